# The benchmark workloads, shared by the Google Benchmark programs and `sharp bench`.
add_library(sharp_bench_workloads emulator.cpp aircraft.cpp closed_loop.cpp)
target_include_directories(sharp_bench_workloads PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_bench_workloads PUBLIC sharp_emu sharp_isa sharp_aircraft sharp_aircraft_environment
                      sharp_harness PRIVATE sharp_options fmt::fmt)
