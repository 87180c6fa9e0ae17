#include "report/charts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "report/campaign.hpp"
#include "report/downsample.hpp"
#include "report/markup.hpp"
#include "report/numbers.hpp"

namespace sharp::report {
namespace {

constexpr double chart_width = 760;
constexpr double char_width = 6.6;  // of the 11 px chart font, for laying out labels

// Colour-blind-safe colours (Okabe and Ito), and strokes that keep coinciding lines apart: the first
// configuration is drawn widest, later ones narrower and dashed on top of it.
struct LineStyle {
  const char* colour;
  const char* width;
  const char* dash;
};
constexpr std::array<LineStyle, 6> line_styles{{{"#0072B2", "3", ""},
                                                {"#D55E00", "1.8", "7 3"},
                                                {"#009E73", "1.4", "2 2"},
                                                {"#CC79A7", "1.4", "9 3 2 3"},
                                                {"#E69F00", "1.4", "4 4"},
                                                {"#000000", "1", ""}}};

std::string stroke(std::size_t config) {
  const auto& s = line_styles[config % line_styles.size()];
  return fmt::format(R"(stroke="{}" stroke-width="{}"{})", s.colour, s.width,
                     *s.dash ? fmt::format(R"( stroke-dasharray="{}")", s.dash) : "");
}

// Maps a value interval onto a pixel interval.
class Scale {
 public:
  Scale(double lo, double hi, double from_px, double to_px) : lo_(lo), hi_(hi), from_(from_px), to_(to_px) {}
  double operator()(double x) const {
    return hi_ == lo_ ? from_ : from_ + (x - lo_) / (hi_ - lo_) * (to_ - from_);
  }

 private:
  double lo_, hi_, from_, to_;
};

std::string open_svg(double height, const std::string& title) {
  return fmt::format(R"(<svg class="plot" viewBox="0 0 {0} {1}" width="{0}" height="{1}" role="img">)"
                     "<title>{2}</title>",
                     px(chart_width), px(height), escape(title)) +
         "\n";
}

std::string text(double x, double y, const char* anchor, const std::string& content, const char* css = "") {
  return fmt::format(R"(<text x="{}" y="{}" text-anchor="{}"{}>{}</text>)", px(x), px(y), anchor,
                     *css ? fmt::format(R"( class="{}")", css) : "", escape(content));
}

std::string line(double x1, double y1, double x2, double y2, const char* css) {
  return fmt::format(R"(<line class="{}" x1="{}" y1="{}" x2="{}" y2="{}"/>)", css, px(x1), px(y1), px(x2),
                     px(y2));
}

// ---- trajectory plots ------------------------------------------------------------------------------

constexpr double plot_left = 70, plot_top = 34, plot_height = 240;
constexpr double plot_right = plot_left + double(plot_columns);
constexpr double plot_bottom = plot_top + plot_height;
constexpr double trajectory_height = plot_bottom + 46;

std::optional<std::pair<double, double>> value_range(const Variable& v) {
  std::optional<std::pair<double, double>> range;
  for (const auto& s : v.series)
    for (const auto& x : s.values)
      if (x)
        range =
            range ? std::pair{std::min(range->first, *x), std::max(range->second, *x)} : std::pair{*x, *x};
  return range;
}

std::string series_path(const std::vector<Polyline>& lines, const Scale& x, const Scale& y,
                        std::size_t config) {
  std::string d, dots;
  for (const auto& l : lines) {
    if (l.size() == 1) {  // a lone sample has no line to draw: mark it
      dots += fmt::format(R"(<circle class="data" cx="{}" cy="{}" r="2" fill="{}"/>)", px(x(l[0].t)),
                          px(y(l[0].v)), line_styles[config % line_styles.size()].colour);
      continue;
    }
    d += fmt::format("M{} {}L", px(x(l[0].t)), px(y(l[0].v)));
    for (std::size_t i = 1; i < l.size(); ++i)
      d += fmt::format("{}{} {}", i > 1 ? " " : "", px(x(l[i].t)), px(y(l[i].v)));
  }
  if (d.empty()) return dots;
  return fmt::format(R"(<path class="data" fill="none" {} d="{}"/>)", stroke(config), d) + dots + "\n";
}

std::string legend(const Document& d, const Variable& v) {
  std::string out = R"(<g class="legend">)";
  double x = plot_left;
  for (const auto& s : v.series) {
    const auto& name = d.configs[s.config].name;
    out += fmt::format(R"(<line x1="{}" y1="16" x2="{}" y2="16" {}/>)", px(x), px(x + 24), stroke(s.config));
    out += text(x + 30, 20, "start", name);
    x += 46 + char_width * double(name.size());
  }
  return out + "</g>\n";
}

std::string time_axis(const std::vector<double>& time, const Scale& x) {
  const auto ticks = nice_ticks(time.front(), time.back(), 10);
  std::string out;
  for (double t : ticks.values) {
    if (t < time.front() - 1e-9 * ticks.step || t > time.back() + 1e-9 * ticks.step) continue;
    out += line(x(t), plot_top, x(t), plot_bottom, "grid");
    out += text(x(t), plot_bottom + 16, "middle", ticks.label(t));
  }
  return out + text((plot_left + plot_right) / 2, plot_bottom + 36, "middle", "time (s)", "axis-label") +
         "\n";
}

std::string value_axis(const Ticks& ticks, const Scale& y, const std::string& label) {
  std::string out;
  for (double v : ticks.values) {
    out += line(plot_left, y(v), plot_right, y(v), "grid");
    out += text(plot_left - 6, y(v) + 4, "end", ticks.label(v));
  }
  const double mid = (plot_top + plot_bottom) / 2;
  return out +
         fmt::format(R"svg(<text class="axis-label" x="14" y="{0}" text-anchor="middle" )svg"
                     R"svg(transform="rotate(-90 14 {0})">{1}</text>)svg",
                     px(mid), escape(label)) +
         "\n";
}

// ---- bar charts ------------------------------------------------------------------------------------

struct Segment {
  double from = 0;
  double to = 0;
  const char* css = "";
  std::string tip;
};

struct Bar {
  std::string label;
  std::vector<Segment> segments;
  std::optional<std::pair<double, double>> whisker;  // min..max
  std::string note;                                  // the figure written after the bar
  bool alert = false;
};

struct Marker {
  double at = 0;
  std::string label;
};

struct LegendEntry {
  const char* css;
  const char* name;
};

struct BarChart {
  std::string title;
  std::string axis_label;
  double axis_max = 0;
  std::vector<Bar> bars;
  std::optional<Marker> marker;
  std::vector<LegendEntry> legend;
};

constexpr double bar_top = 30, bar_pitch = 22, bar_thickness = 14, note_width = 150;

std::string bar_legend(const BarChart& c, double left) {
  std::string out = R"(<g class="legend">)";
  double x = left;
  for (const auto& e : c.legend) {
    out += fmt::format(R"(<rect class="{}" x="{}" y="9" width="12" height="12"/>)", e.css, px(x));
    out += text(x + 17, 20, "start", e.name);
    x += 30 + char_width * double(std::string_view(e.name).size());
  }
  return out + "</g>\n";
}

std::string draw_bar(const Bar& b, double y, const Scale& x, double left) {
  std::string out = text(left - 8, y + bar_thickness - 3, "end", b.label, b.alert ? "alert" : "");
  for (const auto& s : b.segments) {
    if (s.to <= s.from) continue;
    // At least a pixel wide, so a small routine in a large bank still shows.
    const double width = std::max(1.0, x(s.to) - x(s.from));
    out +=
        fmt::format(R"(<rect class="data {}" x="{}" y="{}" width="{}" height="{}"><title>{}</title></rect>)",
                    s.css, px(x(s.from)), px(y), px(width), px(bar_thickness), escape(s.tip));
  }
  if (b.whisker) {
    const double mid = y + bar_thickness / 2;
    out += line(x(b.whisker->first), mid, x(b.whisker->second), mid, "whisker");
    for (double at : {b.whisker->first, b.whisker->second})
      out += line(x(at), y + 2, x(at), y + bar_thickness - 2, "whisker");
  }
  return out + "\n";
}

std::string render(const BarChart& c) {
  std::size_t longest = 0;
  for (const auto& b : c.bars) longest = std::max(longest, b.label.size());
  const double left = std::clamp(char_width * double(longest) + 16, 60.0, 220.0);
  const double right = chart_width - note_width;
  const double bottom = bar_top + bar_pitch * double(c.bars.size());
  const double height = bottom + 44;
  const auto ticks = nice_ticks(0, c.axis_max > 0 ? c.axis_max : 1, 6);
  const Scale x(0, ticks.hi, left, right);

  std::string out = open_svg(height, c.title);
  for (double v : ticks.values) {
    out += line(x(v), bar_top - 4, x(v), bottom, "grid");
    out += text(x(v), bottom + 16, "middle", ticks.label(v));
  }
  out += text((left + right) / 2, bottom + 36, "middle", c.axis_label, "axis-label") + "\n";
  out += bar_legend(c, left);
  for (std::size_t i = 0; i < c.bars.size(); ++i) {
    const double y = bar_top + bar_pitch * double(i) + (bar_pitch - bar_thickness) / 2;
    out += draw_bar(c.bars[i], y, x, left);
    out += text(right + 8, y + bar_thickness - 3, "start", c.bars[i].note, c.bars[i].alert ? "alert" : "");
  }
  if (c.marker) {
    out += line(x(c.marker->at), bar_top - 4, x(c.marker->at), bottom, "marker");
    out += text(x(c.marker->at), bar_top - 8, "middle", c.marker->label, "marker-label");
  }
  return out + "</svg>\n";
}

// Code, constant, data and common words stacked.
std::vector<Segment> words(const std::string& what, std::int64_t code, std::int64_t constant,
                           std::int64_t data, std::int64_t common) {
  std::vector<Segment> out;
  double from = 0;
  for (const auto& [n, css, kind] :
       {std::tuple{code, "seg-code", "code"}, std::tuple{constant, "seg-constant", "constant"},
        std::tuple{data, "seg-data", "data"}, std::tuple{common, "seg-common", "STL common"}}) {
    out.push_back({from, from + double(n), css, fmt::format("{}: {} {} words", what, n, kind)});
    from += double(n);
  }
  return out;
}

Bar timing_bar(const std::string& label, const Timing& t, std::string note) {
  return {label,
          {{0, t.mean_us, "seg-mean",
            fmt::format("{}: min {} us, mean {} us, max {} us", label, fixed(t.min_us, 1),
                        fixed(t.mean_us, 1), fixed(t.max_us, 1))}},
          std::pair{t.min_us, t.max_us},
          std::move(note)};
}

}  // namespace

std::string trajectory_plot(const Document& d, const Variable& v) {
  const auto& time = d.trajectories.time_s;
  const std::string label = v.unit.empty() ? v.name : fmt::format("{} ({})", v.name, v.unit);
  std::string out = open_svg(trajectory_height, label + " per configuration");
  out += fmt::format(R"(<rect class="frame" x="{}" y="{}" width="{}" height="{}"/>)", px(plot_left),
                     px(plot_top), px(double(plot_columns)), px(plot_height)) +
         "\n";
  const auto range = value_range(v);
  if (time.empty() || !range)
    return out + text((plot_left + plot_right) / 2, (plot_top + plot_bottom) / 2, "middle", "no values") +
           "</svg>\n";

  const auto ticks = nice_ticks(range->first, range->second, 6);
  const Scale y(ticks.lo, ticks.hi, plot_bottom, plot_top);
  const Scale x(time.front(), time.back(), plot_left, plot_right);
  out += time_axis(time, x);
  out += value_axis(ticks, y, label);
  for (const auto& s : v.series) out += series_path(downsample(time, s.values, plot_columns), x, y, s.config);
  return out + legend(d, v) + "</svg>\n";
}

std::string core_bank_chart(const Core& core, const CoreBank& bank) {
  BarChart c{fmt::format("bank {} words against its capacity of {}", bank.bank, core.bank_words),
             "words",
             double(std::max(core.bank_words, bank.used)),
             {},
             Marker{double(core.bank_words), fmt::format("capacity {}", core.bank_words)},
             {{"seg-code", "code"},
              {"seg-constant", "constant"},
              {"seg-data", "data"},
              {"seg-common", "STL common"}}};
  const auto bank_label = fmt::format("bank {}", bank.bank);
  c.bars.push_back(
      {bank_label, words(bank_label, bank.code, bank.constant, bank.data, bank.common), std::nullopt,
       fmt::format("{} used ({})", bank.used, percent(double(bank.used), double(core.bank_words))),
       bank.used > core.bank_words});
  for (const auto& r : core.routines)
    if (r.bank == bank.bank)
      c.bars.push_back({r.name, words(r.name, r.code, r.constant, r.data, 0), std::nullopt,
                        fmt::format("{} words", r.words)});
  return render(c);
}

std::string frame_cycles_chart(const Cycles& cycles) {
  BarChart c{"frame time per configuration against the frame budget",
             "time per frame (us)",
             cycles.frame_budget_us,
             {},
             Marker{cycles.frame_budget_us, fmt::format("budget {} us", exact(cycles.frame_budget_us))},
             {{"seg-mean", "mean"}}};
  for (const auto& cfg : cycles.configs) {
    c.axis_max = std::max(c.axis_max, cfg.frame.max_us);
    auto bar = timing_bar(cfg.config, cfg.frame,
                          fmt::format("max {} us ({})", fixed(cfg.frame.max_us, 1),
                                      percent(cfg.frame.max_us, cycles.frame_budget_us)));
    bar.alert = cfg.frame.max_us > cycles.frame_budget_us;
    c.bars.push_back(std::move(bar));
  }
  return render(c);
}

std::string routine_cycles_chart(const ConfigCycles& config) {
  BarChart c{fmt::format("time per call of each routine, configuration {}", config.config),
             "time per call (us)",
             0,
             {},
             std::nullopt,
             {{"seg-mean", "mean"}}};
  for (const auto& r : config.routines) {
    c.axis_max = std::max(c.axis_max, r.max_us);
    c.bars.push_back(timing_bar(r.name, r, fmt::format("max {} us", fixed(r.max_us, 1))));
  }
  return render(c);
}

}  // namespace sharp::report

// ---- campaign charts (report/campaign.hpp) ---------------------------------------------------------

namespace sharp::report {
namespace {

constexpr double campaign_height = plot_bottom + 46;

// Stretches of consecutive finite values, as index ranges [first, last).
std::vector<std::pair<std::size_t, std::size_t>> finite_runs(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < a.size();) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < a.size() && std::isfinite(a[j]) && std::isfinite(b[j])) ++j;
    out.emplace_back(i, j);
    i = j;
  }
  return out;
}

std::string names_legend(const std::vector<std::string>& names) {
  std::string out = R"(<g class="legend">)";
  double x = plot_left;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += fmt::format(R"(<line x1="{}" y1="16" x2="{}" y2="16" {}/>)", px(x), px(x + 24), stroke(i));
    out += text(x + 30, 20, "start", names[i]);
    x += 46 + char_width * double(names[i].size());
  }
  return out + "</g>\n";
}

std::string x_axis(const Ticks& ticks, const Scale& x, const std::string& label) {
  std::string out;
  for (double t : ticks.values) {
    out += line(x(t), plot_top, x(t), plot_bottom, "grid");
    out += text(x(t), plot_bottom + 16, "middle", ticks.label(t));
  }
  return out + text((plot_left + plot_right) / 2, plot_bottom + 36, "middle", label, "axis-label") + "\n";
}

std::string frame() {
  return fmt::format(R"(<rect class="frame" x="{}" y="{}" width="{}" height="{}"/>)", px(plot_left), px(plot_top),
                     px(double(plot_columns)), px(plot_height)) +
         "\n";
}

std::string no_values(const std::string& why) {
  return text((plot_left + plot_right) / 2, (plot_top + plot_bottom) / 2, "middle", why) + "</svg>\n";
}

std::optional<std::pair<double, double>> widen(std::optional<std::pair<double, double>> r, double v) {
  if (!std::isfinite(v)) return r;
  return r ? std::pair{std::min(r->first, v), std::max(r->second, v)} : std::pair{v, v};
}

std::string band_marks(const BandChart& c, const Band& b, std::size_t config, const Scale& x, const Scale& y) {
  const char* colour = line_styles[config % line_styles.size()].colour;
  std::vector<double> low(b.mean.size()), high(b.mean.size());
  for (std::size_t i = 0; i < b.mean.size(); ++i) {
    low[i] = b.mean[i] - b.sigma[i];
    high[i] = b.mean[i] + b.sigma[i];
  }
  std::string out;
  for (const auto& [first, last] : finite_runs(low, high)) {
    std::string d = "M", mean;
    for (std::size_t i = first; i < last; ++i) d += fmt::format("{}{} {}", i > first ? " L" : "", px(x(c.points[i])), px(y(high[i])));
    for (std::size_t i = last; i-- > first;) d += fmt::format(" L{} {}", px(x(c.points[i])), px(y(low[i])));
    out += fmt::format(R"(<path class="data band" d="{} Z" fill="{}" fill-opacity="0.18" stroke="none"><title>{} mean +- sigma</title></path>)",
                       d, colour, escape(b.config));
    for (std::size_t i = first; i < last; ++i) {
      mean += fmt::format("{}{} {}", i > first ? " L" : "M", px(x(c.points[i])), px(y(b.mean[i])));
      out += fmt::format(R"(<circle class="data" cx="{}" cy="{}" r="2.5" fill="{}"><title>{} at {}: mean {}, sigma {}</title></circle>)",
                         px(x(c.points[i])), px(y(b.mean[i])), colour, escape(b.config), exact(c.points[i]),
                         exact(b.mean[i]), exact(b.sigma[i]));
    }
    out += fmt::format(R"(<path fill="none" {} d="{}"/>)", stroke(config), mean);
  }
  for (const auto& [first, last] : finite_runs(b.nominal, b.nominal)) {
    std::string d;
    for (std::size_t i = first; i < last; ++i) d += fmt::format("{}{} {}", i > first ? " L" : "M", px(x(c.points[i])), px(y(b.nominal[i])));
    out += fmt::format(R"(<path class="nominal" fill="none" stroke="{}" stroke-width="1" stroke-dasharray="2 3" d="{}"/>)", colour, d);
  }
  return out + "\n";
}

}  // namespace

std::string band_chart(const BandChart& c) {
  const std::string label = c.unit.empty() ? c.variable : fmt::format("{} ({})", c.variable, c.unit);
  std::string out = open_svg(campaign_height, label + ": mean +- sigma per configuration") + frame();
  std::optional<std::pair<double, double>> range;
  for (const Band& b : c.bands)
    for (std::size_t i = 0; i < b.mean.size(); ++i) {
      range = widen(widen(range, b.mean[i] - b.sigma[i]), b.mean[i] + b.sigma[i]);
      range = widen(range, b.nominal[i]);
    }
  if (c.points.empty() || !range) return out + no_values("no run reached a point");
  const auto yticks = nice_ticks(range->first, range->second, 6);
  const auto xticks = nice_ticks(c.points.front(), c.points.back(), 10);
  const Scale y(yticks.lo, yticks.hi, plot_bottom, plot_top);
  const Scale x(xticks.lo, xticks.hi, plot_left, plot_right);
  out += x_axis(xticks, x, c.axis_label) + value_axis(yticks, y, label);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < c.bands.size(); ++i) {
    out += band_marks(c, c.bands[i], i, x, y);
    names.push_back(c.bands[i].config);
  }
  return out + names_legend(names) + "</svg>\n";
}

std::string touchdown_chart(const std::vector<std::string>& configs, const std::vector<TouchdownPoint>& points) {
  std::string out = open_svg(campaign_height, "touchdown points, every configuration") + frame();
  std::optional<std::pair<double, double>> xs, ys;
  for (const TouchdownPoint& p : points) {
    xs = widen(xs, p.x_ft);
    ys = widen(ys, p.y_ft);
  }
  if (!xs || !ys) return out + no_values("no run touched down");
  const auto xticks = nice_ticks(xs->first, xs->second, 10);
  const auto yticks = nice_ticks(ys->first, ys->second, 6);
  const Scale x(xticks.lo, xticks.hi, plot_left, plot_right);
  const Scale y(yticks.lo, yticks.hi, plot_bottom, plot_top);
  out += x_axis(xticks, x, "touchdown x along the runway (ft)") + value_axis(yticks, y, "touchdown y (ft)");
  for (const TouchdownPoint& p : points)
    out += fmt::format(R"(<circle class="data" cx="{}" cy="{}" r="2.5" fill="{}" fill-opacity="0.7"><title>run {}, {}: x {} ft, y {} ft</title></circle>)",
                       px(x(p.x_ft)), px(y(p.y_ft)), line_styles[p.config % line_styles.size()].colour, p.run,
                       escape(configs.at(p.config)), exact(p.x_ft), exact(p.y_ft)) +
           "\n";
  return out + names_legend(configs) + "</svg>\n";
}

}  // namespace sharp::report
