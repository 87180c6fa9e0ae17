# The libFuzzer targets for the deck parser, the scenario reader and its [montecarlo] table, a
# standalone project built with clang (the main build is GCC): tests/fuzz/run.cmake configures,
# builds and runs each for a bounded time on its kept corpus.
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/deck_fuzz -max_total_time=60 new/ tests/fuzz/corpus/deck
#   build-fuzz/scenario_fuzz -max_total_time=60 new/ tests/fuzz/corpus/scenario
#   build-fuzz/montecarlo_fuzz -max_total_time=60 new/ tests/fuzz/corpus/montecarlo
cmake_minimum_required(VERSION 3.22)
project(sharp_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(SHARP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)

function(sharp_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${SHARP_ROOT}/toolkit ${SHARP_ROOT})
  target_compile_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE fmt::fmt)
endfunction()

# The deck parser needs nothing but support/error.hpp.
sharp_fuzzer(deck_fuzz deck_fuzz.cpp ${SHARP_ROOT}/toolkit/deck/parse.cpp)
file(GLOB ENVIRONMENT ${SHARP_ROOT}/aircraft/environment/*.cpp)
file(GLOB RANDOM ${SHARP_ROOT}/toolkit/random/*.cpp)
# The scenario reader needs the light harness headers (harness/configuration.hpp, not avionics.hpp),
# the navaid and sensor error models it checks (aircraft/environment) and the waypoints it expands
# (harness/waypoints.cpp), not the NEWFI types.
set(SCENARIO_READER
    ${SHARP_ROOT}/toolkit/harness/scenario.cpp ${SHARP_ROOT}/toolkit/harness/navaid_errors.cpp
    ${SHARP_ROOT}/toolkit/harness/form.cpp ${SHARP_ROOT}/toolkit/harness/configuration.cpp
    ${SHARP_ROOT}/toolkit/harness/waypoints.cpp ${ENVIRONMENT} ${RANDOM})
sharp_fuzzer(scenario_fuzz scenario_fuzz.cpp ${SCENARIO_READER})
target_link_libraries(scenario_fuzz PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)

# The [montecarlo] reader (montecarlo/spec.cpp) on the scenario reader, with the program's cells as
# montecarlo::ProgramCells: the STL names from every avionics-fixed/stl_*.def, included by the
# generated stl_tables.inc, not the common block (its NEWFI types need std::source_location).
file(GLOB STL_TABLES ${SHARP_ROOT}/avionics-fixed/stl_*.def)
set(STL_INCLUDES "")
foreach(table ${STL_TABLES})
  string(APPEND STL_INCLUDES "#include \"${table}\"\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/stl_tables.inc CONTENT "${STL_INCLUDES}")
sharp_fuzzer(montecarlo_fuzz montecarlo_fuzz.cpp ${SHARP_ROOT}/toolkit/montecarlo/spec.cpp ${SCENARIO_READER})
target_include_directories(montecarlo_fuzz PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(montecarlo_fuzz PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)
