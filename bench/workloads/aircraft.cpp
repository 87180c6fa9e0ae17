#include "bench/workloads/aircraft.hpp"

#include "aircraft/core/calibrate/targets.hpp"

namespace sharp::bench {

aircraft::TrimRequest approach_request() {
  aircraft::TrimRequest r = aircraft::calibration::trim_request(aircraft::calibration::kApproachRow);
  r.x_ft = -5700;
  return r;
}

aircraft::AircraftState approach_trim(const aircraft::AircraftConfig& config) {
  return aircraft::trim(aircraft::AircraftModel(config), approach_request()).state;
}

aircraft::environment::EnvironmentConfig stoland_environment() {
  namespace env = aircraft::environment;
  env::EnvironmentConfig c;
  c.seed = random::Seed{1975};
  c.wind = env::WindConfig::altitude_variable(env::stoland_wind(kWindKt * aircraft::kFpsPerKt));
  c.turbulence = env::TurbulenceConfig::mil_f_8785c(env::TurbulenceSeverity::moderate);
  return c;
}

AircraftCycle::AircraftCycle()
    : start_(approach_trim(config_)),
      aircraft_(config_, start_),
      environment_(stoland_environment()),
      commands_(aircraft::holding_commands(start_.controls)) {}

// The avionics inputs of a cycle are sampled with the first LOOP2's kinematics, at the cycle's start
// (the state the 1819A reads at the start of its 50 ms frame), as harness::run does.
void AircraftCycle::cycle() {
  const aircraft::Kinematics start_of_cycle = aircraft_.kinematics();
  inputs_ = environment_.avionics_inputs(start_of_cycle, aircraft::kCycleSeconds);
  const aircraft::AirMotion first = environment_.air_motion(start_of_cycle, aircraft::kLoop2Seconds);
  aircraft_.loop3(commands_);
  aircraft_.loop2(commands_, first);
  aircraft_.loop2(commands_, environment_.air_motion(aircraft_.kinematics(), aircraft::kLoop2Seconds));
  if (++cycles_ == kRestartCycles) {
    aircraft_ = aircraft::Aircraft(config_, start_);
    cycles_ = 0;
  }
}

}  // namespace sharp::bench
