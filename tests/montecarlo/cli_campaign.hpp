#pragma once
// A short campaign run through the built `sharp` as a user runs it, for the tests that compare whole
// campaigns' outputs byte for byte (agreement.cpp, kill.cpp, mpi.cpp).
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "montecarlo/database.hpp"
#include "tests/support/sharp_process.hpp"

namespace sharp::test {

// Three seconds of the FPA hold of the report's Example 2 in the float and fixed forms, with dispersed
// initial conditions, wind and turbulence: a second or so of CPU per run.
constexpr const char* kShortCampaign = R"toml(
name = "short-approach"
duration_s = 3.0
ic_frames = 20
seed = 1975

[trim]
veq_kt = 72.15
height_ft = 632
gamma_deg = -6.0
flaps_deg = 40
x_ft = -6036
y_ft = -12

[environment]
turbulence = "light"
wind_kt = 5

[stl]
IDS07 = -1
IDS06 = -1
IDS08 = -1
"ID(7)" = 0
"ID(9)" = -1

[configs]
fixed = "fixed"
float = "float"

[montecarlo]
runs = 20
seed = 42
points_s = [0.5, 1.5, 2.95]

[[montecarlo.dispersion]]
target = "trim.height_ft"
sigma = 10.0
min = -30.0
max = 30.0

[[montecarlo.dispersion]]
target = "trim.y_ft"
distribution = "uniform"
min = -50.0
max = 50.0

[[montecarlo.dispersion]]
target = "environment.wind_kt"
distribution = "uniform"
min = -5.0
max = 10.0

[[montecarlo.dispersion]]
target = "environment.turbulence"
distribution = "choice"
values = ["none", "light", "moderate"]
)toml";

// A shell command's exit status (-1 if a signal ended it), its output going where the command says.
inline int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The runs a campaign database holds now (0 before the campaign has created it).
inline std::uint64_t stored_runs(const std::filesystem::path& db) {
  try {
    return montecarlo::Database(db).count();
  } catch (const Error&) {
    return 0;
  }
}

}  // namespace sharp::test
