sharp_test(harness_tests scenario.cpp navaid_errors.cpp closed_loop.cpp audit_equiv.cpp fixtures.cpp util2.cpp cli.cpp
           navigation_error.cpp touchdown.cpp tolerances.cpp
           LIBS sharp_harness sharp_program)
sharp_test_runs_cli(harness_tests)
