sharp_test(test_montecarlo statistics.cpp spec.cpp reader_faults.cpp campaign.cpp cli.cpp stats.cpp landing.cpp LIBS sharp_montecarlo sharp_program)
sharp_test_runs_cli(test_montecarlo)
# Whole campaigns through the built `sharp`: serial = threads = shards merged, a real kill and resume,
# and `mpirun -n K` when the MPI build is on (SHARP_MPI, toolkit/montecarlo/CMakeLists.txt).
target_sources(test_montecarlo PRIVATE agreement.cpp kill.cpp)
if(SHARP_MPI)
  target_sources(test_montecarlo PRIVATE mpi.cpp)
  target_compile_definitions(test_montecarlo PRIVATE SHARP_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
