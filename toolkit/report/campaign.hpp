#pragma once
// The HTML page of a Monte Carlo campaign (`sharp montecarlo --html`, docs/montecarlo.md): its facts,
// the statistics of both estimators, each variable's mean +- sigma band along the points per
// configuration, and the touchdown scatter. Built on the comparison report's page frame and charts,
// so it carries the same self-check (docs/reports.md).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "report/table.hpp"

namespace sharp::report {

// One configuration's band: at each point, its nominal (undispersed) value and the runs' mean and
// sigma; NaN where no run, or not the nominal one, reached the point.
struct Band {
  std::string config;
  std::vector<double> nominal, mean, sigma;
};

struct BandChart {
  std::string variable;
  std::string unit;
  std::string axis_label;  // of the points: "time (s)" or "x (ft)"
  std::vector<double> points;
  std::vector<Band> bands;  // in the order of the configurations
};

struct TouchdownPoint {
  std::size_t config = 0;  // index into CampaignPage::configs
  std::uint64_t run = 0;
  double x_ft = 0, y_ft = 0;
};

struct CampaignPage {
  std::string title;
  std::vector<std::pair<std::string, std::string>> facts;
  Table statistics{{}};
  std::vector<std::string> configs;
  std::vector<BandChart> bands;
  std::vector<TouchdownPoint> touchdowns;
  std::string touchdown_note;  // which runs the scatter shows
};

// One <svg class="plot">: the band, the mean and the nominal of every configuration.
std::string band_chart(const BandChart& c);
// One <svg class="plot">: every touchdown, x along the runway against y, coloured by configuration.
std::string touchdown_chart(const std::vector<std::string>& configs, const std::vector<TouchdownPoint>& points);

std::string campaign_html(const CampaignPage& page);

}  // namespace sharp::report
