add_library(sharp_support INTERFACE)
target_include_directories(sharp_support INTERFACE ${PROJECT_SOURCE_DIR}/toolkit)
