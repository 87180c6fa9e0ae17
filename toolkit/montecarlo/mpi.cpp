// The MPI build of montecarlo/mpi.hpp (CMake's SHARP_MPI): the C API of MPI, called from the main
// thread only (MPI_THREAD_FUNNELED); the worker threads only fly.
#include "montecarlo/mpi.hpp"

// The C API only: mpi.h would otherwise declare MPI's C++ bindings (removed in MPI-3), which need
// their own library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include <fmt/format.h>

#include "montecarlo/database.hpp"
#include "support/error.hpp"

namespace sharp::montecarlo::mpi {

namespace {

constexpr int kRecordTag = 1;  // a finished run
constexpr int kEndTag = 2;     // a rank has flown all it will (no data)

// Set by every MPI launcher we know: Open MPI's mpirun, MPICH's hydra, Slurm's srun with PMI or PMIx.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw Error(fmt::format("MPI: {} failed (error {})", what, status));
}

int as_count(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(INT_MAX)) throw Error(fmt::format("MPI: {} too large to send ({} bytes)", what, n));
  return static_cast<int>(n);
}

// A run record as bytes (the ranks of a job share one architecture): its index, seed, the sizes of
// its parts, then the draws, the values and the stop text.
std::vector<char> pack(const RunRecord& r) {
  const std::uint64_t head[5] = {r.run, r.seed, r.drawn.size(), r.values.size(), r.stop.size()};
  std::vector<char> out(sizeof head + (r.drawn.size() + r.values.size()) * sizeof(double) + r.stop.size());
  char* at = out.data();
  const auto put = [&](const void* p, std::size_t n) {
    if (n) std::memcpy(at, p, n);
    at += n;
  };
  put(head, sizeof head);
  put(r.drawn.data(), r.drawn.size() * sizeof(double));
  put(r.values.data(), r.values.size() * sizeof(double));
  put(r.stop.data(), r.stop.size());
  return out;
}

RunRecord unpack(const std::vector<char>& bytes) {
  std::uint64_t head[5];
  if (bytes.size() < sizeof head) throw Error("MPI: a run record too short to read");
  std::memcpy(head, bytes.data(), sizeof head);
  if (bytes.size() != sizeof head + (head[2] + head[3]) * sizeof(double) + head[4])
    throw Error(fmt::format("MPI: the record of run {} has the wrong size", head[0]));
  RunRecord r;
  r.run = head[0];
  r.seed = head[1];
  r.drawn.resize(head[2]);
  r.values.resize(head[3]);
  r.stop.resize(head[4]);
  const char* at = bytes.data() + sizeof head;
  const auto get = [&](void* p, std::size_t n) {
    if (n) std::memcpy(p, at, n);
    at += n;
  };
  get(r.drawn.data(), r.drawn.size() * sizeof(double));
  get(r.values.data(), r.values.size() * sizeof(double));
  get(r.stop.data(), r.stop.size());
  return r;
}

// Every rank must fly the campaign rank 0 flies: the same scenario text, seed and number of runs
// (a node that reads another copy of the file would otherwise give other runs).
void check_same_campaign(const Job& job, const Campaign& c) {
  std::string mine = fmt::format("{}\n{}\n{}", c.spec.seed, c.spec.runs, c.text);
  std::uint64_t size = mine.size();
  check(MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string theirs = job.rank() == 0 ? mine : std::string(size, '\0');
  check(MPI_Bcast(theirs.data(), as_count(theirs.size(), "the scenario"), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  if (theirs != mine)
    throw Error(fmt::format("the campaign (scenario file {}, seed, runs) differs from rank 0's", c.scenario.file.string()));
}

// The runs already in rank 0's database (a resume), which no rank flies.
std::vector<char> stored_runs(const Job& job, const Campaign& c, const Database* db) {
  std::vector<char> stored(c.spec.runs, 0);
  if (job.rank() == 0 && db)
    for (std::uint64_t run = 0; run < c.spec.runs; ++run) stored[run] = db->has_run(run) ? 1 : 0;
  check(MPI_Bcast(stored.data(), as_count(stored.size(), "the stored runs"), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return stored;
}

// Rank 0's side: takes the runs as they are flown, here or by the other ranks, and folds them in run
// order. With a database every run goes into it and is read back at its turn, so rank 0's memory does
// not grow with the runs; without one, the runs that arrive before their turn wait in memory.
class Collector {
 public:
  Collector(const Job& job, const Campaign& c, const CampaignOptions& o, std::vector<char> stored)
      : job_(job), o_(o), stored_(std::move(stored)), out_{Statistics(c, o.db ? o.db->nominal() : fly_nominal(c)), 0, false} {}

  void accept(RunRecord&& r) {
    if (r.run >= stored_.size() || r.run < next_fold_) throw Error(fmt::format("MPI: run {} received out of place", r.run));
    ++out_.flown;
    if (!o_.db) {
      ready_.emplace(r.run, std::move(r));
      return;
    }
    o_.db->put(r);
    stored_[r.run] = 1;
  }

  // The messages of the other ranks: those already here, or (wait) at least one.
  void receive(bool wait) {
    for (;;) {
      int here = 0;
      MPI_Status status;
      if (wait) {
        check(MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
        here = 1;
        wait = false;
      } else {
        check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &here, &status), "MPI_Iprobe");
      }
      if (!here) return;
      if (status.MPI_TAG == kEndTag) {
        check(MPI_Recv(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kEndTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        ++ended_;
        continue;
      }
      int bytes = 0;
      check(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count");
      std::vector<char> buffer(static_cast<std::size_t>(bytes));
      check(MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kRecordTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      accept(unpack(buffer));
    }
  }

  void fold() {
    const std::uint64_t last = stored_.size();
    while (next_fold_ < last) {
      if (const auto it = ready_.find(next_fold_); it != ready_.end()) {
        out_.statistics.add(it->second);
        ready_.erase(it);
      } else if (stored_[next_fold_] && o_.db) {
        out_.statistics.add(*o_.db->run(next_fold_));
      } else {
        return;
      }
      ++next_fold_;
      folded(o_, out_.statistics, next_fold_, last);
    }
  }

  bool all_ended() const { return ended_ == job_.size() - 1; }

  Outcome finish() {
    fold();
    out_.complete = next_fold_ == stored_.size();
    return std::move(out_);
  }

 private:
  const Job& job_;
  const CampaignOptions& o_;
  std::vector<char> stored_;
  Outcome out_;
  std::map<std::uint64_t, RunRecord> ready_;
  std::uint64_t next_fold_ = 0;
  int ended_ = 0;
};

}  // namespace

Job::Job() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
  // An error is ours to report (abort), not MPI's to print and exit on.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  if (provided < MPI_THREAD_FUNNELED && size_ > 1)
    abort("this MPI cannot run worker threads beside MPI calls (MPI_THREAD_FUNNELED)");
}

Job::~Job() {
  if (initialised_) MPI_Finalize();
}

void Job::abort(std::string_view message) const {
  std::fprintf(stderr, "sharp: error: rank %d: %.*s\n", rank_, static_cast<int>(message.size()), message.data());
  std::fflush(stderr);
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, 1);
  std::exit(1);
}

std::optional<Outcome> run_campaign(const Job& job, const Campaign& c, const CampaignOptions& o) {
  if (!job.distributed()) return montecarlo::run_campaign(c, o);
  if (o.shard.count != 1) throw Error("a campaign under mpirun is split over its ranks: it does not fly a --shard");
  check_same_campaign(job, c);
  const std::vector<char> stored = stored_runs(job, c, job.rank() == 0 ? o.db : nullptr);
  const Shard mine{static_cast<std::uint64_t>(job.rank()), static_cast<std::uint64_t>(job.size())};
  // --max-runs is the job's: each rank flies its share of it, split as the runs are.
  const std::uint64_t budget = o.stop_after ? mine.last(o.stop_after) - mine.first(o.stop_after) : UINT64_MAX;
  const auto wanted = [&](std::uint64_t run) { return stored[run] == 0; };
  const std::uint64_t first = mine.first(c.spec.runs), last = mine.last(c.spec.runs);
  std::uint64_t flown = 0;
  if (job.rank() != 0) {
    if (budget > 0)
      fly_runs(c, o.threads, first, last, wanted, [&](RunRecord&& r) {
        const std::vector<char> bytes = pack(r);
        check(MPI_Send(bytes.data(), as_count(bytes.size(), "a run record"), MPI_BYTE, 0, kRecordTag, MPI_COMM_WORLD),
              "MPI_Send");
        return ++flown < budget;
      });
    check(MPI_Send(nullptr, 0, MPI_BYTE, 0, kEndTag, MPI_COMM_WORLD), "MPI_Send");
    return std::nullopt;
  }
  Collector collector(job, c, o, stored);
  if (budget > 0)
    fly_runs(c, o.threads, first, last, wanted, [&](RunRecord&& r) {
      collector.accept(std::move(r));
      collector.receive(false);
      collector.fold();
      return ++flown < budget;
    });
  while (!collector.all_ended()) {
    collector.receive(true);
    collector.fold();
  }
  return collector.finish();
}

}  // namespace sharp::montecarlo::mpi
