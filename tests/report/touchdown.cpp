// The touchdown in the comparison report: the pitch attitude at the mains' touchdown and the first
// wheel contact, in the JSON, the configuration table of the terminal and of the page, on real
// flights (`sharp compare`) and in documents the tests build.
#include <catch2/catch.hpp>

#include <string>

#include <fmt/format.h>

#include "report/report.hpp"
#include "sample.hpp"
#include "support/error.hpp"
#include "tests/support/fpa_hold_landing.hpp"

using nlohmann::json;
using sharp::report::terminal_summary;
using sharp::test::line_with;
using sharp::test::lines;
using sharp::test::Scratch;
using sharp::test::source_path;

namespace {

// What the configuration table shows of a first contact in the nose wheel's document.
std::string nose_first_text(const json& first) {
  return fmt::format("nose wheel first at {:.2f} s, x {:.1f} ft, sink {:.2f} ft/s", first["time_s"].get<double>(),
                     first["x_ft"].get<double>(), first["sink_rate_fps"].get<double>());
}

struct Flight {
  json touchdown;    // report.json's configs[0].touchdown
  std::string out;   // the terminal summary
  std::string page;  // report.html
};

// `sharp compare SCENARIO --configs fixed --out DIR`, as a user runs it.
Flight compare_fixed(const Scratch& s, const std::string& scenario) {
  const auto r = s.sharp("compare '" + scenario + "' --configs fixed --out '" + s.path("report").string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json doc = json::parse(sharp::test::read_file(s.path("report") / "report.json"));
  REQUIRE(doc["configs"].size() == 1);
  return {doc["configs"][0]["touchdown"], r.out, sharp::test::read_file(s.path("report") / "report.html")};
}

void check_nose_first(const Flight& f) {
  REQUIRE(f.touchdown.is_object());
  const json& first = f.touchdown["first_contact"];
  REQUIRE(first.is_object());
  CHECK(first["gear"] == "nose");
  CHECK(first["time_s"].get<double>() < f.touchdown["time_s"].get<double>());
  CHECK(first["x_ft"].get<double>() < f.touchdown["x_ft"].get<double>());
  CHECK(first["theta_deg"].get<double>() < f.touchdown["theta_deg"].get<double>());
  CHECK(first["y_ft"].is_number());
  const auto all = lines(f.out);
  CHECK(line_with(all, {"fixed", fmt::format("{:.2f}", f.touchdown["theta_deg"].get<double>()), nose_first_text(first)}) <
        all.size());
  CHECK(f.page.find(nose_first_text(first)) != std::string::npos);
}

}  // namespace

TEST_CASE("the glide-slope flare's report shows the nose wheel's contact and the attitude at the mains'",
          "[touchdown]") {
  const Scratch s("touchdown-flare");
  const Flight f = compare_fixed(s, source_path("examples/guidance/glideslope-flare.toml").string());
  check_nose_first(f);
  // Measured: the mains at theta -1.71 deg, the nose wheel 0.35 s before them at -3.19 deg.
  CHECK(f.touchdown["theta_deg"].get<double>() < 0);
  CHECK(f.touchdown["theta_deg"].get<double>() > -4);
  const double lead_s = f.touchdown["time_s"].get<double>() - f.touchdown["first_contact"]["time_s"].get<double>();
  CHECK(lead_s > 0.1);
  CHECK(lead_s < 1);
}

TEST_CASE("a flight ended at its cut-off before the mains touched shows the nose wheel's contact too",
          "[touchdown]") {
  const Scratch s("touchdown-cutoff");
  const auto scenario = s.write("fpa-hold-landing.toml", sharp::test::fpa_hold_cut_off_above_the_mains());
  const Flight f = compare_fixed(s, scenario.string());
  CHECK(f.out.find("the avionics set the touchdown cut-off") != std::string::npos);
  check_nose_first(f);
}

TEST_CASE("the configuration table shows main wheels first, and dashes for an older document", "[touchdown]") {
  json doc = sharp::test::sample_document(2);
  const json contact = {{"time_s", 1.25}, {"x_ft", 290.0}, {"y_ft", 1.0}, {"sink_rate_fps", 2.5}, {"theta_deg", 3.5}};
  json touchdown = contact;
  touchdown["first_contact"] = contact;
  touchdown["first_contact"]["gear"] = "main";
  doc["configs"][0]["touchdown"] = touchdown;
  doc["configs"][1]["touchdown"] = {{"time_s", 1.5}, {"x_ft", 300.0}, {"y_ft", 0.0}, {"sink_rate_fps", 2.0}};
  const auto all = lines(terminal_summary(doc));
  CHECK(line_with(all, {"float", "1.25 s, x 290.0 ft, y 1.0 ft, sink 2.50 ft/s", "3.50", "main wheels"}) < all.size());
  const auto older = line_with(all, {"fixed", "1.50 s, x 300.0 ft, y 0.0 ft, sink 2.00 ft/s"});
  REQUIRE(older < all.size());
  CHECK(all[older].find("main wheels") == std::string::npos);
  CHECK(all[older].find("nose wheel") == std::string::npos);
}

TEST_CASE("a first contact of an unknown gear or a mistyped attitude is refused", "[touchdown]") {
  const auto refusal = [](const json& doc) -> std::string {
    try {
      sharp::report::validate(doc);
    } catch (const sharp::Error& e) {
      return e.what();
    }
    return "accepted";
  };
  json doc = sharp::test::sample_document(2);
  json touchdown = {{"time_s", 1.0}, {"x_ft", 300.0}, {"y_ft", 0.0}, {"sink_rate_fps", 2.0}, {"theta_deg", -1.5}};
  touchdown["first_contact"] = touchdown;
  touchdown["first_contact"]["gear"] = "tail";
  doc["configs"][0]["touchdown"] = touchdown;
  CHECK(refusal(doc) == "invalid report document: /configs/0/touchdown/first_contact/gear: expected \"nose\" or "
                        "\"main\", found \"tail\"");
  doc["configs"][0]["touchdown"]["first_contact"] = nullptr;  // no wheel touched before the cut-off
  CHECK(refusal(doc) == "accepted");
  doc["configs"][0]["touchdown"]["theta_deg"] = "-1.5";
  CHECK(refusal(doc) == "invalid report document: /configs/0/touchdown/theta_deg: expected a number, found string");
}
