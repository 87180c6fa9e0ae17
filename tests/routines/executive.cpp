// The executive: the 1819A STLEXC calls the routines of Program::frame in that order and computes,
// frame after frame, what the host sequence of fixed forms computes; the registration names what
// the listings define; the embedded listings are the folder's.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "avionics-1819/sources.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

// The routines STLEXC itself calls, in order, from the emulator's history: each run of instructions
// of one routine of the frame; the subroutines the routines call (LIMIT, a law two modes share) and
// STLEXC's own words left out.
std::vector<std::string> entered(Emulated& emulated, const Block& in) {
  const auto& frame = program().frame;
  emu::Machine& m = emulated.machine();
  m.set_history(1 << 14);
  emulated.call("STLEXC", in);
  std::vector<std::string> names;
  for (const emu::HistoryEntry& e : m.history(m.history_capacity())) {
    const std::string& name = m.routine_name(e.address);
    if (std::find(frame.begin(), frame.end(), name) == frame.end()) continue;
    if (names.empty() || names.back() != name) names.push_back(name);
  }
  m.set_history(0);
  return names;
}

// A frame's inputs as UTIL2 would leave them, varying from frame to frame, and the switches.
void sense(Block& b, int frame, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, 1);
  const double t = frame * 0.05;
  set(b, cell::ITHETA.number, -8 + 3 * std::sin(0.7 * t) + 0.2 * noise(rng));
  set(b, cell::IPHI.number, 10 * std::sin(0.3 * t) + 0.5 * noise(rng));
  set(b, cell::ITHDOT.number, 0.05 * noise(rng));
  set(b, cell::IPHDOT.number, 0.05 * noise(rng));
  set(b, cell::IPSDOT.number, 0.05 * std::sin(0.4 * t) + 0.02 * noise(rng));
  set(b, cell::IHCG.number, 600 - 10 * t);
  set(b, cell::IMODE.number, frame < 10 ? -1 : 1);
  set(b, cell::IDS07.number, frame >= 20 ? -1 : 0);
  set(b, cell::IDS06.number, frame >= 40 ? -1 : 0);
  if (frame == 80) set(b, cell::ITHCOM.number, -4);
  if (frame == 120) set(b, cell::IPHCOM.number, 15);
}

}  // namespace

TEST_CASE("STLEXC calls the routines of Program::frame, in its order") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IDS07.number, -1);
  set(b, cell::IDS06.number, -1);
  const std::vector<std::string> frame(program().frame.begin(), program().frame.end());
  CHECK(entered(emulated, b) == frame);
  CHECK(program().executive == "STLEXC");
}

TEST_CASE("the listing's STLEXC and the host frame of fixed forms agree to the bit, frame after frame") {
  Emulated emulated;
  Block host = block_data();
  set(host, cell::ID.first() + 6, 0);  // no default altitude hold (ID(7)) nor heading hold (ID(10)):
  set(host, cell::ID.first() + 9, 0);  // the attitude commands of frames 80 and 120 are followed
  Block listing = host;
  double longest = 0;
  for (int frame = 0; frame < 200; ++frame) {
    std::mt19937_64 a(static_cast<std::uint64_t>(frame)), b(static_cast<std::uint64_t>(frame));
    sense(host, frame, a);
    sense(listing, frame, b);
    for (const std::string_view routine : program().frame) program().routine(routine).fixed.untraced(host);
    listing = emulated.call("STLEXC", listing);
    longest = std::max(longest, emulated.last().micros);
    for (int c = 1; c <= static_cast<int>(host.size()); ++c) {
      INFO("frame " << frame << " cell " << c);
      REQUIRE(word_of(host, c) == word_of(listing, c));
    }
  }
  // Engaged at frame 40, the commands at frames 80 and 120 were followed.
  CHECK(physical(host, cell::IAPEN.number) == -1);
  CHECK(physical(host, cell::ITHCMR.number) == -4);
  CHECK(physical(host, cell::IPHCMR.number) == 15);
  CHECK(counts(host, cell::IDELCS.number) != 0);
  // The navigation area's trigonometry (DIRCOS, AIRACC) made this 11 ms on random inputs; a third of the
  // frame keeps two thirds for the guidance of issue 8.
  CHECK(longest < emu::kFrameMicros / 3);
}

TEST_CASE("the registration names what the listings define, and the frame registered routines") {
  const image::Image& im = assembled();
  for (const harness::RoutineSpec& r : program().routines) {
    INFO(r.name);
    CHECK(im.find_symbol(r.entry_label()) != nullptr);
    CHECK(std::any_of(im.routines.begin(), im.routines.end(),
                      [&](const image::Routine& ir) { return ir.name == r.entry_label(); }));
    CHECK(r.has(harness::Form::floating));
    CHECK(r.has(harness::Form::fixed));
    CHECK(r.has(harness::Form::emulated));
    for (const std::string_view path : {r.float_source, r.fixed_source, r.listing})
      CHECK(std::filesystem::exists(std::filesystem::path(SHARP_SOURCE_DIR) / path));
  }
  for (const std::string_view name : program().frame) CHECK(program().find(name) != nullptr);
  CHECK(im.find_symbol(program().executive) != nullptr);
  CHECK(program().block->find(program().terminate_cell) != nullptr);
  std::set<int> defaults;
  for (const auto& [c, value] : program().block_data) CHECK(defaults.insert(c).second);
}

TEST_CASE("the embedded listings are the folder's .s files, in name order") {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(SHARP_SOURCE_DIR) / "avionics-1819"))
    if (entry.path().extension() == ".s") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  const auto embedded = avionics_1819::sources();
  REQUIRE(embedded.size() == files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::ifstream in(files[i], std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    CHECK(embedded[i].name == files[i].filename().string());
    CHECK(embedded[i].text == text.str());
  }
  CHECK(program().listing_sources.size() == embedded.size());
}
