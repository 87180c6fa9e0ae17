// `sharp trim`: the report's TRIM command for the simulated C-8A. Prints the trimmed state as the
// PRNT 3 initial-condition print-out, or as JSON.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "aircraft/core/linear_model.hpp"
#include "aircraft/core/printout.hpp"
#include "aircraft/core/trim.hpp"
#include "cli/commands.hpp"

namespace sharp::cli {
namespace {

using namespace sharp::aircraft;

struct TrimOptions {
  TrimRequest request;
  std::string gear;        // "", up, down
  std::string blade_stop;  // "", on, off
  bool modes = false;
  bool json = false;
};

nlohmann::json mode_json(const Mode& m) {
  nlohmann::json j = {{"root", {m.root1.real(), m.root1.imag()}}};
  if (m.root1 != m.root2) j["root2"] = {m.root2.real(), m.root2.imag()};
  if (m.time_constant_s != 0) {
    j["time_constant_s"] = m.time_constant_s;
  } else {
    j["frequency_rps"] = m.frequency_rps;
    j["damping_ratio"] = m.damping_ratio;
    j["period_s"] = m.period_s;
  }
  return j;
}

nlohmann::json trim_json(const TrimResult& t, const Modes* modes) {
  const auto& c = t.evaluation.aero.coefficients;
  const auto& e = t.state.engines;
  nlohmann::json j = {
      {"converged", t.converged},
      {"iterations", t.iterations},
      {"theta_deg", t.theta_deg},
      {"alpha_deg", t.alpha_deg},
      {"beta_deg", t.beta_deg},
      {"phi_deg", t.phi_deg},
      {"pclp_deg", t.pclp_deg},
      {"deltrim_rad", t.deltrim_rad},
      {"delatt_rad", t.delatt_rad},
      {"dptrim_rad", t.dptrim_rad},
      {"thrust_lb", {e[0].thrust_lb, e[1].thrust_lb}},
      {"rpm", {e[0].rpm, e[1].rpm}},
      {"torque_lbft", {e[0].torque_lbft, e[1].torque_lbft}},
      {"shaft_hp", {e[0].shaft_hp, e[1].shaft_hp}},
      {"true_airspeed_fps", t.true_airspeed_fps},
      {"cl", c.lift},
      {"cd", c.drag},
      {"ct", c.thrust},
      {"residual", {t.residual[0], t.residual[1], t.residual[2], t.residual[3], t.residual[4], t.residual[5]}},
  };
  if (modes) {
    j["modes"] = {{"short_period", mode_json(modes->short_period)}, {"phugoid", mode_json(modes->phugoid)},
                  {"dutch_roll", mode_json(modes->dutch_roll)},     {"roll", mode_json(modes->roll)},
                  {"spiral", mode_json(modes->spiral)}};
  }
  return j;
}

void print_mode(const char* name, const Mode& m) {
  if (m.time_constant_s != 0) {
    std::printf("  %-13s root %9.4f            time constant %8.2f s\n", name, m.root1.real(), m.time_constant_s);
  } else {
    std::printf("  %-13s roots %8.4f %+8.4fi  omega %.3f rad/s  zeta %.3f  period %.1f s\n", name,
                m.root1.real(), std::abs(m.root1.imag()), m.frequency_rps, m.damping_ratio, m.period_s);
  }
}

void run_trim(const TrimOptions& o) {
  AircraftConfig config;
  TrimRequest request = o.request;
  if (!o.gear.empty()) request.gear_down = o.gear == "down";
  // Table 4.2: the blade-angle stop (IDLEBT) is in with the flaps out.
  config.blade_stop = o.blade_stop.empty() ? request.flaps_deg > 0 : o.blade_stop == "on";
  const AircraftModel model(config);
  const TrimResult t = trim(model, request);
  Modes modes;
  if (o.modes) modes = aircraft::modes(linearize(model, t));
  if (o.json) {
    std::printf("%s\n", trim_json(t, o.modes ? &modes : nullptr).dump(2).c_str());
    return;
  }
  std::printf("TRIM IS SUCCESSFUL AFTER %d ITERATIONS (largest residual %.2e)\n\n", t.iterations,
              t.residual.cwiseAbs().maxCoeff());
  std::printf("%s", initial_condition_printout(model, t.state, t.evaluation, t.air).c_str());
  if (o.modes) {
    std::printf("\nMODES (linearised about the trim)\n");
    print_mode("short period", modes.short_period);
    print_mode("phugoid", modes.phugoid);
    print_mode("dutch roll", modes.dutch_roll);
    print_mode("roll", modes.roll);
    print_mode("spiral", modes.spiral);
  }
}

}  // namespace

void add_trim_command(CLI::App& app) {
  auto options = std::make_shared<TrimOptions>();
  auto* cmd = app.add_subcommand("trim", "trim the C-8A in steady straight flight (the report's TRIM)");
  TrimRequest& r = options->request;
  cmd->add_option("--veq-kt", r.veq_kt, "equivalent airspeed VEQIC (knots)")->required();
  cmd->add_option("--h-ft", r.height_ft, "height of the CG above the runway HIC (feet)")->required();
  cmd->add_option("--gamma-deg", r.gamma_deg, "flight-path angle GAMVIC (degrees, air mass)")->required();
  cmd->add_option("--flaps-deg", r.flaps_deg, "flap deflection DFIC (0 to 40 degrees)")->required();
  cmd->add_option("--psi-deg", r.psi_deg, "heading PSIIC from the runway axis (degrees)");
  cmd->add_option("--gear", options->gear, "landing gear up|down (default: down with flaps out)")
      ->check(CLI::IsMember({"up", "down"}));
  cmd->add_option("--blade-stop", options->blade_stop,
                  "propeller blade-angle stop IDLEBT on|off (default: on with flaps out)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("--modes", options->modes, "also linearise and print the modes");
  cmd->add_flag("--json", options->json, "print JSON instead of the PRNT 3 print-out");
  cmd->callback([options] { run_trim(*options); });
}

}  // namespace sharp::cli
