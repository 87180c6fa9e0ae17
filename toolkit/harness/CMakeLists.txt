# sharp_harness: the closed-loop harness (docs/harness.md): routines in three forms, the executive,
# the aircraft interface UTIL2, the scenario runner, the comparison document, equivalence and audit.
find_package(tomlplusplus REQUIRED)
add_library(sharp_harness form.cpp routine.cpp cells.cpp configuration.cpp avionics.cpp util2.cpp scenario.cpp navaid_errors.cpp run.cpp compare.cpp
            equiv.cpp audit.cpp budget.cpp waypoints.cpp)
target_include_directories(sharp_harness PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
target_compile_definitions(sharp_harness PRIVATE SHARP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sharp_harness
  PUBLIC sharp_fixed sharp_word sharp_support sharp_emu sharp_common sharp_aircraft sharp_aircraft_environment
         nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE sharp_asm sharp_random tomlplusplus::tomlplusplus sharp_options)
