// The self-contained HTML page: inline CSS, inline SVG, one small inline script that checks the page
// drew its plots and records the result in the DOM (docs/reports.md). No external resource.

#include <algorithm>

#include <fmt/format.h>

#include "report/charts.hpp"
#include "report/document.hpp"
#include "report/markup.hpp"
#include "report/numbers.hpp"
#include "report/page.hpp"
#include "report/render.hpp"
#include "report/sections.hpp"

namespace sharp::report {
namespace {

// Cells shown before the rest of the divergence table folds away (every failure is always shown).
constexpr std::size_t open_cell_rows = 20;

constexpr const char* style = R"css(
body{font:14px/1.4 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:#1a1a1a}
body{margin:0 auto;max-width:1100px;padding:0 16px 48px}
h1{font-size:22px;margin:20px 0 4px}
h2{font-size:18px;margin:32px 0 8px;border-bottom:1px solid #ccc;padding-bottom:4px}
h3{font-size:15px;margin:20px 0 6px}
nav a{margin-right:12px}
table{border-collapse:collapse;margin:8px 0;font-variant-numeric:tabular-nums}
th,td{padding:2px 8px;border-bottom:1px solid #e3e3e3;text-align:left;vertical-align:top}
th{background:#f2f2f2;font-weight:600}
td.num,th.num{text-align:right;white-space:nowrap}
tr.alert td{background:#fde4e1}
dl.facts{display:grid;grid-template-columns:max-content auto;gap:2px 16px}
dl.facts dt{font-weight:600}
dl.facts dd{margin:0}
.verdict{display:inline-block;font-weight:700;padding:4px 12px;border-radius:4px;color:#fff}
.verdict.pass{background:#1b7f3b}
.verdict.fail{background:#b3261e}
.none{color:#555;font-style:italic}
ol.notes{font-size:13px;color:#333}
svg.plot{display:block;max-width:100%;height:auto;margin:6px 0 14px}
svg.plot text{font-size:11px;fill:#333;font-family:inherit}
svg.plot text.alert{fill:#b3261e;font-weight:600}
svg.plot .frame{fill:none;stroke:#999}
svg.plot .grid{stroke:#e6e6e6}
svg.plot .axis-label{font-size:12px;fill:#111}
svg.plot .whisker{stroke:#222;stroke-width:1.2}
svg.plot .marker{stroke:#b3261e;stroke-width:1.5;stroke-dasharray:5 3}
svg.plot .marker-label{fill:#b3261e}
.seg-code{fill:#0072B2}
.seg-constant{fill:#E69F00}
.seg-data{fill:#009E73}
.seg-common{fill:#CC79A7}
.seg-mean{fill:#56B4E9}
)css";

// The self-check: any script error marks the page; on load, count the plots that drew a mark.
constexpr const char* error_hook = R"js(window.onerror=function(message){
(document.body||document.documentElement).dataset.status="error: "+message;
};)js";
constexpr const char* plot_check = R"js(window.addEventListener("load",function(){
var drawn=0;
document.querySelectorAll("svg.plot").forEach(function(svg){
var marks=svg.querySelectorAll(".data");
for(var i=0;i<marks.length;++i){var box=marks[i].getBBox();if(box.width>0||box.height>0){++drawn;break;}}
});
document.body.dataset.plots=String(drawn);
if(document.body.dataset.status==="loading")document.body.dataset.status="ok";
});)js";

}  // namespace

std::string html_table(const Table& t, std::size_t first, std::size_t last) {
  std::string out = "<table><thead><tr>";
  for (const auto& c : t.columns)
    out += fmt::format("<th{}>{}</th>", c.numeric ? R"( class="num")" : "", escape(c.header));
  out += "</tr></thead><tbody>\n";
  for (std::size_t r = first; r < std::min(last, t.rows.size()); ++r) {
    const auto& row = t.rows[r];
    out += row.alert ? R"(<tr class="alert">)" : "<tr>";
    for (std::size_t i = 0; i < row.cells.size(); ++i)
      out +=
          fmt::format("<td{}>{}</td>", t.columns[i].numeric ? R"( class="num")" : "", escape(row.cells[i]));
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string page_open(const std::string& title, const std::vector<std::pair<std::string, std::string>>& nav) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + escape(title) + "</title>\n<style>" + style + "</style>\n";
  page += std::string("<script>") + error_hook + "</script>\n</head>\n";
  page += "<body data-status=\"loading\" data-plots=\"0\">\n<header>\n<h1>" + escape(title) + "</h1>\n<nav>";
  for (const auto& [id, name] : nav) page += fmt::format(R"(<a href="#{}">{}</a>)", id, name);
  return page + "</nav>\n</header>\n<main>\n";
}

std::string page_close() { return "</main>\n<script>" + std::string(plot_check) + "</script>\n</body>\n</html>\n"; }

namespace {

std::string notes_list(const Table& t) {
  if (t.notes.empty()) return "";
  std::string out = R"(<ol class="notes">)";
  for (const auto& n : t.notes) out += "<li>" + escape(n) + "</li>";
  return out + "</ol>\n";
}

std::string none(const std::string& what) { return R"(<p class="none">)" + escape(what) + "</p>\n"; }

std::string summary(const Document& d) {
  std::string out = R"(<dl class="facts">)";
  for (const auto& [label, value] : scenario_facts(d))
    out += "<dt>" + escape(label) + "</dt><dd>" + escape(value) + "</dd>";
  out += "</dl>\n<h3>Configurations</h3>\n" + html_table(configs_table(d));
  out += fmt::format(R"(<h3>Verdict</h3><p><span class="verdict {}">{}</span></p>)",
                     d.verdict.pass ? "pass" : "fail", d.verdict.pass ? "PASS" : "FAIL") +
         "\n";
  if (!d.verdict.failures.empty()) {
    out += "<ul>";
    for (const auto& f : d.verdict.failures) out += "<li>" + escape(f) + "</li>";
    out += "</ul>\n";
  }
  return out;
}

std::string cell_divergence(const Document& d) {
  if (d.divergence.empty()) return none("No STL cell was compared.");
  std::string out = html_table(pair_summary_table(d));
  const auto rows = worst_cells_first(d);
  const auto open = std::min(rows.size(), std::max(open_cell_rows, failing_cells(d)));
  const auto table = cell_divergence_table(d, rows);
  out += "<h3>Worst cells</h3>\n" + html_table(table, 0, open);
  if (open < rows.size())
    out += fmt::format("<details><summary>The other {} cells</summary>\n", rows.size() - open) +
           html_table(table, open) + "</details>\n";
  return out + notes_list(table);
}

std::string trajectory_divergence(const Document& d) {
  if (d.trajectory_divergence.empty()) return none("No trajectory variable was compared.");
  return html_table(trajectory_divergence_table(d));
}

std::string navigation_error(const Document& d) {
  if (!d.navigation) return none("The program has no navigation estimate (IXNAV IYNAV IHNAV).");
  std::string out = fmt::format("<p>Estimate minus truth from {} s of the operate run.</p>\n",
                                Clock(d.scenario.frame_s)(d.navigation->from_s)) +
                    html_table(navigation_error_table(d, *d.navigation));
  if (const auto switches = navaid_switch_table(d, *d.navigation))
    out += "<p>Navaid switch-overs (INAVSL): the horizontal estimate's transient.</p>\n" + html_table(*switches);
  return out;
}

std::string overflows(const Document& d) {
  if (d.overflows.empty()) return none("No overflow was traced.");
  const auto groups = overflow_group_table(d, overflow_groups(d));
  return html_table(groups) + notes_list(groups) +
         fmt::format("<details><summary>All {} overflow sites</summary>\n", d.overflows.size()) +
         html_table(overflow_site_table(d)) + "</details>\n";
}

std::string core(const Document& d) {
  if (!d.core) return none("No configuration was assembled for the 1819A.");
  std::string out = html_table(core_bank_table(*d.core));
  for (const auto& bank : d.core->banks)
    out += fmt::format("<h3>Bank {}</h3>\n", bank.bank) + core_bank_chart(*d.core, bank);
  return out + "<h3>Routines</h3>\n" + html_table(core_routine_table(*d.core));
}

std::string cycles(const Document& d) {
  const auto& c = d.cycles;
  if (c.configs.empty()) return none("No configuration was timed.");
  std::string out = fmt::format("<p>Frame budget {}.</p>\n", frame_budget(c));
  out += html_table(frame_cycles_table(d)) + frame_cycles_chart(c);
  for (const auto& config : c.configs) {
    if (config.routines.empty()) continue;
    out += fmt::format("<h3>Routines, configuration {}: {}</h3>\n", escape(config.config),
                       escape(timing_basis(config)));
    out += routine_cycles_chart(config) + html_table(routine_cycles_table(c, config));
  }
  return out;
}

std::string trajectories(const Document& d) {
  if (d.trajectories.variables.empty()) return none("No trajectory was recorded.");
  std::string out;
  for (const auto& v : d.trajectories.variables)
    out += "<h3>" + escape(v.name) + "</h3>\n" + trajectory_plot(d, v);
  return out;
}

// The page's sections, in order: anchor, heading, content.
struct Section {
  const char* id;
  const char* title;
  std::string (*render)(const Document&);
};
constexpr Section sections[] = {{"summary", "Summary", summary},
                                {"divergence", "Divergence per STL cell", cell_divergence},
                                {"trajectory-divergence", "Trajectory divergence", trajectory_divergence},
                                {"navigation-error", "Navigation error", navigation_error},
                                {"overflows", "Overflows", overflows},
                                {"core", "Core size", core},
                                {"cycles", "Cycles", cycles},
                                {"trajectories", "Trajectories", trajectories}};

}  // namespace

std::string render_html(const Document& d) {
  std::vector<std::pair<std::string, std::string>> nav;
  for (const auto& s : sections) nav.emplace_back(s.id, s.title);
  std::string page = page_open(fmt::format("SHARP comparison: {}", d.scenario.name), nav);
  for (const auto& s : sections)
    page += fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n{}</section>\n", s.id, s.title, s.render(d));
  return page + page_close();
}

}  // namespace sharp::report
