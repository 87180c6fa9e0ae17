# The 1819A listings of the avionics routines, assembled by the toolkit as one program
# (docs/assembler.md). The STL common include they share is generated from the one STL table
# (`sharp stl --include`, docs/stl.md) into this folder's build directory, which the assembly
# searches (-I). The image and listing land there too, for the emulator.
file(GLOB avionics_1819_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.s)
list(SORT avionics_1819_sources)
set(avionics_1819_stl_include ${CMAKE_CURRENT_BINARY_DIR}/stl.inc)
set(avionics_1819_image ${CMAKE_CURRENT_BINARY_DIR}/avionics-1819.img)
set(avionics_1819_listing ${CMAKE_CURRENT_BINARY_DIR}/avionics-1819.lst)
add_custom_command(
  OUTPUT ${avionics_1819_stl_include}
  COMMAND $<TARGET_FILE:sharp> stl --include ${avionics_1819_stl_include}
  DEPENDS sharp
  COMMENT "Generating the STL common include"
  VERBATIM)
add_custom_command(
  OUTPUT ${avionics_1819_image} ${avionics_1819_listing}
  COMMAND $<TARGET_FILE:sharp> asm ${avionics_1819_sources} -I ${CMAKE_CURRENT_BINARY_DIR}
          -o ${avionics_1819_image} --listing ${avionics_1819_listing}
  DEPENDS sharp ${avionics_1819_sources} ${avionics_1819_stl_include}
  COMMENT "Assembling the 1819A listings"
  VERBATIM)
add_custom_target(avionics_1819 ALL DEPENDS ${avionics_1819_image} ${avionics_1819_listing})
