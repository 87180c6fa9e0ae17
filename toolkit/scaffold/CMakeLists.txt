# `sharp new-routine`: scaffolds a routine in its three forms into the source tree (docs/new-routine.md).
add_library(sharp_scaffold request.cpp tree.cpp forms.cpp scaffold.cpp)
target_include_directories(sharp_scaffold PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
target_link_libraries(sharp_scaffold PUBLIC sharp_support PRIVATE sharp_options sharp_fixed sharp_isa sharp_common sharp_asm sharp_image fmt::fmt)
