// The test documents, built the way the harness builds them (docs/reports.md). One translation unit:
// the literals are large and slow to compile.
#include "sample.hpp"

#include <cmath>

namespace sharp::test {

using nlohmann::json;

namespace {

// A time history: a sine of the given amplitude and period, quantised to `lsb` when lsb > 0.
json history(std::size_t frames, double frame_s, double amplitude, double period_s, double offset,
             double lsb) {
  json values = json::array();
  for (std::size_t i = 0; i < frames; ++i) {
    double v = offset + amplitude * std::sin(2 * M_PI * double(i) * frame_s / period_s);
    if (lsb > 0) v = std::round(v / lsb) * lsb;
    values.push_back(v);
  }
  return values;
}

json forms(const std::string& form) { return {{"LATINT", form}, {"INTEGC", form}, {"INTEGG", form}}; }

}  // namespace

json sample_document(std::size_t frames) {
  const double frame_s = 0.05;
  json time = json::array();
  for (std::size_t i = 0; i < frames; ++i) time.push_back(double(i) * frame_s);
  const auto variable = [&](const char* name, const char* unit, double amplitude, double period,
                            double offset, double lsb) {
    return json{{"name", name},
                {"unit", unit},
                {"series",
                 {{"float", history(frames, frame_s, amplitude, period, offset, 0)},
                  {"fixed", history(frames, frame_s, amplitude, period, offset, lsb)},
                  {"1819", history(frames, frame_s, amplitude, period, offset, lsb)}}}};
  };
  return {
      {"tool", "sharp"},
      {"version", "0.1.0"},
      {"scenario",
       {{"name", "attitude-hold"},
        {"file", "examples/attitude-hold.toml"},
        {"mode", "independent"},
        {"duration_s", double(frames) * frame_s},
        {"frame_s", frame_s},
        {"frames", frames},
        {"seed", 1975},
        {"description", "Pitch and roll attitude hold after a 2 deg pitch step"}}},
      {"configs",
       {{{"name", "float"}, {"forms", forms("float")}, {"frames", frames}, {"stop", nullptr}},
        {{"name", "fixed"}, {"forms", forms("fixed")}},
        {{"name", "1819"}, {"forms", forms("1819")}}}},
      {"divergence",
       {{{"a", "float"},
         {"b", "fixed"},
         {"kind", "cell"},
         {"name", "IPHCOM"},
         {"cell", 12},
         {"unit", "deg"},
         {"lsb", 0.01098},
         {"max_abs", 0.01},
         {"max_lsb", 0.91},
         {"rms", 0.004},
         {"rms_lsb", 0.36},
         {"time_of_max_s", 3.2},
         {"first_beyond_s", nullptr},
         {"tolerance_lsb", 4.0},
         {"pass", true},
         {"exception", nullptr}},
        {{"a", "float"},
         {"b", "fixed"},
         {"kind", "cell"},
         {"name", "IDELCS"},
         {"cell", 47},
         {"unit", "deg"},
         {"lsb", 0.01654},
         {"max_abs", 0.03},
         {"max_lsb", 2.0},
         {"rms", 0.01},
         {"rms_lsb", 0.6},
         {"time_of_max_s", 12.35},
         {"first_beyond_s", nullptr},
         {"tolerance_lsb", 4.0},
         {"pass", true},
         {"exception", nullptr}},
        {{"a", "fixed"},
         {"b", "1819"},
         {"kind", "cell"},
         {"name", "IDELCS"},
         {"cell", 47},
         {"unit", "deg"},
         {"lsb", 0.01654},
         {"max_abs", 0.0},
         {"max_lsb", 0.0},
         {"rms", 0.0},
         {"rms_lsb", 0.0},
         {"time_of_max_s", nullptr},
         {"first_beyond_s", nullptr},
         {"tolerance_lsb", 0.0},
         {"pass", true},
         {"exception", nullptr}},
        {{"a", "fixed"},
         {"b", "1819"},
         {"kind", "cell"},
         {"name", "IPHCOM"},
         {"cell", 12},
         {"unit", "deg"},
         {"lsb", 0.01098},
         {"max_abs", 0.01098},
         {"max_lsb", 1.0},
         {"rms", 0.001},
         {"rms_lsb", 0.09},
         {"time_of_max_s", 7.5},
         {"first_beyond_s", 7.5},
         {"tolerance_lsb", 0.0},
         {"pass", true},
         {"exception", "LATINT rounds its quotient on the 1819A (docs/routines.md)"}}}},
      {"trajectory_divergence",
       {{{"a", "float"},
         {"b", "fixed"},
         {"name", "theta"},
         {"unit", "deg"},
         {"max_abs", 0.01},
         {"rms", 0.004},
         {"time_of_max_s", 3.2},
         {"tolerance", 0.1},
         {"first_beyond_s", nullptr},
         {"pass", true}},
        {{"a", "float"},
         {"b", "fixed"},
         {"name", "phi"},
         {"unit", "deg"},
         {"max_abs", 0.05},
         {"rms", 0.01},
         {"time_of_max_s", 10.0},
         {"tolerance", 0.1},
         {"first_beyond_s", nullptr},
         {"pass", true}}}},
      {"overflows",
       {{{"config", "fixed"},
         {"run", "independent"},
         {"source", "newfi"},
         {"routine", "LATINT"},
         {"cell", "IPHCOM"},
         {"where", "avionics-fixed/latint.hpp:50"},
         {"first_time_s", 1.25},
         {"count", 3},
         {"operation", "add"},
         {"description", "add 131000 + 2000 overflows the accumulator"},
         {"explained", "limited in the next statement"}},
        {{"config", "fixed"},
         {"run", "independent"},
         {"source", "newfi"},
         {"routine", "LATINT"},
         {"cell", "IPHCOM"},
         {"where", "avionics-fixed/latint.hpp:54"},
         {"first_time_s", 0.75},
         {"count", 2},
         {"operation", "shift_left"},
         {"description", "shift left 2 loses bits"},
         {"explained", "limited in the next statement"}},
        {{"config", "1819"},
         {"run", "lockstep"},
         {"source", "emulator"},
         {"routine", "INTEGC"},
         {"cell", "IDZG5"},
         {"where", "avionics-1819/integc.s:31"},
         {"first_time_s", 2.5},
         {"count", 1},
         {"operation", "add"},
         {"description", "ADD overflow"},
         {"explained", nullptr}}}},
      {"core",
       {{"bank_words", 4096},
        {"banks",
         {{{"bank", 1}, {"code", 300}, {"constant", 20}, {"data", 700}, {"used", 1020}},
          {{"bank", 2}, {"code", 100}, {"constant", 4}, {"data", 20}, {"common", 20}, {"used", 144}}}},
        {"routines",
         {{{"name", "LATINT"},
           {"bank", 1},
           {"entry", "012340"},
           {"code", 14},
           {"constant", 0},
           {"data", 1},
           {"words", 15}},
          {{"name", "INTEGC"},
           {"bank", 1},
           {"entry", "012400"},
           {"code", 40},
           {"constant", 2},
           {"data", 6},
           {"words", 48}},
          {{"name", "INTEGG"},
           {"bank", 2},
           {"entry", "022000"},
           {"code", 60},
           {"constant", 4},
           {"data", 8},
           {"words", 72}}}}}},
      {"cycles",
       {{"frame_budget_us", 50000.0},
        {"configs",
         {{{"config", "1819"},
           {"measured", true},
           {"frame",
            {{"min_us", 900.0},
             {"mean_us", 950.0},
             {"max_us", 1010.0},
             {"worst_frame", 17},
             {"worst_time_s", 0.85}}},
           {"routines",
            {{{"name", "LATINT"}, {"calls", frames}, {"min_us", 62.0}, {"mean_us", 64.0}, {"max_us", 70.0}},
             {{"name", "INTEGC"}, {"calls", frames}, {"min_us", 30.0}, {"mean_us", 31.5}, {"max_us", 33.0}},
             {{"name", "INTEGG"},
              {"calls", frames / 2},
              {"min_us", 40.0},
              {"mean_us", 41.0},
              {"max_us", 44.0}}}}},
          {{"config", "fixed"},
           {"measured", false},
           {"frame",
            {{"min_us", 880.0},
             {"mean_us", 940.0},
             {"max_us", 1000.0},
             {"worst_frame", 17},
             {"worst_time_s", 0.85}}},
           {"routines",
            {{{"name", "LATINT"},
              {"calls", frames},
              {"min_us", 60.0},
              {"mean_us", 63.0},
              {"max_us", 69.0}}}}}}}}},
      {"trajectories",
       {{"time_s", time},
        {"variables",
         {variable("theta", "deg", 2.0, 8.0, 1.0, 0.01098), variable("phi", "deg", 5.0, 13.0, 0.0, 0.01098),
          variable("h", "ft", 40.0, 30.0, 1500.0, 0.25)}}}},
      {"verdict", {{"pass", true}, {"failures", json::array()}}}};
}

json awkward_document() {
  json d = sample_document(40);
  d["scenario"]["name"] = "<script>alert(\"x\")</script> & 'co'";
  d["scenario"]["file"] = nullptr;
  d["scenario"]["description"] = nullptr;
  d["configs"][2]["name"] = "a<b>&\"c',d";
  d["configs"][2]["forms"] = {{"LATINT", "1819"}, {"INTEGC", "fixed"}, {"INTEGG", "fixed"}};
  d["divergence"][2]["b"] = "a<b>&\"c',d";
  d["divergence"][3]["b"] = "a<b>&\"c',d";
  d["divergence"][3]["exception"] = nullptr;
  d["divergence"][3]["pass"] = false;
  d["divergence"][3]["cell"] = nullptr;
  d["divergence"][3]["name"] = "I<PH>COM";
  d["trajectory_divergence"][1]["pass"] = false;
  d["trajectory_divergence"][1]["max_abs"] = 0.25;
  d["trajectory_divergence"][1]["first_beyond_s"] = 1.2;
  d["trajectory_divergence"][1]["time_of_max_s"] = nullptr;
  d["configs"][1]["frames"] = 30;
  d["configs"][1]["stop"] = "aircraft below the runway at 1.5 s";
  d["configs"][1]["touchdown"] = {{"time_s", 1.48}, {"x_ft", 311.25}, {"y_ft", -3.5}, {"sink_rate_fps", 2.964}};
  d["configs"][2]["touchdown"] = nullptr;
  d["overflows"] = json::array();
  d["core"] = nullptr;
  d["cycles"]["configs"][0]["config"] = "a<b>&\"c',d";
  d["cycles"]["configs"][1]["routines"] = json::array();
  auto& variables = d["trajectories"]["variables"];
  variables[0]["name"] = "<theta>";
  variables[0]["series"]["a<b>&\"c',d"] = variables[0]["series"]["1819"];
  variables[0]["series"].erase("1819");
  variables[0]["series"]["float"][5] = nullptr;  // a gap
  variables[1]["series"].erase("1819");
  variables[2]["series"].erase("1819");
  d["verdict"] = {
      {"pass", false},
      {"failures",
       {"fixed vs a<b>&\"c',d: I<PH>COM differs by 1 LSB", "float vs fixed: phi beyond 0.1 deg"}}};
  return d;
}

}  // namespace sharp::test
