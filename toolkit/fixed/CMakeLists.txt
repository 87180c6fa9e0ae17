# sharp_fixed: the NEWFI scaled-integer types (docs/scaled-types.md).
add_library(sharp_fixed trace.cpp convert.cpp)
target_link_libraries(sharp_fixed PUBLIC sharp_word sharp_isa sharp_support fmt::fmt PRIVATE sharp_options)
