sharp_test(test_montecarlo statistics.cpp LIBS sharp_montecarlo)
