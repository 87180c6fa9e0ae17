sharp_test(test_docs cli_reference.cpp links.cpp LIBS fmt::fmt)
sharp_test_runs_cli(test_docs)
