sharp_test(budget_tests estimate.cpp tradeoff.cpp cli.cpp LIBS sharp_harness sharp_program nlohmann_json::nlohmann_json)
sharp_test_runs_cli(budget_tests)
