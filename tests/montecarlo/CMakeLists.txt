sharp_test(test_montecarlo statistics.cpp spec.cpp campaign.cpp cli.cpp LIBS sharp_montecarlo sharp_program)
sharp_test_runs_cli(test_montecarlo)
