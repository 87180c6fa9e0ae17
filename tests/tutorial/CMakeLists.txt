# The tutorial (docs/tutorial.md) replayed command by command in a fresh copy of the tree: HDTCF
# scaffolded, taken through its three forms from examples/tutorial/, built, tested and compared.
# It rebuilds the copy, so it runs in release builds only; the sanitizer build runs the same
# routines' tests in place.
if(NOT SHARP_SANITIZE)
  add_test(NAME tutorial:replay
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/replay-doc.sh ${PROJECT_SOURCE_DIR}/docs/tutorial.md
                   ${CMAKE_CURRENT_BINARY_DIR}/replay)
  set_tests_properties(tutorial:replay PROPERTIES LABELS tutorial TIMEOUT 1800 RUN_SERIAL TRUE)
endif()
