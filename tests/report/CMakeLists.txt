sharp_test(test_report sample.cpp validate.cpp terminal.cpp csv.cpp html.cpp downsample.cpp browser.cpp
           navigation.cpp touchdown.cpp
           LIBS sharp_report nlohmann_json::nlohmann_json fmt::fmt)
sharp_test_runs_cli(test_report)  # tests/support: its scratch folders
