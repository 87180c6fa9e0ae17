// UTIL2: the B-1 channels, their unit conversion, the transmission delay and the A/D end stops.
#include <catch2/catch.hpp>

#include <algorithm>

#include "aircraft/units.hpp"
#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "common/common_block.hpp"
#include "harness/util2.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

InterfaceSignals level_flight() {
  InterfaceSignals s;
  s.aircraft.x_ft = -30000;
  s.aircraft.height_ft = 2160;
  s.aircraft.calibrated_airspeed_kt = 69.8;
  s.aircraft.true_airspeed_kt = 72.1;  // nav-wind: ITAS
  s.aircraft.climb_rate_fps = -0.5;
  s.aircraft.ground_speed_fps = 117.8;
  s.sensors.euler_rad = {0.0, aircraft::rad(-3.95), 0.0};
  s.sensors.euler_rates_rps = {0.0, 0.01, 0.0};
  s.sensors.accel_body_fps2 = {0.0, 0.0, -aircraft::kGravityFps2};
  s.operate = true;
  return s;
}

}  // namespace

TEST_CASE("UTIL2 writes the B-1 cells at their scales", "[util2]") {
  Avionics avionics(stoland::program(), Configuration::uniform(Form::fixed), nullptr);
  Util2 util2(stl::table(), {});
  util2.send(level_flight(), avionics);
  CHECK(avionics.word(stl::ITHETA.number).value() == -1422);  // -3.95 deg x 360
  CHECK(avionics.word(stl::IXCG.number).value() == -7500);    // 1/4 per ft
  CHECK(avionics.word(stl::IHCG.number).value() == 8640);     // 4 per ft
  CHECK(avionics.word(stl::IACCZB.number).value() == -250);   // -1 g at 1000/4g
  CHECK(avionics.word(stl::ITHDOT.number).value() == 206);    // 0.01 rad/s x 20626.5
  CHECK(avionics.word(stl::IMODE.number).value() == 1);
  CHECK(avionics.word(stl::ICAS.number).value() == 6980);     // INPUT's pickups: 100 per kt
  CHECK(avionics.word(stl::IHDTCM.number).value() == -50);    // 100 per ft/s
  CHECK(avionics.word(stl::IVGND.number).value() == 11780);
  CHECK(avionics.word(stl::ITAS.number).value() == 7210);  // nav-wind: the true airspeed, 100 per kt
  CHECK(avionics.overflows().empty());
  const auto names = [](const std::vector<Util2::Channel>& c) {
    std::vector<std::string> n;
    for (const auto& ch : c) n.push_back(ch.name);
    return n;
  };
  CHECK(names(util2.outputs()) == std::vector<std::string>{"IDELCS", "IDLACS", "IDLRCS", "IDLTQC", "IDLFCS"});
  // B-1 and INPUT's 24, ITAS (nav-wind), the ILS's 4 (nav-ils), the MLS, TACAN and radar altimeter's 12
  // (nav-filter), the VOR/DME's 4 (vor), the MLS EL3's 2 (tesxan).
  CHECK(util2.inputs().size() == 47);
}

TEST_CASE("the flaps follow IDLFCS only when the scenario couples them to the avionics", "[util2]") {
  Avionics avionics(stoland::program(), Configuration::uniform(Form::fixed), nullptr);
  avionics.set(stl::IDLFCS.number, 25.0);
  aircraft::ControlCommands base;
  base.flap_deg = 40;
  CHECK(Util2(stl::table(), {}).receive(avionics, base).flap_deg == 40);  // held, as the report's runs
  CHECK(Util2(stl::table(), {.flaps = FlapCommand::avionics}).receive(avionics, base).flap_deg == Approx(25.0));
}

TEST_CASE("UTIL2 delays each direction by whole frames", "[util2]") {
  Avionics avionics(stoland::program(), Configuration::uniform(Form::fixed), nullptr);
  Util2 util2(stl::table(), {.delay_in_frames = 2, .delay_out_frames = 1});
  std::vector<double> theta, elevator;
  for (int k = 0; k < 5; ++k) {
    InterfaceSignals s = level_flight();
    s.sensors.euler_rad.y() = aircraft::rad(k);
    util2.send(s, avionics);
    theta.push_back(avionics.get(stl::ITHETA.number));
    avionics.set(stl::IDELCS.number, 0.5 * k);
    elevator.push_back(util2.receive(avionics, {}).elevator_deg);
  }
  CHECK(theta == std::vector<double>{0, 0, 0, 1, 2});  // the first frame's until two have passed
  CHECK(elevator[0] == Approx(0));
  CHECK(elevator[1] == Approx(0).margin(0.01));
  CHECK(elevator[4] == Approx(1.5).margin(0.01));  // sent one frame earlier, at the D/A's resolution
  CHECK_THROWS_WITH(Util2(stl::table(), {.delay_in_frames = -1}), Catch::Contains("whole number of frames"));
}

TEST_CASE("a signal beyond the word saturates and is recorded", "[util2]") {
  Avionics avionics(stoland::program(), Configuration::uniform(Form::fixed), nullptr);
  Util2 util2(stl::table(), {});
  InterfaceSignals s = level_flight();
  s.aircraft.x_ft = -600000;  // beyond 131071 counts at 1/4 per ft
  util2.send(s, avionics);
  CHECK(avionics.word(stl::IXCG.number).value() == -131071);
  const auto records = avionics.overflows();
  REQUIRE(records.size() == 1);
  CHECK(records[0].source == "interface");
  CHECK(records[0].cell == "IXCG");
}

// nav-filter: the MLS and TACAN receivers and the radar altimeter reach their cells every frame, the
// receivers' own flags as discretes (IDS12/IDS13 set when NOT valid, B-3), through the delay line.
TEST_CASE("UTIL2 delivers the MLS, TACAN and radar altimeter signals", "[util2]") {
  Avionics avionics(stoland::program(), Configuration::uniform(Form::fixed), nullptr);
  Util2 util2(stl::table(), {.delay_in_frames = 1});
  InterfaceSignals s = level_flight();
  s.mls.azimuth_rad = aircraft::rad(-1.5);
  s.mls.azimuth_valid = true;
  s.mls.elevation_rad[aircraft::environment::kEl2] = aircraft::rad(6.25);
  s.mls.elevation_valid[aircraft::environment::kEl2] = true;
  s.mls.elevation_rad[aircraft::environment::kEl3] = aircraft::rad(3.5);  // tesxan: EL3, valid
  s.mls.elevation_valid[aircraft::environment::kEl3] = true;
  s.mls.dme_ft = 33152;
  s.mls.dme_valid = false;
  s.tacan.bearing_rad = aircraft::rad(270.5);
  s.tacan.range_ft = 40000;
  s.tacan.bearing_valid = true;
  s.tacan.range_valid = false;
  s.sensors.radar_altitude_ft = 85.25;
  s.sensors.radar_altitude_valid = true;
  util2.send(level_flight(), avionics);
  util2.send(s, avionics);
  CHECK(avionics.word(stl::IAZVAL.number).value() == 0);  // last frame's receivers: nothing valid
  util2.send(s, avionics);
  CHECK(avionics.word(stl::IAZMLS.number).value() == -540);  // 360 per deg
  CHECK(avionics.word(stl::IELMLS.number).value() == 2250);
  CHECK(avionics.word(stl::IDMMLS.number).value() == 8288);  // 1/4 per ft
  CHECK(avionics.word(stl::IAZVAL.number).value() == -1);
  CHECK(avionics.word(stl::IELVAL.number).value() == -1);
  CHECK(avionics.word(stl::IE3MLS.number).value() == 1260);
  CHECK(avionics.word(stl::IE3VAL.number).value() == -1);
  CHECK(avionics.word(stl::IDMVAL.number).value() == 0);
  CHECK(avionics.word(stl::ITCBRG.number).value() == 97380);
  CHECK(avionics.word(stl::ITCRNG.number).value() == 10000);
  CHECK(avionics.word(stl::IDS12.number).value() == 0);   // bearing valid
  CHECK(avionics.word(stl::IDS13.number).value() == -1);  // range not valid
  CHECK(avionics.word(stl::IRDALT.number).value() == 341);  // 4 per ft
  CHECK(avionics.word(stl::IRDVAL.number).value() == -1);
}
