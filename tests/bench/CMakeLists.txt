sharp_test(bench_tests cli.cpp workloads.cpp LIBS sharp_bench_workloads sharp_program nlohmann_json::nlohmann_json)
sharp_test_runs_cli(bench_tests)
