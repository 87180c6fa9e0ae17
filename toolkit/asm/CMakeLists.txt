add_library(sharp_asm syntax.cpp fields.cpp source_files.cpp assembler.cpp listing.cpp disassembler.cpp
            calls.cpp)
target_link_libraries(sharp_asm PUBLIC sharp_isa sharp_image PRIVATE sharp_options fmt::fmt)
