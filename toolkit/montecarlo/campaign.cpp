#include "montecarlo/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "harness/cells.hpp"
#include "harness/run.hpp"
#include "montecarlo/database.hpp"
#include "support/error.hpp"

namespace sharp::montecarlo {

namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

std::size_t trajectory_column(std::string_view name) {
  for (std::size_t i = 0; i < harness::kTrajectory.size(); ++i)
    if (harness::kTrajectory[i].name == name) return i;
  throw Error(fmt::format("no trajectory variable {}", name));  // kVariables names only recorded ones
}

constexpr std::size_t kWidth = harness::kTrajectory.size();

// One variable of one configuration's flight, frame by frame.
class History {
 public:
  History(const harness::ConfigRun& run, const Variable& v)
      : run_(run), column_(v.column.empty() ? kWidth : trajectory_column(v.column)), rate_(v.rate) {}
  // The value, or rate, at frame k (k < frames).
  double at(std::size_t k) const {
    if (!rate_) return value(k);
    if (k > 0) return (value(k) - value(k - 1)) / aircraft::kCycleSeconds;
    return run_.frames > 1 ? (value(1) - value(0)) / aircraft::kCycleSeconds : kMissing;
  }

 private:
  double value(std::size_t k) const {
    if (column_ == kWidth) return static_cast<double>(k) * aircraft::kCycleSeconds;
    return run_.trajectory[k * kWidth + column_];
  }
  const harness::ConfigRun& run_;
  std::size_t column_;
  bool rate_;
};

// At operate time t; NaN if the flight ended before it.
double at_time(const harness::ConfigRun& run, const History& h, double t) {
  const auto k = static_cast<std::size_t>(std::llround(t / aircraft::kCycleSeconds));
  return k < run.frames ? h.at(k) : kMissing;
}

// Where the aircraft first reaches x, interpolated linearly between the two frames around it; NaN if
// it never does.
double at_x(const harness::ConfigRun& run, const History& h, double x) {
  const std::size_t column = trajectory_column("x");
  const auto x_at = [&](std::size_t k) { return run.trajectory[k * kWidth + column]; };
  for (std::size_t k = 0; k < run.frames; ++k) {
    if (x_at(k) < x) continue;
    if (k == 0) return h.at(0);
    const double f = (x - x_at(k - 1)) / (x_at(k) - x_at(k - 1));
    return h.at(k - 1) + f * (h.at(k) - h.at(k - 1));
  }
  return kMissing;
}

// The first operate time the cell's value differs from its value in the first operate frame, or
// equals `value` if given; NaN if it never does.
double transition_time(const harness::RunResult& result, const harness::ConfigRun& run, int cell,
                       std::optional<double> value) {
  const auto column = static_cast<std::size_t>(
      std::find(result.cells.begin(), result.cells.end(), cell) - result.cells.begin());
  const std::size_t columns = result.cells.size();
  if (column == columns) throw Error(fmt::format("the run does not record cell {}", cell));  // parse_spec checks it
  for (std::size_t k = value ? 0 : 1; k < run.frames; ++k)
    if (value ? run.at(k, column, columns) == *value : run.at(k, column, columns) != run.at(0, column, columns))
      return static_cast<double>(k) * aircraft::kCycleSeconds;
  return kMissing;
}

// The first contact's sink counts too: a nose wheel that meets the runway hard is a hard landing
// however gently the mains follow it.
bool landed(const TouchdownZone& z, const harness::ConfigRun& run) {
  if (!run.touchdown.occurred) return false;
  const bool in_zone = run.touchdown.x_ft >= z.x_min_ft && run.touchdown.x_ft <= z.x_max_ft;
  const bool soft = run.touchdown.sink_rate_fps < z.sink_max_fps &&
                    (!z.first_contact || !run.first_contact.occurred || run.first_contact.sink_rate_fps < z.sink_max_fps);
  return in_zone && soft;
}

void measure_run_scalars(const Campaign& c, const harness::RunResult& result, std::size_t config,
                         std::vector<double>& values) {
  const Layout layout(c);
  const harness::ConfigRun& run = result.configs[config];
  values[layout.scalar(config, 0)] = static_cast<double>(run.avionics->overflow_count());
  if (run.avionics->frame_time_measured()) values[layout.scalar(config, 1)] = run.avionics->frame_time().max_us;
  values[layout.scalar(config, 2)] = static_cast<double>(run.frames) * aircraft::kCycleSeconds;
  if (run.touchdown.occurred) {
    values[layout.scalar(config, kTouchdownX)] = run.touchdown.x_ft;
    values[layout.scalar(config, kTouchdownY)] = run.touchdown.y_ft;
    values[layout.scalar(config, kSinkRate)] = run.touchdown.sink_rate_fps;
    values[layout.scalar(config, kTouchdownAtStop)] = run.touchdown_at_stop ? 1.0 : 0.0;
    values[layout.scalar(config, kTouchdownTheta)] = aircraft::deg(run.touchdown.theta_rad);
  }
  if (run.first_contact.occurred) values[layout.scalar(config, kNoseFirst)] = run.first_contact.nose_first ? 1.0 : 0.0;
  if (c.spec.zone) values[layout.scalar(config, kLanded)] = landed(*c.spec.zone, run) ? 1.0 : 0.0;
  for (std::size_t t = 0; t < layout.transitions; ++t) {
    const Transition tr = parse_transition(c.spec.transitions[t]);
    const int cell = *harness::find_cell(*c.program->block, tr.cell);
    values[layout.scalar(config, kFirstTransition + t)] = transition_time(result, run, cell, tr.value);
  }
}

std::vector<double> measure(const Campaign& c, const harness::Scenario& s, std::string& stop) {
  const harness::RunResult result = harness::run(*c.program, s);
  const Layout layout(c);
  std::vector<double> values(layout.size(), kMissing);
  for (std::size_t i = 0; i < layout.configs; ++i) {
    const harness::ConfigRun& run = result.configs[i];
    for (std::size_t v = 0; v < layout.variables; ++v)
      for (std::size_t p = 0; p < layout.points; ++p)
      {
        const History h(run, kVariables[c.spec.variables[v]]);
        const double at = c.spec.points[p];
        values[layout.sample(i, v, p)] = c.spec.axis == PointAxis::time ? at_time(run, h, at) : at_x(run, h, at);
      }
    measure_run_scalars(c, result, i, values);
  }
  stop = result.configs.front().stop;
  return values;
}

}  // namespace

std::string transition_quantity(const std::string& cell) { return "transition." + cell; }

Campaign parse_campaign(std::string text, const std::filesystem::path& file, const harness::Program& program) {
  harness::Scenario scenario = harness::parse_scenario(text, file);
  return make_campaign(std::move(text), file, std::move(scenario), program);
}

Campaign make_campaign(std::string text, const std::filesystem::path& file, harness::Scenario scenario,
                       const harness::Program& program) {
  Campaign c;
  c.scenario = std::move(scenario);
  // Paired runs: each configuration flies its own aircraft through the same dispersions and seeds.
  c.scenario.mode = harness::CompareMode::independent;
  c.scenario.flying.clear();
  c.spec = parse_spec(text, file, c.scenario, program);
  c.text = std::move(text);
  c.program = &program;
  return c;
}

Campaign load_campaign(const std::filesystem::path& file, const harness::Program& program) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read the scenario " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_campaign(text.str(), file, program);
}

Layout::Layout(const Campaign& c)
    : configs(c.scenario.configs.size()),
      variables(c.spec.variables.size()),
      points(c.spec.points.size()),
      transitions(c.spec.transitions.size()) {}

namespace {

std::uint64_t run_seed(const Campaign& c, std::uint64_t run) { return random::derive(random::Seed{c.spec.seed}, run).value; }

harness::Scenario scenario_of(const Campaign& c, std::uint64_t seed, const std::vector<double>& drawn) {
  harness::Scenario s = c.scenario;
  s.seed = seed;
  apply(c.spec, drawn, *c.program, s);
  return s;
}

}  // namespace

harness::Scenario run_scenario(const Campaign& c, std::uint64_t run) {
  const std::uint64_t seed = run_seed(c, run);
  return scenario_of(c, seed, draw(c.spec, random::Seed{seed}));
}

RunRecord fly(const Campaign& c, std::uint64_t run) {
  RunRecord r;
  r.run = run;
  r.seed = run_seed(c, run);
  r.drawn = draw(c.spec, random::Seed{r.seed});
  const harness::Scenario s = scenario_of(c, r.seed, r.drawn);
  try {
    r.values = measure(c, s, r.stop);
  } catch (const Error& e) {
    throw Error(fmt::format("run {} (seed {}): {} (sharp montecarlo --replay {} flies it alone)", run, r.seed, e.what(), run));
  }
  return r;
}

std::vector<double> fly_nominal(const Campaign& c) {
  std::string stop;
  return measure(c, c.scenario, stop);
}

Statistics::Statistics(const Campaign& c, std::vector<double> nominal)
    : layout_(c), nominal_(std::move(nominal)), axis_(c.spec.axis) {
  if (nominal_.size() != layout_.size()) throw Error("the nominal run does not match the campaign's layout");
  const auto& configs = c.scenario.configs;
  const auto add = [&](const std::string& config, std::string_view quantity, std::string_view unit,
                       std::optional<double> point, bool difference) {
    Cell cell;
    cell.config = config;
    cell.quantity = quantity;
    cell.unit = unit;
    cell.point = point;
    cell.difference = difference;
    cells_.push_back(std::move(cell));
  };
  const auto add_samples = [&](const std::string& config, bool difference) {
    for (std::size_t v : c.spec.variables)
      for (double t : c.spec.points) add(config, kVariables[v].name, kVariables[v].unit, t, difference);
  };
  // The touchdown and the transitions are compared across configurations too: does a form move them?
  const auto add_scalars = [&](const std::string& config, std::size_t from, bool difference) {
    for (std::size_t k = from; k < Layout::kScalars; ++k) add(config, kRunScalars[k].name, kRunScalars[k].unit, std::nullopt, difference);
    for (const std::string& cell : c.spec.transitions) add(config, transition_quantity(cell), "s", std::nullopt, difference);
  };
  for (const harness::Configuration& config : configs) {
    add_samples(config.name, false);
    add_scalars(config.name, 0, false);
  }
  for (std::size_t i = 1; i < configs.size(); ++i) {
    add_samples(configs[i].name + "-" + configs[0].name, true);
    add_scalars(configs[i].name + "-" + configs[0].name, kTouchdownX, true);
  }
}

void Statistics::sample(std::size_t cell, double value) {
  if (std::isnan(value)) return;  // the run ended before this point, or has no such measurement
  cells_[cell].report.add(value);
  cells_[cell].block.add(value);
}

void Statistics::add(const RunRecord& r) {
  if (r.values.size() != layout_.size()) throw Error(fmt::format("run {} does not match the campaign's layout", r.run));
  if (runs_ < kTouchdownSample)
    for (std::size_t i = 0; i < layout_.configs; ++i)
      if (const double x = r.values[layout_.scalar(i, kTouchdownX)]; !std::isnan(x))
        touchdowns_.push_back({i, r.run, x, r.values[layout_.scalar(i, kTouchdownY)]});
  const std::size_t samples = layout_.variables * layout_.points;
  std::size_t cell = 0;
  for (std::size_t i = 0; i < layout_.configs; ++i) {
    for (std::size_t j = 0; j < samples; ++j) {
      const std::size_t at = i * layout_.per_config() + j;
      sample(cell++, r.values[at] - nominal_[at]);
    }
    for (std::size_t s = 0; s < layout_.scalars(); ++s) sample(cell++, r.values[layout_.scalar(i, s)]);
  }
  for (std::size_t i = 1; i < layout_.configs; ++i) {
    for (std::size_t j = 0; j < samples; ++j) sample(cell++, r.values[i * layout_.per_config() + j] - r.values[j]);
    for (std::size_t s = kTouchdownX; s < layout_.scalars(); ++s)
      sample(cell++, r.values[layout_.scalar(i, s)] - r.values[layout_.scalar(0, s)]);
  }
  if (++runs_ % kBlock != 0) return;
  for (Cell& c : cells_) {
    c.total.merge(c.block);
    c.block = Streaming{};
  }
}

namespace {

// The runs of a campaign flown on worker threads, handed back in any order.
class Pool {
 public:
  Pool(const Campaign& c, unsigned threads) : campaign_(c) {
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    work_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  void submit(std::uint64_t run) {
    {
      const std::lock_guard lock(mutex_);
      queue_.push_back(run);
    }
    work_.notify_one();
  }
  // Waits for at least one finished run; rethrows a run's failure.
  std::vector<RunRecord> wait() {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return !finished_.empty() || error_; });
    if (error_) std::rethrow_exception(error_);
    std::vector<RunRecord> out = std::move(finished_);
    finished_.clear();
    return out;
  }

 private:
  void work() {
    for (;;) {
      std::unique_lock lock(mutex_);
      work_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      const std::uint64_t run = queue_.front();
      queue_.pop_front();
      lock.unlock();
      try {
        RunRecord r = fly(campaign_, run);
        lock.lock();
        finished_.push_back(std::move(r));
      } catch (...) {
        lock.lock();
        if (!error_) error_ = std::current_exception();
      }
      done_.notify_one();
    }
  }

  const Campaign& campaign_;
  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<std::uint64_t> queue_;
  std::vector<RunRecord> finished_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

unsigned worker_count(unsigned threads) { return threads ? threads : std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace

void fly_runs(const Campaign& c, unsigned threads, std::uint64_t first, std::uint64_t last,
              const std::function<bool(std::uint64_t)>& wanted, const std::function<bool(RunRecord&&)>& done) {
  const std::uint64_t window = 4ull * worker_count(threads);
  Pool pool(c, worker_count(threads));
  std::uint64_t queued = 0;
  for (std::uint64_t next = first;;) {
    for (; next < last && queued < window; ++next)
      if (wanted(next)) {
        pool.submit(next);
        ++queued;
      }
    if (queued == 0) return;
    for (RunRecord& r : pool.wait()) {
      --queued;
      if (!done(std::move(r))) return;  // the runs still flying are dropped, as a kill would
    }
  }
}

void folded(const CampaignOptions& o, const Statistics& s, std::uint64_t done, std::uint64_t total) {
  if (o.db && (s.runs() % Statistics::kBlock == 0 || done == total)) o.db->put(s);
  if (o.progress) o.progress(done, total);
}

Outcome run_campaign(const Campaign& c, const CampaignOptions& o) {
  if (o.shard.count == 0 || o.shard.index >= o.shard.count) throw Error("a shard is i/N with 0 <= i < N");
  const std::uint64_t first = o.shard.first(c.spec.runs), last = o.shard.last(c.spec.runs);
  Outcome out{Statistics(c, o.db ? o.db->nominal() : fly_nominal(c)), 0, false};
  const unsigned threads = worker_count(o.threads);
  // Runs are folded in index order; at most `window` of them are in flight or waiting for their
  // turn, so memory does not grow with the number of runs.
  const std::uint64_t window = 4ull * threads;
  Pool pool(c, threads);
  std::set<std::uint64_t> in_flight, stored;  // flying now; in the database, not to be flown
  std::map<std::uint64_t, RunRecord> ready;
  std::uint64_t next_fold = first, next_submit = first;
  bool stopping = false;
  const auto fold = [&](const RunRecord& r) {
    out.statistics.add(r);
    ++next_fold;
    folded(o, out.statistics, next_fold - first, last - first);
  };
  while (next_fold < last) {
    for (; !stopping && next_submit < last && next_submit - next_fold < window; ++next_submit)
      if (o.db && o.db->has_run(next_submit)) {
        stored.insert(next_submit);
      } else {
        in_flight.insert(next_submit);
        pool.submit(next_submit);
      }
    while (next_fold < next_submit) {
      if (const auto it = ready.find(next_fold); it != ready.end()) {
        fold(it->second);
        ready.erase(it);
      } else if (stored.erase(next_fold)) {
        fold(*o.db->run(next_fold));
      } else {
        break;
      }
    }
    if (next_fold == last || stopping) break;  // stopped: what is folded is folded, the rest is in the database
    if (in_flight.empty()) continue;            // everything flown is folded: submit the next window
    for (RunRecord& r : pool.wait()) {
      in_flight.erase(r.run);
      if (stopping) continue;  // flown after the stop: dropped, as a kill would
      if (o.db) o.db->put(r);
      ready.emplace(r.run, std::move(r));
      ++out.flown;
      stopping = o.stop_after > 0 && out.flown >= o.stop_after;
    }
  }
  out.complete = next_fold == last;
  return out;
}

}  // namespace sharp::montecarlo
