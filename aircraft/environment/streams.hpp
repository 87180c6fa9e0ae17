#pragma once
// The identities of the environment's random sources: every source draws from its own stream of
// (run seed, identity), so switching one source on or off, or reordering the calls, leaves every other
// source's numbers unchanged. Listing them here makes a collision a compile error.

#include <algorithm>
#include <array>

#include "random/random.hpp"

namespace sharp::aircraft::environment::streams {

using random::stream_id;

inline constexpr random::StreamId kTurbulenceU = stream_id("turbulence.u");
inline constexpr random::StreamId kTurbulenceV = stream_id("turbulence.v");
inline constexpr random::StreamId kTurbulenceW = stream_id("turbulence.w");
inline constexpr random::StreamId kTurbulenceP = stream_id("turbulence.p");
inline constexpr random::StreamId kMlsAzimuth = stream_id("mls.azimuth");
inline constexpr random::StreamId kMlsDme = stream_id("mls.dme");
inline constexpr random::StreamId kMlsEl2 = stream_id("mls.elevation", 2);
inline constexpr random::StreamId kMlsEl3 = stream_id("mls.elevation", 3);
inline constexpr random::StreamId kTacanBearing = stream_id("tacan.bearing");
inline constexpr random::StreamId kTacanRange = stream_id("tacan.range");
inline constexpr random::StreamId kIlsLocalizer = stream_id("ils.localizer");
inline constexpr random::StreamId kIlsGlideslope = stream_id("ils.glideslope");
inline constexpr random::StreamId kVorBearing = stream_id("vor.bearing");  // vor: the VOR/DME receivers
inline constexpr random::StreamId kVorRange = stream_id("vor.range");
// Sensor channels: accelerometers x, y, z (0-2), attitude phi, theta, psi (3-5), body rates p, q, r
// (6-8), heading (9), radar altitude (10).
inline constexpr int kSensorChannels = 11;
inline constexpr random::StreamId sensor(int channel) {
  return stream_id("sensor", static_cast<std::uint64_t>(channel));
}

namespace detail {
constexpr bool all_distinct() {
  constexpr std::size_t kNamed = 14;
  std::array<std::uint64_t, kNamed + kSensorChannels> ids{
      kTurbulenceU.value, kTurbulenceV.value, kTurbulenceW.value, kTurbulenceP.value,
      kMlsAzimuth.value,  kMlsDme.value,      kMlsEl2.value,      kMlsEl3.value,
      kTacanBearing.value, kTacanRange.value, kIlsLocalizer.value, kIlsGlideslope.value,
      kVorBearing.value,  kVorRange.value};
  for (int i = 0; i < kSensorChannels; ++i) ids[kNamed + static_cast<std::size_t>(i)] = sensor(i).value;
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) == ids.end();
}
}  // namespace detail
static_assert(detail::all_distinct(), "two environment random sources share a stream identity");

}  // namespace sharp::aircraft::environment::streams
