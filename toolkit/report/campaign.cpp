#include "report/campaign.hpp"

#include <fmt/format.h>

#include "report/markup.hpp"
#include "report/page.hpp"

namespace sharp::report {

namespace {

std::string facts(const CampaignPage& p) {
  std::string out = R"(<dl class="facts">)";
  for (const auto& [label, value] : p.facts) out += "<dt>" + escape(label) + "</dt><dd>" + escape(value) + "</dd>";
  return out + "</dl>\n";
}

std::string bands(const CampaignPage& p) {
  if (p.bands.empty()) return R"(<p class="none">The campaign keeps no variable at points.</p>)" "\n";
  std::string out =
      "<p>Each configuration's runs: mean (solid, with dots at the points) and mean &plusmn; sigma (shaded), from the "
      "exact estimator; the dotted line is its nominal (undispersed) run.</p>\n";
  for (const BandChart& c : p.bands) out += "<h3>" + escape(c.variable) + "</h3>\n" + band_chart(c);
  return out;
}

std::string touchdowns(const CampaignPage& p) {
  return "<p>" + escape(p.touchdown_note) + "</p>\n" + touchdown_chart(p.configs, p.touchdowns);
}

}  // namespace

std::string campaign_html(const CampaignPage& p) {
  std::string page = page_open(p.title, {{"summary", "Summary"},
                                         {"bands", "Bands along the points"},
                                         {"touchdown", "Touchdown"},
                                         {"statistics", "Statistics"}});
  const auto section = [&](const char* id, const char* title, const std::string& body) {
    page += fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n{}</section>\n", id, title, body);
  };
  section("summary", "Summary", facts(p));
  section("bands", "Bands along the points", bands(p));
  section("touchdown", "Touchdown", touchdowns(p));
  section("statistics", "Statistics", html_table(p.statistics));
  return page + page_close();
}

}  // namespace sharp::report
