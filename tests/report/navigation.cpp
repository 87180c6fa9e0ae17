// The navigation error section (docs/reports.md, "Navigation error"): read, drawn in the terminal and
// on the page, refused when malformed, and left out for a program without a navigation estimate.
#include <catch2/catch.hpp>

#include "report/report.hpp"
#include "sample.hpp"
#include "support/error.hpp"

using nlohmann::json;
using sharp::test::sample_document;

namespace {

json axis(const char* name, const char* cell, const char* truth, double mean) {
  return {{"name", name}, {"cell", cell},      {"truth", truth},           {"unit", "ft"},
          {"mean", mean}, {"sigma", 0.5 * mean}, {"max_abs", 3.0 * mean}, {"time_of_max_s", 1.25}};
}

json with_navigation() {
  json doc = sample_document(40);
  json configs = json::array();
  for (const json& c : doc["configs"])
    configs.push_back({{"config", c["name"]},
                       {"frames", 20},
                       {"axes", {axis("along-track", "IXNAV", "x", 1.5), axis("cross-track", "IYNAV", "y", 0.25),
                                 axis("height", "IHNAV", "height", -0.75)}}});
  doc["navigation_error"] = {{"from_s", 1.0}, {"configs", configs}};
  return doc;
}

}  // namespace

TEST_CASE("the terminal lists the navigation error per configuration and axis", "[report][navigation error]") {
  const std::string text = sharp::report::terminal_summary(with_navigation());
  const auto at = text.find("Navigation error (estimate - truth), from 1.00 s");
  REQUIRE(at != std::string::npos);
  CHECK(text.find("along-track", at) != std::string::npos);
  CHECK(text.find("IHNAV", at) != std::string::npos);
  CHECK(text.find("-2.25", at) != std::string::npos);  // height's max |error| is drawn as given: 3 x -0.75
  CHECK(text.find("Overflows", at) != std::string::npos);  // before the overflows
}

TEST_CASE("the navigation error section is absent or null without an estimate", "[report][navigation error]") {
  json doc = sample_document(40);
  CHECK(sharp::report::terminal_summary(doc).find("Navigation error") == std::string::npos);
  doc["navigation_error"] = nullptr;
  CHECK(sharp::report::terminal_summary(doc).find("Navigation error") == std::string::npos);
  CHECK(sharp::report::html_page(doc).find("no navigation estimate") != std::string::npos);
}

TEST_CASE("the page draws the navigation error table", "[report][navigation error]") {
  const std::string page = sharp::report::html_page(with_navigation());
  const auto at = page.find("<section id=\"navigation-error\">");
  REQUIRE(at != std::string::npos);
  CHECK(page.find("cross-track", at) != std::string::npos);
  CHECK(page.find("from 1.00 s", at) != std::string::npos);
}

TEST_CASE("a malformed navigation error section is refused by its pointer", "[report][navigation error]") {
  json doc = with_navigation();
  doc["navigation_error"]["configs"][1]["axes"][2]["mean"] = "big";
  CHECK_THROWS_WITH(sharp::report::validate(doc), Catch::Contains("/navigation_error/configs/1/axes/2/mean"));
  doc = with_navigation();
  doc["navigation_error"]["configs"][0]["config"] = "nosuch";
  CHECK_THROWS_AS(sharp::report::validate(doc), sharp::Error);
}

namespace {

json with_switch() {
  json doc = with_navigation();
  doc["navigation_error"]["configs"][0]["switches"] = json::array(
      {{{"time_s", 15.65}, {"from", 1}, {"to", 2}, {"window_s", 20.0}, {"error_before_ft", {120.0, -90.0}},
        {"settled_ft", {20.0, -5.0}}, {"step_ft", 157.0}, {"moved_ft", 209.0}, {"largest_step_ft", 10.1},
        {"settled_after_s", 19.9}}});
  return doc;
}

}  // namespace

TEST_CASE("a navaid switch-over is drawn with its transient, and no table without one", "[report][navigation error]") {
  const std::string text = sharp::report::terminal_summary(with_switch());
  const auto at = text.find("Navaid switch-overs");
  REQUIRE(at != std::string::npos);
  CHECK(text.find("1 -> 2", at) != std::string::npos);
  CHECK(text.find("209", at) != std::string::npos);
  CHECK(text.find("19.90", at) != std::string::npos);
  CHECK(sharp::report::html_page(with_switch()).find("Navaid switch-overs") != std::string::npos);
  CHECK(sharp::report::terminal_summary(with_navigation()).find("Navaid switch-overs") == std::string::npos);
  json doc = with_switch();
  doc["navigation_error"]["configs"][0]["switches"][0]["moved_ft"] = "far";
  CHECK_THROWS_WITH(sharp::report::validate(doc), Catch::Contains("/navigation_error/configs/0/switches/0/moved_ft"));
}
