#pragma once
// The aircraft's environment in one object, configured once per run from one seed: WINDC (mean wind
// and turbulence, for the aerodynamics, at the LOOP2 rate) and the avionics' inputs (NAVMLS, VORTC and
// the sensor side of UTIL2/INPUT, once per 50 ms cycle). Per-call work is allocation-free.

#include <limits>
#include <optional>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/ils.hpp"
#include "aircraft/environment/mls.hpp"
#include "aircraft/environment/sensors.hpp"
#include "aircraft/environment/tacan.hpp"
#include "aircraft/environment/windc.hpp"
#include "aircraft/state.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

// A loss of every navaid (MLS, TACAN, ILS) from start_s to end_s of the flight's time: the stations
// off the air, so the receivers' flags drop while their noise streams run on (docs/navigation.md,
// "Dead reckoning"). nav-wind.
struct NavaidOutage {
  double start_s = 0, end_s = 0;
  bool covers(double time_s) const { return time_s >= start_s && time_s < end_s; }
};

// vor: a loss of one navaid's stations (its receivers' flags clear) over its own window, besides the
// loss of all of them above.
struct NavaidOutages {
  std::optional<NavaidOutage> mls, tacan, vor;
};

struct EnvironmentConfig {
  random::Seed seed;
  Airfield airfield = stoland_airfield();
  WindConfig wind;               // IWIND; zero by default
  TurbulenceConfig turbulence;   // ITURB; off by default
  MlsErrors mls = MlsErrors::reconstructed();
  TacanErrors tacan;
  TacanErrors vor = vor_dme_errors();  // vor: the VOR/DME station's
  std::optional<IlsErrors> ils;  // empty: CAT I on the airfield's ILS (IlsErrors::of_category)
  SensorErrors sensors;          // exact by default
  std::optional<NavaidOutage> navaid_outage;  // none by default
  NavaidOutages outages;                      // vor: per navaid; none by default
};

// What the 8400 side hands the avionics each cycle.
struct AvionicsInputs {
  MlsSignals mls;
  TacanSignals tacan;
  TacanSignals vor;  // vor: the VOR radial (IDS02) and the DME (IDS01)
  IlsSignals ils;
  SensorOutputs sensors;
};

class Environment {
 public:
  explicit Environment(const EnvironmentConfig& config);

  AirMotion air_motion(const Kinematics& k, double dt_s);
  AvionicsInputs avionics_inputs(const Kinematics& k, double dt_s);

  // The one airfield definition: the avionics' navigation reads its sites from here.
  const Airfield& airfield() const { return airfield_; }
  const MeanWind& mean_wind() const { return windc_.mean_wind(); }

 private:
  // The attitude matrix of `euler`, memoised: the avionics inputs at the end of a cycle and the next
  // cycle's first WINDC update see the same state.
  const Eigen::Matrix3d& runway_to_body(const Eigen::Vector3d& euler);

  Airfield airfield_;
  Eigen::Vector3d euler_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix3d runway_to_body_ = Eigen::Matrix3d::Identity();
  Windc windc_;
  Navmls mls_;
  Vortc tacan_;
  Vortc vor_;
  Vhfils ils_;
  Sensors sensors_;
  std::optional<NavaidOutage> navaid_outage_;
  NavaidOutages outages_;
};

}  // namespace sharp::aircraft::environment
