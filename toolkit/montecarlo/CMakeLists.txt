# sharp_montecarlo: campaigns of dispersed closed-loop runs and their statistics (docs/montecarlo.md).
find_package(tomlplusplus REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
add_library(sharp_montecarlo statistics.cpp spec.cpp program_spec.cpp campaign.cpp database.cpp results.cpp)
target_include_directories(sharp_montecarlo PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
# No fused multiply-add contraction: a campaign's statistics must be the same bits on every machine.
target_compile_options(sharp_montecarlo PRIVATE -ffp-contract=off)
target_link_libraries(sharp_montecarlo
  PUBLIC sharp_harness sharp_random sharp_support nlohmann_json::nlohmann_json
  PRIVATE sharp_options sharp_report fmt::fmt tomlplusplus::tomlplusplus SQLite::SQLite3 Threads::Threads)
# MPI, optional (docs/montecarlo.md "Cluster"): `mpirun -n K sharp montecarlo` splits a campaign over
# K processes (mpi.cpp, the C API). Without it mpi_off.cpp flies every campaign in one process.
# FindMPI's C component (libmpi alone; its CXX one adds the removed C++ bindings) needs C enabled.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C)
endif()
option(SHARP_MPI "Build MPI campaigns (needs an MPI, e.g. Debian's libopenmpi-dev)" ${MPI_C_FOUND})
if(SHARP_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_sources(sharp_montecarlo PRIVATE mpi.cpp)
  target_link_libraries(sharp_montecarlo PRIVATE MPI::MPI_C)
else()
  target_sources(sharp_montecarlo PRIVATE mpi_off.cpp)
endif()
