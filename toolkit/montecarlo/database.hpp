#pragma once
// The campaign database (SQLite, docs/montecarlo.md): the scenario text, the seeds, the nominal run,
// one row per finished run and the running statistics. Every run is committed as it finishes, so a
// kill loses no finished run; a resume reads them back, and merging shards reads every shard's.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo/campaign.hpp"

struct sqlite3;

namespace sharp::montecarlo {

class Database {
 public:
  // Creates `file` for the campaign, or opens it if it exists, when it holds the same campaign
  // (scenario text, seed, runs): otherwise sharp::Error saying what differs.
  Database(const std::filesystem::path& file, const Campaign& c, const std::vector<double>& nominal);
  // Opens an existing database to read it (merge, export).
  explicit Database(const std::filesystem::path& file);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  const std::filesystem::path& file() const { return file_; }
  std::string scenario_text() const;
  std::string scenario_file() const;
  std::uint64_t seed() const;
  std::uint64_t runs() const;
  std::vector<double> nominal() const;

  bool has_run(std::uint64_t run) const;
  std::optional<RunRecord> run(std::uint64_t run) const;
  std::uint64_t count() const;  // runs stored
  void each_run(const std::function<void(const RunRecord&)>& f) const;  // in run order

  void put(const RunRecord& r);
  void put(const Statistics& s);  // replaces the stored statistics

 private:
  void exec(const char* sql) const;
  std::string meta(const char* key) const;
  void set_meta(const char* key, const std::string& value) const;
  void open(int flags);
  void closing_on_error(const std::function<void()>& check);
  void prepare(const Campaign& c, const std::vector<double>& nominal);  // create, or check it is this campaign

  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

// The campaign a database was made for, as it was (the scenario text it stored, its seed and runs).
Campaign campaign_of(const Database& db, const harness::Program& program);

}  // namespace sharp::montecarlo
