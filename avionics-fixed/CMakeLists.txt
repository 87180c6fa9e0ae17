# sharp_avionics_fixed: the NEWFI (scaled-integer) forms of the avionics routines. Headers are
# included as "avionics-fixed/<routine>.hpp" from the repository root.
add_library(sharp_avionics_fixed latint.cpp)
target_include_directories(sharp_avionics_fixed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_avionics_fixed PUBLIC sharp_fixed PRIVATE sharp_options)
