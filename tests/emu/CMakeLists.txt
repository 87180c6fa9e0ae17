sharp_test(test_emu instructions.cpp faults.cpp latint.cpp differential.cpp debugging.cpp console.cpp
           cli.cpp LIBS sharp_emu fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(test_emu PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_emu PRIVATE SHARP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SHARP_BINARY="$<TARGET_FILE:sharp>")
add_dependencies(test_emu sharp)
