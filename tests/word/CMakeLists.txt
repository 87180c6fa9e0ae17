sharp_test(test_word word_basics.cpp word_properties.cpp LIBS sharp_word Boost::headers)
# Random operand sets per operation in the property tests. The release run proves the 10^6 the
# issue asks for; the sanitizer build checks the same code paths on a tenth of them.
if(SHARP_SANITIZE)
  target_compile_definitions(test_word PRIVATE SHARP_PROPERTY_CASES=100000)
else()
  target_compile_definitions(test_word PRIVATE SHARP_PROPERTY_CASES=1000000)
endif()
