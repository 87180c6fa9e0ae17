# The `sharp` command. Each subcommand lives in its own file and is declared in commands.hpp.
add_executable(sharp main.cpp demo.cpp)
target_link_libraries(sharp PRIVATE sharp_options sharp_support sharp_word sharp_isa CLI11::CLI11)
