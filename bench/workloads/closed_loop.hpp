#pragma once
// Benchmark workloads (docs/benchmarks.md) shared by bench/ and `sharp bench`: the closed loop of
// aircraft, environment and avionics, run by the harness.
#include <array>
#include <cstdint>
#include <string_view>

#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::bench {

// The closed-loop configurations benchmarked: uniform ones, the fixed form under NEWFI recording,
// and the three-way lockstep comparison (float flies; fixed and 1819A receive the same inputs; NEWFI
// recording on, as in `sharp compare`). The others run untraced.
enum class Loop : std::uint8_t { floating, fixed, fixed_traced, emulated, lockstep };
inline constexpr std::array<Loop, 5> kLoops{Loop::floating, Loop::fixed, Loop::fixed_traced, Loop::emulated,
                                            Loop::lockstep};
std::string_view loop_name(Loop loop);  // float, fixed, fixed-traced, 1819, lockstep

// The operate time of one benchmark flight: the approach reaches the ground after about 45 s.
inline constexpr double kLoopSeconds = 30;

// The STOL approach trim with the STOLAND wind and moderate turbulence (bench/workloads/aircraft.hpp),
// navaids generated every frame, the SAS and attitude hold engaged (IDS07 = IDS06 = -1), for
// `duration_s` of operate time after the default I.C. frames.
harness::Scenario loop_scenario(Loop loop, double duration_s = kLoopSeconds);

// Runs the scenario without keeping histories (harness::RunOptions::record off) and gives the
// operate time flown, in seconds: the whole duration (sharp::Error if the flight ended early, as
// that is not the workload the figures describe).
double fly(const harness::Program& program, const harness::Scenario& scenario);

}  // namespace sharp::bench
