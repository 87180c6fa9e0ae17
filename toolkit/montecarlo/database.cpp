#include "montecarlo/database.hpp"

#include <functional>

#include <bit>
#include <cstring>

#include <fmt/format.h>
#include <sqlite3.h>

#include "support/error.hpp"

namespace sharp::montecarlo {

namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS campaign (key TEXT PRIMARY KEY, value BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS runs (run INTEGER PRIMARY KEY, seed INTEGER NOT NULL, drawn BLOB NOT NULL,
                                 run_values BLOB NOT NULL, stop TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS statistics (ord INTEGER PRIMARY KEY, config TEXT, quantity TEXT, unit TEXT, point REAL,
                                       n INTEGER, mean REAL, variance REAL, m2 REAL, min REAL, max REAL,
                                       report_n INTEGER, report_mean REAL, report_variance REAL);
)";

// Doubles as their bytes: a value read back is the value written, bit for bit.
std::string to_blob(const std::vector<double>& v) {
  std::string b(v.size() * sizeof(double), '\0');
  if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  return b;
}
std::vector<double> from_blob(const void* data, int bytes) {
  std::vector<double> v(static_cast<std::size_t>(bytes) / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), data, v.size() * sizeof(double));
  return v;
}

// One prepared statement, finalised on every path.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail();
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Statement& bind(int i, std::uint64_t v) { return bind(i, std::bit_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(s_, i, v)); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& blob(int i, const std::string& v) {
    return check(sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail();
    return false;
  }
  std::uint64_t u64(int c) const { return std::bit_cast<std::uint64_t>(sqlite3_column_int64(s_, c)); }
  std::string text(int c) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(s_, c));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : std::string();
  }
  std::vector<double> doubles(int c) const { return from_blob(sqlite3_column_blob(s_, c), sqlite3_column_bytes(s_, c)); }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail();
    return *this;
  }
  [[noreturn]] void fail() const { throw Error(fmt::format("campaign database: {}", sqlite3_errmsg(db_))); }
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

RunRecord read_run(const Statement& s) {
  RunRecord r;
  r.run = s.u64(0);
  r.seed = s.u64(1);
  r.drawn = s.doubles(2);
  r.values = s.doubles(3);
  r.stop = s.text(4);
  return r;
}

}  // namespace

void Database::open(int flags) {
  if (sqlite3_open_v2(file_.string().c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(fmt::format("cannot open the campaign database {}: {}", file_.string(), why));
  }
  sqlite3_busy_timeout(db_, 5000);
}

// A constructor that throws after opening runs no destructor: it closes the connection itself.
void Database::closing_on_error(const std::function<void()>& check) {
  try {
    check();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Database::Database(const std::filesystem::path& file) : file_(file) {
  if (!std::filesystem::exists(file)) throw Error("no campaign database " + file.string());
  open(SQLITE_OPEN_READWRITE);
  closing_on_error([&] {
    Statement s(db_, "SELECT count(*) FROM sqlite_master WHERE name = 'campaign'");
    if (!s.step() || s.u64(0) == 0) throw Error(file.string() + " is not a campaign database");
  });
}

Database::Database(const std::filesystem::path& file, const Campaign& c, const std::vector<double>& nominal)
    : file_(file) {
  open(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  closing_on_error([&] { prepare(c, nominal); });
}

void Database::prepare(const Campaign& c, const std::vector<double>& nominal) {
  const auto& file = file_;
  // WAL with NORMAL synchronisation: a commit survives the process being killed (the issue's case);
  // only a power cut may lose the last commits.
  exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
  exec(kSchema);
  if (meta("scenario_text").empty()) {
    exec("BEGIN");
    set_meta("scenario_text", c.text);
    set_meta("scenario_file", c.scenario.file.string());
    set_meta("seed", std::to_string(c.spec.seed));
    set_meta("runs", std::to_string(c.spec.runs));
    Statement s(db_, "INSERT INTO campaign VALUES ('nominal', ?)");
    s.blob(1, to_blob(nominal)).step();
    exec("COMMIT");
    return;
  }
  const auto differs = [&](const std::string& what) {
    throw Error(fmt::format("{} holds another campaign ({} differs): give a new --db, or the same scenario and options",
                            file.string(), what));
  };
  if (scenario_text() != c.text) differs("the scenario file");
  if (seed() != c.spec.seed) differs(fmt::format("seed {} against {}", seed(), c.spec.seed));
  if (runs() != c.spec.runs) differs(fmt::format("runs {} against {}", runs(), c.spec.runs));
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const char* sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : "error";
    sqlite3_free(message);
    throw Error(fmt::format("campaign database {}: {}", file_.string(), why));
  }
}

std::string Database::meta(const char* key) const {
  Statement s(db_, "SELECT value FROM campaign WHERE key = ?");
  s.bind(1, std::string(key));
  return s.step() ? s.text(0) : std::string();
}
void Database::set_meta(const char* key, const std::string& value) const {
  Statement s(db_, "INSERT OR REPLACE INTO campaign VALUES (?, ?)");
  s.bind(1, std::string(key)).blob(2, value).step();
}

std::string Database::scenario_text() const { return meta("scenario_text"); }
std::string Database::scenario_file() const { return meta("scenario_file"); }
std::uint64_t Database::seed() const { return std::stoull(meta("seed")); }
std::uint64_t Database::runs() const { return std::stoull(meta("runs")); }
std::vector<double> Database::nominal() const {
  const std::string b = meta("nominal");
  return from_blob(b.data(), static_cast<int>(b.size()));
}

bool Database::has_run(std::uint64_t run) const {
  Statement s(db_, "SELECT 1 FROM runs WHERE run = ?");
  s.bind(1, run);
  return s.step();
}

std::optional<RunRecord> Database::run(std::uint64_t run) const {
  Statement s(db_, "SELECT run, seed, drawn, run_values, stop FROM runs WHERE run = ?");
  s.bind(1, run);
  if (!s.step()) return std::nullopt;
  return read_run(s);
}

std::uint64_t Database::count() const {
  Statement s(db_, "SELECT count(*) FROM runs");
  s.step();
  return s.u64(0);
}

void Database::each_run(const std::function<void(const RunRecord&)>& f) const {
  Statement s(db_, "SELECT run, seed, drawn, run_values, stop FROM runs ORDER BY run");
  while (s.step()) f(read_run(s));
}

void Database::put(const RunRecord& r) {
  Statement s(db_, "INSERT OR REPLACE INTO runs VALUES (?, ?, ?, ?, ?)");
  s.bind(1, r.run).bind(2, r.seed).blob(3, to_blob(r.drawn)).blob(4, to_blob(r.values)).bind(5, r.stop).step();
}

void Database::put(const Statistics& stats) {
  exec("BEGIN");
  exec("DELETE FROM statistics");
  std::int64_t ord = 0;
  for (const Cell& c : stats.cells()) {
    const Streaming e = c.exact();
    Statement s(db_, "INSERT INTO statistics VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, ord++).bind(2, c.config).bind(3, c.quantity).bind(4, c.unit).bind(6, e.count());
    if (c.point) s.bind(5, *c.point);  // NULL for a per-run scalar
    s.bind(7, e.mean()).bind(8, e.variance()).bind(9, e.sum_of_squared_deviations()).bind(10, e.min()).bind(11, e.max());
    s.bind(12, c.report.count()).bind(13, c.report.mean()).bind(14, c.report.variance()).step();
  }
  exec("COMMIT");
}

Campaign campaign_of(const Database& db, const harness::Program& program) {
  Campaign c = parse_campaign(db.scenario_text(), db.scenario_file(), program);
  c.spec.seed = db.seed();
  c.spec.runs = db.runs();
  return c;
}

}  // namespace sharp::montecarlo
