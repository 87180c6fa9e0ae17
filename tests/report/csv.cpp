// The CSV files: one row per document entry, exact numbers, empty fields for null, RFC 4180 quoting.
#include <catch2/catch.hpp>

#include "report/report.hpp"
#include "sample.hpp"
#include "support/error.hpp"

using nlohmann::json;
using sharp::test::awkward_document;
using sharp::test::lines;
using sharp::test::read_file;
using sharp::test::sample_document;
using sharp::test::Scratch;

namespace {

std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out(1);
  for (char c : row) {
    if (c == ',')
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

}  // namespace

TEST_CASE("divergence.csv has every cell comparison in document order") {
  const Scratch scratch("csv-divergence");
  sharp::report::write_csv(sample_document(), scratch.path(""));
  const auto r = lines(read_file(scratch.path("divergence.csv")));
  REQUIRE(r.size() == 5);
  CHECK(r[0] ==
        "a,b,kind,name,cell,unit,lsb,max_abs,max_lsb,rms,rms_lsb,time_of_max_s,first_beyond_s,tolerance_lsb,"
        "pass,exception");
  CHECK(r[1] == "float,fixed,cell,IPHCOM,12,deg,0.01098,0.01,0.91,0.004,0.36,3.2,,4,true,");
  CHECK(r[3] == "fixed,1819,cell,IDELCS,47,deg,0.01654,0,0,0,0,,,0,true,");
  CHECK(r[4] ==
        "fixed,1819,cell,IPHCOM,12,deg,0.01098,0.01098,1,0.001,0.09,7.5,7.5,0,true,"
        "LATINT rounds its quotient on the 1819A (docs/routines.md)");
}

TEST_CASE("the other tables are written one row per entry") {
  const Scratch scratch("csv-tables");
  sharp::report::write_csv(sample_document(), scratch.path(""));
  const auto trajectory = lines(read_file(scratch.path("trajectory_divergence.csv")));
  REQUIRE(trajectory.size() == 3);
  CHECK(trajectory[0] == "a,b,name,unit,max_abs,rms,time_of_max_s,tolerance,first_beyond_s,pass");
  CHECK(trajectory[2] == "float,fixed,phi,deg,0.05,0.01,10,0.1,,true");
  const auto overflows = lines(read_file(scratch.path("overflows.csv")));
  REQUIRE(overflows.size() == 4);
  CHECK(overflows[0] ==
        "config,run,source,routine,cell,where,first_time_s,count,operation,description,explained");
  CHECK(overflows[3] == "1819,lockstep,emulator,INTEGC,IDZG5,avionics-1819/integc.s:31,2.5,1,add,ADD overflow,");
  const auto core = lines(read_file(scratch.path("core.csv")));
  REQUIRE(core.size() == 6);
  CHECK(core[0] == "record,bank,name,entry,code,constant,data,common,words,bank_words");
  CHECK(core[1] == "bank,1,,,300,20,700,0,1020,4096");
  CHECK(core[2] == "bank,2,,,100,4,20,20,144,4096");
  CHECK(core[5] == "routine,2,INTEGG,022000,60,4,8,,72,4096");
  const auto cycles = lines(read_file(scratch.path("cycles.csv")));
  REQUIRE(cycles.size() == 7);
  CHECK(cycles[0] ==
        "config,measured,scope,name,calls,min_us,mean_us,max_us,worst_frame,worst_time_s,frame_budget_us");
  CHECK(cycles[1] == "1819,true,frame,,,900,950,1010,17,0.85,50000");
  CHECK(cycles[2] == "1819,true,routine,LATINT,600,62,64,70,,,50000");
  CHECK(cycles[5] == "fixed,false,frame,,,880,940,1000,17,0.85,50000");
}

TEST_CASE("trajectories.csv has the time and one column per variable and configuration, exactly") {
  const auto doc = sample_document(100);
  const Scratch scratch("csv-trajectories");
  sharp::report::write_csv(doc, scratch.path(""));
  const auto r = lines(read_file(scratch.path("trajectories.csv")));
  REQUIRE(r.size() == 101);
  CHECK(r[0] ==
        "time_s,theta/float [deg],theta/fixed [deg],theta/1819 [deg],phi/float [deg],phi/fixed [deg],"
        "phi/1819 [deg],h/float [ft],h/fixed [ft],h/1819 [ft]");
  const auto row = fields(r[38]);
  REQUIRE(row.size() == 10);
  CHECK(std::stod(row[0]) == doc["trajectories"]["time_s"][37].get<double>());
  CHECK(std::stod(row[1]) == doc["trajectories"]["variables"][0]["series"]["float"][37].get<double>());
  CHECK(std::stod(row[8]) == doc["trajectories"]["variables"][2]["series"]["fixed"][37].get<double>());
}

TEST_CASE("names are quoted, nulls are empty fields, empty tables keep their header") {
  const Scratch scratch("csv-awkward");
  sharp::report::write_csv(awkward_document(), scratch.path(""));
  const auto divergence = lines(read_file(scratch.path("divergence.csv")));
  CHECK(divergence[4] ==
        "fixed,\"a<b>&\"\"c',d\",cell,I<PH>COM,,deg,0.01098,0.01098,1,0.001,0.09,7.5,7.5,0,false,");
  CHECK(lines(read_file(scratch.path("overflows.csv"))).size() == 1);
  CHECK(lines(read_file(scratch.path("core.csv"))).size() == 1);
  const auto trajectories = lines(read_file(scratch.path("trajectories.csv")));
  CHECK(trajectories[0] ==
        "time_s,<theta>/float [deg],<theta>/fixed [deg],\"<theta>/a<b>&\"\"c',d [deg]\","
        "phi/float [deg],phi/fixed [deg],h/float [ft],h/fixed [ft]");
  CHECK(fields(trajectories[6])[1].empty());  // the gap in theta/float at frame 5
  CHECK_FALSE(fields(trajectories[7])[1].empty());
}

TEST_CASE("a folder that cannot be written is named") {
  const Scratch scratch("csv-missing");
  const auto missing = scratch.path("no/such/folder");
  CHECK_THROWS_WITH(sharp::report::write_csv(sample_document(2), missing),
                    Catch::Contains("cannot write " + (missing / "divergence.csv").string()));
}
