// The user guide is a web of pages: every relative link of the README and of docs/ must reach a file.
#include <filesystem>
#include <regex>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/sharp_process.hpp"

namespace fs = std::filesystem;

namespace {

void check_links(const fs::path& page) {
  const auto text = sharp::test::read_file(page);
  const std::regex link(R"(\]\(([^)#:\s]+)(#[^)]*)?\))");  // [text](target), not URLs or anchors
  for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
    const auto target = page.parent_path() / (*it)[1].str();
    INFO(page.filename().string() << " -> " << (*it)[1].str());
    CHECK(fs::exists(target));
  }
}

}  // namespace

TEST_CASE("the relative links of the README and docs/ reach files", "[docs]") {
  check_links(sharp::test::source_path("README.md"));
  for (const auto& entry : fs::recursive_directory_iterator(sharp::test::source_path("docs")))
    if (entry.path().extension() == ".md") check_links(entry.path());
}
