#pragma once
// Rendering the comparison report of `sharp compare` (docs/reports.md). The harness produces one JSON
// document per run; these turn it into what a user reads: a terminal summary, CSV files for tools
// and one self-contained HTML page. Each first checks the whole document (validate), so a bad
// document is refused with the JSON pointer of its first bad field and never renders half.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace sharp::report {

// sharp::Error naming the first missing, mistyped or inconsistent field (JSON pointer).
void validate(const nlohmann::json& doc);

// What `sharp compare` prints: fixed-width, no colour, the same bytes for the same document.
std::string terminal_summary(const nlohmann::json& doc);

// divergence.csv, trajectory_divergence.csv, overflows.csv, core.csv, cycles.csv, trajectories.csv
// into an existing folder.
void write_csv(const nlohmann::json& doc, const std::filesystem::path& dir);

// One self-contained HTML page with SVG plots (no external resource).
std::string html_page(const nlohmann::json& doc);

// report.json, the CSV files and report.html into `dir`, created if missing. sharp::Error naming the
// path when a file cannot be written.
void write_report(const nlohmann::json& doc, const std::filesystem::path& dir);

}  // namespace sharp::report
