#pragma once
// The simulated C-8A: the report's 8400-side executive. Per 50 ms avionics cycle it runs the
// low-frequency loop (LOOP3: CONTR3 flaps/throttle/trims/gear, ENGINE, AERO3 coefficient set) once and
// the high-frequency loop (LOOP2: CONTR2 servos, then AERO2 forces and moments integrated over 25 ms
// by Heun's method, integrator.hpp) twice. Inputs and outputs are typed structs: no string look-ups.

#include <array>
#include <optional>

#include <Eigen/Core>

#include "aircraft/core/aerodynamics.hpp"
#include "aircraft/core/atmosphere.hpp"
#include "aircraft/core/c8a_data.hpp"
#include "aircraft/core/controls.hpp"
#include "aircraft/core/engine.hpp"
#include "aircraft/core/landing_gear.hpp"
#include "aircraft/core/rigid_body.hpp"
#include "aircraft/state.hpp"

namespace sharp::aircraft {

inline constexpr double kCycleSeconds = 0.05;  // one avionics cycle: LOOP3 once, LOOP2 twice
inline constexpr double kLoop2Seconds = kCycleSeconds / 2;

struct AircraftConfig {
  C8AData data = c8a_data();
  double runway_elevation_ft = 0;  // IRNALT
  double runway_heading_deg = 0;   // runway x axis from north (for the heading signal IPSIA)
  double delta_temperature_K = 0;  // DELAT
  double altimeter_bias_ft = 0;    // IABIAS
  double cg_shift_mac = 0;         // CG DELT, positive aft of 0.275 MAC
  std::optional<double> stop_height_ft;  // IZ (CG above the runway); default: main wheels touching
  bool blade_stop = true;          // IDLEBT
  bool ground_effect = true;
};

struct TouchdownRecord {
  bool occurred = false;
  double time_s = 0, sink_rate_fps = 0, x_ft = 0, y_ft = 0, airspeed_fps = 0, theta_rad = 0, phi_rad = 0;
};

// The first wheel contact of any strut. The nose wheel is 25.4 ft ahead of the CG and the mains 2.5 ft
// behind it, so at a negative pitch attitude the nose wheel meets the runway first, often long before
// the mains (`touchdown`, which keeps meaning the mains' first contact).
struct FirstContactRecord : TouchdownRecord {
  bool nose_first = false;  // the nose wheel alone carried load; false when a main wheel did (with it or not)
};

struct AircraftState {
  double time_s = 0;
  RigidBodyState body;
  std::array<EngineState, 2> engines{};  // left, right
  ControlState controls;
  TouchdownRecord touchdown;         // the main wheels' first contact
  FirstContactRecord first_contact;  // any wheel's: at or before `touchdown`
};

// What LOOP3 holds for the LOOP2 evaluations (the ambient air too: it changes by parts in 1e5 over a
// cycle).
struct HeldInputs {
  AeroSlow aero;
  std::array<EngineState, 2> engines{};
  SurfacePositions surfaces;
  double gear_position = 1;
  double brake = 0;
  AtmosphereState atmosphere;
};

// Everything the model computes at one instant.
struct Evaluation {
  StateVector derivative = StateVector::Zero();
  AeroResult aero;
  Eigen::Vector3d thrust_force = Eigen::Vector3d::Zero(), thrust_moment = Eigen::Vector3d::Zero();
  GearLoads gear;
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();   // applied, without gravity
  Eigen::Vector3d moment_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // what body accelerometers at the CG sense
  Eigen::Vector3d air_velocity_body = Eigen::Vector3d::Zero();
  double alpha_dot = 0;
};

// The Appendix B-1 signals UTIL2 sends the avionics, in B-1's units before scaling, plus the air
// data INPUT picks up.
struct AvionicsSignals {
  Eigen::Vector3d body_acceleration_fps2 = Eigen::Vector3d::Zero();  // IACCXB, IACCYB, IACCZB
  double theta_deg = 0, psi_deg = 0, phi_deg = 0;                   // ITHETA, IPSI, IPHI
  double heading_deg = 0;                                           // IPSIA (from north)
  double theta_dot_rps = 0, phi_dot_rps = 0, psi_dot_rps = 0;       // ITHDOT, IPHDOT, IPSDOT
  Eigen::Vector3d body_rates_rps = Eigen::Vector3d::Zero();
  double flap_deg = 0;                                              // IDLFLP
  double throttle_rate_dps = 0;                                     // ITHRTE
  double baro_altitude_ft = 0;                                      // IZCG (with IABIAS)
  double x_ft = 0, y_ft = 0, height_ft = 0;                         // IXCG, IYCG, IHCG
  double climb_rate_fps = 0, ground_speed_fps = 0;                  // IHDTCM, IVGND (inertial)
  double runway_altitude_ft = 0;                                    // IRNALT
  bool throttle_not_min = false, throttle_not_max = false;          // IDS45, IDS411
  bool flap_in_position = false;                                    // IFLAP
  bool touchdown = false;                                           // IDS44
  double calibrated_airspeed_kt = 0, true_airspeed_kt = 0, equivalent_airspeed_kt = 0;
  double mach = 0, dynamic_pressure_psf = 0, static_pressure_psf = 0;
  double alpha_deg = 0, beta_deg = 0, pclp_deg = 0;
};

// The aircraft's equations: configuration, mass properties and the evaluation of forces, moments and
// state derivatives. Stateless; shared by the simulation, trim and linearisation.
class AircraftModel {
 public:
  explicit AircraftModel(AircraftConfig config);  // throws sharp::Error for a bad configuration

  const AircraftConfig& config() const { return config_; }
  const C8AData& data() const { return config_.data; }
  const MassProperties& mass() const { return mass_; }
  double cg_shift_ft() const { return config_.cg_shift_mac * config_.data.geometry.chord_ft; }
  double stop_height_ft() const;

  AtmosphereState atmosphere(double height_ft) const;
  Eigen::Vector3d air_velocity_body(const StateVector& x, const AirMotion& air) const;
  Eigen::Vector3d air_velocity_body(const StateVector& x, const Eigen::Matrix3d& body_to_runway,
                                    const AirMotion& air) const;
  static Eigen::Matrix3d body_to_runway(const StateVector& x);
  EngineConditions engine_conditions(const StateVector& x, const ControlState& c, const AirMotion& air,
                                     const AtmosphereState& atmosphere) const;
  HeldInputs held_inputs(const ControlState& c, const std::array<EngineState, 2>& e,
                         const AtmosphereState& atmosphere, bool lift_dump, double brake) const;
  Evaluation evaluate(const StateVector& x, const HeldInputs& held, const AirMotion& air) const;
  AirData air_data(const StateVector& x, const AirMotion& air) const;

 private:
  AircraftConfig config_;
  MassProperties mass_;
};

class Aircraft {
 public:
  // `air`: the air motion the initial state was trimmed in, which its air data see until the first
  // LOOP2 (the I.C. frames' signals).
  Aircraft(AircraftConfig config, const AircraftState& initial, const AirMotion& air = {});

  // One 50 ms avionics cycle: LOOP3, then LOOP2 twice with this air motion.
  void cycle(const ControlCommands& commands, const AirMotion& air);
  void loop3(const ControlCommands& commands);
  void loop2(const ControlCommands& commands, const AirMotion& air);

  const AircraftState& state() const { return state_; }
  const AircraftModel& model() const { return model_; }
  const AirMotion& air() const { return air_; }  // the last LOOP2's, for the print-outs
  bool stop_height_reached() const;

  // At the current state with the last air motion; computed once per state (cached until the next
  // loop), so asking for all three costs one evaluation of the equations.
  const Evaluation& evaluation() const;
  Kinematics kinematics() const;
  AvionicsSignals signals() const;
  // The current state as a touchdown's record (occurred set): where, how fast it sinks, its attitude.
  TouchdownRecord contact_record() const;

 private:
  void refresh_held(const ControlCommands& commands, const AtmosphereState& atmosphere);
  void record_contacts();

  AircraftModel model_;
  AircraftState state_;
  HeldInputs held_;
  AirMotion air_;
  mutable std::optional<Evaluation> evaluation_;
};

}  // namespace sharp::aircraft
