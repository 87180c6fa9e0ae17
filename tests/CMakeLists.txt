# Catch2 tests, one executable per folder, registered with CTest.
add_library(sharp_catch_main OBJECT catch_main.cpp)
target_link_libraries(sharp_catch_main PUBLIC Catch2::Catch2)

# sharp_test(NAME sources... LIBS libs...)
function(sharp_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sharp_catch_main sharp_options ${T_LIBS})
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES LABELS ${name})
endfunction()

# A test that runs the built `sharp` and reads the source tree (tests/support/sharp_process.hpp).
function(sharp_test_runs_cli name)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SHARP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SHARP_BINARY="$<TARGET_FILE:sharp>")
  target_link_libraries(${name} PRIVATE fmt::fmt)
  add_dependencies(${name} sharp)
endfunction()

add_subdirectory(word)
add_subdirectory(fixed)
add_subdirectory(isa)
add_subdirectory(asm)
add_subdirectory(emu)
add_subdirectory(environment)
add_subdirectory(aircraft)
add_subdirectory(report)
add_subdirectory(stl)
add_subdirectory(routines)
add_subdirectory(harness)
add_subdirectory(autopilot)
add_subdirectory(bench)
