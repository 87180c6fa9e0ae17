#pragma once
// The report's Example 2 (the FPA hold at -6 deg from 632 ft, examples/autopilot/vertical-fpa-hold.toml)
// flown unflared until the wheels meet the runway, some 49 s later, nose wheel first (theta about
// -8 deg). Without [configs]: a test appends its own (and may add cells to the [stl] table it ends in).
#include <string>

namespace sharp::test {

inline constexpr const char* kFpaHoldLanding = R"toml(
name = "landing"
duration_s = 75.0
ic_frames = 20
seed = 1975

[trim]
veq_kt = 72.15
height_ft = 632
gamma_deg = -6.0
flaps_deg = 40
x_ft = -6036
y_ft = -12

[stl]
IDS07 = -1
IDS06 = -1
IDS08 = -1
"ID(7)" = 0
"ID(9)" = -1
)toml";

// The same in the fixed form with INPUT's touchdown cut-off IZ at 9 ft of CG height instead of 8: the
// nose wheel touches at some 11.5 ft, and the cut-off ends the run with the mains still a foot up.
inline std::string fpa_hold_cut_off_above_the_mains() {
  return std::string(kFpaHoldLanding) + "IZ = -9.0\n[configs]\nfixed = \"fixed\"\n";
}

}  // namespace sharp::test
