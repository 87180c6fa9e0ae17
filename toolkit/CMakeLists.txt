# Generic machinery. Each module is a library named sharp_<module>; headers are included as
# "module/header.hpp" relative to this folder.
add_subdirectory(support)
add_subdirectory(word)
add_subdirectory(random)
add_subdirectory(fixed)
add_subdirectory(isa)
add_subdirectory(image)
add_subdirectory(asm)
add_subdirectory(common)
add_subdirectory(emu)
add_subdirectory(report)
add_subdirectory(harness)
add_subdirectory(cli)
