// A bad document is refused, whole, with the JSON pointer of its first bad field.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "report/report.hpp"
#include "sample.hpp"
#include "support/error.hpp"

using nlohmann::json;
using sharp::test::awkward_document;
using sharp::test::sample_document;

namespace {

std::string refusal(const json& doc) {
  try {
    sharp::report::validate(doc);
  } catch (const sharp::Error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("the sample documents are valid") {
  CHECK(refusal(sample_document()) == "accepted");
  CHECK(refusal(awkward_document()) == "accepted");
  CHECK(refusal(json::parse(sample_document().dump())) == "accepted");
}

TEST_CASE("a missing field is named by its JSON pointer") {
  auto doc = sample_document();
  doc["divergence"][1].erase("max_lsb");
  CHECK(refusal(doc) == "invalid report document: /divergence/1/max_lsb: missing");
  doc = sample_document();
  doc.erase("verdict");
  CHECK(refusal(doc) == "invalid report document: /verdict: missing");
  doc = sample_document();
  doc["cycles"]["configs"][1]["frame"].erase("worst_time_s");
  CHECK(refusal(doc) == "invalid report document: /cycles/configs/1/frame/worst_time_s: missing");
}

TEST_CASE("a mistyped field is named with what was expected and what was found") {
  auto doc = sample_document();
  doc["scenario"]["frames"] = "600";
  CHECK(refusal(doc) == "invalid report document: /scenario/frames: expected an integer, found string");
  doc = sample_document();
  doc["scenario"]["frames"] = 600.5;
  CHECK(refusal(doc) == "invalid report document: /scenario/frames: expected an integer, found number");
  doc = sample_document();
  doc["verdict"]["pass"] = nullptr;
  CHECK(refusal(doc) == "invalid report document: /verdict/pass: expected true or false, found null");
  doc = sample_document();
  doc["overflows"][2]["count"] = -1;
  CHECK(refusal(doc) == "invalid report document: /overflows/2/count: must not be negative, found -1");
  doc = sample_document();
  doc["core"]["banks"] = json::object();
  CHECK(refusal(doc) == "invalid report document: /core/banks: expected an array, found object");
  doc = sample_document();
  doc["trajectories"]["time_s"][3] = "0.15";
  CHECK(refusal(doc) == "invalid report document: /trajectories/time_s/3: expected a number, found string");
  CHECK(refusal(json::array()) == "invalid report document: /: expected an object, found array");
}

TEST_CASE("optional members may be left out, but not mistyped") {
  auto doc = sample_document(2);
  doc["configs"][0].erase("frames");
  doc["configs"][0].erase("stop");
  doc["core"]["banks"][1].erase("common");
  CHECK(refusal(doc) == "accepted");
  doc["configs"][0]["frames"] = -2;
  CHECK(refusal(doc) == "invalid report document: /configs/0/frames: must not be negative, found -2");
  doc = sample_document(2);
  doc["configs"][0]["touchdown"] = {{"time_s", 1.0}, {"x_ft", "300"}, {"y_ft", 0.0}, {"sink_rate_fps", 2.0}};
  CHECK(refusal(doc) == "invalid report document: /configs/0/touchdown/x_ft: expected a number, found string");
  doc = sample_document(2);
  doc["core"]["banks"][1]["common"] = "20";
  CHECK(refusal(doc) == "invalid report document: /core/banks/1/common: expected an integer, found string");
  doc = sample_document(2);
  doc["scenario"]["flying"] = 1819;
  CHECK(refusal(doc) == "invalid report document: /scenario/flying: expected a string, found number");
}

TEST_CASE("the first bad field is the one reported") {
  auto doc = sample_document();
  doc["scenario"].erase("seed");
  doc["verdict"].erase("pass");
  CHECK(refusal(doc) == "invalid report document: /scenario/seed: missing");
}

TEST_CASE("values the schema constrains are checked") {
  auto doc = sample_document();
  doc["scenario"]["mode"] = "lock-step";
  CHECK(refusal(doc) ==
        "invalid report document: /scenario/mode: expected \"independent\", \"lockstep\" or \"both\", found "
        "\"lock-step\"");
  doc = sample_document();
  doc["scenario"]["frame_s"] = 0.0;
  CHECK(refusal(doc) == "invalid report document: /scenario/frame_s: must be positive, found 0");
  doc = sample_document();
  doc["divergence"][0]["max_abs"] = std::numeric_limits<double>::quiet_NaN();
  CHECK(refusal(doc) == "invalid report document: /divergence/0/max_abs: not a finite number");
  doc = sample_document();
  doc["scenario"]["name"] = std::string("bad \xff utf-8");
  CHECK(refusal(doc) == "invalid report document: /scenario/name: not valid UTF-8");
}

TEST_CASE("references to configurations and banks must resolve") {
  auto doc = sample_document();
  doc["overflows"][0]["config"] = "fixd";
  CHECK(refusal(doc) ==
        "invalid report document: /overflows/0/config: \"fixd\" is not one of the configurations (float, "
        "fixed, 1819)");
  doc = sample_document();
  doc["overflows"][1]["run"] = "fixed (lockstep)";
  CHECK(refusal(doc) == "invalid report document: /overflows/1/run: run is \"independent\" or \"lockstep\"");
  doc = sample_document();
  doc["divergence"][2]["b"] = "1819A";
  CHECK(refusal(doc).find("/divergence/2/b: \"1819A\" is not one of the configurations") !=
        std::string::npos);
  doc = sample_document();
  doc["trajectories"]["variables"][1]["series"]["mixed/a"] = doc["trajectories"]["time_s"];
  CHECK(refusal(doc).find("/trajectories/variables/1/series/mixed~1a: \"mixed/a\" is not one") !=
        std::string::npos);
  doc = sample_document();
  doc["core"]["routines"][2]["bank"] = 3;
  CHECK(refusal(doc) ==
        "invalid report document: /core/routines/2/bank: bank 3 is not listed in /core/banks");
  doc = sample_document();
  doc["configs"][2]["name"] = "fixed";
  CHECK(refusal(doc) == "invalid report document: /configs: configuration \"fixed\" appears twice");
}

TEST_CASE("time histories must match the time axis, which never goes backwards") {
  auto doc = sample_document(10);
  doc["trajectories"]["variables"][0]["series"]["fixed"].erase(9);
  CHECK(refusal(doc) ==
        "invalid report document: /trajectories/variables/0/series/fixed: 9 values for 10 times in "
        "/trajectories/time_s");
  doc = sample_document(10);
  doc["trajectories"]["time_s"][4] = 0.1;
  CHECK(
      refusal(doc) ==
      "invalid report document: /trajectories/time_s/4: time goes backwards (0.1 after 0.15000000000000002)");
  doc = sample_document(10);
  doc["trajectories"]["variables"][0]["series"]["fixed"][2] = true;
  CHECK(refusal(doc) ==
        "invalid report document: /trajectories/variables/0/series/fixed/2: expected a number or null, found "
        "boolean");
}

TEST_CASE("a missing value in a time history is a gap, whether null or not finite") {
  auto doc = sample_document(10);
  doc["trajectories"]["variables"][0]["series"]["float"][3] = nullptr;
  doc["trajectories"]["variables"][0]["series"]["float"][4] = std::numeric_limits<double>::infinity();
  CHECK(refusal(doc) == "accepted");
}

TEST_CASE("every renderer refuses a bad document and writes nothing") {
  auto doc = sample_document(10);
  doc["cycles"]["frame_budget_us"] = "50 ms";
  const std::string why = "invalid report document: /cycles/frame_budget_us: expected a number, found string";
  CHECK_THROWS_WITH(sharp::report::terminal_summary(doc), why);
  CHECK_THROWS_WITH(sharp::report::html_page(doc), why);
  const sharp::test::Scratch scratch("refuse");
  CHECK_THROWS_WITH(sharp::report::write_csv(doc, scratch.path("")), why);
  CHECK_THROWS_WITH(sharp::report::write_report(doc, scratch.path("out")), why);
  CHECK_FALSE(std::filesystem::exists(scratch.path("out")));
  CHECK(std::filesystem::is_empty(scratch.path("")));
}
