#include "harness/util2.hpp"

#include <array>
#include <string_view>

#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "common/common_block.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

using aircraft::kDegPerRad;
using aircraft::kGravityFps2;

// A signal's unit and the factor that takes it to another unit; the B-1 list gives the unit each
// signal has "before scaling".
struct UnitPair {
  std::string_view from, to;
  double factor;
};
constexpr std::array<UnitPair, 6> kConversions{{
    {"ft/s^2", "g", 1.0 / kGravityFps2},
    {"rad/s", "deg/s", kDegPerRad},
    {"rad", "deg", kDegPerRad},
    {"g", "ft/s^2", kGravityFps2},
    {"deg/s", "rad/s", 1.0 / kDegPerRad},
    {"deg", "rad", 1.0 / kDegPerRad},
}};

double conversion(std::string_view from, std::string_view to, std::string_view cell) {
  if (from == to || to == "counts") return 1.0;
  for (const UnitPair& p : kConversions)
    if (p.from == from && p.to == to) return p.factor;
  throw Error(fmt::format("UTIL2: cell {} is in {}, the signal in {}: no conversion", cell, to, from));
}

struct ChannelSpec {
  std::string_view cell;
  std::string_view unit;  // the signal's
};

// Appendix B-1, "Parameters Transferred from A/C Model (8400) to 1819A", in this order.
constexpr std::array<ChannelSpec, 47> kInputs{{
    {"IACCXB", "ft/s^2"}, {"IACCYB", "ft/s^2"}, {"IACCZB", "ft/s^2"}, {"ITHETA", "deg"},
    {"IPSI", "deg"},      {"IPHI", "deg"},      {"IDLFLP", "deg"},    {"ITHRTE", "deg/s"},
    {"ITHDOT", "rad/s"},  {"IPHDOT", "rad/s"},  {"IPSDOT", "rad/s"},  {"IPSIA", "deg"},
    {"IZCG", "ft"},       {"IYCG", "ft"},       {"IHCG", "ft"},       {"IXCG", "ft"},
    {"IRNALT", "ft"},     {"IDS45", "discrete"}, {"IDS23", "discrete"}, {"IDS411", "discrete"},
    {"IMODE", "discrete"},
    // INPUT's pickups from BASIC (docs/harness.md, "UTIL2").
    {"ICAS", "kt"},       {"IHDTCM", "ft/s"},   {"IVGND", "ft/s"},
    {"ITAS", "kt"},  // B-1 "other parameters": the true airspeed (nav-wind's AIRACC)
    // The ILS receivers (nav-ils; docs/navigation.md, "ILS"): DDMs and flags.
    {"ILOCDM", "1"},      {"IGSDM", "1"},       {"ILOCVL", "discrete"}, {"IGSVL", "discrete"},
    // The MLS and TACAN receivers and the radar altimeter (nav-filter; docs/navigation.md, "UTIL2's
    // navaid pickups"): the receivers' own validity flags, IDS12/IDS13 set when NOT valid (B-3).
    {"IAZMLS", "rad"},    {"IELMLS", "rad"},    {"IDMMLS", "ft"},     {"IAZVAL", "discrete"},
    {"IELVAL", "discrete"}, {"IDMVAL", "discrete"}, {"ITCBRG", "rad"}, {"ITCRNG", "ft"},
    {"IDS12", "discrete"}, {"IDS13", "discrete"}, {"IRDALT", "ft"},   {"IRDVAL", "discrete"},
    // The VOR/DME receivers (vor; docs/navigation.md, "VOR/DME"): IDS02 VOR valid, IDS01 DME valid (B-3).
    {"IVRBRG", "rad"},    {"IVDRNG", "ft"},     {"IDS02", "discrete"}, {"IDS01", "discrete"},
    // The MLS flare elevation EL3 (tesxan; docs/navigation.md, "TESXAN"), as EL2's IELMLS and IELVAL.
    {"IE3MLS", "rad"},    {"IE3VAL", "discrete"},
}};

// "Parameters Transferred from 1819A to A/C Model (8400)", and the flap command.
constexpr std::array<ChannelSpec, 5> kOutputs{{
    {"IDELCS", "deg"}, {"IDLACS", "deg"}, {"IDLRCS", "deg"}, {"IDLTQC", "deg/s"}, {"IDLFCS", "deg"},
}};

// A true discrete is -1, as the report's buttons are (section 4.2).
double discrete(bool on) { return on ? -1.0 : 0.0; }

template <std::size_t N>
std::vector<Util2::Channel> resolve(const common::CommonBlock& block, const std::array<ChannelSpec, N>& specs,
                                    bool to_cell) {
  std::vector<Util2::Channel> out;
  for (const ChannelSpec& s : specs) {
    const common::CellSpec* spec = block.find(s.cell);
    if (!spec) throw Error(fmt::format("UTIL2: the common block {} has no cell {}", block.name(), s.cell));
    const double f = to_cell ? conversion(s.unit, spec->unit, s.cell) : conversion(spec->unit, s.unit, s.cell);
    out.push_back({std::string(s.cell), spec->cell, f});
  }
  return out;
}

}  // namespace

DelayLine::DelayLine(int frames, std::size_t width) : delay_(0) {
  if (frames < 0) throw Error("UTIL2: a transmission delay is a whole number of frames, 0 or more");
  delay_ = static_cast<std::size_t>(frames);
  slots_.assign(delay_ + 1, std::vector<double>(width));
}

void DelayLine::push(std::span<const double> values) {
  std::copy(values.begin(), values.end(), slots_[pushed_ % slots_.size()].begin());
  ++pushed_;
}

std::span<const double> DelayLine::out() const {
  const std::size_t sent = pushed_ > delay_ ? pushed_ - 1 - delay_ : 0;
  return slots_[sent % slots_.size()];
}

Util2::Util2(const common::CommonBlock& block, InterfaceConfig config)
    : inputs_(resolve(block, kInputs, true)),
      outputs_(resolve(block, kOutputs, false)),
      flaps_(config.flaps),
      in_(config.delay_in_frames, kInputs.size()),
      out_(config.delay_out_frames, kOutputs.size()) {}

void Util2::send(const InterfaceSignals& s, Avionics& avionics) {
  const aircraft::AvionicsSignals& a = s.aircraft;
  const auto& sensed = s.sensors;
  const std::array<double, kInputs.size()> raw{
      sensed.accel_body_fps2.x(),
      sensed.accel_body_fps2.y(),
      sensed.accel_body_fps2.z(),
      sensed.euler_rad.y() * kDegPerRad,
      sensed.euler_rad.z() * kDegPerRad,
      sensed.euler_rad.x() * kDegPerRad,
      a.flap_deg,
      a.throttle_rate_dps,
      sensed.euler_rates_rps.y(),
      sensed.euler_rates_rps.x(),
      sensed.euler_rates_rps.z(),
      sensed.heading_mag_rad * kDegPerRad,
      a.baro_altitude_ft,
      a.y_ft,
      a.height_ft,
      a.x_ft,
      a.runway_altitude_ft,
      discrete(a.throttle_not_min),
      discrete(a.flap_in_position),
      discrete(a.throttle_not_max),
      s.operate ? 1.0 : -1.0,
      a.calibrated_airspeed_kt,
      a.climb_rate_fps,
      a.ground_speed_fps,
      a.true_airspeed_kt,
      s.ils.localizer_ddm,
      s.ils.glideslope_ddm,
      discrete(s.ils.localizer_valid),
      discrete(s.ils.glideslope_valid),
      s.mls.azimuth_rad,
      s.mls.elevation_rad[aircraft::environment::kEl2],
      s.mls.dme_ft,
      discrete(s.mls.azimuth_valid),
      discrete(s.mls.elevation_valid[aircraft::environment::kEl2]),
      discrete(s.mls.dme_valid),
      s.tacan.bearing_rad,
      s.tacan.range_ft,
      discrete(!s.tacan.bearing_valid),
      discrete(!s.tacan.range_valid),
      sensed.radar_altitude_ft,
      discrete(sensed.radar_altitude_valid),
      s.vor.bearing_rad,
      s.vor.range_ft,
      discrete(s.vor.bearing_valid),
      discrete(s.vor.range_valid),
      s.mls.elevation_rad[aircraft::environment::kEl3],
      discrete(s.mls.elevation_valid[aircraft::environment::kEl3]),
  };
  std::array<double, kInputs.size()> scaled;
  for (std::size_t i = 0; i < raw.size(); ++i) scaled[i] = raw[i] * inputs_[i].factor;
  in_.push(scaled);
  const std::span<const double> v = in_.out();
  for (std::size_t i = 0; i < inputs_.size(); ++i) avionics.set(inputs_[i].cell, v[i]);
}

aircraft::ControlCommands Util2::receive(const Avionics& avionics, const aircraft::ControlCommands& base) {
  std::array<double, kOutputs.size()> v;
  for (std::size_t i = 0; i < outputs_.size(); ++i) v[i] = avionics.get(outputs_[i].cell) * outputs_[i].factor;
  out_.push(v);
  const std::span<const double> d = out_.out();
  aircraft::ControlCommands c = base;
  c.elevator_deg = d[0];
  c.aileron_deg = d[1];
  c.rudder_deg = d[2];
  c.throttle_rate_dps = d[3];
  if (flaps_ == FlapCommand::avionics) c.flap_deg = d[4];
  return c;
}

}  // namespace sharp::harness
