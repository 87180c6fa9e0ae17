#pragma once
// The navaid and sensor errors of a scenario (docs/scenarios.md, "Navaid and sensor errors"): per
// navaid a preset, and terms that replace the preset's, in the file's units (deg, ft, ft/s^2, deg/s)
// and the error model's vocabulary (aircraft/environment/error_model.hpp). The terms are kept as the
// file gives them, so that write_scenario gives back the same numbers, and turned into the
// environment's own units only when a run builds its environment.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aircraft/environment/environment.hpp"

namespace sharp::harness {

// none: no error at all; reconstructed: the levels of docs/environment.md (for MLS the MODILS
// levels of gnc-notes C5, MlsErrors::reconstructed(); for TACAN the TacanErrors defaults), what runs
// had before navaid errors could be set.
enum class ErrorPreset : std::uint8_t { none, reconstructed };

struct NavaidErrors {
  ErrorPreset mls = ErrorPreset::reconstructed;
  ErrorPreset tacan = ErrorPreset::reconstructed;
  ErrorPreset vor = ErrorPreset::reconstructed;  // vor: the VOR/DME station (vor_dme_errors())
  // [environment.ils] category = "I" | "II" | "III" (nav-ils): the ILS's ICAO error level (ils.hpp).
  aircraft::environment::IlsCategory ils = aircraft::environment::IlsCategory::one;
  // "mls.azimuth.bias_deg" -> 0.1, "mls.nois1" -> 0 (a switch is 0 or 1), "tacan.sigc_deg",
  // "sensors.accel_x.bias_fps2": the term's path below [environment] and its value in the file's unit.
  std::map<std::string, double, std::less<>> terms;
  // vor: [environment.NAVAID] outage_s = [start, end], per navaid ("mls", "tacan", "vor"): that
  // navaid's stations off the air over [start, end) seconds of operate.
  std::map<std::string, std::array<double, 2>, std::less<>> outages;
};

std::string_view preset_name(ErrorPreset p);

// One term a scenario may set: its path, unit and least value (a switch is a term too).
struct ErrorTerm {
  std::string path;     // mls.azimuth.bias_deg
  std::string_view unit;
  double floor;         // the least value it may take (-inf for a bias)
  bool is_switch = false;
  bool is_bias = false;  // a bias: what a dispersion target adds to
};
const std::vector<ErrorTerm>& error_terms();
const ErrorTerm* find_error_term(std::string_view path);

// The term's value in the scenario: its override, or else its preset's (in the file's unit).
double term_value(const NavaidErrors& e, const ErrorTerm& t);

// The channels whose noise a factor scales (the Gauss-Markov and white sigmas together): mls.azimuth,
// mls.el2, mls.el3, mls.dme, tacan.bearing, tacan.range, sensors.accel_x, ...
const std::vector<std::string>& noise_channels();
// Multiplies the channel's noise sigmas by `factor` (>= 0), as overrides.
void scale_noise(NavaidErrors& e, std::string_view channel, double factor);

// The scenario's errors applied to an environment: the presets, then the terms.
void apply_errors(const NavaidErrors& e, aircraft::environment::EnvironmentConfig& config);

// [environment.mls], [environment.tacan], [environment.sensors] and [environment.ils] as TOML, each only when it differs
// from the default (write_scenario).
std::string write_errors(const NavaidErrors& e);

}  // namespace sharp::harness
