add_library(sharp_image image_io.cpp)
target_link_libraries(sharp_image PUBLIC sharp_word sharp_support PRIVATE sharp_options fmt::fmt)
