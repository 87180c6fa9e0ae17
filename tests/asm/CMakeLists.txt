sharp_test(test_asm image_io.cpp latint.cpp assembler.cpp disassembler.cpp cli.cpp
           LIBS sharp_asm nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(test_asm PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_asm PRIVATE SHARP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SHARP_BINARY="$<TARGET_FILE:sharp>")
add_dependencies(test_asm sharp)
