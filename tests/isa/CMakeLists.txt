sharp_test(test_isa isa_table.cpp LIBS sharp_isa)
