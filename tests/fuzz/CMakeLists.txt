# The libFuzzer target for the deck parser, a standalone project built with clang (the main build is
# GCC): tests/fuzz/run.cmake configures, builds and runs it for a bounded time on the kept corpus.
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/deck_fuzz -max_total_time=60 new/ tests/fuzz/corpus/deck
cmake_minimum_required(VERSION 3.22)
project(sharp_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(SHARP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(fmt REQUIRED)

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
