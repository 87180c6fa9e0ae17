// `sharp montecarlo SCENARIO` and `sharp merge DB...`: Monte Carlo campaigns of the scenario's
// configurations on the dispersions of its [montecarlo] table (or of a job deck's LOOP, STAT and
// DISP cards), their database, shards and merge (docs/montecarlo.md).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "avionics-fixed/program.hpp"
#include "cli/commands.hpp"
#include "deck/campaign.hpp"
#include "deck/deck.hpp"
#include "montecarlo/campaign.hpp"
#include "montecarlo/database.hpp"
#include "montecarlo/mpi.hpp"
#include "montecarlo/results.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

namespace mc = montecarlo;

struct Outputs {
  std::string csv, json, html;
};

struct MonteCarloOptions {
  std::string scenario;
  std::optional<std::uint64_t> runs, seed, replay;
  std::string write_scenario;  // with --replay: the run's scenario, to fly with sharp compare or run
  unsigned threads = 0;
  std::string db, shard;
  bool resume = false, quiet = false;
  std::uint64_t max_runs = 0;
  Outputs outputs;
};

// A bar with the rate and the time left on a terminal; a plain line per tenth otherwise.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    if (quiet_ || total == 0) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = s > 0 ? static_cast<double>(done) / s : 0;
    const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0;
    if (tty_) {
      constexpr std::uint64_t width = 30;
      const std::uint64_t filled = done * width / total;
      std::fprintf(stderr, "\r[%s%s] %llu/%llu runs  %.2f runs/s  ETA %.0f s ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total), rate, left);
      if (done == total) std::fputc('\n', stderr);
    } else if (done * 10 / total != last_tenth_ || done == total) {
      last_tenth_ = done * 10 / total;
      std::fprintf(stderr, "montecarlo: %llu/%llu runs, %.2f runs/s, %.0f s left\n",
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), rate, left);
    }
    std::fflush(stderr);
  }

 private:
  bool quiet_, tty_;
  std::uint64_t last_tenth_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

mc::Shard parse_shard(const std::string& text) {
  mc::Shard s;
  unsigned long long i = 0, n = 0;
  char end = 0;
  if (std::sscanf(text.c_str(), "%llu/%llu%c", &i, &n, &end) != 2 || n == 0 || i >= n)
    throw Error(fmt::format("--shard is i/N with 0 <= i < N, not '{}'", text));
  s.index = i;
  s.count = n;
  return s;
}

void write(const std::string& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  if (!(out << text)) throw Error("cannot write " + file);
}

void write_outputs(const Outputs& o, const mc::Campaign& c, const mc::Statistics& s) {
  if (!o.csv.empty()) write(o.csv, mc::statistics_csv(s));
  if (!o.json.empty()) write(o.json, mc::statistics_json(c, s).dump(1) + "\n");
  if (!o.html.empty()) write(o.html, mc::statistics_html(c, s));
}

// The run alone: its seed, draws and values, exactly as the campaign flew it; and its scenario, to
// look into with sharp compare or sharp run.
void replay(const mc::Campaign& c, std::uint64_t run, const std::string& scenario_file) {
  if (run >= c.spec.runs) throw Error(fmt::format("--replay {}: the campaign has runs 0..{}", run, c.spec.runs - 1));
  if (!scenario_file.empty()) write(scenario_file, harness::write_scenario(mc::run_scenario(c, run)));
  const mc::RunRecord r = mc::fly(c, run);
  std::cout << fmt::format("run {} of {}, seed {}\n", run, c.spec.runs, r.seed);
  for (std::size_t i = 0; i < r.drawn.size(); ++i)
    std::cout << fmt::format("  {} = {}\n", c.spec.dispersions[i].target, mc::drawn_text(c.spec.dispersions[i], r.drawn[i]));
  if (!r.stop.empty()) std::cout << "  stopped: " << r.stop << '\n';
  const mc::Layout layout(c);
  for (std::size_t k = 0; k < layout.configs; ++k) {
    std::cout << c.scenario.configs[k].name << ":\n";
    for (std::size_t v = 0; v < layout.variables; ++v) {
      std::cout << fmt::format("  {:<14}", mc::kVariables[c.spec.variables[v]].name);
      for (std::size_t p = 0; p < layout.points; ++p) std::cout << fmt::format(" {}", r.values[layout.sample(k, v, p)]);
      std::cout << '\n';
    }
    std::cout << fmt::format("  overflows {}, worst frame {} us, flown {} s\n", r.values[layout.scalar(k, 0)],
                             r.values[layout.scalar(k, 1)], r.values[layout.scalar(k, 2)]);
    std::cout << fmt::format("  touchdown x {} ft, y {} ft, sink rate {} ft/s, theta {} deg{}\n",
                             r.values[layout.scalar(k, mc::kTouchdownX)], r.values[layout.scalar(k, mc::kTouchdownY)],
                             r.values[layout.scalar(k, mc::kSinkRate)], r.values[layout.scalar(k, mc::kTouchdownTheta)],
                             r.values[layout.scalar(k, mc::kTouchdownAtStop)] == 1 ? " (at the stop height)" : "");
    std::cout << fmt::format("  nose wheel first {}, landed {}\n", r.values[layout.scalar(k, mc::kNoseFirst)],
                             r.values[layout.scalar(k, mc::kLanded)]);
    for (std::size_t t = 0; t < layout.transitions; ++t)
      std::cout << fmt::format("  {} at {} s\n", mc::transition_quantity(c.spec.transitions[t]),
                               r.values[layout.scalar(k, mc::kFirstTransition + t)]);
  }
}

// A scenario file, or a job deck with the Monte Carlo option (LOOP: docs/decks.md).
mc::Campaign load_campaign(const std::string& file, bool notes) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!(in && text << in.rdbuf())) throw Error("cannot read the scenario " + file);
  if (!deck::looks_like_deck(text.str())) return mc::parse_campaign(text.str(), file, stoland::program());
  const deck::Conversion conversion = deck::to_scenario(deck::parse_deck(text.str(), file), stoland::program());
  for (const std::string& n : notes ? conversion.notes : std::vector<std::string>{}) std::cerr << "sharp: note: " << n << '\n';
  return deck::to_campaign(conversion, stoland::program());
}

// Under mpirun every rank comes here; rank 0 alone keeps the database and prints and writes the results.
void run_montecarlo(const MonteCarloOptions& o, const mc::mpi::Job& job) {
  mc::Campaign c = load_campaign(o.scenario, job.rank() == 0);
  if (o.runs) c.spec.runs = *o.runs;
  if (o.seed) c.spec.seed = *o.seed;
  if (o.replay) return job.rank() == 0 ? replay(c, *o.replay, o.write_scenario) : void();
  if (job.distributed() && !o.shard.empty()) throw Error("--shard and mpirun are two ways of splitting a campaign: give one");
  mc::CampaignOptions options;
  options.threads = o.threads;
  if (!o.shard.empty()) options.shard = parse_shard(o.shard);
  options.stop_after = o.max_runs;
  std::unique_ptr<mc::Database> db;
  if (!o.db.empty() && job.rank() == 0) {
    if (std::filesystem::exists(o.db) && !o.resume)
      throw Error(fmt::format("{} exists: --resume continues its campaign, or give a new --db", o.db));
    db = std::make_unique<mc::Database>(o.db, c, mc::fly_nominal(c));
    options.db = db.get();
  } else if (o.resume && o.db.empty()) {
    throw Error("--resume needs --db FILE, the campaign's database");
  }
  Progress progress(o.quiet);
  options.progress = [&](std::uint64_t done, std::uint64_t total) { progress(done, total); };
  const std::optional<mc::Outcome> outcome = mc::mpi::run_campaign(job, c, options);
  if (!outcome) return;
  const mc::Outcome& out = *outcome;
  std::cout << fmt::format("campaign {} of {}: seed {}, runs {}..{}{}, {} flown here{}\n", c.scenario.name,
                           c.scenario.file.string(), c.spec.seed, options.shard.first(c.spec.runs),
                           options.shard.last(c.spec.runs), options.shard.count > 1 ? fmt::format(" (shard {})", o.shard) : "",
                           out.flown, job.distributed() ? fmt::format(" by {} MPI ranks", job.size()) : "");
  if (!out.complete)
    std::cout << fmt::format("stopped after {} runs: sharp montecarlo {} --db {} --resume completes it\n", out.flown,
                             o.scenario, o.db);
  std::cout << mc::statistics_table(out.statistics) << mc::landing_summary(c, out.statistics);
  write_outputs(o.outputs, c, out.statistics);
}

void run_merge(const std::vector<std::string>& files, const Outputs& outputs) {
  std::vector<std::filesystem::path> paths(files.begin(), files.end());
  const mc::Merged m = mc::merge(paths, stoland::program());
  std::cout << fmt::format("campaign {}: seed {}, {} runs merged from {} database(s)\n", m.campaign.scenario.name,
                           m.campaign.spec.seed, m.statistics.runs(), files.size());
  std::cout << mc::statistics_table(m.statistics) << mc::landing_summary(m.campaign, m.statistics);
  write_outputs(outputs, m.campaign, m.statistics);
}

void add_outputs(CLI::App* cmd, Outputs& o) {
  cmd->add_option("--csv", o.csv, "write the statistics as CSV");
  cmd->add_option("--json", o.json, "write the campaign and its statistics as JSON");
  cmd->add_option("--html", o.html, "write one HTML page: mean +- sigma bands along the points, the touchdown scatter");
}

}  // namespace

void add_montecarlo_commands(CLI::App& app) {
  auto o = std::make_shared<MonteCarloOptions>();
  auto* cmd = app.add_subcommand("montecarlo", "fly a Monte Carlo campaign of a scenario's configurations");
  cmd->add_option("scenario", o->scenario, "scenario file with a [montecarlo] table (docs/montecarlo.md)")->required();
  cmd->add_option("--runs", o->runs, "number of runs (default: the file's)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "worker threads (default: every core); the results do not depend on it");
  cmd->add_option("--seed", o->seed, "campaign seed (default: the file's)");
  auto* replay = cmd->add_option("--replay", o->replay, "fly run RUN alone and print it");
  cmd->add_option("--write-scenario", o->write_scenario,
                  "with --replay: write the run's own scenario (its seed and draws) to this file")
      ->needs(replay);
  cmd->add_option("--db", o->db, "campaign database (SQLite): every finished run and the running statistics");
  cmd->add_flag("--resume", o->resume, "continue the campaign of --db, flying only the runs it lacks");
  cmd->add_option("--shard", o->shard, "fly shard i of N (i/N) of the runs; sharp merge joins the shards");
  cmd->add_option("--max-runs", o->max_runs, "fly at most this many runs now (a time-boxed batch; --resume goes on)");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  add_outputs(cmd, o->outputs);
  cmd->callback([o] {
    const mc::mpi::Job job;
    try {
      run_montecarlo(*o, job);
    } catch (const std::exception& e) {
      if (!job.distributed()) throw;
      job.abort(e.what());  // every rank ends, not only this one
    }
  });

  auto files = std::make_shared<std::vector<std::string>>();
  auto outputs = std::make_shared<Outputs>();
  auto* merge = app.add_subcommand("merge", "join the databases of a campaign's shards (or read one) into its statistics");
  merge->add_option("databases", *files, "campaign databases")->required();
  add_outputs(merge, *outputs);
  merge->callback([files, outputs] { run_merge(*files, *outputs); });
}

}  // namespace sharp::cli
