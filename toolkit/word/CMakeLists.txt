add_library(sharp_word INTERFACE)
target_include_directories(sharp_word INTERFACE ${PROJECT_SOURCE_DIR}/toolkit)
target_compile_features(sharp_word INTERFACE cxx_std_20)
