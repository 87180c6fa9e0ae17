#pragma once
// UTIL2, the aircraft/avionics interface (report section 3.3, Appendix B-1): each frame the 8400
// side's signals go to the 1819A's STL cells with the B-1 scale factors, with the IC/operate
// discrete IMODE, and the four commands come back (IDELCS, IDLACS, IDLRCS, IDLTQC). INPUT's pickups
// from BASIC (section 3.3: airspeed; the altitude rate and ground speed until the navigation filter
// estimates them) travel with them. The flap command IDLFCS reaches the aircraft when the scenario
// couples the flap servo to the avionics; the report's runs hold the flaps. Each direction can be
// delayed by whole frames: none by default, as in the report's 360 version; the real-time STOLAND
// had a transmission delay (section 5.2 (3)).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "aircraft/core/aircraft.hpp"
#include "aircraft/environment/ils.hpp"
#include "aircraft/environment/mls.hpp"
#include "aircraft/environment/tacan.hpp"
#include "aircraft/environment/sensors.hpp"
#include "harness/avionics.hpp"
#include "harness/configuration.hpp"

namespace sharp::harness {

// FlapCommand and InterfaceConfig, what a scenario says of the interface: harness/configuration.hpp.

// What UTIL2 reads each frame: the aircraft's signals and, where the environment has sensors, what
// they measure.
struct InterfaceSignals {
  aircraft::AvionicsSignals aircraft;
  aircraft::environment::SensorOutputs sensors;
  aircraft::environment::IlsSignals ils;  // nav-ils: the ILS receivers (ILOCDM, IGSDM, ILOCVL, IGSVL)
  aircraft::environment::MlsSignals mls;      // nav-filter: IAZMLS IELMLS IDMMLS and their flags
  aircraft::environment::TacanSignals tacan;  // nav-filter: ITCBRG ITCRNG, IDS12 IDS13
  aircraft::environment::TacanSignals vor;    // vor: IVRBRG IVDRNG, IDS02 IDS01
  bool operate = false;  // IMODE: IC (< 0) or operate (> 0)
};

// Values sent one frame and delivered `frames` frames later (the first frame's until then), in
// storage allocated once.
class DelayLine {
 public:
  DelayLine(int frames, std::size_t width);
  void push(std::span<const double> values);
  std::span<const double> out() const;

 private:
  std::size_t delay_;
  std::vector<std::vector<double>> slots_;
  std::size_t pushed_ = 0;
};

class Util2 {
 public:
  // Resolves the B-1 cells of the avionics' common block once (sharp::Error for a missing cell or
  // a unit the signal cannot be converted to).
  Util2(const common::CommonBlock& block, InterfaceConfig config);

  // 8400 -> 1819A: writes this frame's inputs (those of `delay_in_frames` frames ago).
  void send(const InterfaceSignals& signals, Avionics& avionics);
  // 1819A -> 8400: the surface and throttle-rate commands (those of `delay_out_frames` frames ago),
  // and the flap command if the avionics have it; the rest comes from `base`.
  aircraft::ControlCommands receive(const Avionics& avionics, const aircraft::ControlCommands& base);

  struct Channel {
    std::string name;  // the STL cell
    int cell = 0;
    double factor = 1;  // signal unit -> the cell's unit
  };
  const std::vector<Channel>& inputs() const { return inputs_; }
  const std::vector<Channel>& outputs() const { return outputs_; }

 private:
  std::vector<Channel> inputs_;
  std::vector<Channel> outputs_;
  FlapCommand flaps_;
  DelayLine in_;
  DelayLine out_;
};

}  // namespace sharp::harness
