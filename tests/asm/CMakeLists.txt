sharp_test(test_asm image_io.cpp latint.cpp assembler.cpp disassembler.cpp cli.cpp banks.cpp
           LIBS sharp_asm sharp_stl nlohmann_json::nlohmann_json fmt::fmt)
sharp_test_runs_cli(test_asm)
