# sharp_avionics_float: the float (NEWFL) forms of the avionics routines, in physical units
# (docs/routines.md). Headers are included as "avionics-float/<name>.hpp" from the repository root.
add_library(sharp_avionics_float
  ap4d.cpp
  approach.cpp
  clock.cpp
  engage.cpp
  g4dbeg.cpp
  guidance.cpp
  hold.cpp
  ils.cpp
  input.cpp
  integ.cpp
  lateral.cpp
  latint.cpp
  limit.cpp
  locapp.cpp
  modes.cpp
  navcom.cpp
  navigation.cpp
  navfilter.cpp
  pitch.cpp
  roll.cpp
  speed.cpp
  vertical.cpp
  vor.cpp
  wind.cpp
  # sharp new-routine: NEWFL sources above this line (docs/new-routine.md)
  )
target_include_directories(sharp_avionics_float PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_avionics_float PUBLIC sharp_harness sharp_stl PRIVATE sharp_options)
