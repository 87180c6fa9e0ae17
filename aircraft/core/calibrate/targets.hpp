#pragma once
// The report's numbers the C-8A model is calibrated to and tested against: the trim rows of
// Table 4.2, the approach print-outs of Tables 4.1 and 4.3, and the Fig. 3.4 performance figure used
// to anchor the clean drag. Shared by the calibration tool and the tests, so both use one copy.

#include <array>

#include "aircraft/core/trim.hpp"

namespace sharp::aircraft::calibration {

struct TrimRow {
  double veq_kt, height_ft, gamma_deg;  // the request
  double theta_deg, pclp_deg, deltrim_rad;  // the report's trim
  double flaps_deg;
  bool blade_stop_and_gear;  // IDLEBT / IWEEL
};

// Table 4.2 (the rows in this copy of the report).
inline constexpr std::array<TrimRow, 6> kTable42{{
    {69.8, 2160, 0, -3.95, 48.5, 0.141, 40, true},
    {72.1, 200, -6.0, -8.235, 21.37, 0.057, 40, true},
    {72.05, 2160, 0, -4.94, 49.43, 0.078, 40, true},
    {137.1, 1500, 0, 2.22, 32.72, 0.017, 0, false},
    {212.2, 3220, 0, -1.17, 66.8, -0.031, 0, false},
    {72.15, 600, -6.0, -8.257, 21.73, 0.056, 40, true},
}};

// The STOL approach row (72.15 kt, 600 ft, -6 deg, flaps 40: Tables 4.1 and 4.3 print it).
inline constexpr const TrimRow& kApproachRow = kTable42[5];

// The trim request and configuration of a row (its IDLEBT / IWEEL).
inline TrimRequest trim_request(const TrimRow& row) {
  TrimRequest r;
  r.veq_kt = row.veq_kt;
  r.height_ft = row.height_ft;
  r.gamma_deg = row.gamma_deg;
  r.flaps_deg = row.flaps_deg;
  r.gear_down = row.blade_stop_and_gear;
  return r;
}

inline AircraftConfig configuration(const TrimRow& row) {
  AircraftConfig c;
  c.blade_stop = row.blade_stop_and_gear;
  return c;
}

// Acceptance tolerances (issue 4).
inline constexpr double kThetaToleranceDeg = 0.3;
inline constexpr double kPclpToleranceDeg = 1.5;
inline constexpr double kDeltrimToleranceRad = 0.015;

// Table 4.1, card 28 (after TRIM) and Table 4.3: the approach at 72.15 kt, gamma -6 deg, flaps 40,
// deck height 632 ft.
struct ApproachPrintout {
  double veq_kt = 72.15, height_ft = 632, gamma_deg = -6, flaps_deg = 40;
  double cl = 1.952, cd = 0.3034, alpha_deg = -2.26;  // ALFA -2.2 (4.1), -2.263 (4.3); UB, WB give -2.26
  double thrust_lb = 819.4;                           // THP = THS
  double rpm = 1007.5;                                // RPMP = RPMS
  double torque = 159.132;                            // TQTP, unit not given in the report
  // Table 4.1, card 26: the same flight condition before TRIM, at PCLP 21.0.
  double ic_pclp_deg = 21.0, ic_thrust_lb = 781.5, ic_rpm = 993.49, ic_torque = 152.234;
};
inline constexpr ApproachPrintout kApproach{};

// Fig. 3.4: maximum level speed 271 mph at 10 000 ft at the maximum take-off weight of 41 000 lb.
struct MaxLevelSpeed {
  double tas_mph = 271, altitude_ft = 10000, weight_lb = 41000;
};
inline constexpr MaxLevelSpeed kMaxLevelSpeed{};

}  // namespace sharp::aircraft::calibration
