sharp_test(autopilot_tests scenarios.cpp LIBS sharp_harness sharp_program nlohmann_json::nlohmann_json)
target_compile_definitions(autopilot_tests PRIVATE SHARP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
