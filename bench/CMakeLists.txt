# Benchmarks (Google Benchmark). Figures are reported in closing notes as medians of repetitions:
#   build/release/bench/<name> --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
function(sharp_bench name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} ${B_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sharp_options benchmark::benchmark ${B_LIBS})
endfunction()

add_subdirectory(workloads)

sharp_bench(aircraft_cycle aircraft_cycle.cpp LIBS sharp_bench_workloads)
sharp_bench(environment_cycle environment_cycle.cpp LIBS sharp_bench_workloads)
sharp_bench(fixed_kernel fixed_kernel.cpp LIBS sharp_fixed)
sharp_bench(emu_throughput emu_throughput.cpp LIBS sharp_bench_workloads)
sharp_bench(closed_loop closed_loop.cpp LIBS sharp_bench_workloads sharp_program)
sharp_bench(montecarlo_campaign montecarlo.cpp LIBS sharp_montecarlo sharp_program)  # docs/montecarlo.md
