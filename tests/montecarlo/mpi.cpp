// `mpirun -n K sharp montecarlo` (built with MPI only, tests/montecarlo/CMakeLists.txt): the job
// writes the serial campaign's CSV and JSON byte for byte, for 2 and 3 ranks, with threads, with a
// database; a job stopped by --max-runs and resumed gives them too; an error on any rank ends the job
// with its message and a non-zero exit.
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "tests/montecarlo/cli_campaign.hpp"

using sharp::test::read_file;
using sharp::test::Scratch;
using sharp::test::shell;
using sharp::test::stored_runs;

namespace {

// Open MPI's mpirun, allowed to run as root (a container's user; harmless otherwise) and to start more
// ranks than the machine has cores. Under the sanitizer build the ranks do not check for leaks: Open
// MPI leaves its plug-ins' allocations at MPI_Finalize (about 120 kB in 3000 blocks, in modules it has
// unloaded, so no suppression can name them); every other test checks sharp's own for leaks.
std::string mpirun(int ranks) {
  return fmt::format("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 "
                     "'{}' --oversubscribe -n {}",
                     SHARP_MPIEXEC, ranks);
}

}  // namespace

TEST_CASE("mpirun campaigns write the serial campaign's statistics, byte for byte", "[montecarlo][cli][mpi]") {
  Scratch dir("montecarlo-mpi");
  const std::string scenario = dir.write("short.toml", sharp::test::kShortCampaign).string();
  const std::string sharp = sharp::test::sharp_binary().string();
  const auto outputs = [&](const std::string& name) {
    return fmt::format("--csv '{}' --json '{}'", dir.path(name + ".csv").string(), dir.path(name + ".json").string());
  };
  // `mpirun -n RANKS sharp montecarlo SCENARIO MORE`, its output in NAME.out and NAME.err.
  const auto job = [&](int ranks, const std::string& name, const std::string& more) {
    return shell(fmt::format("{} '{}' montecarlo '{}' --quiet {} >'{}' 2>'{}'", mpirun(ranks), sharp, scenario, more,
                             dir.path(name + ".out").string(), dir.path(name + ".err").string()));
  };
  REQUIRE(dir.sharp(fmt::format("montecarlo '{}' --quiet --threads 1 {}", scenario, outputs("serial"))).exit_code == 0);
  const std::string csv = read_file(dir.path("serial.csv")), json = read_file(dir.path("serial.json"));

  SECTION("2 ranks of 1 thread, 3 ranks of 2 threads") {
    REQUIRE(job(2, "two", "--threads 1 " + outputs("two")) == 0);
    CHECK_THAT(read_file(dir.path("two.out")), Catch::Contains("20 flown here by 2 MPI ranks"));
    CHECK(read_file(dir.path("two.csv")) == csv);
    CHECK(read_file(dir.path("two.json")) == json);
    REQUIRE(job(3, "three", "--threads 2 " + outputs("three")) == 0);
    CHECK(read_file(dir.path("three.csv")) == csv);
    CHECK(read_file(dir.path("three.json")) == json);
  }
  SECTION("with a database, stopped by --max-runs and resumed") {
    const std::string db = dir.path("job.db").string();
    REQUIRE(job(2, "first", fmt::format("--threads 1 --db '{}' --max-runs 7", db)) == 0);
    CHECK_THAT(read_file(dir.path("first.out")), Catch::Contains("stopped after 7 runs"));
    CHECK(stored_runs(db) == 7);
    REQUIRE(job(2, "resumed", fmt::format("--threads 1 --db '{}' --resume {}", db, outputs("resumed"))) == 0);
    CHECK_THAT(read_file(dir.path("resumed.out")), Catch::Contains("13 flown here by 2 MPI ranks"));
    CHECK(read_file(dir.path("resumed.csv")) == csv);
    CHECK(read_file(dir.path("resumed.json")) == json);
    // The job's database is a whole campaign's, as one process would have written it.
    REQUIRE(dir.sharp(fmt::format("merge '{}' {}", db, outputs("merged"))).exit_code == 0);
    CHECK(read_file(dir.path("merged.csv")) == csv);

    // An error on rank 0 (the database exists, no --resume) ends the whole job.
    CHECK(job(2, "exists", fmt::format("--db '{}'", db)) != 0);
    CHECK_THAT(read_file(dir.path("exists.err")), Catch::Contains("sharp: error: rank 0: " + db + " exists"));
  }
  SECTION("an error on another rank ends the job with its message") {
    // Two programs in one job (mpirun's A : B): rank 1 is given another seed, so another campaign.
    const int status = shell(fmt::format("{} '{}' montecarlo '{}' --quiet : -n 1 '{}' montecarlo '{}' --quiet --seed 5 >'{}' 2>'{}'",
                                         mpirun(1), sharp, scenario, sharp, scenario, dir.path("mpmd.out").string(),
                                         dir.path("mpmd.err").string()));
    CHECK(status != 0);
    CHECK_THAT(read_file(dir.path("mpmd.err")), Catch::Contains("sharp: error: rank 1: the campaign"));
    CHECK_THAT(read_file(dir.path("mpmd.err")), Catch::Contains("differs from rank 0's"));
    CHECK(read_file(dir.path("mpmd.out")).find("runs.") == std::string::npos);  // no statistics printed
  }
}
