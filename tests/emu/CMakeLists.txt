sharp_test(test_emu instructions.cpp faults.cpp latint.cpp differential.cpp debugging.cpp console.cpp
           cli.cpp banks.cpp LIBS sharp_emu sharp_asm sharp_stl fmt::fmt nlohmann_json::nlohmann_json)
sharp_test_runs_cli(test_emu)
