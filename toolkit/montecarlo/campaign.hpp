#pragma once
// A Monte Carlo campaign (docs/montecarlo.md): the scenario's configurations flown N times on
// dispersed conditions, every run a function of (campaign seed, run index) alone, and the statistics
// of each variable at each point folded in run order, so that they are the same bits whatever the
// thread count, the shards, or the interruptions.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/routine.hpp"
#include "harness/scenario.hpp"
#include "montecarlo/spec.hpp"
#include "montecarlo/statistics.hpp"

namespace sharp::montecarlo {

// Everything a campaign is, fixed before its first run.
struct Campaign {
  std::string text;  // the scenario file as read: a database keeps it, to check a resume or a merge
  harness::Scenario scenario;  // every configuration flies its own aircraft (independent mode)
  Spec spec;
  const harness::Program* program = nullptr;
};

// Reads the scenario and its [montecarlo] table; `seed` and `runs` override the file's.
Campaign load_campaign(const std::filesystem::path& file, const harness::Program& program);
Campaign parse_campaign(std::string text, const std::filesystem::path& file, const harness::Program& program);
// A campaign of a scenario already read (a job deck's: deck/campaign.hpp) whose file text, with its
// [montecarlo] table, is `text`.
Campaign make_campaign(std::string text, const std::filesystem::path& file, harness::Scenario scenario,
                       const harness::Program& program);

// Run `run`'s scenario: the campaign's with the run's seed and its drawn dispersions applied, the
// one a `sharp compare` of the run flies (sharp montecarlo --replay RUN --write-scenario FILE).
harness::Scenario run_scenario(const Campaign& c, std::uint64_t run);

// One run's values: per configuration, each variable at each point (NaN where the run ended before
// it), then the per-run scalars of kRunScalars (the worst frame time is NaN unless an 1819A form ran;
// the touchdown's NaN when the run ended in the air), then the time of each of the spec's
// transitions (NaN if the cell never changed).
struct Layout {
  std::size_t configs = 0, variables = 0, points = 0, transitions = 0;
  static constexpr std::size_t kScalars = 10;
  explicit Layout(const Campaign& c);
  std::size_t scalars() const { return kScalars + transitions; }
  std::size_t per_config() const { return variables * points + scalars(); }
  std::size_t size() const { return configs * per_config(); }
  std::size_t sample(std::size_t config, std::size_t variable, std::size_t point) const {
    return config * per_config() + variable * points + point;
  }
  std::size_t scalar(std::size_t config, std::size_t which) const {
    return config * per_config() + variables * points + which;
  }
};

struct RunScalar {
  std::string_view name, unit;
};
inline constexpr std::array<RunScalar, Layout::kScalars> kRunScalars{{{"overflows", ""},
                                                                      {"worst_frame_us", "us"},
                                                                      {"flown_s", "s"},
                                                                      {"touchdown_x", "ft"},
                                                                      {"touchdown_y", "ft"},
                                                                      {"sink_rate", "ft/s"},
                                                                      {"touchdown_at_stop", ""},
                                                                      {"touchdown_theta", "deg"},
                                                                      {"nose_first", ""},
                                                                      {"landed", ""}}};
// Where the touchdown's are among them, and the first transition (Layout::scalar's `which`).
// touchdown_at_stop is 1 when the run's touchdown is its stop at the stop height, before the main
// wheels touched (harness::ConfigRun::touchdown), 0 for a wheel contact: its mean is the fraction.
// touchdown_theta is the pitch attitude there. nose_first is 1 when the nose wheel met the runway
// before the mains (harness::ConfigRun::first_contact), 0 when a main wheel was first, NaN when no
// wheel touched: its mean is the fraction of nose-first landings among the runs that touched.
// landed is 1 when the run meets the spec's touchdown zone (a run that never touched down does not), 0
// when it does not, NaN without a zone: its mean is the fraction of the runs that land.
inline constexpr std::size_t kTouchdownX = 3, kTouchdownY = 4, kSinkRate = 5, kTouchdownAtStop = 6,
                             kTouchdownTheta = 7, kNoseFirst = 8, kLanded = 9, kFirstTransition = Layout::kScalars;
// "transition.IGSENG": the quantity of a transition time.
std::string transition_quantity(const std::string& cell);

struct RunRecord {
  std::uint64_t run = 0;
  std::uint64_t seed = 0;      // the run's environment seed, derived from the campaign seed
  std::vector<double> drawn;   // one per dispersion
  std::vector<double> values;  // Layout
  std::string stop;            // why the first configuration stopped early, if it did
};

// The run of index `run` alone (what --replay does).
RunRecord fly(const Campaign& c, std::uint64_t run);
// The undispersed scenario with its own seed: the reference of every error until the 4D guidance
// gives one (issue 8).
std::vector<double> fly_nominal(const Campaign& c);

// One statistic of the campaign: both estimators, the exact one in blocks merged in index order.
struct Cell {
  std::string config;      // the configuration, or "B-A" for a difference
  std::string quantity;    // variable name, or overflows, worst_frame_us, flown_s
  std::string unit;
  std::optional<double> point;  // none for a per-run scalar
  bool difference = false;
  ReportRecursion report;
  Streaming exact() const {
    Streaming s = total;
    s.merge(block);
    return s;
  }
  Streaming total, block;  // the finished blocks, and the block in progress
};

// Where one run's configuration touched down (the HTML report's scatter).
struct TouchdownSample {
  std::size_t config = 0;
  std::uint64_t run = 0;
  double x_ft = 0, y_ft = 0;
};

// The fold of run records, in run order, into the campaign's statistics. Its size depends on the
// layout only, never on the number of runs.
class Statistics {
 public:
  static constexpr std::uint64_t kBlock = 16;  // runs per exact block
  // The touchdowns of the first this many runs folded are kept for the scatter: a bounded sample.
  static constexpr std::uint64_t kTouchdownSample = 2000;
  const std::vector<TouchdownSample>& touchdowns() const { return touchdowns_; }
  Statistics(const Campaign& c, std::vector<double> nominal);
  void add(const RunRecord& r);
  std::uint64_t runs() const { return runs_; }
  const std::vector<Cell>& cells() const { return cells_; }
  const std::vector<double>& nominal() const { return nominal_; }
  PointAxis axis() const { return axis_; }

 private:
  void sample(std::size_t cell, double value);
  Layout layout_;
  std::vector<double> nominal_;
  std::vector<Cell> cells_;
  std::vector<TouchdownSample> touchdowns_;
  PointAxis axis_;
  std::uint64_t runs_ = 0;
};

class Database;

struct Shard {
  std::uint64_t index = 0, count = 1;  // shard index of count
  std::uint64_t first(std::uint64_t runs) const { return runs * index / count; }
  std::uint64_t last(std::uint64_t runs) const { return runs * (index + 1) / count; }
};

struct CampaignOptions {
  unsigned threads = 0;  // 0: every core
  Shard shard;
  Database* db = nullptr;  // runs already in it are read, not flown; new runs are written as they finish
  std::uint64_t stop_after = 0;  // stop after flying this many runs (a test hook for an interruption)
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
};

struct Outcome {
  Statistics statistics;
  std::uint64_t flown = 0;  // runs flown here (the others came from the database)
  bool complete = false;    // every run of the shard is in
};

Outcome run_campaign(const Campaign& c, const CampaignOptions& options);

// After a run is folded: the database keeps the statistics at the end of every exact block and after
// the last run of the shard (what a resume starts from), the progress callback hears of it.
void folded(const CampaignOptions& options, const Statistics& s, std::uint64_t done, std::uint64_t total);

// Flies the runs of [first, last) that `wanted` accepts on `threads` worker threads (0: every core),
// and hands each record to `done` on the calling thread, in the order they finish; stops flying when
// `done` returns false. At most 4 x threads runs are queued at a time. (A rank's part of an MPI
// campaign, montecarlo/mpi.cpp.)
void fly_runs(const Campaign& c, unsigned threads, std::uint64_t first, std::uint64_t last,
              const std::function<bool(std::uint64_t)>& wanted, const std::function<bool(RunRecord&&)>& done);

}  // namespace sharp::montecarlo
