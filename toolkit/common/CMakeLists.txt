# sharp_common: the description of a common block shared by the three forms (docs/stl.md).
add_library(sharp_common common_block.cpp include.cpp)
target_link_libraries(sharp_common PUBLIC sharp_fixed sharp_word sharp_isa fmt::fmt PRIVATE sharp_asm sharp_options)
