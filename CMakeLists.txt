cmake_minimum_required(VERSION 3.25)
project(sharp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHARP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHARP_WERROR "Treat warnings as errors" ON)

# A compiler cache, when the machine has one: rebuilding a copy of the tree (the scaffold and
# tutorial tests build one) then compiles only what differs. Paths are made relative to the tree so
# that copies share entries.
find_program(SHARP_CCACHE ccache)
if(SHARP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${SHARP_CCACHE})
endif()

add_library(sharp_options INTERFACE)
target_compile_options(sharp_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${SHARP_WERROR}>:-Werror>)
if(SHARP_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires on libstdc++'s own std::regex and std::function under the
  # sanitizers' instrumentation; the release build keeps the warning for our code.
  target_compile_options(sharp_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  target_link_options(sharp_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2.13 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(benchmark REQUIRED)

include(CTest)
include(Catch)

add_subdirectory(toolkit)
add_subdirectory(aircraft)
add_subdirectory(avionics-float)
add_subdirectory(avionics-fixed)
add_subdirectory(avionics-1819)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
