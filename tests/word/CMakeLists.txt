sharp_test(test_word word_basics.cpp LIBS sharp_word)
