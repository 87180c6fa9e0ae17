sharp_test(harness_tests scenario.cpp closed_loop.cpp audit_equiv.cpp fixtures.cpp util2.cpp LIBS sharp_harness sharp_program)
