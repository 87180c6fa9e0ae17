#include "aircraft/core/printout.hpp"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "aircraft/units.hpp"

namespace sharp::aircraft {
namespace {

// Balances solved to machine precision leave residues below 1e-9; the print-out shows them as zero.
constexpr double kRoundOff = 1e-9;

struct Field {
  std::string_view name;
  double value;
  std::string_view unit;
};

std::string row(const Field& a, const Field& b, const Field& c) {
  std::string out;
  for (const Field* f : {&a, &b, &c}) {
    if (f->name.empty()) continue;
    out += fmt::format("{:<5}= {:>11} {:<6}", f->name, fortran_e(f->value), f->unit);
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out + "\n";
}

}  // namespace

std::string fortran_e(double value) {
  if (!std::isfinite(value)) return "NaN";
  if (std::abs(value) < kRoundOff) return "0.0000";
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(value)))) + 1;
  double mantissa = value / std::pow(10.0, exponent);
  if (std::abs(mantissa) >= 0.99995) {  // rounding would print 1.0000
    mantissa /= 10;
    ++exponent;
  }
  return fmt::format("{:.4f}E{}{:02d}", mantissa, exponent < 0 ? '-' : ' ', std::abs(exponent));
}

std::string initial_condition_printout(const AircraftModel& model, const AircraftState& state,
                                       const Evaluation& e, const AirMotion& air) {
  const C8AData& d = model.data();
  const RigidBodyState& b = state.body;
  const ControlState& c = state.controls;
  const AeroCoefficients& k = e.aero.coefficients;
  const Eigen::Vector3d euler = b.euler();
  const Eigen::Vector3d v_runway = b.attitude() * Eigen::Vector3d(b.velocity());
  const Eigen::Vector3d a_runway = b.attitude() * Eigen::Vector3d(e.derivative.segment<3>(3));
  const Eigen::Vector3d va = e.air_velocity_body;
  const double v = va.norm();
  const double beta_dot =
      v > 0 ? (e.derivative[4] - va.y() * va.dot(e.derivative.segment<3>(3)) / (v * v)) /
                  std::sqrt(std::max(v * v - va.y() * va.y(), 1e-9))
            : 0;
  const AirData ad = model.air_data(b.x, air);
  const double qs = e.aero.dynamic_pressure * d.geometry.wing_area_ft2;
  const Eigen::Vector3d fa = e.aero.force_body + e.thrust_force;
  const Eigen::Vector3d ta = e.aero.moment_body + e.thrust_moment +
                             Eigen::Vector3d(0, e.aero.pitch_moment_per_alpha_dot * e.alpha_dot, 0);
  const double gamma_v = std::asin(std::clamp(-v_runway.z() / std::max(v_runway.norm(), 1e-9), -1.0, 1.0));
  const double gamma_h = std::atan2(v_runway.y(), v_runway.x());
  const double pitch_moment_coefficient = qs > 0 ? ta.y() / (qs * d.geometry.chord_ft) : 0;

  std::string out = "C-8 INITIAL CONDITION PRINTOUT\n";
  out += row({"XIXX", d.mass.ixx, "SFT2"}, {"XIYY", d.mass.iyy, "SFT2"}, {"XIZZ", d.mass.izz, "SFT2"});
  out += row({"XIXZ", d.mass.ixz, "SFT2"}, {"WAIT", d.mass.weight_lb, "LB"},
             {"CG", (d.mass.cg_mac + model.config().cg_shift_mac) * 100, ""});
  out += row({"SPAN", d.geometry.span_ft, "FT"}, {"CHORD", d.geometry.chord_ft, "FT"},
             {"AREA", d.geometry.wing_area_ft2, "FT2"});
  out += row({"DE", c.elevator_deg, "DEG."}, {"DR", c.rudder_deg, "DEG."}, {"DW", c.aileron_deg, "DEG."});
  out += row({"DF", c.flap_deg, "DEG."}, {"PCLP", c.pclp_deg, "DEG."}, {"CT", k.thrust, ""});
  out += row({"THP", state.engines[0].thrust_lb, "LBS"}, {"THS", state.engines[1].thrust_lb, "LBS"}, {"", 0, ""});
  out += row({"UB", b.x[3], "F/S"}, {"VB", b.x[4], "F/S"}, {"WB", b.x[5], "F/S"});
  out += row({"XR", b.x[0], "FT"}, {"YR", b.x[1], "FT"}, {"HR", -b.x[2], "FT"});
  out += row({"PHI", deg(euler[0]), "DEG."}, {"THET", deg(euler[1]), "DEG."}, {"PSI", deg(euler[2]), "DEG."});
  out += row({"ALFA", deg(e.aero.alpha), "DEG."}, {"BETA", deg(e.aero.beta), "DEG."}, {"GAMV", deg(gamma_v), "DEG."});
  out += row({"ALFD", e.alpha_dot, "R/S"}, {"BETD", beta_dot, "R/S"}, {"GAMH", deg(gamma_h), "DEG."});
  out += row({"PB", b.x[10], "R/S"}, {"QB", b.x[11], "R/S"}, {"RB", b.x[12], "R/S"});
  out += row({"PBD", e.derivative[10], "R/S2"}, {"QBD", e.derivative[11], "R/S2"}, {"RBD", e.derivative[12], "R/S2"});
  out += row({"CD", k.drag, ""}, {"CL", k.lift, ""}, {"CZ", k.normal, ""});
  out += row({"CX", qs > 0 ? fa.x() / qs : 0, ""}, {"CY", k.side, ""}, {"CLN", k.yaw, ""});
  out += row({"CLL", k.roll, ""}, {"CLM", pitch_moment_coefficient, ""}, {"DELCL", k.power_lift, ""});
  out += row({"FAX", fa.x(), "LB"}, {"FAY", fa.y(), "LB"}, {"FAZ", fa.z(), "LB"});
  out += row({"FGX", e.gear.force_body.x(), "LB"}, {"FGY", e.gear.force_body.y(), "LB"},
             {"FGZ", e.gear.force_body.z(), "LB"});
  out += row({"FTX", e.force_body.x(), "LB"}, {"FTY", e.force_body.y(), "LB"}, {"FTZ", e.force_body.z(), "LB"});
  out += row({"TAL", ta.x(), "LBFT"}, {"TAM", ta.y(), "LBFT"}, {"TAN", ta.z(), "LBFT"});
  out += row({"TGL", e.gear.moment_body.x(), "LBFT"}, {"TGM", e.gear.moment_body.y(), "LBFT"},
             {"TGN", e.gear.moment_body.z(), "LBFT"});
  out += row({"TTL", e.moment_body.x(), "LBFT"}, {"TTM", e.moment_body.y(), "LBFT"}, {"TTN", e.moment_body.z(), "LBFT"});
  out += row({"VN", v_runway.x(), "F/S"}, {"VE", v_runway.y(), "F/S"}, {"VD", v_runway.z(), "F/S"});
  out += row({"VND", a_runway.x(), "F/S2"}, {"VED", a_runway.y(), "F/S2"}, {"VDD", a_runway.z(), "F/S2"});
  out += row({"VT", ad.true_airspeed_fps, "F/S"}, {"VEQ", ad.equivalent_airspeed_fps / kFpsPerKt, "KT"},
             {"VMACH", ad.mach, ""});
  out += row({"VCAS", ad.calibrated_airspeed_fps / kFpsPerKt, "KT"}, {"QBAR", ad.dynamic_pressure_psf, "PSF"},
             {"VTAS", ad.true_airspeed_fps / kFpsPerKt, "KT"});
  out += fmt::format(" DELTRIM = {:.3f}  RPMP = {:.2f}  RPMS = {:.2f}  TQTP = {:.1f}  TQTS = {:.1f} (LBFT)\n",
                     c.trims.deltrim_rad, state.engines[0].rpm, state.engines[1].rpm, state.engines[0].torque_lbft,
                     state.engines[1].torque_lbft);
  return out;
}

}  // namespace sharp::aircraft
