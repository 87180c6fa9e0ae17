sharp_test(deck_tests parse.cpp examples.cpp montecarlo.cpp LIBS sharp_deck sharp_program)
sharp_test_runs_cli(deck_tests)

# The parsers' fuzzers (tests/fuzz), built with clang in their own project; not under the
# sanitizer preset, whose GCC flags the fuzzers do not share (they carry ASan and UBSan themselves).
find_program(SHARP_CLANGXX clang++)
if(NOT SHARP_SANITIZE AND SHARP_CLANGXX)
  add_test(NAME fuzz_parsers
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/fuzz
                   -DFUZZ_SECONDS=15 -P ${PROJECT_SOURCE_DIR}/tests/fuzz/run.cmake)
  set_tests_properties(fuzz_parsers PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
