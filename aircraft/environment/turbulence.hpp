#pragma once
// Dryden turbulence per MIL-F-8785C (the BWIND part of WINDC, switched by ITURB): linear components
// u_g, v_g, w_g with the Dryden spectra, rotary components p_g, q_g, r_g, intensities and scale
// lengths as functions of height. The forming filters are stepped by exact discretisation of their
// states normalised to unit variance, so the samples have the MIL-F-8785C covariance for any step and
// a change of intensity with height changes the output at once, without a filter transient
// (docs/environment.md, "Dryden turbulence").

#include <Eigen/Core>

#include "random/random.hpp"

namespace sharp::aircraft::environment {

enum class TurbulenceModel { off, mil_f_8785c, fixed };
enum class TurbulenceSeverity { light, moderate, severe };

struct TurbulenceConfig {
  TurbulenceModel model = TurbulenceModel::off;
  // MIL-F-8785C: the wind speed at 20 ft sets the low-altitude intensity sigma_w = 0.1 W20; the
  // probability-of-exceedance curve (1: 2e-1, 2: 1e-1, 3: 1e-2, 4: 1e-3, 5: 1e-4, 6: 1e-5, 7: 1e-6) sets
  // the intensity above 2,000 ft.
  double w20_fps = 0;
  int exceedance_curve = 3;
  // The fixed model: constant intensities (u, v, w) and scale lengths (L_u, L_v, L_w), body axes.
  Eigen::Vector3d sigma_fps = Eigen::Vector3d::Zero();
  Eigen::Vector3d scale_ft = Eigen::Vector3d::Constant(1750);
  double wingspan_ft = 96;    // b of the rotary spectra (C-8A span)
  double min_height_ft = 10;  // the low-altitude forms are used no lower than this
  bool rotary = true;         // p_g, q_g, r_g

  static TurbulenceConfig off() { return {}; }
  // Light (W20 = 15 kt, curve 3), moderate (30 kt, curve 4) or severe (45 kt, curve 6).
  static TurbulenceConfig mil_f_8785c(TurbulenceSeverity severity);
  static TurbulenceConfig mil_f_8785c(double w20_fps, int exceedance_curve);
  static TurbulenceConfig fixed(const Eigen::Vector3d& sigma_fps, const Eigen::Vector3d& scale_ft);

  void validate() const;  // throws sharp::Error naming the bad field
};

// Intensities and scale lengths at one height.
struct DrydenParameters {
  Eigen::Vector3d sigma_fps = Eigen::Vector3d::Zero();  // sigma_u, sigma_v, sigma_w
  Eigen::Vector3d scale_ft = Eigen::Vector3d::Ones();   // L_u, L_v, L_w
  double sigma_p_rps = 0;                               // of p_g
  // The axes of u, v, w: 0 = horizontal axes along the mean wind (at and below 1,000 ft), 1 = body axes
  // (at and above 2,000 ft), linearly between.
  double body_axes_weight = 1;
};

DrydenParameters dryden_parameters(const TurbulenceConfig& config, double height_ft);

// MIL-F-8785C Fig. 7: the medium/high-altitude intensity (ft/s) on one exceedance curve.
double mil_f_8785c_high_altitude_sigma(int exceedance_curve, double height_ft);

// Turbulence at the aircraft. Air-relative body rates are (p - p_g, q - q_g, r - r_g), with
// p_g = dw_g/dy, q_g = -dw_g/dx and r_g = dv_g/dx in body axes.
struct Gust {
  Eigen::Vector3d velocity_body_fps = Eigen::Vector3d::Zero();
  Eigen::Vector3d rates_rps = Eigen::Vector3d::Zero();
};

class DrydenTurbulence {
 public:
  DrydenTurbulence(const TurbulenceConfig& config, random::Seed seed);

  // Advances the turbulence over dt seconds flown at `airspeed_fps` at `height_ft`. The attitude
  // `runway_to_body` and the horizontal unit vector along which the mean wind blows (`wind_axis`,
  // runway x-y) place the low-altitude turbulence axes.
  Gust step(double height_ft, double airspeed_fps, double dt_s, const Eigen::Matrix3d& runway_to_body,
            const Eigen::Vector2d& wind_axis);

  // u_g, v_g, w_g in the turbulence axes of the last step.
  const Eigen::Vector3d& velocity_turbulence_axes() const { return velocity_; }
  const TurbulenceConfig& config() const { return config_; }

 private:
  TurbulenceConfig config_;
  random::Stream stream_u_, stream_v_, stream_w_, stream_p_;
  double u_ = 0, p_ = 0;                                           // unit-variance states
  Eigen::Vector2d v_ = Eigen::Vector2d::Zero(), w_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Gust gust_;
  bool started_ = false;
};

}  // namespace sharp::aircraft::environment
