add_library(sharp_isa isa.cpp)
target_link_libraries(sharp_isa PUBLIC sharp_word PRIVATE sharp_options)
