# sharp_montecarlo: campaigns of dispersed closed-loop runs and their statistics (docs/montecarlo.md).
find_package(tomlplusplus REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
add_library(sharp_montecarlo statistics.cpp spec.cpp campaign.cpp database.cpp results.cpp)
target_include_directories(sharp_montecarlo PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
# No fused multiply-add contraction: a campaign's statistics must be the same bits on every machine.
target_compile_options(sharp_montecarlo PRIVATE -ffp-contract=off)
target_link_libraries(sharp_montecarlo
  PUBLIC sharp_harness sharp_random sharp_support nlohmann_json::nlohmann_json
  PRIVATE sharp_options fmt::fmt tomlplusplus::tomlplusplus SQLite::SQLite3 Threads::Threads)
