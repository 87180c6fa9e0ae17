add_library(sharp_montecarlo statistics.cpp)
target_include_directories(sharp_montecarlo PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
# No fused multiply-add contraction: a campaign's statistics must be the same bits on every machine.
target_compile_options(sharp_montecarlo PRIVATE -ffp-contract=off)
target_link_libraries(sharp_montecarlo PRIVATE sharp_options)
