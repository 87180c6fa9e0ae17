// The PRNT 3 print-out format.
#include <catch2/catch.hpp>

#include "aircraft/core/printout.hpp"
#include "aircraft/core/trim.hpp"

using namespace sharp::aircraft;

TEST_CASE("numbers print in the report's FORTRAN E format", "[printout]") {
  CHECK(fortran_e(122.9) == "0.1229E 03");
  CHECK(fortran_e(-8.26) == "-0.8260E 01");
  CHECK(fortran_e(0.05) == "0.5000E-01");
  CHECK(fortran_e(0) == "0.0000");
  CHECK(fortran_e(1e-18) == "0.0000");
  CHECK(fortran_e(99999.9) == "0.1000E 06");
  CHECK(fortran_e(32680) == "0.3268E 05");
}

TEST_CASE("the initial-condition print-out carries the report's fields", "[printout]") {
  const AircraftConfig config;
  const AircraftModel model(config);
  TrimRequest r;
  r.veq_kt = 72.15;
  r.height_ft = 632;
  r.gamma_deg = -6;
  r.flaps_deg = 40;
  const TrimResult t = trim(model, r);
  const std::string p = initial_condition_printout(model, t.state, t.evaluation, t.air);
  CHECK_THAT(p, Catch::StartsWith("C-8 INITIAL CONDITION PRINTOUT"));
  for (const char* field : {"XIXX =  0.2763E 06", "XIXZ =  0.2950E 05", "WAIT =  0.3268E 05", "AREA =  0.9450E 03",
                            "GAMV = -0.6000E 01", "HR   =  0.6320E 03", "VEQ  =  0.7215E 02", "CL   =  0.19",
                            "CD   =  0.30", "ALFA = -0.22", "DELTRIM = 0.05", "RPMP = 100"}) {
    CAPTURE(field);
    CHECK_THAT(p, Catch::Contains(field));
  }
}
