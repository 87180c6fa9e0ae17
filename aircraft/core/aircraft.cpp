#include "aircraft/core/aircraft.hpp"

#include <cmath>
#include <limits>

#include "aircraft/core/integrator.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

namespace sharp::aircraft {
namespace {

struct PropulsionLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// Thrust along body x at each hub, the reaction to the propeller torque (both propellers turn
// clockwise seen from behind, so the airframe is rolled left) and the propellers' gyroscopic moment.
PropulsionLoads propulsion_loads(const C8AData& d, const std::array<EngineState, 2>& engines,
                                 const Eigen::Vector3d& rates, double cg_shift_ft) {
  PropulsionLoads l;
  const GeometryData& g = d.geometry;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d hub(g.engine_x_ft + cg_shift_ft, side * g.engine_y_ft, g.engine_z_ft);
    const Eigen::Vector3d thrust(engines[i].thrust_lb, 0, 0);
    const Eigen::Vector3d spin(d.engine.prop_inertia * engines[i].rpm * kRadPerSecPerRpm, 0, 0);
    l.force += thrust;
    l.moment += hub.cross(thrust) - Eigen::Vector3d(engines[i].torque_lbft, 0, 0) - rates.cross(spin);
  }
  return l;
}

void require(bool ok, const char* message) {
  if (!ok) throw Error(std::string("aircraft configuration: ") + message);
}

}  // namespace

AircraftModel::AircraftModel(AircraftConfig config)
    : config_(std::move(config)),
      mass_(MassProperties::symmetric(config_.data.mass.weight_lb / kGravityFps2, config_.data.mass.ixx,
                                      config_.data.mass.iyy, config_.data.mass.izz, config_.data.mass.ixz)) {
  require(std::isfinite(config_.runway_elevation_ft) && std::abs(config_.runway_elevation_ft) < 15000,
          "runway elevation must be within +-15 000 ft");
  require(std::isfinite(config_.runway_heading_deg), "runway heading must be finite");
  require(std::isfinite(config_.delta_temperature_K) && std::abs(config_.delta_temperature_K) <= 60,
          "temperature offset (DELAT) must be within +-60 K");
  require(std::isfinite(config_.altimeter_bias_ft), "altimeter bias must be finite");
  require(std::isfinite(config_.cg_shift_mac) && std::abs(config_.cg_shift_mac) <= 0.25,
          "CG shift must be within +-0.25 MAC");
  require(!config_.stop_height_ft || std::isfinite(*config_.stop_height_ft), "stop height must be finite");
  const GearData& gear = config_.data.gear;
  require(valid_wheel_height(gear.nose_z_ft) && valid_wheel_height(gear.main_z_ft),
          "the wheels' heights below the CG must be above 0 and at most 30 ft");
}

double AircraftModel::stop_height_ft() const {
  return config_.stop_height_ft.value_or(main_gear_contact_height_ft(config_.data.gear));
}

AtmosphereState AircraftModel::atmosphere(double height_ft) const {
  return standard_atmosphere(height_ft + config_.runway_elevation_ft, config_.delta_temperature_K);
}

Eigen::Vector3d AircraftModel::air_velocity_body(const StateVector& x, const AirMotion& air) const {
  return air_velocity_body(x, body_to_runway(x), air);
}

Eigen::Vector3d AircraftModel::air_velocity_body(const StateVector& x, const Eigen::Matrix3d& body_to_runway,
                                                 const AirMotion& air) const {
  return x.segment<3>(3) - body_to_runway.transpose() * air.wind_fps - air.gust_body_fps;
}

Eigen::Matrix3d AircraftModel::body_to_runway(const StateVector& x) {
  return Eigen::Quaterniond(x[6], x[7], x[8], x[9]).normalized().toRotationMatrix();
}

EngineConditions AircraftModel::engine_conditions(const StateVector& x, const ControlState& c,
                                                  const AirMotion& air,
                                                  const AtmosphereState& atmosphere) const {
  EngineConditions e;
  e.pclp_deg = c.pclp_deg;
  e.axial_airspeed_fps = std::max(air_velocity_body(x, air).x(), 0.0);
  e.air = atmosphere;
  e.blade_stop = config_.blade_stop;
  return e;
}

HeldInputs AircraftModel::held_inputs(const ControlState& c,
                                      const std::array<EngineState, 2>& e,
                                      const AtmosphereState& atmosphere, bool lift_dump, double brake) const {
  HeldInputs h;
  h.aero = aero3(config_.data, c.flap_deg, c.gear_position, {e[0].thrust_lb, e[1].thrust_lb});
  h.engines = e;
  h.surfaces = surface_positions(config_.data, c, lift_dump);
  h.gear_position = c.gear_position;
  h.brake = brake;
  h.atmosphere = atmosphere;
  return h;
}

Evaluation AircraftModel::evaluate(const StateVector& x, const HeldInputs& held, const AirMotion& air) const {
  Evaluation e;
  const Eigen::Vector3d gravity(0, 0, kGravityFps2);
  const Eigen::Matrix3d to_runway = body_to_runway(x);
  AeroInput in;
  in.air_velocity_body = air_velocity_body(x, to_runway, air);
  in.air_rates = x.segment<3>(10) - air.gust_rates_rps;
  in.density = held.atmosphere.density_slugft3;
  in.height_ft = config_.ground_effect ? -x[2] : std::numeric_limits<double>::infinity();
  in.cg_shift_mac = config_.cg_shift_mac;
  e.air_velocity_body = in.air_velocity_body;
  e.aero = aero2(config_.data, held.aero, held.surfaces, in);
  const PropulsionLoads p = propulsion_loads(config_.data, held.engines, x.segment<3>(10), cg_shift_ft());
  e.thrust_force = p.force;
  e.thrust_moment = p.moment;
  e.gear = gear_loads(config_.data.gear, x, to_runway, held.gear_position, held.brake, cg_shift_ft());
  e.force_body = e.aero.force_body + p.force + e.gear.force_body;
  // alpha-dot from the translational equations (which do not depend on it) feeds the pitching moment.
  const Eigen::Vector3d v_dot = body_velocity_derivative(mass_, x, to_runway, e.force_body, gravity);
  const Eigen::Vector3d& va = in.air_velocity_body;
  const double uw = va.x() * va.x() + va.z() * va.z();
  e.alpha_dot = uw > 0 ? (va.x() * v_dot.z() - va.z() * v_dot.x()) / uw : 0;
  e.moment_body = e.aero.moment_body + p.moment + e.gear.moment_body +
                  Eigen::Vector3d(0, e.aero.pitch_moment_per_alpha_dot * e.alpha_dot, 0);
  e.specific_force = mass_.inverse_mass * e.force_body;
  e.derivative = rigid_body_derivative(mass_, x, to_runway, e.force_body, e.moment_body, gravity);
  return e;
}

AirData AircraftModel::air_data(const StateVector& x, const AirMotion& air) const {
  return sharp::aircraft::air_data(atmosphere(-x[2]), air_velocity_body(x, air).norm());
}

Aircraft::Aircraft(AircraftConfig config, const AircraftState& initial, const AirMotion& air)
    : model_(std::move(config)), state_(initial), air_(air) {
  if (!state_.body.x.allFinite() || state_.body.x.segment<4>(6).norm() == 0) {
    throw Error("aircraft: initial state is not finite (or its attitude quaternion is zero)");
  }
  state_.body.set_attitude(state_.body.attitude());
  refresh_held(ControlCommands{}, model_.atmosphere(-state_.body.x[2]));
}

void Aircraft::refresh_held(const ControlCommands& commands, const AtmosphereState& atmosphere) {
  evaluation_.reset();
  held_ = model_.held_inputs(state_.controls, state_.engines, atmosphere, commands.lift_dump,
                             commands.brake);
}

void Aircraft::cycle(const ControlCommands& commands, const AirMotion& air) {
  loop3(commands);
  loop2(commands, air);
  loop2(commands, air);
}

void Aircraft::loop3(const ControlCommands& commands) {
  const C8AData& d = model_.data();
  contr3(d.controls, state_.controls, commands, kCycleSeconds);
  const AtmosphereState atmosphere = model_.atmosphere(-state_.body.x[2]);
  const EngineConditions c = model_.engine_conditions(state_.body.x, state_.controls, air_, atmosphere);
  const double demanded = power_lever_shp(d.engine, c.pclp_deg) * power_lapse(atmosphere);
  for (EngineState& e : state_.engines) {
    e = engine_step(d.engine, d.geometry.prop_diameter_ft, e, demanded, c, kCycleSeconds);
  }
  refresh_held(commands, atmosphere);
}

void Aircraft::loop2(const ControlCommands& commands, const AirMotion& air) {
  evaluation_.reset();
  air_ = air;
  contr2(model_.data().controls, state_.controls, commands, kLoop2Seconds);
  held_.surfaces = surface_positions(model_.data(), state_.controls, commands.lift_dump);
  held_.brake = commands.brake;
  state_.body.x = heun_step(state_.body.x, kLoop2Seconds,
                           [&](const StateVector& x) { return model_.evaluate(x, held_, air_).derivative; });
  state_.time_s += kLoop2Seconds;
  if (!state_.body.x.allFinite()) throw Error("aircraft: the state became non-finite");
  if (!state_.touchdown.occurred) record_contacts();
}

void Aircraft::record_contacts() {
  const GearLoads g = gear_loads(model_.data().gear, state_.body.x, AircraftModel::body_to_runway(state_.body.x),
                                 held_.gear_position, held_.brake, model_.cg_shift_ft());
  if (g.any_contact && !state_.first_contact.occurred) state_.first_contact = {contact_record(), !g.main_contact};
  if (g.main_contact) state_.touchdown = contact_record();
}

TouchdownRecord Aircraft::contact_record() const {
  TouchdownRecord t;
  const Eigen::Vector3d euler = state_.body.euler();
  t.occurred = true;
  t.time_s = state_.time_s;
  t.sink_rate_fps = (state_.body.attitude() * state_.body.velocity()).z();
  t.x_ft = state_.body.x[0];
  t.y_ft = state_.body.x[1];
  t.airspeed_fps = evaluation().air_velocity_body.norm();
  t.theta_rad = euler[1];
  t.phi_rad = euler[0];
  return t;
}

bool Aircraft::stop_height_reached() const { return -state_.body.x[2] <= model_.stop_height_ft(); }

const Evaluation& Aircraft::evaluation() const {
  if (!evaluation_) evaluation_ = model_.evaluate(state_.body.x, held_, air_);
  return *evaluation_;
}

Kinematics Aircraft::kinematics() const {
  Kinematics k;
  const RigidBodyState& b = state_.body;
  k.time_s = state_.time_s;
  k.position_ft = b.position();
  k.velocity_fps = b.attitude() * Eigen::Vector3d(b.velocity());
  k.euler_rad = b.euler();
  k.rates_rps = b.rates();
  k.specific_force_fps2 = evaluation().specific_force;
  k.true_airspeed_fps = model_.air_velocity_body(b.x, air_).norm();
  return k;
}

AvionicsSignals Aircraft::signals() const {
  AvionicsSignals s;
  const RigidBodyState& b = state_.body;
  const ControlData& c = model_.data().controls;
  const Evaluation& e = evaluation();
  const Eigen::Vector3d euler = b.euler();
  const Eigen::Vector3d euler_dot = euler_rates(euler, b.rates());
  const AtmosphereState atmosphere = model_.atmosphere(-b.x[2]);
  const AirData air = sharp::aircraft::air_data(atmosphere, e.air_velocity_body.norm());
  s.body_acceleration_fps2 = e.specific_force;
  s.phi_deg = deg(euler[0]);
  s.theta_deg = deg(euler[1]);
  s.psi_deg = deg(euler[2]);
  s.heading_deg = std::fmod(model_.config().runway_heading_deg + s.psi_deg + 720.0, 360.0);
  s.phi_dot_rps = euler_dot[0];
  s.theta_dot_rps = euler_dot[1];
  s.psi_dot_rps = euler_dot[2];
  s.body_rates_rps = b.rates();
  s.flap_deg = state_.controls.flap_deg;
  s.throttle_rate_dps = state_.controls.throttle_rate_dps;
  s.baro_altitude_ft = pressure_altitude_ft(atmosphere.pressure_psf) + model_.config().altimeter_bias_ft;
  s.x_ft = b.x[0];
  s.y_ft = b.x[1];
  s.height_ft = -b.x[2];
  const Eigen::Vector3d velocity_runway = b.attitude() * Eigen::Vector3d(b.velocity());
  s.climb_rate_fps = -velocity_runway.z();
  s.ground_speed_fps = velocity_runway.head<2>().norm();
  s.runway_altitude_ft = model_.config().runway_elevation_ft;
  s.throttle_not_min = throttle_not_min(c, state_.controls);
  s.throttle_not_max = throttle_not_max(c, state_.controls);
  s.flap_in_position = state_.controls.flap_in_position;
  s.touchdown = state_.touchdown.occurred;
  s.calibrated_airspeed_kt = air.calibrated_airspeed_fps / kFpsPerKt;
  s.true_airspeed_kt = air.true_airspeed_fps / kFpsPerKt;
  s.equivalent_airspeed_kt = air.equivalent_airspeed_fps / kFpsPerKt;
  s.mach = air.mach;
  s.dynamic_pressure_psf = air.dynamic_pressure_psf;
  s.static_pressure_psf = atmosphere.pressure_psf;
  s.alpha_deg = deg(e.aero.alpha);
  s.beta_deg = deg(e.aero.beta);
  s.pclp_deg = state_.controls.pclp_deg;
  return s;
}

}  // namespace sharp::aircraft
