# sharp_emu: the 1819A emulator and its console (docs/emulator.md).
add_library(sharp_emu machine.cpp execute.cpp io.cpp events.cpp symbols.cpp console.cpp)
target_link_libraries(sharp_emu PUBLIC sharp_isa sharp_image sharp_asm sharp_support PRIVATE sharp_options fmt::fmt)
