#pragma once
// The VHF ILS on the aircraft side: the localizer and glide-slope receivers' difference in depth of
// modulation (DDM) at the aircraft, from the sites of the one Airfield (IlsSites), with the error
// levels of ICAO Annex 10 Vol I's facility performance categories I, II and III (docs/navigation.md,
// "ILS"). Per channel, in the angle the DDM is proportional to:
//   localizer:   DDM = 0.155 (az + e_L) / half course sector,         + right of the course
//   glide slope: DDM = 0.0875 (el - path + e_G) / (0.12 path),          + above the path
// with e = ErrorModel (alignment bias per run, displacement-sensitivity scale factor per run, a
// Gauss-Markov bend, receiver white noise), and the DDM limited to the 0.4 the two tones' 20 %
// modulation depths allow. The flags say the receiver is in the antenna's coverage.

#include <Eigen/Core>
#include <string_view>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/error_model.hpp"
#include "aircraft/environment/mls.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

// ICAO Annex 10's facility performance categories.
enum class IlsCategory { one, two, three };

// "I", "II" or "III"; anything else throws sharp::Error naming the text.
IlsCategory parse_ils_category(std::string_view text);
std::string_view to_string(IlsCategory c);

// The receivers' output scales: 150 microamps of deflection at DDM 0.155 (localizer) and 0.175
// (glide slope), ARINC 578's standard deflection.
inline constexpr double kLocalizerDdmFullScale = 0.155;
inline constexpr double kGlideslopeDdmFullScale = 0.175;
inline constexpr double kFullScaleMicroamps = 150;
inline constexpr double kLocalizerDdmAtHalfSector = 0.155;
inline constexpr double kGlideslopeDdmAtHalfSector = 0.0875;
inline constexpr double kDdmLimit = 0.4;  // 20 % + 20 % modulation depth

struct IlsErrors {
  IlsCategory category = IlsCategory::one;
  ErrorSpec localizer;   // rad of localizer azimuth
  ErrorSpec glideslope;  // rad of glide-slope elevation
  bool noise = true;     // the bends and receiver noise on (the bias and scale factor always apply)

  // The error level of a category on `sites` (the alignment limits are distances at the threshold
  // and fractions of the path angle; docs/navigation.md gives the numbers and their evidence).
  static IlsErrors of_category(IlsCategory c, const IlsSites& sites);
  void validate() const;
};

struct IlsSignals {
  double localizer_ddm = 0;   // + right of the course (fly left)
  double glideslope_ddm = 0;  // + above the path (fly down)
  bool localizer_valid = false;
  bool glideslope_valid = false;

  double localizer_microamps() const { return localizer_ddm * kFullScaleMicroamps / kLocalizerDdmFullScale; }
  double glideslope_microamps() const { return glideslope_ddm * kFullScaleMicroamps / kGlideslopeDdmFullScale; }
};

class Vhfils {
 public:
  Vhfils(const IlsSites& sites, const IlsErrors& errors, random::Seed seed);

  IlsSignals generate(const Eigen::Vector3d& receiver_ft, double dt_s);

  const IlsSites& sites() const { return sites_; }

 private:
  IlsSites sites_;
  AntennaModel localizer_antenna_, glideslope_antenna_;
  double localizer_ddm_per_rad_, glideslope_ddm_per_rad_;
  ErrorModel localizer_, glideslope_;
};

}  // namespace sharp::aircraft::environment
