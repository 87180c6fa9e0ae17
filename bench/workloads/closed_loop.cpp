#include "bench/workloads/closed_loop.hpp"

#include <fmt/format.h>

#include "bench/workloads/aircraft.hpp"
#include "harness/run.hpp"
#include "support/error.hpp"

namespace sharp::bench {

std::string_view loop_name(Loop loop) {
  switch (loop) {
    case Loop::floating: return "float";
    case Loop::fixed: return "fixed";
    case Loop::fixed_traced: return "fixed-traced";
    case Loop::emulated: return "1819";
    case Loop::lockstep: return "lockstep";
  }
  return "?";
}

harness::Scenario loop_scenario(Loop loop, double duration_s) {
  harness::Scenario s;
  s.name = fmt::format("bench-{}", loop_name(loop));
  s.description = "The STOL approach with SAS and attitude hold, wind and moderate turbulence";
  s.duration_s = duration_s;
  s.trim = approach_request();
  s.environment.turbulence = aircraft::environment::TurbulenceSeverity::moderate;
  s.environment.wind_kt = kWindKt;
  s.cells = {{"IDS07", -1, {}}, {"IDS06", -1, {}}};  // the SAS and auto switches (docs/routines.md)
  // A comparison is what the overflow report is for: the lockstep records, as `sharp compare` does.
  s.tracing = loop == Loop::fixed_traced || loop == Loop::lockstep ? harness::Tracing::record : harness::Tracing::off;
  using harness::Configuration;
  using harness::Form;
  switch (loop) {
    case Loop::floating: s.configs = {Configuration::uniform(Form::floating)}; break;
    case Loop::fixed:
    case Loop::fixed_traced: s.configs = {Configuration::uniform(Form::fixed)}; break;
    case Loop::emulated: s.configs = {Configuration::uniform(Form::emulated)}; break;
    case Loop::lockstep:
      s.mode = harness::CompareMode::lockstep;
      s.configs = {Configuration::uniform(Form::floating), Configuration::uniform(Form::fixed),
                   Configuration::uniform(Form::emulated)};
      break;
  }
  return s;
}

double fly(const harness::Program& program, const harness::Scenario& scenario) {
  harness::RunOptions options;
  options.record = false;
  const harness::RunResult result = harness::run(program, scenario, options);
  const harness::ConfigRun& flown = result.configs.at(result.flying);
  if (!flown.stop.empty())
    throw Error(fmt::format("benchmark scenario {}: the flight ended early: {}", scenario.name, flown.stop));
  return static_cast<double>(flown.frames) * result.frame_s;
}

}  // namespace sharp::bench
