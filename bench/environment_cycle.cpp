// The environment's share of one 50 ms avionics cycle: two WINDC updates (mean wind + Dryden
// turbulence, at the LOOP2 rate) and one set of avionics inputs (NAVMLS, VORTC, sensors). The
// aircraft benchmark's budget for a whole cycle is 2.5 us (20,000x real time).
#include <benchmark/benchmark.h>

#include "aircraft/environment/environment.hpp"
#include "bench/workloads/aircraft.hpp"

namespace env = sharp::aircraft::environment;
using sharp::aircraft::Kinematics;

namespace {

env::EnvironmentConfig config(bool sensor_noise) {
  env::EnvironmentConfig c = sharp::bench::stoland_environment();
  if (sensor_noise) {
    for (auto* group : {&c.sensors.accelerometer, &c.sensors.attitude, &c.sensors.rate_gyro})
      for (env::ErrorSpec& e : *group) {
        e.bias.sigma = 0.01;
        e.correlated = {0.01, 1.0};
        e.white_sigma = 0.01;
      }
    c.sensors.heading.white_sigma = 0.001;
    c.sensors.radar_altimeter.white_sigma = 1.0;
  }
  return c;
}

Kinematics approach() {
  Kinematics k;
  k.position_ft = {-6036, -12, -632};
  k.velocity_fps = {122.2, 0, 12.8};
  k.euler_rad = {0.01, -0.144, 0.02};
  k.rates_rps = {0.001, -0.002, 0.003};
  k.specific_force_fps2 = {-4.6, 0.1, -31.9};
  k.true_airspeed_fps = 122.9;
  return k;
}

// The aircraft state moves (position and attitude) over each LOOP2 step, as in a run; the avionics
// inputs are taken at the end of the cycle, as in the aircraft executive (bench/aircraft_cycle.cpp).
void advance(Kinematics& k, double dt) {
  k.time_s += dt;
  k.position_ft += k.velocity_fps * dt;
  k.euler_rad += k.rates_rps * dt;
  if (k.position_ft.x() > 0) k.position_ft = approach().position_ft;
}

void cycle(benchmark::State& state, bool sensor_noise) {
  env::Environment e(config(sensor_noise));
  Kinematics k = approach();
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.air_motion(k, 0.025));
    advance(k, 0.025);
    benchmark::DoNotOptimize(e.air_motion(k, 0.025));
    advance(k, 0.025);
    benchmark::DoNotOptimize(e.avionics_inputs(k, 0.05));
  }
}

void BM_EnvironmentCycle_NavaidNoise(benchmark::State& s) { cycle(s, false); }
void BM_EnvironmentCycle_AllNoise(benchmark::State& s) { cycle(s, true); }

void BM_AirMotion(benchmark::State& state) {
  env::Environment e(config(false));
  Kinematics k = approach();
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.air_motion(k, 0.025));
    advance(k, 0.025);
  }
}

void BM_AvionicsInputs(benchmark::State& state) {
  env::Environment e(config(false));
  Kinematics k = approach();
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.avionics_inputs(k, 0.05));
    advance(k, 0.05);
  }
}

void BM_NormalDraw(benchmark::State& state) {
  sharp::random::Stream s(sharp::random::Seed{1}, sharp::random::stream_id("bench"));
  for (auto _ : state) benchmark::DoNotOptimize(s.normal());
}

}  // namespace

BENCHMARK(BM_EnvironmentCycle_NavaidNoise);
BENCHMARK(BM_EnvironmentCycle_AllNoise);
BENCHMARK(BM_AirMotion);
BENCHMARK(BM_AvionicsInputs);
BENCHMARK(BM_NormalDraw);
BENCHMARK_MAIN();
