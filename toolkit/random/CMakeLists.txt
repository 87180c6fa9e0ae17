add_library(sharp_random random.cpp)
target_include_directories(sharp_random PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
# No fused multiply-add contraction: the draws must be the same bits on every IEEE-754 platform.
target_compile_options(sharp_random PRIVATE -ffp-contract=off)
target_link_libraries(sharp_random PRIVATE sharp_options)
