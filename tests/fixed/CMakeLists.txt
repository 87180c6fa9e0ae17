sharp_test(test_fixed fixed_types.cpp fixed_trace.cpp latint.cpp LIBS sharp_fixed sharp_avionics_fixed)
