# The aircraft's environment: WINDC (winds, Dryden turbulence), NAVMLS and VORTC (navaid signals) and
# the sensor side of UTIL2/INPUT. See docs/environment.md.
add_library(sharp_aircraft_environment
  airfield.cpp checks.cpp environment.cpp error_model.cpp ils.cpp mls.cpp sensors.cpp tacan.cpp
  turbulence.cpp wind.cpp windc.cpp)
target_include_directories(sharp_aircraft_environment PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(sharp_aircraft_environment PRIVATE -ffp-contract=off)
target_link_libraries(sharp_aircraft_environment
  PUBLIC sharp_random sharp_support Eigen3::Eigen
  PRIVATE sharp_options fmt::fmt)
