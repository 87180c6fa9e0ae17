# The libFuzzer targets for the deck parser and the scenario reader, a standalone project built with
# clang (the main build is GCC): tests/fuzz/run.cmake configures, builds and runs each for a bounded
# time on its kept corpus.
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/deck_fuzz -max_total_time=60 new/ tests/fuzz/corpus/deck
#   build-fuzz/scenario_fuzz -max_total_time=60 new/ tests/fuzz/corpus/scenario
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
# The scenario reader needs the light harness headers (harness/configuration.hpp, not avionics.hpp)
# and the navaid and sensor error models it checks (aircraft/environment), not the NEWFI types.
sharp_fuzzer(scenario_fuzz scenario_fuzz.cpp
             ${SHARP_ROOT}/toolkit/harness/scenario.cpp ${SHARP_ROOT}/toolkit/harness/navaid_errors.cpp
             ${SHARP_ROOT}/toolkit/harness/form.cpp ${SHARP_ROOT}/toolkit/harness/configuration.cpp
             ${ENVIRONMENT} ${RANDOM})
target_link_libraries(scenario_fuzz PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)
