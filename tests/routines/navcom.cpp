// The rest of NAVCOM (docs/navigation.md, "The rest of NAVCOM: AUTONV, FRMTO, MODOFF, NAVOFF, TESXAN,
// MLSTRY, TACTRY") in its three forms: MLSTRY and TACTRY as routines of their own that VLDNAV calls,
// AUTONV's pilot-selected navaid, FRMTO's TO/FROM flag and course deviation, MODOFF's 60 s limit and
// NAVOFF's reset. Every routine run checks the fixed form against the 1819A listing word for word.
#include <cmath>
#include <string_view>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/tacan.hpp"
#include "aircraft/units.hpp"

#include "avionics-fixed/navcom.hpp"
#include "avionics-fixed/navigation.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;

namespace {

constexpr double kSet = -1;

// The navaid flags VLDNAV and AUTONV read.
struct Navaids {
  bool mls, tacan, ils, vor;
};

Block with_navaids(const Navaids& n) {
  Block b = block_data();
  set(b, cell::IAZVAL.number, n.mls ? kSet : 0);
  set(b, cell::IDMVAL.number, n.mls ? kSet : 0);
  set(b, cell::IMLSTM.number, physical(b, cell::IMLSDL.number));  // usable for its 2 s
  set(b, cell::IDS12.number, n.tacan ? 0 : kSet);
  set(b, cell::IDS13.number, n.tacan ? 0 : kSet);
  set(b, cell::IILSOK.number, n.ils ? kSet : 0);
  set(b, cell::IVOROK.number, n.vor ? kSet : 0);
  return b;
}

// VLDNAV then AUTONV, as STLEXC runs them.
Ran select(Emulated& emulated, const Block& in) { return run(emulated, "AUTONV", run(emulated, "VLDNAV", in).fixed); }

void check_navaid(const Ran& r, int navaid) {
  CHECK(r.at(cell::INAVSL.number) == navaid);
  CHECK(r.float_at(cell::INAVSL.number) == navaid);
  const double dead_reckoning = navaid == fx::kDeadReckoning ? kSet : 0;
  CHECK(r.at(cell::IDRFLG.number) == dead_reckoning);
  CHECK(r.float_at(cell::IDRFLG.number) == dead_reckoning);
}

constexpr int kVorIlsButton = cell::ID.first() + fx::kVorIlsMode;  // ID(14)
constexpr int kTacanButton = cell::ID.first() + fx::kTacanMode;    // ID(16)

}  // namespace

TEST_CASE("MLSTRY counts the usable MLS frames to IMLSDL and TACTRY reads IDS12 and IDS13, alone and in VLDNAV",
          "[navcom]") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAZVAL.number, kSet);
  set(b, cell::IDMVAL.number, kSet);
  const int delay = static_cast<int>(physical(b, cell::IMLSDL.number));
  for (int frame = 1; frame <= delay + 2; ++frame) b = run(emulated, "MLSTRY", b).fixed;
  CHECK(physical(b, cell::IMLSTM.number) == delay);  // held at the delay
  CHECK(physical(b, cell::IMLSOK.number) == kSet);
  set(b, cell::IAZVAL.number, 0);
  Ran r = run(emulated, "MLSTRY", b);
  CHECK(r.at(cell::IMLSTM.number) == 0);
  CHECK(r.at(cell::IMLSOK.number) == 0);
  CHECK(r.float_at(cell::IMLSTM.number) == 0);
  for (const bool bearing : {false, true})
    for (const bool range : {false, true}) {
      Block t = block_data();
      set(t, cell::IDS12.number, bearing ? kSet : 0);
      set(t, cell::IDS13.number, range ? kSet : 0);
      const double expected = !bearing && !range ? kSet : 0;
      CHECK(run(emulated, "TACTRY", t).at(cell::ITACOK.number) == expected);
      CHECK(run(emulated, "TACTRY", t).float_at(cell::ITACOK.number) == expected);
    }
  // VLDNAV calls them: its block equals theirs followed by its selection, in every cell.
  Block in = block_data();
  set(in, cell::IAZVAL.number, kSet);
  set(in, cell::IDMVAL.number, kSet);
  set(in, cell::IMLSTM.number, delay - 1);
  const Block alone = run(emulated, "TACTRY", run(emulated, "MLSTRY", in).fixed).fixed;
  const Block called = run(emulated, "VLDNAV", in).fixed;
  CHECK(physical(called, cell::IMLSTM.number) == physical(alone, cell::IMLSTM.number));
  CHECK(physical(called, cell::IMLSOK.number) == physical(alone, cell::IMLSOK.number));
  CHECK(physical(called, cell::ITACOK.number) == physical(alone, cell::ITACOK.number));
  CHECK(physical(called, cell::INAVSL.number) == fx::kMls);
}

TEST_CASE("AUTONV: the automatic choice stands until a navaid button is pressed, then the pilot's while usable",
          "[navcom]") {
  Emulated emulated;
  REQUIRE(physical(block_data(), cell::IAUTNV.number) == kSet);
  // Automatic: VLDNAV's MLS, whatever else is usable.
  check_navaid(select(emulated, with_navaids({true, true, true, true})), fx::kMls);

  // The TACAN button: taken, the TACAN while usable.
  Block b = with_navaids({true, true, false, true});
  set(b, kTacanButton, kSet);
  Ran r = select(emulated, b);
  check_navaid(r, fx::kTacan);
  CHECK(r.at(kTacanButton) == 0);
  CHECK(r.float_at(kTacanButton) == 0);
  CHECK(r.at(cell::IAUTNV.number) == 0);
  CHECK(r.at(cell::INAVPS.number) == fx::kTacanMode);
  // Next frame, the press kept in INAVPS; the TACAN lost: VLDNAV's MLS again.
  Block lost = r.fixed;
  set(lost, cell::IDS13.number, kSet);
  check_navaid(select(emulated, lost), fx::kMls);

  // The VOR/ILS button: the ILS when usable, else the VOR/DME, else VLDNAV's choice.
  Block v = with_navaids({true, true, true, true});
  set(v, kVorIlsButton, kSet);
  r = select(emulated, v);
  check_navaid(r, fx::kIls);
  CHECK(r.at(cell::INAVPS.number) == fx::kVorIlsMode);
  CHECK(r.at(kVorIlsButton) == 0);
  Block no_ils = r.fixed;
  set(no_ils, cell::IILSOK.number, 0);
  check_navaid(select(emulated, no_ils), fx::kVorDme);
  set(no_ils, cell::IVOROK.number, 0);
  check_navaid(select(emulated, no_ils), fx::kMls);
  // Nothing but the VOR/DME's pilot choice against dead reckoning: not usable, dead reckoning stays.
  Block none = with_navaids({false, false, false, false});
  set(none, kVorIlsButton, kSet);
  check_navaid(select(emulated, none), fx::kDeadReckoning);
  // A deck setting IAUTNV again: the automatic choice.
  Block back = r.fixed;
  set(back, cell::IAUTNV.number, kSet);
  check_navaid(select(emulated, back), fx::kMls);
}

TEST_CASE("FRMTO: FROM within 90 deg of the course, TO beyond, the deviation + right of the course line",
          "[navcom]") {
  Emulated emulated;
  struct Case {
    double course, radial;
    int flag;
    double deviation;
  };
  // Outbound 090 on radial 095 is right (south) of the track; inbound 090 on radial 265 is right too
  // (south of west), on radial 275 left.
  for (const Case c : {Case{90, 95, -1, 5}, Case{90, 85, -1, -5}, Case{90, 265, 1, 5}, Case{90, 275, 1, -5},
                       Case{10, 355, -1, -15}, Case{350, 5, -1, 15}, Case{350, 170, 1, 0}, Case{0, 90, -1, 90},
                       Case{0, 90.5, 1, 89.5}}) {
    for (const bool tacan : {true, false}) {
      Block b = block_data();
      set(b, cell::ICRSEL.number, c.course);
      set(b, tacan ? cell::ITACOK.number : cell::IVOROK.number, kSet);
      set(b, tacan ? cell::ITCBRG.number : cell::IVRBRG.number, c.radial);
      set(b, tacan ? cell::IVRBRG.number : cell::ITCBRG.number, 180);  // the other station's: not read
      const Ran r = run(emulated, "FRMTO", b);
      INFO("course " << c.course << " radial " << c.radial << (tacan ? " TACAN" : " VOR"));
      CHECK(r.at(cell::ITOFR.number) == c.flag);
      CHECK(r.float_at(cell::ITOFR.number) == c.flag);
      CHECK(r.at(cell::IDEVCR.number) == Approx(c.deviation).margin(1.0 / 360));
      CHECK(r.float_at(cell::IDEVCR.number) == Approx(c.deviation).margin(1.0 / 360));
    }
  }
  // The TACAN before the VOR; without either, no flag and the deviation held.
  Block b = block_data();
  set(b, cell::ICRSEL.number, 90);
  set(b, cell::ITACOK.number, kSet);
  set(b, cell::IVOROK.number, kSet);
  set(b, cell::ITCBRG.number, 100);
  set(b, cell::IVRBRG.number, 80);
  CHECK(run(emulated, "FRMTO", b).at(cell::IDEVCR.number) == Approx(10).margin(1.0 / 360));
  Block none = block_data();
  set(none, cell::ITOFR.number, 1);
  set(none, cell::IDEVCR.number, 3);
  const Ran r = run(emulated, "FRMTO", none);
  CHECK(r.at(cell::ITOFR.number) == 0);
  CHECK(r.at(cell::IDEVCR.number) == Approx(3).margin(1.0 / 360));
  CHECK(r.float_at(cell::ITOFR.number) == 0);
}

TEST_CASE("FRMTO on the aircraft side's TACAN: the flag and the deviation are the geometry's", "[navcom]") {
  // Around the station, for three courses: FROM beyond the station along the course, TO before it, and
  // the deviation the angle of the aircraft off the course line seen from the station, + right.
  namespace env = sharp::aircraft::environment;
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  const Eigen::Vector3d station = field.tacan.position_ft;
  const double heading_deg = field.runway_heading_mag_rad * aircraft::kDegPerRad;
  int from = 0, to = 0;
  for (const double course : {heading_deg, std::fmod(heading_deg + 135, 360.0), std::fmod(heading_deg + 250, 360.0)})
    for (const double along : {-40000.0, -12000.0, 15000.0, 35000.0})
      for (const double across : {-3000.0, -400.0, 900.0, 5000.0}) {
        const double a = (course - heading_deg) / aircraft::kDegPerRad;  // the course in runway axes
        const Eigen::Vector2d u{std::cos(a), std::sin(a)}, right{-std::sin(a), std::cos(a)};
        const Eigen::Vector2d p = station.head<2>() + along * u + across * right;
        const env::TacanView v = env::view_from(field.tacan, field.runway_heading_mag_rad, {p.x(), p.y(), -1500});
        REQUIRE(v.bearing_valid);
        Block b = block_data();
        set(b, cell::ICRSEL.number, course);
        set(b, cell::ITACOK.number, kSet);
        set(b, cell::ITCBRG.number, std::fmod(v.bearing_rad * aircraft::kDegPerRad + 360, 360.0));
        const Ran r = run(emulated, "FRMTO", b);
        const int flag = along >= 0 ? -1 : 1;
        const double deviation = std::atan2(across, std::abs(along)) * aircraft::kDegPerRad;
        INFO("course " << course << " along " << along << " across " << across);
        CHECK(r.at(cell::ITOFR.number) == flag);
        CHECK(r.at(cell::IDEVCR.number) == Approx(deviation).margin(0.01));
        CHECK(r.float_at(cell::IDEVCR.number) == Approx(deviation).margin(0.01));
        (flag < 0 ? from : to) += 1;
      }
  CHECK(from == 24);
  CHECK(to == 24);
}

TEST_CASE("MODOFF flags the navigation lost after 60 s of dead reckoning, and clears with a navaid", "[navcom]") {
  Emulated emulated;
  Block b = block_data();
  const int limit = static_cast<int>(physical(b, cell::IDRLIM.number));
  REQUIRE(limit == 1200);  // 60 s at 20 frames a second (gnc-notes C12)
  set(b, cell::IDRFLG.number, kSet);
  for (int frame = 1; frame <= 3; ++frame) b = run(emulated, "MODOFF", b).fixed;
  CHECK(physical(b, cell::IDRTM.number) == 3);
  CHECK(physical(b, cell::IMODOF.number) == 0);
  set(b, cell::IDRTM.number, limit - 2);  // 59.9 s of dead reckoning so far
  Ran r = run(emulated, "MODOFF", b);
  CHECK(r.at(cell::IDRTM.number) == limit - 1);
  CHECK(r.at(cell::IMODOF.number) == 0);
  r = run(emulated, "MODOFF", r.fixed);
  CHECK(r.at(cell::IDRTM.number) == limit);
  CHECK(r.at(cell::IMODOF.number) == kSet);
  CHECK(r.float_at(cell::IMODOF.number) == kSet);
  r = run(emulated, "MODOFF", r.fixed);
  CHECK(r.at(cell::IDRTM.number) == limit);  // held at the limit
  CHECK(r.at(cell::IMODOF.number) == kSet);
  Block fix = r.fixed;
  set(fix, cell::IDRFLG.number, 0);  // a navaid again
  r = run(emulated, "MODOFF", fix);
  CHECK(r.at(cell::IDRTM.number) == 0);
  CHECK(r.at(cell::IMODOF.number) == 0);
  CHECK(r.float_at(cell::IMODOF.number) == 0);
}

TEST_CASE("NAVOFF holds the navigation reset at I.C. and while switched off, and COMFIL starts again after it",
          "[navcom]") {
  Emulated emulated;
  struct Case {
    double mode;
    bool off, reset;
  };
  for (const Case c : {Case{-1, false, true}, Case{0, false, true}, Case{1, false, false}, Case{1, true, true}}) {
    Block b = block_data();
    set(b, cell::IMODE.number, c.mode);
    set(b, cell::INAVOF.number, c.off ? kSet : 0);
    set(b, cell::INAVIN.number, kSet);
    set(b, cell::IDRTM.number, 1200);
    set(b, cell::IMODOF.number, kSet);
    const Ran r = run(emulated, "NAVOFF", b);
    INFO("IMODE " << c.mode << " INAVOF " << c.off);
    CHECK(r.at(cell::INAVIN.number) == (c.reset ? 0 : kSet));
    CHECK(r.float_at(cell::INAVIN.number) == (c.reset ? 0 : kSet));
    CHECK(r.at(cell::IDRTM.number) == (c.reset ? 0 : 1200));
    CHECK(r.at(cell::IMODOF.number) == (c.reset ? 0 : kSet));
  }
  // After the reset COMFIL takes the position it is given (its initialisation), not its old estimate.
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::INAVOF.number, kSet);
  set(b, cell::INAVIN.number, kSet);
  set(b, cell::IXNAV.number, -9000);
  set(b, cell::IXCG.number, -5000);
  b = run(emulated, "NAVOFF", b).fixed;
  const Ran r = run(emulated, "COMFIL", b);
  CHECK(r.at(cell::INAVIN.number) == kSet);
  CHECK(r.at(cell::IXNAV.number) == Approx(-5000).margin(4));
}
