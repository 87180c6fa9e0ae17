#pragma once
// VORTC: TACAN (VORTAC) bearing and slant range from the station of the Airfield, with the noise and
// bias parameters of Appendix B-2 (BT 55-62) and the noise switches INOIS4 (bearing) and INOIS5
// (range). The roles of the eight parameters are a reconstruction (docs/environment.md, "VORTC"):
//   bearing = true + GBIAS + VAKGRD nu0 + n_B,  n_B Gauss-Markov (sigma SIGC, bandwidth OMEGAL)
//   range   = true + DMBIAS + n_R,             n_R Gauss-Markov (sigma DMEB, bandwidth OMEGAS)
// with nu0 ~ N(0, 1) drawn once per run (the ground station's alignment error) and the noise updated
// every DT12 seconds and held between updates.

#include <string_view>

#include <Eigen/Core>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/error_model.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

struct TacanErrors {
  double gbias_deg = 0;      // GBIAS: bearing bias
  double vakgrd_deg = 0.5;   // VAKGRD: sigma of the ground station's bearing error, per run
  double sigc_deg = 0.3;     // SIGC: sigma of the bearing noise
  double omegal_rps = 0.1;   // OMEGAL: bandwidth of the bearing noise
  double dmbias_ft = 0;      // DMBIAS: range bias
  double dmeb_ft = 120;      // DMEB: sigma of the range noise
  double omegas_rps = 1.0;   // OMEGAS: bandwidth of the range noise
  double dt12_s = 0.05;      // DT12: interval between noise updates
  bool inois4 = true;        // INOIS4: bearing noise on
  bool inois5 = true;        // INOIS5: range noise on

  // The errors name the station: "TACAN", or "VOR/DME" for the VOR/DME's (vor).
  void validate(std::string_view station = "TACAN") const;
};

// vor: a VOR/DME station's errors in the same eight terms (the radial in place of the TACAN bearing,
// the DME in place of its range). The VOR radial: +-1.4 deg at 2 sigma (ICAO Annex 10's and the
// FAA's VOR system accuracy, as commonly cited), split into the ground station's alignment (VAKGRD
// 0.5 deg per run) and a Gauss-Markov bend (SIGC 0.5 deg, 20 s: gnc-notes C5's VOR tau); RSS 0.71
// deg. The DME: an older DME/N's 0.1-0.2 nmi at 2 sigma, taken at its worse end: 600 ft (0.1 nmi) of
// Gauss-Markov noise at 0.5 rad/s. docs/navigation.md, "VOR/DME: VORDME, VORTAC, VORTRY".
TacanErrors vor_dme_errors();

// One station's name (in its errors) and the random streams of its two channels.
struct StationStreams {
  std::string_view name;
  random::StreamId bearing, range;
};

struct TacanSignals {
  double bearing_rad = 0;  // from the station, from magnetic north, [0, 2 pi)
  double range_ft = 0;     // slant range
  bool bearing_valid = false;  // not IDS12 (TACAN bearing not valid)
  bool range_valid = false;    // not IDS13 (TACAN range not valid)
};

// The noise-free TACAN geometry at a receiver position.
struct TacanView {
  double bearing_rad = 0;
  double range_ft = 0;
  bool range_valid = false;
  bool bearing_valid = false;
};

TacanView view_from(const TacanSite& site, double runway_heading_mag_rad,
                    const Eigen::Vector3d& receiver_ft);

class Vortc {
 public:
  // A station on its own streams: the VOR/DME's (vor).
  Vortc(const TacanSite& site, double runway_heading_mag_rad, const TacanErrors& errors,
        random::Seed seed, const StationStreams& streams);
  // The TACAN, on its streams.
  Vortc(const TacanSite& site, double runway_heading_mag_rad, const TacanErrors& errors,
        random::Seed seed);

  TacanSignals generate(const Eigen::Vector3d& receiver_ft, double dt_s);

  const TacanSite& site() const { return site_; }

 private:
  TacanSite site_;
  double runway_heading_rad_;
  double tan_cone_;
  double dt12_s_;
  double since_update_s_ = 0;
  ErrorModel bearing_, range_;
};

}  // namespace sharp::aircraft::environment
