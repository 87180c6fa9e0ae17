// The report's CSV files (RFC 4180 quoting, "\n" line ends), one row per document entry in document
// order, numbers written exactly (shortest text that reads back as the same double), empty fields
// for null.

#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "report/document.hpp"
#include "report/numbers.hpp"
#include "report/render.hpp"

namespace sharp::report {
namespace {

std::string csv_quoted(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos &&
      (field.empty() || (field.front() != ' ' && field.back() != ' ')))
    return std::string(field);
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string field(const std::string& s) { return s; }
std::string field(const std::optional<std::string>& s) { return s.value_or(""); }
std::string field(double x) { return exact(x); }
std::string field(const std::optional<double>& x) { return x ? exact(*x) : ""; }
std::string field(std::int64_t n) { return std::to_string(n); }
std::string field(const std::optional<std::int64_t>& n) { return n ? std::to_string(*n) : ""; }
std::string field(bool b) { return b ? "true" : "false"; }

class Csv {
 public:
  explicit Csv(const std::vector<std::string>& header) { line(header); }
  template <class... Fields>
  void row(const Fields&... fields) {
    line({field(fields)...});
  }
  void line(const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0) text_ += ',';
      text_ += csv_quoted(fields[i]);
    }
    text_ += '\n';
  }
  std::string& text() { return text_; }

 private:
  std::string text_;
};

std::string divergence_csv(const Document& d) {
  Csv csv({"a", "b", "kind", "name", "cell", "unit", "lsb", "max_abs", "max_lsb", "rms", "rms_lsb",
           "time_of_max_s", "first_beyond_s", "tolerance_lsb", "pass", "exception"});
  for (const auto& c : d.divergence)
    csv.row(c.a, c.b, c.kind, c.name, c.cell, c.unit, c.lsb, c.max_abs, c.max_lsb, c.rms, c.rms_lsb,
            c.time_of_max_s, c.first_beyond_s, c.tolerance_lsb, c.pass, c.exception);
  return std::move(csv.text());
}

std::string trajectory_divergence_csv(const Document& d) {
  Csv csv(
      {"a", "b", "name", "unit", "max_abs", "rms", "time_of_max_s", "tolerance", "first_beyond_s", "pass"});
  for (const auto& t : d.trajectory_divergence)
    csv.row(t.a, t.b, t.name, t.unit, t.max_abs, t.rms, t.time_of_max_s, t.tolerance, t.first_beyond_s,
            t.pass);
  return std::move(csv.text());
}

std::string overflows_csv(const Document& d) {
  Csv csv({"config", "run", "source", "routine", "cell", "where", "first_time_s", "count", "operation",
           "description", "explained"});
  for (const auto& o : d.overflows)
    csv.row(o.config, o.run, o.source, o.routine, o.cell, o.where, o.first_time_s, o.count, o.operation,
            o.description, o.explained);
  return std::move(csv.text());
}

// Banks and routines in one table: a bank row's words are the bank's used words; only banks have
// common words.
std::string core_csv(const Document& d) {
  Csv csv({"record", "bank", "name", "entry", "code", "constant", "data", "common", "words", "bank_words"});
  const std::optional<std::int64_t> none;
  if (!d.core) return std::move(csv.text());
  const auto& core = *d.core;
  for (const auto& b : core.banks)
    csv.row(std::string("bank"), b.bank, std::string(), std::string(), b.code, b.constant, b.data,
            std::optional(b.common), b.used, core.bank_words);
  for (const auto& r : core.routines)
    csv.row(std::string("routine"), r.bank, r.name, r.entry, r.code, r.constant, r.data, none, r.words,
            core.bank_words);
  return std::move(csv.text());
}

// Per configuration its frame row, then its routine rows.
std::string cycles_csv(const Document& d) {
  Csv csv({"config", "measured", "scope", "name", "calls", "min_us", "mean_us", "max_us", "worst_frame",
           "worst_time_s", "frame_budget_us"});
  const std::optional<std::int64_t> none_count;
  const std::optional<double> none_time;
  for (const auto& c : d.cycles.configs) {
    const auto& f = c.frame;
    csv.row(c.config, c.measured, std::string("frame"), std::string(), none_count, f.min_us, f.mean_us,
            f.max_us, std::optional(f.worst_frame), std::optional(f.worst_time_s), d.cycles.frame_budget_us);
    for (const auto& r : c.routines)
      csv.row(c.config, c.measured, std::string("routine"), r.name, std::optional(r.calls), r.min_us,
              r.mean_us, r.max_us, none_count, none_time, d.cycles.frame_budget_us);
  }
  return std::move(csv.text());
}

// The time and one column per variable and configuration, "name/config [unit]".
std::string trajectories_csv(const Document& d) {
  std::vector<std::string> header{"time_s"};
  std::vector<const Series*> columns;
  for (const auto& v : d.trajectories.variables)
    for (const auto& s : v.series) {
      header.push_back(fmt::format("{}/{} [{}]", v.name, d.configs[s.config].name, v.unit));
      columns.push_back(&s);
    }
  Csv csv(header);
  auto& text = csv.text();
  const auto& time = d.trajectories.time_s;
  for (std::size_t i = 0; i < time.size(); ++i) {
    append_exact(text, time[i]);
    for (const auto* s : columns) {
      text += ',';
      if (s->values[i]) append_exact(text, *s->values[i]);
    }
    text += '\n';
  }
  return std::move(text);
}

}  // namespace

std::vector<File> render_csv(const Document& d) {
  return {{"divergence.csv", divergence_csv(d)}, {"trajectory_divergence.csv", trajectory_divergence_csv(d)},
          {"overflows.csv", overflows_csv(d)},   {"core.csv", core_csv(d)},
          {"cycles.csv", cycles_csv(d)},         {"trajectories.csv", trajectories_csv(d)}};
}

}  // namespace sharp::report
