// The HTML page: self-contained, escaped, deterministic, small for long runs.
#include <catch2/catch.hpp>


#include "report/report.hpp"
#include "sample.hpp"
#include "support/error.hpp"

using nlohmann::json;
using sharp::report::html_page;
using sharp::test::awkward_document;
using sharp::test::between;
using sharp::test::occurrences;
using sharp::test::read_file;
using sharp::test::sample_document;
using sharp::test::Scratch;

TEST_CASE("the page has every section, in order, and one SVG chart per plot") {
  const auto page = html_page(sample_document());
  std::size_t at = 0;
  for (const char* id :
       {"summary", "divergence", "trajectory-divergence", "navigation-error", "overflows", "core", "cycles", "trajectories"}) {
    const auto next = page.find(fmt::format("<section id=\"{}\">", id));
    REQUIRE(next != std::string::npos);
    CHECK(next > at);
    at = next;
  }
  // 3 trajectory variables, 2 banks, the frame chart, 2 configurations' routine charts.
  CHECK(occurrences(page, "<svg class=\"plot\"") == 8);
  CHECK(occurrences(page, "<path class=\"data\"") == 9);
  CHECK(page.find("<span class=\"verdict pass\">PASS</span>") != std::string::npos);
  CHECK(page.find("<td>avionics-1819/integc.s:31</td>") != std::string::npos);
}

TEST_CASE("the page needs nothing from outside") {
  for (const auto& page : {html_page(sample_document()), html_page(awkward_document())}) {
    CHECK(page.find("http:") == std::string::npos);
    CHECK(page.find("https:") == std::string::npos);
    CHECK(page.find("src=") == std::string::npos);
    CHECK(page.find("<link") == std::string::npos);
    CHECK(page.find("@import") == std::string::npos);
    CHECK(page.find("url(") == std::string::npos);
    CHECK(page.find("<iframe") == std::string::npos);
  }
}

TEST_CASE("every name from the document is escaped") {
  const auto page = html_page(awkward_document());
  CHECK(occurrences(page, "<script>") == 2);  // the page's own
  CHECK(page.find("alert(\"x\")") == std::string::npos);
  CHECK(page.find("<b>") == std::string::npos);
  CHECK(page.find("<theta>") == std::string::npos);
  CHECK(page.find("<title>SHARP comparison: &lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; "
                  "&#39;co&#39;</title>") != std::string::npos);
  CHECK(page.find("<td>a&lt;b&gt;&amp;&quot;c&#39;,d</td>") != std::string::npos);
  CHECK(page.find("<h3>&lt;theta&gt;</h3>") != std::string::npos);
  CHECK(page.find("<span class=\"verdict fail\">FAIL</span>") != std::string::npos);
  CHECK(page.find("No overflow was traced.") != std::string::npos);
  CHECK(page.find("No configuration was assembled for the 1819A.") != std::string::npos);
  // 3 variables, the frame chart, one configuration's routine chart; no core.
  CHECK(occurrences(page, "<svg class=\"plot\"") == 5);
}

TEST_CASE("the same document gives the same page, byte for byte") {
  const auto doc = sample_document();
  const auto page = html_page(doc);
  CHECK(html_page(doc) == page);
  CHECK(html_page(json::parse(doc.dump())) == page);
}

TEST_CASE("a 10^5-frame run still makes a small page") {
  const auto doc = sample_document(100000);
  const auto page = html_page(doc);
  CHECK(page.size() < 250000);
  // Each line has at most two points per pixel column (a point is "x y", points apart by spaces).
  std::size_t paths = 0;
  for (auto at = page.find("<path class=\"data\""); at != std::string::npos;
       at = page.find("<path class=\"data\"", at + 1), ++paths) {
    const auto d = between(page, " d=\"", "\"", at);
    CHECK(occurrences(d, " ") + 1 <= 2 * (2 * 680));
    CHECK(occurrences(d, " ") + 1 > 2 * 680);
  }
  CHECK(paths == 9);
}

TEST_CASE("the divergence table folds away passing cells beyond the worst 20") {
  auto doc = sample_document(2);
  const auto row = doc["divergence"][0];
  doc["divergence"] = json::array();
  for (int i = 0; i < 30; ++i) {
    auto c = row;
    c["name"] = fmt::format("C{:02}", i);
    doc["divergence"].push_back(c);
  }
  const auto page = html_page(doc);
  CHECK(page.find("<details><summary>The other 10 cells</summary>") != std::string::npos);
  for (int i = 0; i < 30; ++i) CHECK(page.find(fmt::format("<td>C{:02}</td>", i)) != std::string::npos);
}

TEST_CASE("write_report writes the JSON, the CSV files and the page into a new folder") {
  const Scratch scratch("write");
  const auto doc = awkward_document();
  const auto dir = scratch.path("deep/report");
  sharp::report::write_report(doc, dir);
  for (const char* name : {"report.json", "report.html", "divergence.csv", "trajectory_divergence.csv",
                           "overflows.csv", "core.csv", "cycles.csv", "trajectories.csv"})
    CHECK(std::filesystem::is_regular_file(dir / name));
  CHECK(json::parse(read_file(dir / "report.json")) == json::parse(doc.dump()));
  CHECK(read_file(dir / "report.html") == html_page(doc));
}

TEST_CASE("write_report names the folder it cannot create") {
  const Scratch scratch("write-blocked");
  { std::ofstream(scratch.path("taken")) << "a file"; }
  CHECK_THROWS_WITH(
      sharp::report::write_report(sample_document(2), scratch.path("taken/report")),
      Catch::StartsWith("cannot create report folder " + scratch.path("taken/report").string()));
}
