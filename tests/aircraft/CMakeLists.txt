sharp_test(test_aircraft
  test_aerodynamics.cpp test_atmosphere.cpp test_controls.cpp test_dynamics.cpp test_engine.cpp
  test_printout.cpp test_rigid_body.cpp test_simulation.cpp test_trim.cpp
  LIBS sharp_aircraft)

# The `sharp trim` command end to end: JSON fields, the print-out, and a clear error exit.
add_test(NAME "sharp-trim:json" COMMAND sharp trim --veq-kt 72.15 --h-ft 600 --gamma-deg -6 --flaps-deg 40 --json)
set_tests_properties("sharp-trim:json" PROPERTIES LABELS test_aircraft
  PASS_REGULAR_EXPRESSION "\"converged\": true.*\"pclp_deg\": 21\\.[0-9]+.*\"theta_deg\": -8\\.2")
add_test(NAME "sharp-trim:printout" COMMAND sharp trim --veq-kt 137.1 --h-ft 1500 --gamma-deg 0 --flaps-deg 0)
set_tests_properties("sharp-trim:printout" PROPERTIES LABELS test_aircraft
  PASS_REGULAR_EXPRESSION "TRIM IS SUCCESSFUL.*C-8 INITIAL CONDITION PRINTOUT.*THET =  0\\.2[0-9]+E 01")
add_test(NAME "sharp-trim:bad-flaps" COMMAND sharp trim --veq-kt 72 --h-ft 600 --gamma-deg -6 --flaps-deg 50)
set_tests_properties("sharp-trim:bad-flaps" PROPERTIES LABELS test_aircraft WILL_FAIL TRUE)
add_test(NAME "sharp-trim:bad-flaps-message" COMMAND sharp trim --veq-kt 72 --h-ft 600 --gamma-deg -6 --flaps-deg 50)
set_tests_properties("sharp-trim:bad-flaps-message" PROPERTIES LABELS test_aircraft
  PASS_REGULAR_EXPRESSION "sharp: error: trim: flaps 50 deg are outside")
