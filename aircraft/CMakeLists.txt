# The simulated C-8A (the report's "8400 side"): core = rigid body, atmosphere, aerodynamics, engines,
# controls, gear and trim; environment = winds, turbulence, navaid signals and sensors. They meet at
# aircraft/state.hpp and neither depends on the other.
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/environment/CMakeLists.txt)
  add_subdirectory(environment)
endif()
