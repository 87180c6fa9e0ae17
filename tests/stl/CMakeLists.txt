sharp_test(test_stl common_block.cpp stl_table.cpp include.cpp cli.cpp
           LIBS sharp_common sharp_stl sharp_asm nlohmann_json::nlohmann_json fmt::fmt)
sharp_test_runs_cli(test_stl)
