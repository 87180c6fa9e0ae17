// `sharp new-routine` on a scratch copy of the files it reads and edits: what it writes and where
// (the cells, the STLEXC call, the registration, the build lines), the next routine's slot and
// cells, and each refusal (exit 1, a message, nothing written).
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/sharp_process.hpp"

namespace {

namespace fs = std::filesystem;
using sharp::test::read_file;
using sharp::test::Scratch;
using sharp::test::source_path;

// The files the command reads or edits, copied from the source tree.
void copy_tree(const fs::path& root) {
  for (const char* dir : {"avionics-fixed", "avionics-float", "avionics-1819", "tests/routines"}) {
    fs::create_directories(root / dir);
    for (const auto& entry : fs::directory_iterator(source_path(dir))) {
      const auto ext = entry.path().extension();
      if (ext == ".def" || ext == ".s" || entry.path().filename() == "CMakeLists.txt" ||
          entry.path().filename() == "program_user.cpp")
        fs::copy_file(entry.path(), root / dir / entry.path().filename());
    }
  }
}

struct Tree {
  Scratch scratch{"scaffold"};
  fs::path root = scratch.path("tree");
  Tree() { copy_tree(root); }
  sharp::test::Run run(const std::string& args) const {
    return scratch.sharp("new-routine " + args + " --root '" + root.string() + "'");
  }
  std::string read(const std::string& file) const { return read_file(root / file); }
  // Every file of the tree and its text, to show a refusal wrote nothing.
  std::string snapshot() const {
    std::string all;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file()) all += entry.path().string() + "\n" + read_file(entry.path());
    return all;
  }
};

const std::string kSmooth =
    "SMOOTH --after ROLATT --cell ITHETA:input:-30:30 --cell ITHSM:output:360:deg --cell ITHSMS:state:360:deg "
    "--cell IKSM:input:1000:one";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The number of a cell of stl_user_cells.def (STL_CELL(NAME, LABEL, NUMBER, ...), 0 when absent.
int cell_number(const std::string& def, const std::string& name) {
  const std::size_t at = def.find("STL_CELL(" + name + ", ");
  if (at == std::string::npos) return 0;
  const std::size_t label_end = def.find(", ", at + 10 + name.size());
  return std::stoi(def.substr(label_end + 2));
}

// The ORG of a generated listing, -1 when absent.
int origin(const std::string& listing) {
  const std::string directive = "\n         ORG'";
  const std::size_t at = listing.find(directive);
  return at == std::string::npos ? -1 : std::stoi(listing.substr(at + directive.size()), nullptr, 8);
}

}  // namespace

TEST_CASE("new-routine writes the three forms and registers them at the markers", "[scaffold]") {
  const Tree tree;
  const auto r = tree.run(kSmooth);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* file : {"avionics-float/smooth.hpp", "avionics-float/smooth.cpp", "avionics-fixed/smooth.hpp",
                           "avionics-fixed/smooth.cpp", "avionics-1819/smooth.s", "tests/routines/smooth.cpp",
                           "docs/routines/smooth.md"})
    CHECK(fs::exists(tree.root / file));
  // The new cells: consecutive, the highest free run up to cell 1600.
  const std::string cells = tree.read("avionics-fixed/stl_user_cells.def");
  const int first = cell_number(cells, "ITHSM");
  CHECK(contains(cells, "STL_CELL(ITHSM, THSM, " + std::to_string(first) + ", 360, 1, deg, 0,"));
  CHECK(contains(cells, "STL_CELL(ITHSMS, THSMS, " + std::to_string(first + 1) + ", 360, 1, deg, 0,"));
  CHECK(contains(cells, "STL_CELL(IKSM, KSM, " + std::to_string(first + 2) + ", 1000, 1, one, 0,"));
  CHECK(first + 2 <= 1600);
  CHECK(first > 1300);  // 1398..1400 in this tree, the highest run of three free cells
  CHECK(!contains(cells, "STL_CELL(ITHETA"));  // an existing cell is not added
  CHECK(contains(tree.read("avionics-1819/stlexc.s"), "RJP'ROLATT\n         RJP'SMOOTH "));
  const std::string registration = tree.read("avionics-fixed/program_user.cpp");
  CHECK(contains(registration, "placed.push_back({\"ROLATT\", smooth_routine()});"));
  CHECK(contains(registration, "r.inputs = {cells(cell::ITHETA, -30, 30), cells(cell::IKSM, "));
  CHECK(contains(registration, "r.outputs = {cells(cell::ITHSM)};"));
  CHECK(contains(tree.read("avionics-float/CMakeLists.txt"), "  smooth.cpp\n  # sharp new-routine"));
  CHECK(contains(tree.read("avionics-fixed/CMakeLists.txt"), "  smooth.cpp\n  # sharp new-routine"));
  CHECK(contains(tree.read("tests/routines/CMakeLists.txt"), "smooth.cpp\n           # sharp new-routine"));
  // The placeholder: the output copies the input of its scale and unit, in each form.
  const std::string listing = tree.read("avionics-1819/smooth.s");
  CHECK(contains(listing, "         BANK'1\n         ORG'0"));
  CHECK(contains(listing, "\n         ROUTINE\nSMOOTH   0'0\n"));
  CHECK(origin(listing) % 0100 == 0);
  CHECK(origin(listing) > 02337);  // above the STL common's cells
  CHECK(contains(listing, "         ENTAL'THETA\n         STRAL'THSM\n         IJP'SMOOTH\n"));
  CHECK(contains(tree.read("avionics-fixed/smooth.hpp"), "  ITHSM = ITHETA.read();\n"));
  CHECK(contains(tree.read("avionics-float/smooth.cpp"), "  at(c, stl::ITHSM) = at(c, stl::ITHETA);\n"));
}

TEST_CASE("a second routine takes the next slot and the next cells, and may follow the first", "[scaffold]") {
  const Tree tree;
  REQUIRE(tree.run(kSmooth).exit_code == 0);
  // 1491: in a gap no area claims, so the explicit number is free.
  const auto r = tree.run("GAIN2 --after SMOOTH --cell IG2OUT:output:1:discrete --first-cell 1491");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // The next free slot below the first routine's, which is taken now.
  const int first = origin(tree.read("avionics-1819/smooth.s")), second = origin(tree.read("avionics-1819/gain2.s"));
  CHECK(second < first);
  CHECK(second % 0100 == 0);
  CHECK(contains(tree.read("avionics-1819/gain2.s"), "         STRZ'G2OUT\n"));  // no input of its scale: +0
  CHECK(contains(tree.read("avionics-fixed/stl_user_cells.def"), "STL_CELL(IG2OUT, G2OUT, 1491, 1, 1, discrete,"));
  const std::string executive = tree.read("avionics-1819/stlexc.s");
  const std::size_t smooth = executive.find("         RJP'SMOOTH ");
  REQUIRE(smooth != std::string::npos);
  CHECK(executive.rfind("RJP'ROLATT", smooth) == executive.rfind("RJP'", smooth - 1));  // the call before it
  CHECK(executive.compare(executive.find('\n', smooth) + 1, 19, "         RJP'GAIN2 ") == 0);
}

TEST_CASE("new-routine refuses, with a message and nothing written", "[scaffold]") {
  const Tree tree;
  REQUIRE(tree.run(kSmooth).exit_code == 0);
  const std::string before = tree.snapshot();
  const auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = tree.run(args);
    INFO(args << "\n" << r.err);
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "sharp: error: "));
    CHECK(contains(r.err, message));
    CHECK(tree.snapshot() == before);
  };
  refused("SMOOTH --after ROLATT --cell IX1:output:1:one", "the routine name 'SMOOTH' is taken");
  refused("LATINT --after ROLATT --cell IX1:output:1:one", "'LATINT' is taken: a label of avionics-1819/latint.s");
  refused("ENGAGE --after ROLATT --cell IX1:output:1:one", "'ENGAGE' is taken");
  refused("TOOLONGX --after ROLATT --cell IX1:output:1:one", "is not a FORTRAN name");
  refused("NEWR --after NOWHERE --cell IX1:output:1:one", "--after NOWHERE: STLEXC (avionics-1819/stlexc.s) does not call it");
  refused("NEWR --after LIMIT --cell IX1:output:1:one", "--after LIMIT");  // a routine, but not in the frame
  refused("NEWR --after ROLATT --cell IX1:sideways:1:one", "the role 'sideways' is not input, output or state");
  refused("NEWR --after ROLATT --cell IX1:output:abc:one", "the scale 'abc' is not N or N/D");
  refused("NEWR --after ROLATT --cell IX1:output:360/0:deg", "the scale '360/0' is not N or N/D");
  refused("NEWR --after ROLATT --cell IX1:output:1:furlong", "unknown unit 'furlong'");
  refused("NEWR --after ROLATT --cell IX1:output:1", "a new cell needs NAME:output:scale:unit");
  refused("NEWR --after ROLATT --cell IX1:output:1:one:5:2", "the interval 5 .. 2 is empty");
  refused("NEWR --after ROLATT --cell X1:output:1:one", "named I...");
  refused("NEWR --after ROLATT --cell ITHETA:output", "an existing cell can be named only as an input");
  refused("NEWR --after ROLATT --cell ITHETA:input:360:deg --cell IX1:output:1:one", "takes no scale or unit");
  refused("NEWR --after ROLATT --cell IZG:input --cell IX1:output:1:one", "IZG is an array");
  refused("NEWR --after ROLATT --cell IKSM:input", "give at least one output or state cell");
  refused("NEWR --after ROLATT --cell IX1:output:1:one --cell IX1:state:1:one", "--cell IX1: named 2 times");
  refused("NEWR --after ROLATT --cell IINTD:output:1:one", "the 1819A label 'INTD' is taken");  // a listing's label
  refused("NEWR --after ROLATT --cell IX1:output:1:one --first-cell 1466", "cell 1466 collides with IASPSP");
  const int smooth = cell_number(tree.read("avionics-fixed/stl_user_cells.def"), "ITHSM");
  refused("NEWR --after ROLATT --cell IX1:output:1:one --first-cell " + std::to_string(smooth),
          "cell " + std::to_string(smooth) + " collides with ITHSM");
  refused("NEWR --after ROLATT --cell IX1:output:1:one --cell IX2:output:1:one --first-cell 1600", "--first-cell 1600");
  refused("NEWR --after ROLATT --cell IX1:output:1:one --bank 2", "--bank 2: the routine reads and writes STL cells");
  refused("NEWR --after ROLATT --cell IX1:output:1:one --description 'say \"hi\"'", "--description");
}

TEST_CASE("new-routine writes nothing when a file lacks its marker", "[scaffold]") {
  const Tree tree;
  const fs::path cmake = tree.root / "tests/routines/CMakeLists.txt";
  std::string text = read_file(cmake);
  text.erase(text.find("# sharp new-routine"), 1);
  std::ofstream(cmake, std::ios::binary) << text;
  const std::string before = tree.snapshot();
  const auto r = tree.run(kSmooth);
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "tests/routines/CMakeLists.txt has not exactly one marker"));
  CHECK(tree.snapshot() == before);
}
