#pragma once
// A campaign split over the processes of an MPI job (`mpirun -n K sharp montecarlo ...`,
// docs/montecarlo.md "Cluster"): rank r flies the runs of shard r/K on its own threads and sends each
// finished run to rank 0, which folds every run in run order, as `sharp merge` does, and alone keeps
// the database and writes the results. The statistics are the bits of the serial campaign.
//
// mpi.cpp is built when CMake's SHARP_MPI is on (an MPI was found); otherwise mpi_off.cpp, in which a
// job is always one process and being started by mpirun is an error. Nothing else knows which.
#include <optional>
#include <string_view>

#include "montecarlo/campaign.hpp"

namespace sharp::montecarlo::mpi {

// This process's place in its MPI job. MPI is initialised only when an MPI launcher (mpirun, srun)
// started the process, so a plain `sharp montecarlo` never touches it.
class Job {
 public:
  Job();
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  // Prints "sharp: error: rank R: MESSAGE" and ends every rank of the job with a non-zero exit.
  [[noreturn]] void abort(std::string_view message) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

// The campaign flown by every rank of the job (the whole of `o.shard` is the campaign: a job does
// not fly a shard). Rank 0 returns the outcome of the whole campaign; the other ranks return nothing.
// `o.db` and `o.progress` are used on rank 0 only; `o.stop_after` is the job's total, split over the
// ranks as the runs are. With one process this is run_campaign.
std::optional<Outcome> run_campaign(const Job& job, const Campaign& c, const CampaignOptions& o);

}  // namespace sharp::montecarlo::mpi
