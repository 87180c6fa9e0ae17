// The HTML page in a real headless browser (Debian's chromium-headless-shell): it loads without a
// script error and draws every plot, as its own self-check records in the DOM (docs/reports.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>

#include <sys/wait.h>

#include "report/campaign.hpp"
#include "report/report.hpp"
#include "sample.hpp"

using nlohmann::json;
using sharp::test::awkward_document;
using sharp::test::between;
using sharp::test::read_file;
using sharp::test::sample_document;
using sharp::test::Scratch;

namespace {

std::optional<std::filesystem::path> find_browser() {
  for (const char* candidate :
       {"/usr/bin/chromium-headless-shell", "/usr/lib/chromium/chromium-headless-shell"})
    if (std::filesystem::exists(candidate)) return std::filesystem::path(candidate);
  return std::nullopt;
}

struct Check {
  std::string status;
  std::string plots;
};

// Loads the page, runs its scripts and reads back what the self-check wrote on <body>.
Check load(const std::filesystem::path& page, const Scratch& scratch) {
  const auto browser = find_browser();
  if (!browser)
    FAIL(
        "no headless Chromium at /usr/bin/chromium-headless-shell: install the Debian package "
        "chromium-headless-shell (scripts/setup.sh installs it)");
  // Root in CI: no sandbox; no display, GPU or shared-memory assumptions; a profile of its own.
  const auto command = fmt::format(
      "timeout 60 '{}' --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
      "--user-data-dir='{}' --dump-dom 'file://{}' >'{}' 2>'{}'",
      browser->string(), scratch.path("profile").string(), std::filesystem::absolute(page).string(),
      scratch.path("dom.html").string(), scratch.path("browser.log").string());
  const int status = std::system(command.c_str());
  INFO("browser log:\n" << read_file(scratch.path("browser.log")));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const auto body = between(read_file(scratch.path("dom.html")), "<body", ">");
  return {between(body, "data-status=\"", "\""), between(body, "data-plots=\"", "\"")};
}

// Charts the document calls for: one per trajectory variable, per core bank, per timed
// configuration with routines, and the frame chart.
std::size_t expected_plots(const json& doc) {
  std::size_t n = doc["trajectories"]["variables"].size();
  if (!doc["core"].is_null()) n += doc["core"]["banks"].size();
  const auto& configs = doc["cycles"]["configs"];
  if (!configs.empty()) ++n;
  for (const auto& c : configs) n += c["routines"].empty() ? 0 : 1;
  return n;
}

}  // namespace

TEST_CASE("the report page loads in Chromium without script errors and draws all its plots") {
  for (const auto& doc : {sample_document(), awkward_document(), sample_document(20000)}) {
    const Scratch scratch("browser");
    sharp::report::write_report(doc, scratch.path("report"));
    const auto check = load(scratch.path("report/report.html"), scratch);
    CHECK(check.status == "ok");
    CHECK(check.plots == std::to_string(expected_plots(doc)));
  }
}

TEST_CASE("the page's self-check reports a script error") {
  const Scratch scratch("browser-error");
  auto page = sharp::report::html_page(sample_document(50));
  page.insert(page.find("</main>"), "<script>no_such_function();</script>");
  std::ofstream(scratch.path("broken.html"), std::ios::binary) << page;
  const auto check = load(scratch.path("broken.html"), scratch);
  CHECK(check.status.rfind("error: ", 0) == 0);
  CHECK(check.status.find("no_such_function") != std::string::npos);
}

namespace {

// A campaign page as `sharp montecarlo --html` builds it: two configurations (one name needing
// escaping), a band with a point no run reached, and touchdowns of both.
sharp::report::CampaignPage campaign_page(bool touchdowns) {
  using namespace sharp::report;
  CampaignPage p;
  p.title = "SHARP Monte Carlo campaign: <b>&";
  p.facts = {{"Runs", "3 folded of 3"}};
  p.configs = {"float", "fix<e>d"};
  const double nan = std::nan("");
  p.bands.push_back({"altitude", "ft", "operate time (s)", {10, 30, 50},
                     {{"float", {500, 300, 100}, {505, 302, 99}, {10, 12, 15}},
                      {"fix<e>d", {500, 300, nan}, {506, 301, nan}, {11, 12, nan}}}});
  p.bands.push_back({"airspeed", "kt", "operate time (s)", {10, 30, 50},
                     {{"float", {72, 72, 72}, {72.1, 72.4, 71.8}, {0.5, 0.6, 0.7}}, {"fix<e>d", {72, 72, 72}, {72, 72, 72}, {0, 0, 0}}}});
  p.bands.push_back({"time", "s", "x (ft)", {100}, {{"float", {nan}, {nan}, {nan}}}});  // nothing to draw
  if (touchdowns) p.touchdowns = {{0, 0, 10.5, -3}, {1, 0, 12, -2.5}, {0, 1, -40, 4}, {1, 1, -38, 4.2}};
  p.touchdown_note = "the first runs";
  return p;
}

}  // namespace

TEST_CASE("the campaign page loads in Chromium and draws its bands and touchdown scatter") {
  for (const bool touchdowns : {true, false}) {
    const Scratch scratch("browser-campaign");
    std::ofstream(scratch.path("campaign.html"), std::ios::binary) << sharp::report::campaign_html(campaign_page(touchdowns));
    const auto check = load(scratch.path("campaign.html"), scratch);
    CHECK(check.status == "ok");
    // Two bands that have values, and the scatter when a run touched down.
    CHECK(check.plots == (touchdowns ? "3" : "2"));
  }
}

TEST_CASE("the campaign page escapes names and says when nothing touched down") {
  const std::string page = sharp::report::campaign_html(campaign_page(false));
  CHECK(page.find("fix<e>d") == std::string::npos);
  CHECK(page.find("fix&lt;e&gt;d") != std::string::npos);
  CHECK(page.find("<b>&") == std::string::npos);
  CHECK(page.find("no run touched down") != std::string::npos);
  CHECK(page.find("no run reached a point") != std::string::npos);
}
