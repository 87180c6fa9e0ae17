// The scenario's navaid and sensor errors: presets, terms in the file's units, what the run's
// environment receives, the faults at file:line:column, and write_scenario giving them back.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "aircraft/units.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;
namespace env = sharp::aircraft::environment;

namespace {

constexpr const char* kMinimal = R"(
[trim]
veq_kt = 72.15
height_ft = 600
gamma_deg = -6.0
flaps_deg = 40
[environment]
)";  // the [environment] table is line 7; what a case adds starts on line 8

env::EnvironmentConfig environment_of(const std::string& text) {
  const Scenario s = parse_scenario(text, "s.toml");
  env::EnvironmentConfig c;
  apply_errors(s.environment.errors, c);
  return c;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_same(const env::ErrorSpec& a, const env::ErrorSpec& b) {
  CHECK(same_bits(a.bias.value, b.bias.value));
  CHECK(same_bits(a.bias.sigma, b.bias.sigma));
  CHECK(same_bits(a.scale_factor.value, b.scale_factor.value));
  CHECK(same_bits(a.scale_factor.sigma, b.scale_factor.sigma));
  CHECK(same_bits(a.correlated.sigma, b.correlated.sigma));
  CHECK(same_bits(a.correlated.bandwidth_rps, b.correlated.bandwidth_rps));
  CHECK(same_bits(a.white_sigma, b.white_sigma));
  CHECK(same_bits(a.quantum, b.quantum));
}

}  // namespace

TEST_CASE("without error tables a run has the errors it always had", "[scenario][navaid]") {
  const env::EnvironmentConfig c = environment_of(kMinimal);
  const env::MlsErrors mls = env::MlsErrors::reconstructed();
  check_same(c.mls.azimuth, mls.azimuth);
  check_same(c.mls.dme, mls.dme);
  check_same(c.mls.elevation[env::kEl2], mls.elevation[env::kEl2]);
  check_same(c.mls.elevation[env::kEl3], mls.elevation[env::kEl3]);
  CHECK(c.mls.azimuth.bias.sigma > 0);  // the reconstructed levels, not zero
  const env::TacanErrors tacan;
  CHECK(c.tacan.vakgrd_deg == tacan.vakgrd_deg);
  CHECK(c.tacan.sigc_deg == tacan.sigc_deg);
  CHECK(c.tacan.dmeb_ft == tacan.dmeb_ft);
  for (const env::ErrorSpec& s : c.sensors.accelerometer) check_same(s, env::ErrorSpec{});
  check_same(c.sensors.radar_altimeter, env::ErrorSpec{});
  // And the written scenario says nothing of them.
  CHECK(write_scenario(parse_scenario(kMinimal, "s.toml")).find("environment.") == std::string::npos);
}

TEST_CASE("presets and terms reach the environment in its units", "[scenario][navaid]") {
  const env::EnvironmentConfig c = environment_of(std::string(kMinimal) + R"(
[environment.mls]
errors = "none"
nois2 = false
[environment.mls.azimuth]
bias_deg = 0.25
white_sigma_deg = 0.02
gm_bandwidth_rps = 0.4
[environment.mls.dme]
bias_sigma_ft = 30
quantum_ft = 60.8
[environment.tacan]
gbias_deg = 1.5
dmeb_ft = 60
inois5 = false
[environment.sensors.accel_z]
bias_fps2 = -0.1
scale_factor = 0.01
[environment.sensors.q]
white_sigma_dps = 0.5
[environment.sensors.radar_altitude]
bias_sigma_ft = 1
)");
  CHECK(c.mls.azimuth.bias.value == Approx(0.25 * aircraft::kRadPerDeg));
  CHECK(c.mls.azimuth.white_sigma == Approx(0.02 * aircraft::kRadPerDeg));
  CHECK(c.mls.azimuth.correlated.bandwidth_rps == 0.4);
  CHECK(c.mls.azimuth.bias.sigma == 0);  // "none": the preset's other terms are zero
  CHECK_FALSE(c.mls.nois2);
  CHECK(c.mls.nois1);
  CHECK(c.mls.dme.bias.sigma == 30);
  CHECK(c.mls.dme.quantum == 60.8);
  check_same(c.mls.elevation[env::kEl2], env::ErrorSpec{});
  CHECK(c.tacan.gbias_deg == 1.5);
  CHECK(c.tacan.dmeb_ft == 60);
  CHECK(c.tacan.vakgrd_deg == env::TacanErrors{}.vakgrd_deg);  // reconstructed, the default
  CHECK_FALSE(c.tacan.inois5);
  CHECK(c.sensors.accelerometer[2].bias.value == -0.1);
  CHECK(c.sensors.accelerometer[2].scale_factor.value == 0.01);
  CHECK(c.sensors.rate_gyro[1].white_sigma == Approx(0.5 * aircraft::kRadPerDeg));
  CHECK(c.sensors.radar_altimeter.bias.sigma == 1);
}

TEST_CASE("a TACAN without errors", "[scenario][navaid]") {
  const env::EnvironmentConfig c = environment_of(std::string(kMinimal) + "[environment.tacan]\nerrors = \"none\"\n");
  CHECK(c.tacan.gbias_deg == 0);
  CHECK(c.tacan.vakgrd_deg == 0);
  CHECK(c.tacan.sigc_deg == 0);
  CHECK(c.tacan.dmbias_ft == 0);
  CHECK(c.tacan.dmeb_ft == 0);
  CHECK_NOTHROW(c.tacan.validate());
}

TEST_CASE("write_scenario gives the error tables back", "[scenario][navaid]") {
  const std::string text = std::string(kMinimal) + R"(
[environment.mls]
errors = "none"
nois4 = false
[environment.mls.el3]
bias_deg = 0.1
gm_sigma_deg = 0.03
[environment.tacan]
sigc_deg = 0.7
[environment.sensors.heading]
bias_deg = -0.3
)";
  const Scenario s = parse_scenario(text, "s.toml");
  const std::string written = write_scenario(s);
  CHECK_THAT(written, Catch::Contains("[environment.mls]\nerrors = \"none\"\nnois4 = false\n"));
  CHECK_THAT(written, Catch::Contains("[environment.mls.el3]\nbias_deg = 0.1\ngm_sigma_deg = 0.03\n"));
  CHECK_THAT(written, Catch::Contains("[environment.tacan]\nsigc_deg = 0.7\n"));
  CHECK_THAT(written, Catch::Contains("[environment.sensors.heading]\nbias_deg = -0.3\n"));
  const Scenario back = parse_scenario(written, "back.toml");
  CHECK(back.environment.errors.mls == ErrorPreset::none);
  CHECK(back.environment.errors.tacan == ErrorPreset::reconstructed);
  CHECK(back.environment.errors.terms == s.environment.errors.terms);
  CHECK(write_scenario(back) == written);
}

TEST_CASE("a bad error table is an error at its place", "[scenario][navaid]") {
  struct Bad {
    const char* text;  // from line 8
    int line, column;
    const char* message;
  };
  const Bad cases[] = {
      {"[environment.mls]\nerrors = \"modils\"\n", 9, 10, "MLS errors are \"none\" or \"reconstructed\""},
      {"[environment.mls]\nerror = \"none\"\n", 9, 1, "unknown key 'error' in [environment.mls] (known: errors, azimuth"},
      {"[environment.mls.azimuth]\nbias_ft = 1\n", 9, 1, "unknown key 'bias_ft' in [environment.mls.azimuth] (known: bias_deg,"},
      {"[environment.mls]\nazimuth = 0.1\n", 9, 11, "'azimuth' is a table of mls.azimuth's error terms"},
      {"[environment.mls.dme]\nwhite_sigma_ft = -2\n", 9, 18, "mls.dme.white_sigma_ft must be 0 or more"},
      {"[environment.mls.dme]\nwhite_sigma_ft = \"big\"\n", 9, 18, "must be a finite number"},
      {"[environment.mls]\nnois1 = 1\n", 9, 9, "mls.nois1 is a switch: true or false"},
      {"[environment.tacan]\ndt12_s = 0\n", 8, 1, "TACAN noise update interval DT12"},
      {"[environment.mls.el2]\ngm_sigma_deg = 0.1\ngm_bandwidth_rps = 0\n", 8, 1, "MLS EL2 correlated noise bandwidth"},
      {"[environment.sensors]\nerrors = \"none\"\n", 9, 1, "unknown key 'errors' in [environment.sensors] (known: accel_x,"},
      {"[environment.sensors.gyro_q]\nbias_dps = 1\n", 8, 22, "unknown key 'gyro_q' in [environment.sensors]"},
      {"[environment.radio]\nx = 1\n", 8, 14, "unknown key 'radio' in [environment]"},
      {"mls = 3\n", 8, 7, "'mls' must be a table"},
  };
  for (const Bad& b : cases) {
    INFO(b.text);
    try {
      parse_scenario(std::string(kMinimal) + b.text, "s.toml");
      FAIL("no error");
    } catch (const SourceError& e) {
      CHECK(e.pos().file == "s.toml");
      CHECK(e.pos().line == b.line);
      CHECK(e.pos().column == b.column);
      CHECK_THAT(e.message(), Catch::Contains(b.message));
    }
  }
}
