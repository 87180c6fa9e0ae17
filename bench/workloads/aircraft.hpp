#pragma once
// Benchmark workloads (docs/benchmarks.md) shared by bench/ and `sharp bench`: the aircraft core and
// its environment.
#include "aircraft/core/aircraft.hpp"
#include "aircraft/core/trim.hpp"
#include "aircraft/environment/environment.hpp"

namespace sharp::bench {

// The STOL approach trim (Table 4.2's 72.15 kt, 600 ft, -6 deg, flaps 40), 5700 ft before the
// threshold, on the glide path.
aircraft::TrimRequest approach_request();
aircraft::AircraftState approach_trim(const aircraft::AircraftConfig& config);
// The STOLAND altitude-variable wind of 15 kt at 20 ft and moderate MIL-F-8785C turbulence.
inline constexpr double kWindKt = 15;
aircraft::environment::EnvironmentConfig stoland_environment();

// The whole 8400 side of one 50 ms avionics cycle: the avionics inputs (MLS, TACAN, sensors) at the
// cycle's start, LOOP3 once and LOOP2 twice with the environment's wind and turbulence; the
// commands hold the trim. Restarts from the trim every 30 simulated seconds, before the approach
// reaches the ground.
class AircraftCycle {
 public:
  AircraftCycle();
  void cycle();
  const aircraft::Aircraft& aircraft() const { return aircraft_; }
  const aircraft::environment::AvionicsInputs& inputs() const { return inputs_; }

 private:
  aircraft::AircraftConfig config_;
  aircraft::AircraftState start_;
  aircraft::Aircraft aircraft_;
  aircraft::environment::Environment environment_;
  aircraft::ControlCommands commands_;
  aircraft::environment::AvionicsInputs inputs_;
  int cycles_ = 0;
  static constexpr int kRestartCycles = 600;
};

}  // namespace sharp::bench
