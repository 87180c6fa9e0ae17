# sharp_stl: the STOLAND STL common block, one definition in stl_cells.def and stl_routine_cells.def
# (docs/stl.md). sharp_avionics_fixed: the NEWFI (scaled-integer) forms of the avionics routines.
# Headers are included as "avionics-fixed/<name>.hpp" from the repository root.
add_library(sharp_stl stl.cpp)
target_include_directories(sharp_stl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_stl PUBLIC sharp_common sharp_fixed PRIVATE sharp_options)

add_library(sharp_avionics_fixed latint.cpp limit.cpp integ.cpp clock.cpp engage.cpp modes.cpp input.cpp pitch.cpp roll.cpp vertical.cpp
  lateral.cpp speed.cpp navigation.cpp
  ils.cpp
  wind.cpp
  navfilter.cpp
  guidance.cpp
  g4dbeg.cpp
  vor.cpp
  navcom.cpp
  approach.cpp
  ap4d.cpp
  locapp.cpp
  # sharp new-routine: NEWFI sources above this line (docs/new-routine.md)
  )
target_include_directories(sharp_avionics_fixed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_avionics_fixed PUBLIC sharp_fixed sharp_stl PRIVATE sharp_options)

# sharp_program: the STOLAND program of routines registered once in three forms (program.hpp).
add_library(sharp_program program.cpp program_modes.cpp program_vertical.cpp program_lateral.cpp program_speed.cpp
  program_navigation.cpp program_navfilter.cpp program_wind.cpp program_ils.cpp program_user.cpp
  program_guidance.cpp program_g4dbeg.cpp program_vor.cpp program_approach.cpp
  program_ap4d.cpp program_locapp.cpp program_navcom.cpp stored_trajectory.cpp)
target_include_directories(sharp_program PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_program
  PUBLIC sharp_harness sharp_stl sharp_avionics_fixed sharp_avionics_float sharp_avionics_1819
  PRIVATE sharp_options)
