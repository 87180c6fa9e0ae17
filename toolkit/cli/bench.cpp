// `sharp bench`: the toolkit's benchmarks run in-process on the workloads the Google Benchmark
// programs in bench/ run (bench/workloads/), each as repeated timed samples whose median is
// reported, with the issues' targets (docs/benchmarks.md). One JSON object with --json.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aircraft/core/aircraft.hpp"
#include "avionics-fixed/program.hpp"
#include "bench/workloads/aircraft.hpp"
#include "bench/workloads/closed_loop.hpp"
#include "bench/workloads/emulator.hpp"
#include "cli/commands.hpp"

namespace sharp::cli {
namespace {

constexpr int kRepetitions = 9;     // samples per benchmark when the time allows
constexpr int kMinRepetitions = 3;  // always, whatever the time: a median needs them

// One piece of a workload: runs it once and gives the work done (instructions, simulated seconds).
using Unit = std::function<double()>;

struct Benchmark {
  std::string_view key;
  std::string_view what;
  double target;                  // the goal; 0: none
  std::string_view goal_source;   // the issue that sets it
  std::function<Unit()> prepare;  // builds the workload once
};

Unit emulator_unit() {
  auto mix = std::make_shared<bench::EmulatorMix>();
  return [mix] { return static_cast<double>(mix->run(1'000'000)); };
}

Unit aircraft_unit() {
  auto cycle = std::make_shared<bench::AircraftCycle>();
  return [cycle] {
    constexpr int kCycles = 200;
    for (int i = 0; i < kCycles; ++i) cycle->cycle();
    return kCycles * aircraft::kCycleSeconds;
  };
}

Unit loop_unit(bench::Loop loop) {
  return [scenario = bench::loop_scenario(loop)] { return bench::fly(stoland::program(), scenario); };
}

std::vector<Benchmark> benchmarks() {
  using bench::Loop;
  const auto loop = [](Loop l) { return [l] { return loop_unit(l); }; };
  return {
      {"emu_instructions_per_s", "1819A emulator, control-law mix", 200e6, "issue 3", emulator_unit},
      {"aircraft_realtime_factor", "aircraft core + environment, 50 ms cycle", 20000, "issue 4",
       aircraft_unit},
      {"loop_float_realtime_factor", "closed loop, all-float", 10000, "issue 5", loop(Loop::floating)},
      {"loop_fixed_realtime_factor", "closed loop, all-fixed (untraced)", 0, "", loop(Loop::fixed)},
      {"loop_fixed_traced_realtime_factor", "closed loop, all-fixed (NEWFI recording)", 0, "",
       loop(Loop::fixed_traced)},
      {"loop_1819_realtime_factor", "closed loop, all-1819A (emulated)", 2000, "issue 5",
       loop(Loop::emulated)},
      {"lockstep_realtime_factor", "closed loop, float/fixed/1819A lockstep", 1000, "issue 5",
       loop(Loop::lockstep)},
  };
}

// The CPU time of this thread (the figure "on one core", whatever else the machine runs) and the
// wall clock.
struct Stopwatch {
  static double cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  }
  static double wall_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  double cpu0 = cpu_s(), wall0 = wall_s();
  double cpu() const { return cpu_s() - cpu0; }
  double wall() const { return wall_s() - wall0; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Measurement {
  std::vector<double> cpu_rates;   // work per CPU second, one per sample
  std::vector<double> wall_rates;  // work per wall second
  int units_per_sample = 1;
};

// A warm-up unit sizes the samples so that about kRepetitions of them fill the budget (wall clock:
// the command takes about the time asked for); each sample runs whole units back to back.
Measurement measure(const Unit& unit, double budget_s) {
  const Stopwatch warm_up;
  unit();
  const double unit_s = std::max(warm_up.wall(), 1e-9);
  Measurement m;
  const int repetitions = std::clamp(static_cast<int>(budget_s / unit_s), kMinRepetitions, kRepetitions);
  m.units_per_sample = std::max(1, static_cast<int>(budget_s / (repetitions * unit_s)));
  for (int r = 0; r < repetitions; ++r) {
    const Stopwatch watch;
    double work = 0;
    for (int u = 0; u < m.units_per_sample; ++u) work += unit();
    m.cpu_rates.push_back(work / watch.cpu());
    m.wall_rates.push_back(work / watch.wall());
  }
  return m;
}

struct Result {
  const Benchmark* benchmark;
  Measurement measurement;
  double cpu_median() const { return median(measurement.cpu_rates); }
  double wall_median() const { return median(measurement.wall_rates); }
  bool meets_target() const { return cpu_median() >= benchmark->target; }
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  return "unknown";
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
  return false;
#endif
}

bool optimized() {
#if defined(NDEBUG) && defined(__OPTIMIZE__)
  return true;
#else
  return false;
#endif
}

nlohmann::ordered_json to_json(const std::vector<Result>& results, double seconds) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json wall, spread, targets;
  int repetitions = kRepetitions;
  for (const Result& r : results) {
    const auto key = std::string(r.benchmark->key);
    j[key] = r.cpu_median();
    wall[key] = r.wall_median();
    const auto [lo, hi] = std::minmax_element(r.measurement.cpu_rates.begin(), r.measurement.cpu_rates.end());
    spread[key] = {{"min", *lo}, {"max", *hi}, {"samples", r.measurement.cpu_rates.size()},
                   {"units_per_sample", r.measurement.units_per_sample}};
    if (r.benchmark->target > 0)
      targets[key] = {
          {"target", r.benchmark->target}, {"source", r.benchmark->goal_source}, {"pass", r.meets_target()}};
    repetitions = std::min(repetitions, static_cast<int>(r.measurement.cpu_rates.size()));
  }
  j["repetitions"] = repetitions;
  j["seconds"] = seconds;
  j["clock"] = "thread CPU time";
  j["hardware_concurrency"] = std::thread::hardware_concurrency();
  j["cpu"] = cpu_model();
  j["compiler"] = __VERSION__;
  j["optimized"] = optimized();
  j["sanitized"] = sanitized();
  j["wall_clock"] = wall;
  j["spread"] = spread;
  j["targets"] = targets;
  return j;
}

std::string figure(double v) {
  if (v >= 1e6) return fmt::format("{:.1f} M", v / 1e6);
  return fmt::format("{:.0f}", v);
}

void print_table(const std::vector<Result>& results) {
  std::printf("sharp bench: medians per CPU second of one thread (%u hardware threads)\n\n",
              std::thread::hardware_concurrency());
  std::printf("%-34s %-42s %12s %25s %7s %12s %10s\n", "key", "benchmark", "median", "spread (min .. max)", "samples",
              "wall clock", "target");
  for (const Result& r : results) {
    const auto [lo, hi] = std::minmax_element(r.measurement.cpu_rates.begin(), r.measurement.cpu_rates.end());
    const Benchmark& b = *r.benchmark;
    const std::string target = b.target > 0 ? figure(b.target) : "-";
    const std::string verdict = b.target > 0 ? (r.meets_target() ? "pass" : "MISS") : "";
    std::printf("%-34s %-42s %12s %25s %7zu %12s %10s  %s\n", std::string(b.key).c_str(),
                std::string(b.what).c_str(), figure(r.cpu_median()).c_str(),
                fmt::format("{} .. {}", figure(*lo), figure(*hi)).c_str(), r.measurement.cpu_rates.size(),
                figure(r.wall_median()).c_str(), target.c_str(), verdict.c_str());
  }
  std::printf("\nFigures: instructions per second for the emulator, simulated seconds per second (times real\n"
              "time) for the rest; targets from issues 3, 4 and 5.\n");
}

void run_bench(double seconds, bool json) {
  const std::vector<Benchmark> all = benchmarks();
  const double budget = seconds / static_cast<double>(all.size());
  std::vector<Result> results;
  for (const Benchmark& b : all) results.push_back({&b, measure(b.prepare(), budget)});
  if (json) std::printf("%s\n", to_json(results, seconds).dump(2).c_str());
  else print_table(results);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Run the toolkit's benchmarks and print their medians against the targets");
  struct Options {
    double seconds = 60;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  cmd->add_option("--seconds", options->seconds, "About how long to run them all, in seconds")
      ->check(CLI::PositiveNumber & CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->callback([options] { run_bench(options->seconds, options->json); });
}

}  // namespace sharp::cli
