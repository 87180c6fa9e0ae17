// The public entry points: each reads and checks the whole document once, then renders.

#include <system_error>

#include <fmt/format.h>

#include "report/document.hpp"
#include "report/render.hpp"
#include "report/report.hpp"
#include "support/error.hpp"

namespace sharp::report {

void validate(const nlohmann::json& doc) { (void)read_document(doc); }

std::string terminal_summary(const nlohmann::json& doc) { return render_terminal(read_document(doc)); }

std::string html_page(const nlohmann::json& doc) { return render_html(read_document(doc)); }

void write_csv(const nlohmann::json& doc, const std::filesystem::path& dir) {
  write_files(dir, render_csv(read_document(doc)));
}

void write_report(const nlohmann::json& doc, const std::filesystem::path& dir) {
  // Everything rendered before anything is written: a bad document leaves no partial report.
  const Document d = read_document(doc);
  auto files = render_csv(d);
  files.push_back({"report.html", render_html(d)});
  // Compact: the time histories make up most of it, one number a line would triple its size.
  files.push_back({"report.json", doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"});
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error(fmt::format("cannot create report folder {}: {}", dir.string(), error.message()));
  write_files(dir, files);
}

}  // namespace sharp::report
