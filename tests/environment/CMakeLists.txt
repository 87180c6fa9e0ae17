sharp_test(test_environment
  random_test.cpp wind_test.cpp turbulence_test.cpp mls_test.cpp tacan_test.cpp sensors_test.cpp
  environment_test.cpp ils_test.cpp
  LIBS sharp_aircraft_environment)
