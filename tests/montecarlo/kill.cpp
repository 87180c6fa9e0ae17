// A real kill: `sharp montecarlo --db` started as a child process and killed with SIGKILL once its
// database holds some but not all of the runs, then `--resume`d: the statistics are the uninterrupted
// campaign's, byte for byte, and the resume flew only the runs the database lacked.
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "tests/montecarlo/cli_campaign.hpp"

extern char** environ;

using sharp::test::read_file;
using sharp::test::Scratch;
using sharp::test::stored_runs;

namespace {

// `sharp ARGS...` as a child process of this one, its output discarded.
pid_t spawn_sharp(const std::vector<std::string>& args) {
  std::vector<std::string> all{sharp::test::sharp_binary().string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  REQUIRE(failed == 0);
  return pid;
}

}  // namespace

TEST_CASE("a campaign killed with SIGKILL mid-flight and resumed gives the uninterrupted statistics, byte for byte",
          "[montecarlo][cli][kill]") {
  Scratch dir("montecarlo-kill");
  const std::string scenario = dir.write("short.toml", sharp::test::kShortCampaign).string();
  constexpr std::uint64_t kRuns = 200;  // a run takes milliseconds: enough of them to be killed mid-campaign
  const auto outputs = [&](const std::string& name) {
    return fmt::format("--csv '{}' --json '{}'", dir.path(name + ".csv").string(), dir.path(name + ".json").string());
  };
  REQUIRE(dir.sharp(fmt::format("montecarlo '{}' --runs {} --quiet --threads 2 {}", scenario, kRuns, outputs("whole"))).exit_code == 0);

  const auto db = dir.path("killed.db");
  const pid_t pid = spawn_sharp({"montecarlo", scenario, "--runs", std::to_string(kRuns), "--quiet", "--threads", "2", "--db", db.string()});
  // Poll the database until it holds a quarter of the runs: finished runs, committed, more to come.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (stored_runs(db) < kRuns / 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  const std::uint64_t before = stored_runs(db);
  REQUIRE(before >= kRuns / 4);
  REQUIRE(before < kRuns);  // killed mid-campaign, not after it

  const auto resumed = dir.sharp(fmt::format("montecarlo '{}' --runs {} --quiet --threads 2 --db '{}' --resume {}",
                                             scenario, kRuns, db.string(), outputs("resumed")));
  REQUIRE(resumed.exit_code == 0);
  CHECK_THAT(resumed.out, Catch::Contains(fmt::format("{} flown here", kRuns - before)));
  CHECK(stored_runs(db) == kRuns);
  CHECK(read_file(dir.path("resumed.csv")) == read_file(dir.path("whole.csv")));
  CHECK(read_file(dir.path("resumed.json")) == read_file(dir.path("whole.json")));
}
