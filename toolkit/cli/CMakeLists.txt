# The `sharp` command. Each subcommand lives in its own file and is declared in commands.hpp.
add_executable(sharp main.cpp demo.cpp asm.cpp isa_doc.cpp)
target_link_libraries(sharp PRIVATE sharp_options sharp_support sharp_word sharp_isa CLI11::CLI11)
target_link_libraries(sharp PRIVATE sharp_asm sharp_image fmt::fmt nlohmann_json::nlohmann_json)
target_sources(sharp PRIVATE emu.cpp debug.cpp)
target_link_libraries(sharp PRIVATE sharp_emu)
target_sources(sharp PRIVATE trim.cpp)
target_link_libraries(sharp PRIVATE sharp_aircraft)
target_link_libraries(sharp PRIVATE sharp_avionics_fixed)  # `sharp demo`: LATINT in NEWFI form
target_sources(sharp PRIVATE stl.cpp)
target_link_libraries(sharp PRIVATE sharp_stl)
target_sources(sharp PRIVATE compare.cpp equiv.cpp bench.cpp)  # docs/harness.md, docs/benchmarks.md
target_sources(sharp PRIVATE budget.cpp)  # docs/budget.md
target_link_libraries(sharp PRIVATE sharp_harness sharp_report sharp_program sharp_bench_workloads)
target_sources(sharp PRIVATE run.cpp)  # run, convert: docs/decks.md
target_link_libraries(sharp PRIVATE sharp_deck)
target_sources(sharp PRIVATE new_routine.cpp)  # docs/new-routine.md
target_link_libraries(sharp PRIVATE sharp_scaffold)
target_sources(sharp PRIVATE montecarlo.cpp)  # montecarlo, merge: docs/montecarlo.md
target_link_libraries(sharp PRIVATE sharp_montecarlo)
