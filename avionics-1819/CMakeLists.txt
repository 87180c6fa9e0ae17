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

# sharp_avionics_1819: the same listings, in the same order, embedded as text (sources.hpp), so the
# harness and the tests assemble them in memory with the generated include.
set(avionics_1819_embedded ${CMAKE_CURRENT_BINARY_DIR}/sources.cpp)
list(JOIN avionics_1819_sources "|" avionics_1819_source_list)
add_custom_command(
  OUTPUT ${avionics_1819_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${avionics_1819_embedded} -DSOURCES=${avionics_1819_source_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${avionics_1819_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the 1819A listings"
  VERBATIM)
add_library(sharp_avionics_1819 ${avionics_1819_embedded})
target_include_directories(sharp_avionics_1819 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_avionics_1819 PUBLIC sharp_harness PRIVATE sharp_options)
