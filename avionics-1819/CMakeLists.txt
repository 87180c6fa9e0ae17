# The 1819A listings of the avionics routines, assembled by the toolkit as one program
# (docs/assembler.md). The image and listing land in this folder's build directory for the emulator.
file(GLOB avionics_1819_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.s)
file(GLOB avionics_1819_includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.inc)
list(SORT avionics_1819_sources)
set(avionics_1819_image ${CMAKE_CURRENT_BINARY_DIR}/avionics-1819.img)
set(avionics_1819_listing ${CMAKE_CURRENT_BINARY_DIR}/avionics-1819.lst)
add_custom_command(
  OUTPUT ${avionics_1819_image} ${avionics_1819_listing}
  COMMAND $<TARGET_FILE:sharp> asm ${avionics_1819_sources} -o ${avionics_1819_image}
          --listing ${avionics_1819_listing}
  DEPENDS sharp ${avionics_1819_sources} ${avionics_1819_includes}
  COMMENT "Assembling the 1819A listings"
  VERBATIM)
add_custom_target(avionics_1819 ALL DEPENDS ${avionics_1819_image} ${avionics_1819_listing})
