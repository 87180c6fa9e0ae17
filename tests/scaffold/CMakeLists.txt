# `sharp new-routine` (docs/new-routine.md): the command on a scratch copy of the files it reads and
# edits, its refusals, and (release only) the replay of docs/new-routine.md, which rebuilds a copy of
# the whole tree with the new routine and runs its generated test (the generated code of the
# routines in the tree is covered by the normal suite).
sharp_test(test_scaffold scaffold.cpp LIBS fmt::fmt)
sharp_test_runs_cli(test_scaffold)

if(NOT SHARP_SANITIZE)
  add_test(NAME scaffold:replay-new-routine
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/replay-doc.sh ${PROJECT_SOURCE_DIR}/docs/new-routine.md
                   ${CMAKE_CURRENT_BINARY_DIR}/replay)
  set_tests_properties(scaffold:replay-new-routine PROPERTIES LABELS test_scaffold TIMEOUT 1800 RUN_SERIAL TRUE)
endif()
