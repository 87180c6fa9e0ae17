# sharp_aircraft: the C-8A's equations of motion, atmosphere, aerodynamics, engines, controls,
# landing gear, trim and linearisation. Depends on Eigen only (and the toolkit's error type).
add_library(sharp_aircraft
  aerodynamics.cpp
  aircraft.cpp
  atmosphere.cpp
  c8a_data.cpp
  controls.cpp
  engine.cpp
  landing_gear.cpp
  linear_model.cpp
  printout.cpp
  rigid_body.cpp
  trim.cpp)
target_include_directories(sharp_aircraft PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sharp_aircraft PUBLIC Eigen3::Eigen sharp_support PRIVATE sharp_options fmt::fmt)

# The offline calibration of the [FIT] coefficients (scripts/calibrate-aircraft runs it).
add_executable(c8a_calibrate calibrate/c8a_calibrate.cpp)
target_link_libraries(c8a_calibrate PRIVATE sharp_aircraft sharp_options)
