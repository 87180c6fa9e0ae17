#include "aircraft/core/c8a_data.hpp"

#include <algorithm>
#include <array>

namespace sharp::aircraft {
namespace {

// Values marked [FIT] are the output of scripts/calibrate-aircraft (docs/aircraft-model.md, "Fit").
const C8AData kC8A = {
    .mass = {.weight_lb = 32680,  // [BRIEF] XAIT, Table 4.1 print-out
             .ixx = 0.2763e6,     // [BRIEF] XIXX
             .iyy = 0.2231e6,     // [BRIEF] XIYY
             .izz = 0.4590e6,     // [BRIEF] XIZZ
             .ixz = 0.2950e5,     // [BRIEF] XIXZ
             .cg_mac = 0.275},    // [BRIEF] CG
    .geometry = {.wing_area_ft2 = 945,  // [BRIEF] AREA, [DOC] Fig. 3.4
                 .span_ft = 96,         // [BRIEF] SPAN
                 .chord_ft = 10.29,     // [BRIEF] CHORD
                 .engine_x_ft = 8.0,    // [EST] propeller plane ahead of the CG
                 .engine_y_ft = 15.25,  // [DOC] half the 30 ft 6 in wheel track (mains in the nacelles)
                 .engine_z_ft = -5.19016,  // [FIT] prior -3.5: thrust line above the CG (high wing)
                 .wing_z_ft = -3.24107,    // [FIT] prior -4: wing reference height above the CG
                 .prop_diameter_ft = 14.5,   // [DOC] Hamilton Standard 63E60, 14 ft 6 in
                 .tail_area_ft2 = 151.5,     // [DOC] tailplane area
                 .tail_arm_ft = 41.0,        // [EST] CG to tail aerodynamic centre (T tail on a swept fin)
                 .tail_lift_slope = 4.69,    // [EST] 2 pi A/(2 + sqrt(A^2 + 4)), A = 32^2/151.5
                 .tail_efficiency = 0.95,    // [EST] T tail, clear of the wake
                 .elevator_effectiveness = 0.70,  // [EST] elevator 81.5 of 151.5 ft^2 [DOC]
                 .downwash_per_cl = 0.0364908},   // [FIT] prior 0.05: 2/(pi A) reduced for the high tail
    .lift = {.alpha_zero_lift_rad = {-0.0659876, -0.450641},  // [FIT]
             .lift_slope = {5.19399, 4.84832},                // [FIT]
             .cl_max = {1.54, 2.87},  // [DOC] stall 105 mph flaps up at 41 000 lb; 75 mph flaps down at 39 000 lb
             .stall_knee = 0.8,       // [EST]
             .ground_lift_gain = 0.05},  // [EST] notes 3.3: +0.1 on CL 2 at the ground
    .drag = {.cd0 = {0.0306295, 0.089369},             // [FIT]
             .induced_factor = {0.0403326, 0.0342164},  // flaps 0 [EST] e = 0.75, A = 9.75; flaps 40 [FIT]
             .gear_cd = 0.018,                // [EST] between the C-130 (0.023) and a clean twin
             .sideslip_cd = 0.3,              // [EST]
             .stall_cd = 0.5},                // [EST]
    .power = {.immersed_area_fraction = 0.265,  // [EST] 2 x 13.3 ft slipstream x 9.4 ft chord / 945
              .development = 0.751368,          // [FIT] prior 0.757: actuator disk, wing 0.6 R behind the disk
              .height_factor = 0.574901,        // [FIT] prior 0.6, de Vries et al. (2019) beta
              .turning_lift_40 = 0.384909,           // [FIT]
              .turning_drag_40 = 0.342972},          // [FIT]
    .pitch = {.cm_ac = {-0.08, -0.398639},            // flaps 0 [EST] NACA 64A417 camber; flaps 40 [FIT]
              .aero_centre_mac = {0.149947, 0.369433},    // [FIT]
              .power_lift_centre_mac = 0.647645,      // [FIT]
              .tail_setting_rad = {-0.0147135, -0.0389564},     // [FIT]
              .tail_cl_max = 1.8,                 // [EST]
              .tail_knee = 0.8,                   // [EST]
              .cmq_wing_body = -4.0,              // [EST]
              .tail_induced_factor = 0.059},      // [EST] 1/(pi A e), A 6.76, e 0.8
    .lateral = {.cy_beta = {-0.8, -0.9},     // [EST] analogs DHC-6 -0.6, C-130 -1.0
                .cl_beta = {-0.08, -0.12},   // [EST] high wing, 5 deg outboard dihedral [DOC]
                .cn_beta = {0.11, 0.12},     // [EST] analogs 0.10-0.12
                .cy_p = -0.1,
                .cy_r = 0.4,                 // [EST] DHC-6
                .cl_p = -0.5,                // [EST] DHC-6 -0.5, C-130 -0.4
                .cl_r_base = 0.02,
                .cl_r_per_cl = 0.25,         // [EST] strip theory Cl_r ~ CL/4
                .cn_p_per_cl = -0.10,        // [EST] Cn_p ~ -CL/10
                .cn_r = {-0.15, -0.22},      // [EST] analogs
                .cl_da = 0.14,               // [EST] analogs 0.15 (outboard flap-ailerons)
                .cn_da = {-0.008, -0.02},    // [EST] more adverse yaw at high CL
                .cy_dr = 0.17,               // [EST] DHC-6 0.15
                .cl_dr = 0.012,              // [EST]
                .cn_dr = -0.09},             // [EST] C-130 -0.10
    .spoiler = {.lift_full = 0.3,    // [EST] notes 3.3: -0.4 to -0.8 at flaps 40
                .drag_full = 0.08,   // [EST]
                .roll_full = 0.05,   // [EST] notes 3.4: spoilers add ~0.05
                .yaw_full = 0.01,    // [EST] proverse
                .max_deg = 60,
                .aileron_dead_band_deg = 2,
                .aileron_full_deg = 17},
    .engine = {.shp_flight_idle = 143.261,   // [FIT]
               .knee_pclp_deg = 20.1488,      // [FIT]
               .knee_width_deg = 1.83772,      // [FIT]
               .shp_max = 2650,          // [DOC] T64-10 take-off rating
               .pclp_max_deg = 75,       // [BRIEF] BT(43), VPCLP = 75 - PCLP
               .lag_s = 0.6,             // [EST] free-turbine turboprop at constant prop speed
               .prop_efficiency = 0.85,  // [EST] notes 1.4
               .governed_rpm = 1160,     // [EST] notes 1.2 [MEM]
               .stop_cp0 = 0.0380599,         // [FIT]
               .stop_j0 = 0.952177,           // [FIT]
               .rpm_lag_s = 1.0,         // [EST]
               .prop_inertia = 250},     // [EST] notes 3.2: 150-250 slug ft^2
    .controls = {.elevator = {.lag_s = 0.05, .rate_dps = 30, .min_deg = -25, .max_deg = 15},  // [EST]
                 .aileron = {.lag_s = 0.05, .rate_dps = 40, .min_deg = -17, .max_deg = 17},   // [EST]
                 .rudder = {.lag_s = 0.05, .rate_dps = 30, .min_deg = -25, .max_deg = 25},    // [EST]
                 .flap_rate_dps = 2.5,         // [EST] 0 to 40 deg in 16 s
                 .flap_max_deg = kFlapMaxDeg,
                 .flap_in_position_deg = 0.05,
                 .throttle_rate_max_dps = 15,  // [EST]
                 .throttle_min_deg = 0,        // [BRIEF] BT(42)
                 .throttle_max_deg = 75,       // [BRIEF] BT(43)
                 .rudder_trim_limit_rad = 0.1,   // [EST]
                 .aileron_trim_limit_rad = 0.1,  // [EST]
                 .gear_down_time_s = 8,        // [EST] GDTIM
                 .gear_up_time_s = 8},         // [EST] GUTIM
    .gear = {.nose_x_ft = 25.42,  // [DOC] wheelbase 27 ft 11 in, mains 2.5 ft aft of the CG [EST]
             .main_x_ft = -2.5,
             .main_y_ft = 15.25,   // [DOC] half track
             .nose_z_ft = 8.0,     // [EST] tyre bottom below the CG: a level floor on the ground
             .main_z_ft = 8.0,     //   (docs/aircraft-model.md, "The ground attitude")
             .nose_stiffness = 5850,   // [EST] notes 1.9: static load on 0.5 ft of stroke
             .main_stiffness = 29750,
             .nose_damping = 580,      // [EST] damping ratio 0.4
             .main_damping = 2970,
             .rolling_friction = 0.02,  // [EST] notes 1.9
             .brake_friction = 0.5,
             .side_friction = 0.6,
             .friction_speed_fps = 1.0}};

// Normalised flap lift increment, DHC-6 dCL_flap(10, 20, 30, 40) / dCL_flap(40).
constexpr std::array<double, 5> kLiftShape{0, 0.925 / 1.633, 1.189 / 1.633, 1.475 / 1.633, 1.0};

}  // namespace

const C8AData& c8a_data() { return kC8A; }

double flap_lift_shape(double flap_deg) {
  const double x = std::clamp(flap_deg, 0.0, kFlapMaxDeg) / 10.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(x), kLiftShape.size() - 2);
  const double t = x - static_cast<double>(i);
  return kLiftShape[i] + t * (kLiftShape[i + 1] - kLiftShape[i]);
}

double flap_drag_shape(double flap_deg) { return std::clamp(flap_deg, 0.0, kFlapMaxDeg) / kFlapMaxDeg; }

double blend_lift(const FlapPair& p, double flap_deg) {
  return p.up + (p.down - p.up) * flap_lift_shape(flap_deg);
}

double blend_drag(const FlapPair& p, double flap_deg) {
  return p.up + (p.down - p.up) * flap_drag_shape(flap_deg);
}

}  // namespace sharp::aircraft
