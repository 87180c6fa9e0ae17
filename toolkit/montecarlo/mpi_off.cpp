// montecarlo/mpi.hpp without MPI (CMake's SHARP_MPI off): every job is this one process. Started by
// mpirun with several processes, each would fly the whole campaign and write the same files, so
// that is refused with the way to the MPI build.
#include <cstdio>
#include <cstdlib>

#include "montecarlo/mpi.hpp"
#include "support/error.hpp"

namespace sharp::montecarlo::mpi {

namespace {

// The number of processes an MPI launcher (Open MPI's mpirun, MPICH's hydra) says the job has.
long launched_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* size = std::getenv(v)) return std::strtol(size, nullptr, 10);
  return 1;
}

}  // namespace

Job::Job() {
  if (launched_size() > 1)
    throw Error("this sharp was built without MPI (configure with libopenmpi-dev installed, SHARP_MPI=ON): "
                "under mpirun every process would fly the whole campaign");
}

Job::~Job() = default;

void Job::abort(std::string_view message) const {
  std::fprintf(stderr, "sharp: error: %.*s\n", static_cast<int>(message.size()), message.data());
  std::exit(1);
}

std::optional<Outcome> run_campaign(const Job&, const Campaign& c, const CampaignOptions& o) {
  return montecarlo::run_campaign(c, o);
}

}  // namespace sharp::montecarlo::mpi
