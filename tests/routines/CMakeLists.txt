sharp_test(test_routines fixture.cpp equivalence.cpp behaviour.cpp executive.cpp modes.cpp lateral.cpp speed.cpp vertical.cpp navigation.cpp
           ils.cpp
           wind.cpp dead_reckoning.cpp
           navfilter.cpp
           navigation_loop.cpp navigation_scenarios.cpp
           vor.cpp
           navcom.cpp tesxan.cpp
           guidance.cpp
           g4dbeg.cpp
           approach.cpp
           locapp.cpp
           ap4d.cpp
           full_auto.cpp
           # sharp new-routine: tests above this line (docs/new-routine.md)
           LIBS sharp_program sharp_asm sharp_emu fmt::fmt)
target_include_directories(test_routines PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_routines PRIVATE SHARP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
