// TRIM: the calibration targets (Table 4.2 and the approach print-out of Tables 4.1/4.3), the
// lateral trims, and clear errors for requests that describe no flight state.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "aircraft/core/calibrate/targets.hpp"
#include "aircraft/core/trim.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

using namespace sharp::aircraft;
namespace cal = sharp::aircraft::calibration;

namespace {

AircraftModel model(bool blade_stop) {
  AircraftConfig c;
  c.blade_stop = blade_stop;
  return AircraftModel(c);
}

TrimRequest request(double veq, double h, double gamma, double flaps) {
  TrimRequest r;
  r.veq_kt = veq;
  r.height_ft = h;
  r.gamma_deg = gamma;
  r.flaps_deg = flaps;
  return r;
}

}  // namespace

TEST_CASE("the trim rows of Table 4.2 are reproduced within the calibration tolerances", "[trim]") {
  for (const cal::TrimRow& row : cal::kTable42) {
    CAPTURE(row.veq_kt, row.height_ft, row.gamma_deg, row.flaps_deg);
    const TrimResult t = trim(AircraftModel(cal::configuration(row)), cal::trim_request(row));
    CHECK(t.converged);
    CHECK(t.theta_deg == Approx(row.theta_deg).margin(cal::kThetaToleranceDeg));
    CHECK(t.pclp_deg == Approx(row.pclp_deg).margin(cal::kPclpToleranceDeg));
    CHECK(t.deltrim_rad == Approx(row.deltrim_rad).margin(cal::kDeltrimToleranceRad));
    CHECK(t.residual.head<3>().cwiseAbs().maxCoeff() < 1e-9);  // ft/s^2
    CHECK(t.residual.tail<3>().cwiseAbs().maxCoeff() < 1e-10);  // rad/s^2
    CHECK(t.iterations < 15);
  }
}

TEST_CASE("the approach print-out of Tables 4.1 and 4.3 is reproduced", "[trim]") {
  const cal::ApproachPrintout& p = cal::kApproach;
  const TrimResult t = trim(model(true), request(p.veq_kt, p.height_ft, p.gamma_deg, p.flaps_deg));
  const AeroCoefficients& c = t.evaluation.aero.coefficients;
  CHECK(c.lift == Approx(p.cl).margin(0.02));
  CHECK(c.drag == Approx(p.cd).margin(0.01));
  CHECK(t.alpha_deg == Approx(p.alpha_deg).margin(0.15));
  CHECK(t.state.engines[0].thrust_lb == Approx(p.thrust_lb).margin(15));
  CHECK(t.state.engines[1].thrust_lb == t.state.engines[0].thrust_lb);
  CHECK(t.state.engines[0].rpm == Approx(p.rpm).margin(5));
  CHECK(c.thrust == Approx(0.0984).margin(0.002));  // CT
  CHECK(t.true_airspeed_fps == Approx(122.9).margin(0.1));
  // Body velocities UB, WB of the print-out.
  CHECK(t.state.body.x[3] == Approx(122.9).margin(0.2));
  CHECK(t.state.body.x[5] == Approx(-4.85).margin(0.15));
}

TEST_CASE("the lateral trims balance the propeller torque, and a crosswind is flown crabbed", "[trim]") {
  const TrimResult calm = trim(model(true), request(72.15, 600, -6, 40));
  // Both propellers turn the same way: their torque needs a little aileron, and a little rudder
  // and bank for the aileron's yaw.
  CHECK(calm.delatt_rad > 0.001);
  CHECK(calm.delatt_rad < 0.05);
  CHECK(std::abs(calm.dptrim_rad) > 1e-4);
  CHECK(std::abs(calm.phi_deg) < 1);
  CHECK(std::abs(calm.beta_deg) < 0.01);
  // A steady crosswind: the trim holds the heading along the air path, so the aircraft crabs.
  TrimRequest r = request(72.15, 600, -6, 40);
  r.wind_fps = Eigen::Vector3d(0, -15, 0);
  const TrimResult windy = trim(model(true), r);
  CHECK(windy.residual.cwiseAbs().maxCoeff() < 1e-9);
  CHECK(windy.theta_deg == Approx(calm.theta_deg).margin(1e-6));
  CHECK(windy.delatt_rad == Approx(calm.delatt_rad).margin(1e-9));
  const Eigen::Vector3d ground = windy.state.body.attitude() * Eigen::Vector3d(windy.state.body.velocity());
  CHECK(deg(std::atan2(ground.y(), ground.x())) == Approx(deg(std::atan2(-15, 122.9 * std::cos(rad(6))))).margin(0.01));
}

// Tables 4.5/4.6: PSIIC 62.7 with GAMHIC -2.7, the air path 2.7 deg left of the nose.
TEST_CASE("GAMHIC turns the air path from the heading: a steady sideslip along PSIIC + GAMHIC", "[trim]") {
  TrimRequest r = request(72.05, 2100, 0, 40);
  r.psi_deg = 62.7;
  r.gamma_h_deg = -2.7;
  const TrimResult t = trim(model(true), r);
  CHECK(t.residual.cwiseAbs().maxCoeff() < 1e-9);
  const Eigen::Vector3d ground = t.state.body.attitude() * Eigen::Vector3d(t.state.body.velocity());
  CHECK(deg(std::atan2(ground.y(), ground.x())) == Approx(60.0).margin(1e-9));
  // The relative wind from the left of the nose: a negative sideslip of about the angle, held by bank,
  // aileron and rudder.
  CHECK(t.beta_deg < -2.5);
  CHECK(t.beta_deg > -2.8);
  CHECK(t.phi_deg < 0);
  TrimRequest straight = r;
  straight.gamma_h_deg = 0;
  CHECK(std::abs(trim(model(true), straight).beta_deg) < 0.01);
}

TEST_CASE("trimming is reproducible bit for bit", "[trim]") {
  const TrimResult a = trim(model(true), request(72.05, 2160, 0, 40));
  const TrimResult b = trim(model(true), request(72.05, 2160, 0, 40));
  CHECK(a.state.body.x == b.state.body.x);
  CHECK(a.pclp_deg == b.pclp_deg);
  CHECK(a.deltrim_rad == b.deltrim_rad);
}

TEST_CASE("requests that describe no flight state are clear errors", "[trim]") {
  const AircraftModel m = model(true);
  CHECK_THROWS_WITH(trim(m, request(std::nan(""), 600, -6, 40)), Catch::Contains("NaN"));
  CHECK_THROWS_WITH(trim(m, request(72, 600, -6, 45)), Catch::Contains("flaps 45 deg are outside"));
  CHECK_THROWS_WITH(trim(m, request(72, 600, -6, -1)), Catch::Contains("outside"));
  CHECK_THROWS_WITH(trim(m, request(35, 600, 0, 40)), Catch::Contains("below the stall"));
  CHECK_THROWS_WITH(trim(m, request(0, 600, 0, 40)), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(trim(m, request(72, 3, 0, 40)), Catch::Contains("wheels on the runway"));
  CHECK_THROWS_WITH(trim(m, request(72, 600, 35, 40)), Catch::Contains("flight-path angle"));
  CHECK_THROWS_AS(trim(m, request(72, 600, 0, std::numeric_limits<double>::infinity())), sharp::Error);
  TrimRequest crossed = request(72, 600, -6, 40);
  crossed.limits.pclp_min_deg = 80;
  CHECK_THROWS_WITH(trim(m, crossed), Catch::Contains("lower limit below its upper"));
}

TEST_CASE("a flight state beyond the limits fails to trim with the limit named", "[trim]") {
  // A 10 deg climb at 72 kt with flaps 40 needs more than the full power lever.
  CHECK_THROWS_WITH(trim(model(true), request(72, 600, 10, 40)), Catch::Contains("PCLP"));
  // The report's THETIC limits (+-10 deg) stop a steep glide.
  TrimRequest steep = request(72, 600, -6, 40);
  steep.limits.theta_min_deg = -5;
  CHECK_THROWS_WITH(trim(model(true), steep), Catch::Contains("THETIC"));
  // solve_trim reports the same without throwing.
  const TrimResult t = solve_trim(model(true), steep);
  CHECK_FALSE(t.converged);
  CHECK_THAT(t.failure, Catch::Contains("THETIC"));
}

TEST_CASE("a speed only reachable past the lift peak is reported as below the stall", "[trim]") {
  const double stall = stall_speed_kt(c8a_data(), 0);
  CHECK(stall == Approx(81.4).margin(0.2));  // Fig. 3.4: 105 mph at 41 000 lb, scaled to 32 680 lb
  CHECK_THROWS_WITH(trim(model(false), request(0.8 * stall, 1500, 0, 0)), Catch::Contains("stall"));
}
