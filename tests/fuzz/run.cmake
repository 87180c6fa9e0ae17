# ctest's fuzz_parsers: builds tests/fuzz with clang and runs each target (docs/decks.md) for FUZZ_SECONDS on a copy
# of the kept corpus (new inputs go to the build folder; tests/fuzz/corpus is only read).
#   cmake -DSOURCE=<repo> -DBUILD=<dir> -DFUZZ_SECONDS=15 -P run.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/tests/fuzz -B ${BUILD} -G Ninja -DCMAKE_CXX_COMPILER=clang++
                        -DCMAKE_BUILD_TYPE=RelWithDebInfo RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the fuzzers failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzzers failed")
endif()
foreach(target deck scenario montecarlo)
  file(MAKE_DIRECTORY ${BUILD}/new/${target})
  execute_process(COMMAND ${BUILD}/${target}_fuzz -max_total_time=${FUZZ_SECONDS} -seed=1975 -max_len=4096
                          -artifact_prefix=${BUILD}/${target}- ${BUILD}/new/${target} ${SOURCE}/tests/fuzz/corpus/${target}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${target}_fuzz found a failure: the input is ${BUILD}/${target}-*")
  endif()
endforeach()
