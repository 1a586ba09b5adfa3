#include "core/records/record_store.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <sodium.h>
#include <sqlite3.h>
#include <nlohmann/json.hpp>

namespace specscan::core {

// ---------------------------------------------------------------------------------------------------------
// names

const char* runStateName(RunState s) {
  switch (s) {
    case RunState::kProcessing:
      return "processing";
    case RunState::kCompleted:
      return "completed";
    case RunState::kAborted:
      return "aborted";
    case RunState::kFailed:
      return "failed";
  }
  return "processing";
}
const char* patchStatusName(PatchStatus s) {
  switch (s) {
    case PatchStatus::kPending:
      return "pending";
    case PatchStatus::kScanning:
      return "scanning";
    case PatchStatus::kDone:
      return "done";
    case PatchStatus::kFailed:
      return "failed";
    case PatchStatus::kSkipped:
      return "skipped";
  }
  return "pending";
}
const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kUndecided:
      return "undecided";
    case Verdict::kPass:
      return "pass";
    case Verdict::kFail:
      return "fail";
  }
  return "undecided";
}
const char* reviewDecisionName(ReviewDecision d) {
  switch (d) {
    case ReviewDecision::kAccept:
      return "accept";
    case ReviewDecision::kReject:
      return "reject";
    case ReviewDecision::kUnsure:
      return "unsure";
  }
  return "unsure";
}
const char* eventLevelName(EventLevel l) {
  switch (l) {
    case EventLevel::kDebug:
      return "debug";
    case EventLevel::kInfo:
      return "info";
    case EventLevel::kWarning:
      return "warning";
    case EventLevel::kError:
      return "error";
  }
  return "info";
}

namespace {

template <typename E, size_t N>
Result<E> parseName(const std::string& name, const E (&values)[N], const char* (*nameOf)(E),
                    const char* what) {
  std::string accepted;
  for (E v : values) {
    if (name == nameOf(v)) return v;
    if (!accepted.empty()) accepted += ", ";
    accepted += nameOf(v);
  }
  return makeError(ErrorCode::kInvalidArgument,
                   std::string("unknown ") + what + " '" + name + "' (accepted: " + accepted + ")");
}

constexpr RunState kRunStates[] = {RunState::kProcessing, RunState::kCompleted, RunState::kAborted,
                                   RunState::kFailed};
constexpr PatchStatus kPatchStatuses[] = {PatchStatus::kPending, PatchStatus::kScanning, PatchStatus::kDone,
                                          PatchStatus::kFailed, PatchStatus::kSkipped};
constexpr Verdict kVerdicts[] = {Verdict::kUndecided, Verdict::kPass, Verdict::kFail};
constexpr ReviewDecision kDecisions[] = {ReviewDecision::kAccept, ReviewDecision::kReject,
                                         ReviewDecision::kUnsure};
constexpr EventLevel kLevels[] = {EventLevel::kDebug, EventLevel::kInfo, EventLevel::kWarning,
                                  EventLevel::kError};

}  // namespace

Result<RunState> parseRunState(const std::string& n) {
  return parseName(n, kRunStates, runStateName, "run state");
}
Result<PatchStatus> parsePatchStatus(const std::string& n) {
  return parseName(n, kPatchStatuses, patchStatusName, "patch status");
}
Result<Verdict> parseVerdict(const std::string& n) {
  return parseName(n, kVerdicts, verdictName, "verdict");
}
Result<ReviewDecision> parseReviewDecision(const std::string& n) {
  return parseName(n, kDecisions, reviewDecisionName, "review decision");
}
Result<EventLevel> parseEventLevel(const std::string& n) {
  return parseName(n, kLevels, eventLevelName, "event level");
}

Verdict RunSummary::finalVerdict() const {
  return reviewedVerdict ? *reviewedVerdict : verdict;
}

std::string RunSummary::displayState() const {
  if (state == RunState::kProcessing && interrupted) return "interrupted";
  return runStateName(state);
}

std::string utcNowIso() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long long ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

std::string makeUuidV4() {
  std::random_device rd;
  std::seed_seq seq{rd(), rd(), rd(), rd(), rd(), rd(), rd(), rd()};
  std::mt19937_64 rng(seq);
  uint64_t hi = rng();
  uint64_t lo = rng();
  hi = (hi & 0xFFFFFFFFFFFF0FFFULL) | 0x0000000000004000ULL;  // version 4
  lo = (lo & 0x3FFFFFFFFFFFFFFFULL) | 0x8000000000000000ULL;  // variant 10xx
  char buf[96];
  std::snprintf(
      buf, sizeof buf, "%08llx-%04llx-%04llx-%04llx-%012llx", static_cast<unsigned long long>(hi >> 32),
      static_cast<unsigned long long>((hi >> 16) & 0xFFFF), static_cast<unsigned long long>(hi & 0xFFFF),
      static_cast<unsigned long long>(lo >> 48), static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFULL));
  return buf;
}

// ---------------------------------------------------------------------------------------------------------
// SHA-256

std::string sha256Hex(const void* data, size_t size) {
  // sodium_init() is idempotent and thread-safe; SHA-256 itself does not need it, but it picks the fastest
  // implementation.
  static const int init = sodium_init();
  (void)init;
  unsigned char out[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(out, static_cast<const unsigned char*>(data), static_cast<unsigned long long>(size));
  static const char* kHex = "0123456789abcdef";
  std::string hex(2 * sizeof out, '0');
  for (size_t i = 0; i < sizeof out; ++i) {
    hex[2 * i] = kHex[out[i] >> 4];
    hex[2 * i + 1] = kHex[out[i] & 15];
  }
  return hex;
}

std::string sha256Hex(const std::string& bytes) {
  return sha256Hex(bytes.data(), bytes.size());
}

Result<std::string> sha256File(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    return makeError(e == ENOENT ? ErrorCode::kNotFound : ErrorCode::kUnreadable,
                     "cannot open " + path + ": " + std::strerror(e));
  }
  crypto_hash_sha256_state state;
  crypto_hash_sha256_init(&state);
  std::vector<unsigned char> buf(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      return makeError(ErrorCode::kIoError, "cannot read " + path + ": " + std::strerror(e));
    }
    if (n == 0) break;
    crypto_hash_sha256_update(&state, buf.data(), static_cast<unsigned long long>(n));
  }
  ::close(fd);
  unsigned char out[crypto_hash_sha256_BYTES];
  crypto_hash_sha256_final(&state, out);
  static const char* kHex = "0123456789abcdef";
  std::string hex(2 * sizeof out, '0');
  for (size_t i = 0; i < sizeof out; ++i) {
    hex[2 * i] = kHex[out[i] >> 4];
    hex[2 * i + 1] = kHex[out[i] & 15];
  }
  return hex;
}

// ---------------------------------------------------------------------------------------------------------
// SQLite helpers

namespace {

ErrorCode codeOf(int rc) {
  switch (rc & 0xFF) {
    case SQLITE_FULL:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_IOERR:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_PERM:
      return ErrorCode::kIoError;
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT:
      return ErrorCode::kCorruptData;
    case SQLITE_CONSTRAINT:
    case SQLITE_MISMATCH:
      return ErrorCode::kInvalidArgument;
    default:
      return ErrorCode::kInternal;
  }
}

std::string reasonOf(int rc, sqlite3* db) {
  std::string reason = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  switch (rc & 0xFF) {
    case SQLITE_FULL:
      return "disk or database full (" + reason + ")";
    case SQLITE_READONLY:
      return "the database is read-only (" + reason + ")";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return "the database is locked by another process (" + reason + ")";
    case SQLITE_NOTADB:
      return "not a SpecScan records database (" + reason + ")";
    case SQLITE_CORRUPT:
      return "the database file is corrupt (" + reason + ")";
    default:
      return reason;
  }
}

/// A prepared statement, finalized on scope exit.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql) : db_(db) {
    prepareRc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
    rc_ = prepareRc_;
  }
  ~Stmt() { sqlite3_finalize(stmt_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  bool prepared() const { return prepareRc_ == SQLITE_OK; }
  int rc() const { return rc_; }
  Stmt& bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bind(int i, const char* s) { return bind(i, std::string(s)); }
  Stmt& bind(int i, long long v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Stmt& bind(int i, int v) { return bind(i, static_cast<long long>(v)); }
  Stmt& bind(int i, bool v) { return bind(i, v ? 1LL : 0LL); }
  Stmt& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Stmt& bindNull(int i) {
    sqlite3_bind_null(stmt_, i);
    return *this;
  }
  /// SQLITE_ROW, SQLITE_DONE or an error code.
  int step() {
    if (!prepared()) return rc_;
    rc_ = sqlite3_step(stmt_);
    return rc_;
  }
  std::string text(int col) const {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t),
                           static_cast<size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }
  long long integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  bool isNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  Error error(const std::string& what) const {
    return makeError(codeOf(rc_), what + ": " + reasonOf(rc_, db_));
  }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  int prepareRc_ = SQLITE_OK;
  int rc_ = SQLITE_OK;
};

Result<void> exec(sqlite3* db, const std::string& sql, const std::string& what) {
  char* msg = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
  if (rc != SQLITE_OK) {
    std::string reason = msg ? msg : sqlite3_errstr(rc);
    sqlite3_free(msg);
    if ((rc & 0xFF) == SQLITE_FULL) reason = "disk or database full (" + reason + ")";
    if ((rc & 0xFF) == SQLITE_READONLY) reason = "the database is read-only (" + reason + ")";
    if ((rc & 0xFF) == SQLITE_NOTADB) reason = "not a SpecScan records database (" + reason + ")";
    if ((rc & 0xFF) == SQLITE_BUSY) reason = "the database is locked by another process (" + reason + ")";
    return makeError(codeOf(rc), what + ": " + reason);
  }
  return {};
}

// The schema, one migration step per user_version. Never edit a released step: add a new one.
const char* const kMigrations[] = {
    // 1: initial schema
    R"SQL(
CREATE TABLE parts(
  id INTEGER PRIMARY KEY,
  serial_number TEXT NOT NULL,
  lot_number TEXT NOT NULL,
  product_id TEXT NOT NULL,
  creation_time TEXT NOT NULL,
  UNIQUE(serial_number, lot_number, product_id));
CREATE TABLE recipes(
  id INTEGER PRIMARY KEY,
  recipe_id TEXT NOT NULL,
  version INTEGER NOT NULL,
  content_hash TEXT NOT NULL,
  body TEXT NOT NULL,
  creation_time TEXT NOT NULL,
  UNIQUE(recipe_id, version, content_hash));
CREATE TABLE runs(
  id INTEGER PRIMARY KEY,
  result_id TEXT NOT NULL UNIQUE,
  part INTEGER NOT NULL REFERENCES parts(id),
  recipe INTEGER REFERENCES recipes(id),
  job_id TEXT NOT NULL,
  software_version TEXT NOT NULL,
  device_serials TEXT NOT NULL,
  creation_time TEXT NOT NULL,
  end_time TEXT,
  result_state TEXT NOT NULL CHECK(result_state IN ('processing','completed','aborted','failed')),
  is_simulated INTEGER NOT NULL,
  is_partial INTEGER NOT NULL DEFAULT 0,
  verdict TEXT NOT NULL DEFAULT 'undecided' CHECK(verdict IN ('undecided','pass','fail')),
  cycle_time_s REAL,
  patch_count INTEGER NOT NULL,
  owner_pid INTEGER,
  owner_host TEXT,
  owner_boot_id TEXT,
  heartbeat_time TEXT);
CREATE INDEX runs_by_time ON runs(creation_time);
CREATE TABLE patches(
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL REFERENCES runs(id),
  tour_index INTEGER NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('pending','scanning','done','failed','skipped')),
  retries INTEGER NOT NULL DEFAULT 0,
  start_time TEXT,
  end_time TEXT,
  acquisition_s REAL,
  detection_s REAL,
  lines INTEGER,
  missing_lines INTEGER,
  message TEXT NOT NULL DEFAULT '',
  UNIQUE(run, tour_index));
CREATE TABLE images(
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL REFERENCES runs(id),
  patch INTEGER NOT NULL REFERENCES patches(id),
  path TEXT NOT NULL UNIQUE,
  sha256 TEXT NOT NULL,
  size_bytes INTEGER NOT NULL,
  width INTEGER NOT NULL,
  height INTEGER NOT NULL,
  pose TEXT NOT NULL);
CREATE INDEX images_by_run ON images(run);
CREATE TABLE defects(
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL REFERENCES runs(id),
  patch INTEGER NOT NULL REFERENCES patches(id),
  image INTEGER REFERENCES images(id),
  box_x INTEGER NOT NULL, box_y INTEGER NOT NULL, box_width INTEGER NOT NULL, box_height INTEGER NOT NULL,
  has_position INTEGER NOT NULL,
  x_m REAL, y_m REAL, z_m REAL, nx REAL, ny REAL, nz REAL,
  size_mm REAL NOT NULL,
  defect_class TEXT NOT NULL,
  score REAL NOT NULL,
  auto_verdict TEXT NOT NULL CHECK(auto_verdict IN ('undecided','pass','fail')));
CREATE INDEX defects_by_run ON defects(run);
CREATE TABLE reviews(
  id INTEGER PRIMARY KEY,
  defect INTEGER NOT NULL REFERENCES defects(id),
  user TEXT NOT NULL,
  time TEXT NOT NULL,
  decision TEXT NOT NULL CHECK(decision IN ('accept','reject','unsure')),
  reason_code TEXT NOT NULL,
  comment TEXT NOT NULL);
CREATE INDEX reviews_by_defect ON reviews(defect);
CREATE TABLE events(
  id INTEGER PRIMARY KEY,
  run INTEGER REFERENCES runs(id),
  time TEXT NOT NULL,
  level TEXT NOT NULL CHECK(level IN ('debug','info','warning','error')),
  kind TEXT NOT NULL,
  message TEXT NOT NULL);
CREATE INDEX events_by_run ON events(run);
CREATE TABLE audit_log(
  id INTEGER PRIMARY KEY,
  time TEXT NOT NULL,
  user TEXT NOT NULL,
  action TEXT NOT NULL,
  object TEXT NOT NULL,
  old_value TEXT NOT NULL,
  new_value TEXT NOT NULL);
CREATE TRIGGER reviews_append_only_u BEFORE UPDATE ON reviews BEGIN SELECT RAISE(ABORT, 'reviews are append-only'); END;
CREATE TRIGGER reviews_append_only_d BEFORE DELETE ON reviews BEGIN SELECT RAISE(ABORT, 'reviews are append-only'); END;
CREATE TRIGGER events_append_only_u BEFORE UPDATE ON events BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
CREATE TRIGGER events_append_only_d BEFORE DELETE ON events BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
CREATE TRIGGER audit_append_only_u BEFORE UPDATE ON audit_log BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END;
CREATE TRIGGER audit_append_only_d BEFORE DELETE ON audit_log BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END;
)SQL",
    // 2: the hash of the executed plan (freshness checks) and part lookups by part number
    R"SQL(
ALTER TABLE runs ADD COLUMN plan_hash TEXT NOT NULL DEFAULT '';
CREATE INDEX parts_by_product ON parts(product_id);
)SQL",
    // 3: local user accounts (core/users), reviewed part verdicts (append-only), lookups by lot and recipe
    R"SQL(
CREATE TABLE users(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  role TEXT NOT NULL CHECK(role IN ('operator','engineer','admin')),
  password_hash TEXT NOT NULL,
  active INTEGER NOT NULL DEFAULT 1,
  failed_attempts INTEGER NOT NULL DEFAULT 0,
  locked_until TEXT NOT NULL DEFAULT '',
  created_time TEXT NOT NULL,
  last_login_time TEXT NOT NULL DEFAULT '');
CREATE TABLE run_verdicts(
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL REFERENCES runs(id),
  time TEXT NOT NULL,
  user TEXT NOT NULL,
  verdict TEXT NOT NULL,
  comment TEXT NOT NULL);
CREATE INDEX run_verdicts_by_run ON run_verdicts(run);
CREATE INDEX parts_by_lot ON parts(lot_number);
CREATE TRIGGER run_verdicts_append_only_u BEFORE UPDATE ON run_verdicts BEGIN SELECT RAISE(ABORT, 'reviewed verdicts are append-only'); END;
CREATE TRIGGER run_verdicts_append_only_d BEFORE DELETE ON run_verdicts BEGIN SELECT RAISE(ABORT, 'reviewed verdicts are append-only'); END;
)SQL",
    // 4: who started the run (the logged-in operator; the OS account for the command line)
    R"SQL(
ALTER TABLE runs ADD COLUMN operator TEXT NOT NULL DEFAULT '';
)SQL",
    // 5: a scratch's long axis on the part (both ends, part frame; NULL: no axis)
    R"SQL(
ALTER TABLE defects ADD COLUMN axis_a_x_m REAL;
ALTER TABLE defects ADD COLUMN axis_a_y_m REAL;
ALTER TABLE defects ADD COLUMN axis_a_z_m REAL;
ALTER TABLE defects ADD COLUMN axis_b_x_m REAL;
ALTER TABLE defects ADD COLUMN axis_b_y_m REAL;
ALTER TABLE defects ADD COLUMN axis_b_z_m REAL;
)SQL",
};
static_assert(sizeof(kMigrations) / sizeof(kMigrations[0]) == RecordStore::kSchemaVersion,
              "one migration step per schema version");

Result<void> migrate(sqlite3* db, int from, int to) {
  for (int v = from + 1; v <= to; ++v) {
    // Each step and its user_version bump commit together, so a crash mid-migration leaves the old version.
    auto begin = exec(db, "BEGIN IMMEDIATE", "starting the migration to schema version " + std::to_string(v));
    if (!begin) return begin;
    auto step = exec(db, kMigrations[v - 1], "migrating the schema to version " + std::to_string(v));
    if (step) step = exec(db, "PRAGMA user_version = " + std::to_string(v), "setting the schema version");
    if (step) step = exec(db, "COMMIT", "committing the migration to schema version " + std::to_string(v));
    if (!step) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      return step;
    }
  }
  return {};
}

std::string readBootId() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// Runs held by any store of this process (a second store in the same process must not see them as
// interrupted).
std::mutex& heldMutex() {
  static std::mutex m;
  return m;
}
std::multiset<std::string>& heldRuns() {
  static std::multiset<std::string> s;
  return s;
}

double secondsSinceIso(const std::string& iso) {
  std::tm tm{};
  int ms = 0;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%d.%dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec, &ms) < 6)
    return 1e18;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t t = timegm(&tm);
  const double then = static_cast<double>(t) + ms / 1000.0;
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return now - then;
}

bool fsyncPath(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

Result<void> makeDir(const std::string& path) {
  if (::mkdir(path.c_str(), 0755) == 0 || errno == EEXIST) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return {};
    return makeError(ErrorCode::kIoError,
                     "cannot create the image folder " + path + ": a file of that name exists");
  }
  return makeError(ErrorCode::kIoError,
                   "cannot create the image folder " + path + ": " + std::strerror(errno));
}

/// Writes bytes to `finalPath` through `finalPath.tmp`: write, fsync, rename, fsync of the folder. On failure
/// the temporary file is removed.
Result<void> writeImageFile(const std::string& dir, const std::string& finalPath,
                            const std::vector<uint8_t>& bytes) {
  const std::string tmp = finalPath + ".tmp";
  // No O_EXCL: a leftover temporary file of a killed process is simply overwritten.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    return makeError(ErrorCode::kIoError,
                     "cannot create the image file " + tmp + ": " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      return makeError(ErrorCode::kIoError, "cannot write the image file " + tmp + ": " + std::strerror(e) +
                                                (e == ENOSPC ? " (the disk is full)" : ""));
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    return makeError(ErrorCode::kIoError,
                     "cannot flush the image file " + tmp + " to disk: " + std::strerror(e));
  }
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    return makeError(ErrorCode::kIoError, "cannot close the image file " + tmp + ": " + std::strerror(e));
  }
  if (::rename(tmp.c_str(), finalPath.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    return makeError(ErrorCode::kIoError,
                     "cannot rename " + tmp + " to " + finalPath + ": " + std::strerror(e));
  }
  if (!fsyncPath(dir, true))
    return makeError(ErrorCode::kIoError,
                     "cannot flush the image folder " + dir + ": " + std::strerror(errno));
  return {};
}

bool validFormat(const std::string& f) {
  if (f.empty() || f.size() > 8) return false;
  for (char c : f)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))) return false;
  return true;
}

bool isJsonObject(const std::string& s) {
  const auto j = nlohmann::json::parse(s, nullptr, false);
  return !j.is_discarded() && j.is_object();
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// the store

struct RecordStore::Impl {
  std::string path;
  OpenMode mode = OpenMode::kReadWrite;
  sqlite3* db = nullptr;
  int versionOnOpen = 0;
  std::mutex mutex;
  std::set<std::string> held;  // runs this store owns
  std::string host = hostName();
  std::string bootId = readBootId();

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(heldMutex());
      for (const auto& id : held) {
        auto it = heldRuns().find(id);
        if (it != heldRuns().end()) heldRuns().erase(it);
      }
    }
    if (db) sqlite3_close_v2(db);
  }

  Error err(const std::string& what, int rc) const {
    return makeError(codeOf(rc), what + " in " + path + ": " + reasonOf(rc, db));
  }

  Result<void> requireWritable(const char* what) const {
    if (mode == OpenMode::kReadOnly)
      return makeError(ErrorCode::kIoError,
                       std::string("cannot ") + what + ": " + path + " is opened read-only");
    return {};
  }

  /// Row id and patch count of a run; kNotFound otherwise.
  Result<std::pair<long long, std::string>> runRow(const std::string& resultId) {
    Stmt s(db, "SELECT id, result_state FROM runs WHERE result_id = ?");
    s.bind(1, resultId);
    const int rc = s.step();
    if (rc == SQLITE_ROW) return std::make_pair(s.integer(0), s.text(1));
    if (rc == SQLITE_DONE)
      return makeError(ErrorCode::kNotFound, "no run with result id " + resultId + " in " + path);
    return err("reading run " + resultId, rc);
  }

  bool isInterrupted(const std::string& resultId, const std::string& state, long long pid,
                     const std::string& host_, const std::string& boot, const std::string& heartbeat) {
    if (state != "processing") return false;
    {
      std::lock_guard<std::mutex> lock(heldMutex());
      if (heldRuns().count(resultId)) return false;
    }
    if (host_ != host) return secondsSinceIso(heartbeat) > kHeartbeatTimeoutS;
    if (boot != bootId) return true;
    if (pid == static_cast<long long>(::getpid())) return true;  // ours, but no open store holds it
    if (pid <= 0) return true;
    // ESRCH: no such process. EPERM: alive under another user.
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }

  void hold(const std::string& id) {
    if (held.insert(id).second) {
      std::lock_guard<std::mutex> lock(heldMutex());
      heldRuns().insert(id);
    }
  }
  void release(const std::string& id) {
    if (held.erase(id)) {
      std::lock_guard<std::mutex> lock(heldMutex());
      auto it = heldRuns().find(id);
      if (it != heldRuns().end()) heldRuns().erase(it);
    }
  }

  Result<long long> insertEvent(long long runId, EventLevel level, const std::string& kind,
                                const std::string& message) {
    Stmt s(db, "INSERT INTO events(run, time, level, kind, message) VALUES(?,?,?,?,?)");
    if (runId > 0)
      s.bind(1, runId);
    else
      s.bindNull(1);
    s.bind(2, utcNowIso()).bind(3, eventLevelName(level)).bind(4, kind).bind(5, message);
    const int rc = s.step();
    if (rc != SQLITE_DONE) return err("appending an event", rc);
    return static_cast<long long>(sqlite3_last_insert_rowid(db));
  }

  Result<std::vector<RunSummary>> list(const RunFilter& f, const std::string& onlyResultId);
};

RecordStore::RecordStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RecordStore::~RecordStore() = default;

const std::string& RecordStore::path() const {
  return impl_->path;
}
std::string RecordStore::imageRoot() const {
  return impl_->path + ".images";
}
OpenMode RecordStore::mode() const {
  return impl_->mode;
}
int RecordStore::schemaVersionOnOpen() const {
  return impl_->versionOnOpen;
}
std::string RecordStore::imagePath(const ImageRow& row) const {
  return imageRoot() + "/" + row.relativePath;
}

Result<std::unique_ptr<RecordStore>> RecordStore::open(const std::string& path, OpenMode mode) {
  if (path.empty()) return makeError(ErrorCode::kInvalidArgument, "the records database path is empty");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->mode = mode;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode))
    return makeError(ErrorCode::kIoError, "cannot open the records database " + path + ": it is a folder");
  if (!exists && mode == OpenMode::kReadOnly)
    return makeError(ErrorCode::kNotFound, "the records database " + path + " does not exist");

  const int flags =
      (mode == OpenMode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
      SQLITE_OPEN_NOMUTEX;
  int rc = sqlite3_open_v2(path.c_str(), &impl->db, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string reason = impl->db ? sqlite3_errmsg(impl->db) : sqlite3_errstr(rc);
    if ((rc & 0xFF) == SQLITE_CANTOPEN) {
      const int e = errno;
      reason += e ? std::string(" (") + std::strerror(e) + ")" : std::string();
    }
    return makeError(codeOf(rc) == ErrorCode::kInternal ? ErrorCode::kIoError : codeOf(rc),
                     "cannot open the records database " + path + ": " + reason);
  }
  sqlite3* db = impl->db;
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, 5000);
  if (mode == OpenMode::kReadWrite && sqlite3_db_readonly(db, "main") == 1)
    return makeError(ErrorCode::kIoError, "cannot open the records database " + path +
                                              " for writing: the file or its folder is read-only");

  // The version first: a newer database must not be touched (not even switched to WAL).
  {
    Stmt s(db, "PRAGMA user_version");
    rc = s.step();
    if (rc != SQLITE_ROW) return impl->err("reading the schema version", rc);
    impl->versionOnOpen = static_cast<int>(s.integer(0));
  }
  const int version = impl->versionOnOpen;
  if (version > kSchemaVersion)
    return makeError(ErrorCode::kUnsupportedFormat,
                     "the records database " + path + " has schema version " + std::to_string(version) +
                         ", newer than this build's " + std::to_string(kSchemaVersion) +
                         "; open it with a newer SpecScan (the file was not modified)");
  if (version == 0) {
    Stmt s(db, "SELECT count(*) FROM sqlite_master");
    rc = s.step();
    if (rc != SQLITE_ROW) return impl->err("reading the schema", rc);
    if (s.integer(0) > 0)
      return makeError(
          ErrorCode::kUnsupportedFormat,
          path + " is an SQLite database but not a SpecScan records database (no schema version)");
  }
  if (mode == OpenMode::kReadOnly) {
    if (version < kSchemaVersion)
      return makeError(ErrorCode::kUnsupportedFormat,
                       "the records database " + path + " has the older schema version " +
                           std::to_string(version) + "; open it read-write once to migrate it to version " +
                           std::to_string(kSchemaVersion));
    auto fk = exec(db, "PRAGMA foreign_keys = ON", "configuring " + path);
    if (!fk) return fk.error();
    return std::unique_ptr<RecordStore>(new RecordStore(std::move(impl)));
  }

  // WAL lets the GUI read while a scan writes. synchronous=FULL: every commit (one per patch) is durable
  // before recordPatch() returns, also across a power cut; NORMAL would be crash-safe for the process but may
  // lose the last commits on power loss, which a quality record must not.
  {
    Stmt s(db, "PRAGMA journal_mode = WAL");
    rc = s.step();
    if (rc != SQLITE_ROW) return impl->err("switching to WAL", rc);
    if (s.text(0) != "wal")
      return makeError(ErrorCode::kIoError,
                       "cannot switch " + path + " to WAL journaling (got " + s.text(0) + ")");
  }
  for (const char* pragma : {"PRAGMA synchronous = FULL", "PRAGMA foreign_keys = ON"}) {
    auto r = exec(db, pragma, "configuring " + path);
    if (!r) return r.error();
  }
  auto m = migrate(db, version, kSchemaVersion);
  if (!m) return std::move(m.error()).withContext("opening " + path);
  auto dir = makeDir(path + ".images");
  if (!dir) return dir.error();
  return std::unique_ptr<RecordStore>(new RecordStore(std::move(impl)));
}

Result<long long> RecordStore::setMaxPageCount(long long pages) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Stmt s(impl_->db, ("PRAGMA max_page_count = " + std::to_string(pages)).c_str());
  const int rc = s.step();
  if (rc != SQLITE_ROW) return impl_->err("setting the page limit", rc);
  return s.integer(0);
}

namespace {
Result<long long> upsertRecipe(sqlite3* db, const std::string& path, const RecipeRef& r) {
  {
    Stmt s(db,
           "INSERT OR IGNORE INTO recipes(recipe_id, version, content_hash, body, creation_time) "
           "VALUES(?,?,?,?,?)");
    s.bind(1, r.recipeId).bind(2, r.version).bind(3, r.contentHash).bind(4, r.body).bind(5, utcNowIso());
    const int rc = s.step();
    if (rc != SQLITE_DONE) return s.error("storing recipe " + r.recipeId + " in " + path);
  }
  Stmt s(db, "SELECT id FROM recipes WHERE recipe_id = ? AND version = ? AND content_hash = ?");
  s.bind(1, r.recipeId).bind(2, r.version).bind(3, r.contentHash);
  const int rc = s.step();
  if (rc != SQLITE_ROW) return s.error("reading recipe " + r.recipeId + " in " + path);
  return s.integer(0);
}

/// BEGIN IMMEDIATE ... COMMIT, rolled back unless committed.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) {}
  ~Transaction() {
    if (open_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  Result<void> begin(const std::string& what) {
    auto r = exec(db_, "BEGIN IMMEDIATE", what);
    open_ = r.ok();
    return r;
  }
  Result<void> commit(const std::string& what) {
    auto r = exec(db_, "COMMIT", what);
    if (r) open_ = false;
    // A failed COMMIT (SQLITE_FULL, I/O) leaves the transaction open: the destructor rolls it back.
    return r;
  }

 private:
  sqlite3* db_;
  bool open_ = false;
};
}  // namespace

Result<long long> RecordStore::storeRecipe(const RecipeRef& recipe) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("store a recipe"); !w) return w.error();
  if (recipe.recipeId.empty()) return makeError(ErrorCode::kInvalidArgument, "the recipe id is empty");
  Transaction tx(impl_->db);
  if (auto b = tx.begin("storing a recipe in " + impl_->path); !b) return b.error();
  auto id = upsertRecipe(impl_->db, impl_->path, recipe);
  if (!id) return id;
  if (auto c = tx.commit("storing a recipe in " + impl_->path); !c) return c.error();
  return id;
}

Result<std::string> RecordStore::beginRun(const RunInfo& info) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("begin a run"); !w) return w.error();
  if (info.patchCount < 0)
    return makeError(ErrorCode::kInvalidArgument,
                     "run: patchCount must be >= 0, got " + std::to_string(info.patchCount));
  if (!isJsonObject(info.deviceSerialsJson))
    return makeError(ErrorCode::kInvalidArgument,
                     "run: deviceSerialsJson must be a JSON object, got '" + info.deviceSerialsJson + "'");
  sqlite3* db = impl_->db;
  const std::string what = "beginning a run in " + impl_->path;
  Transaction tx(db);
  if (auto b = tx.begin(what); !b) return b.error();
  const std::string now = utcNowIso();
  long long partId = 0;
  {
    Stmt s(
        db,
        "INSERT OR IGNORE INTO parts(serial_number, lot_number, product_id, creation_time) VALUES(?,?,?,?)");
    s.bind(1, info.part.serialNumber).bind(2, info.part.lotNumber).bind(3, info.part.productId).bind(4, now);
    if (s.step() != SQLITE_DONE) return s.error(what);
    Stmt q(db, "SELECT id FROM parts WHERE serial_number = ? AND lot_number = ? AND product_id = ?");
    q.bind(1, info.part.serialNumber).bind(2, info.part.lotNumber).bind(3, info.part.productId);
    if (q.step() != SQLITE_ROW) return q.error(what);
    partId = q.integer(0);
  }
  long long recipeRow = 0;
  if (!info.recipe.recipeId.empty()) {
    auto r = upsertRecipe(db, impl_->path, info.recipe);
    if (!r) return r.error();
    recipeRow = *r;
  }
  const std::string resultId = makeUuidV4();
  long long runId = 0;
  {
    Stmt s(
        db,
        "INSERT INTO runs(result_id, part, recipe, job_id, software_version, device_serials, creation_time, "
        "result_state, is_simulated, patch_count, owner_pid, owner_host, owner_boot_id, heartbeat_time, "
        "plan_hash, operator) "
        "VALUES(?,?,?,?,?,?,?,'processing',?,?,?,?,?,?,?,?)");
    s.bind(1, resultId).bind(2, partId);
    if (recipeRow > 0)
      s.bind(3, recipeRow);
    else
      s.bindNull(3);
    s.bind(4, info.jobId).bind(5, info.softwareVersion).bind(6, info.deviceSerialsJson).bind(7, now);
    s.bind(8, info.simulated).bind(9, info.patchCount).bind(10, static_cast<long long>(::getpid()));
    s.bind(11, impl_->host).bind(12, impl_->bootId).bind(13, now).bind(14, info.planHash);
    s.bind(15, info.operatorName);
    if (s.step() != SQLITE_DONE) return s.error(what);
    runId = static_cast<long long>(sqlite3_last_insert_rowid(db));
  }
  {
    for (int i = 0; i < info.patchCount; ++i) {
      Stmt one(db, "INSERT INTO patches(run, tour_index, status) VALUES(?, ?, 'pending')");
      one.bind(1, runId).bind(2, i);
      if (one.step() != SQLITE_DONE) return one.error(what);
    }
  }
  auto ev = impl_->insertEvent(runId, EventLevel::kInfo, "state", "run started");
  if (!ev) return ev.error();
  if (auto c = tx.commit(what); !c) return c.error();
  impl_->hold(resultId);
  return resultId;
}

Result<void> RecordStore::recordPatch(const PatchRecord& patch, const std::vector<ImageBlob>& images,
                                      const std::vector<DefectRecord>& defects) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("record a patch"); !w) return w.error();
  const std::string what = "recording patch " + std::to_string(patch.index) + " of run " + patch.resultId;
  for (size_t i = 0; i < images.size(); ++i) {
    if (!validFormat(images[i].format))
      return makeError(ErrorCode::kInvalidArgument, "patch image " + std::to_string(i) +
                                                        ": format must be 1-8 of [a-z0-9], got '" +
                                                        images[i].format + "'");
    if (images[i].bytes.empty())
      return makeError(ErrorCode::kInvalidArgument, "patch image " + std::to_string(i) + ": no bytes");
    if (images[i].width < 0 || images[i].height < 0)
      return makeError(ErrorCode::kInvalidArgument, "patch image " + std::to_string(i) + ": negative size");
    if (!isJsonObject(images[i].poseJson))
      return makeError(ErrorCode::kInvalidArgument,
                       "patch image " + std::to_string(i) + ": poseJson must be a JSON object");
  }
  for (size_t i = 0; i < defects.size(); ++i) {
    const auto& d = defects[i];
    if (d.imageIndex < -1 || d.imageIndex >= static_cast<int>(images.size()))
      return makeError(ErrorCode::kInvalidArgument, "defect " + std::to_string(i) + ": imageIndex " +
                                                        std::to_string(d.imageIndex) + " is not one of the " +
                                                        std::to_string(images.size()) + " images");
    if (!(d.score >= 0.0 && d.score <= 1.0) || !(d.sizeMm >= 0.0))
      return makeError(ErrorCode::kInvalidArgument,
                       "defect " + std::to_string(i) + ": score must be in [0, 1] and sizeMm >= 0");
    if (d.hasAxis && (!d.hasPosition || !d.axisA.allFinite() || !d.axisB.allFinite()))
      return makeError(ErrorCode::kInvalidArgument,
                       "defect " + std::to_string(i) + ": an axis needs a position and two finite ends");
  }
  if (patch.status == PatchStatus::kPending)
    return makeError(ErrorCode::kInvalidArgument,
                     "patch " + std::to_string(patch.index) + ": recording it as pending records nothing");

  sqlite3* db = impl_->db;
  Transaction tx(db);
  if (auto b = tx.begin(what + " in " + impl_->path); !b) return b.error();
  auto run = impl_->runRow(patch.resultId);
  if (!run) return run.error();
  const long long runId = run->first;
  if (run->second != "processing")
    return makeError(ErrorCode::kInvalidArgument,
                     "run " + patch.resultId + " is " + run->second + ", not processing");
  long long patchId = 0;
  int existingImages = 0;
  {
    Stmt s(db,
           "SELECT id, status, (SELECT count(*) FROM images WHERE patch = patches.id) FROM patches WHERE run "
           "= ? AND tour_index = ?");
    s.bind(1, runId).bind(2, patch.index);
    const int rc = s.step();
    if (rc == SQLITE_DONE)
      return makeError(ErrorCode::kNotFound,
                       "run " + patch.resultId + " has no patch " + std::to_string(patch.index));
    if (rc != SQLITE_ROW) return s.error(what);
    if (s.text(1) == "done")
      return makeError(ErrorCode::kInvalidArgument, "patch " + std::to_string(patch.index) + " of run " +
                                                        patch.resultId + " is already done");
    patchId = s.integer(0);
    existingImages = static_cast<int>(s.integer(2));
  }
  {
    Stmt s(db,
           "UPDATE patches SET status = ?, retries = ?, start_time = ?, end_time = ?, acquisition_s = ?, "
           "detection_s = ?, lines = ?, missing_lines = ?, message = ? WHERE id = ?");
    s.bind(1, patchStatusName(patch.status))
        .bind(2, patch.retries)
        .bind(3, patch.startTimeUtc)
        .bind(4, patch.endTimeUtc);
    s.bind(5, patch.acquisitionS).bind(6, patch.detectionS).bind(7, patch.lines).bind(8, patch.missingLines);
    s.bind(9, patch.message).bind(10, patchId);
    if (s.step() != SQLITE_DONE) return s.error(what);
  }

  // Files first (each durable before its row), removed again if anything after fails.
  std::vector<std::string> written;
  struct Cleanup {
    std::vector<std::string>* files;
    bool keep = false;
    ~Cleanup() {
      if (!keep)
        for (const auto& f : *files) ::unlink(f.c_str());
    }
  } cleanup{&written};
  const std::string runDir = imageRoot() + "/" + patch.resultId;
  if (!images.empty()) {
    if (auto d = makeDir(runDir); !d) return d.error();
  }
  std::vector<long long> imageIds;
  for (size_t i = 0; i < images.size(); ++i) {
    char name[96];
    std::snprintf(name, sizeof name, "patch_%04d_%d.", patch.index, existingImages + static_cast<int>(i));
    const std::string rel = patch.resultId + "/" + name + images[i].format;
    const std::string full = imageRoot() + "/" + rel;
    auto w = writeImageFile(runDir, full, images[i].bytes);
    if (!w) return std::move(w.error()).withContext(what);
    written.push_back(full);
    Stmt s(db,
           "INSERT INTO images(run, patch, path, sha256, size_bytes, width, height, pose) "
           "VALUES(?,?,?,?,?,?,?,?)");
    s.bind(1, runId)
        .bind(2, patchId)
        .bind(3, rel)
        .bind(4, sha256Hex(images[i].bytes.data(), images[i].bytes.size()));
    s.bind(5, static_cast<long long>(images[i].bytes.size()))
        .bind(6, images[i].width)
        .bind(7, images[i].height);
    s.bind(8, images[i].poseJson);
    if (s.step() != SQLITE_DONE) return s.error(what + " in " + impl_->path);
    imageIds.push_back(static_cast<long long>(sqlite3_last_insert_rowid(db)));
  }
  for (const auto& d : defects) {
    Stmt s(db,
           "INSERT INTO defects(run, patch, image, box_x, box_y, box_width, box_height, has_position, x_m, "
           "y_m, z_m, "
           "nx, ny, nz, size_mm, defect_class, score, auto_verdict, axis_a_x_m, axis_a_y_m, axis_a_z_m, "
           "axis_b_x_m, axis_b_y_m, axis_b_z_m) "
           "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s.bind(1, runId).bind(2, patchId);
    if (d.imageIndex >= 0)
      s.bind(3, imageIds[static_cast<size_t>(d.imageIndex)]);
    else
      s.bindNull(3);
    s.bind(4, d.boxX).bind(5, d.boxY).bind(6, d.boxWidth).bind(7, d.boxHeight).bind(8, d.hasPosition);
    for (int k = 0; k < 3; ++k) s.bind(9 + k, d.position[k]).bind(12 + k, d.normal[k]);
    s.bind(15, d.sizeMm).bind(16, d.defectClass).bind(17, d.score).bind(18, verdictName(d.autoVerdict));
    for (int k = 0; k < 3; ++k) {
      if (d.hasAxis) {
        s.bind(19 + k, d.axisA[k]).bind(22 + k, d.axisB[k]);
      } else {
        s.bindNull(19 + k);
        s.bindNull(22 + k);
      }
    }
    if (s.step() != SQLITE_DONE) return s.error(what + " in " + impl_->path);
  }
  {
    Stmt s(db, "UPDATE runs SET heartbeat_time = ? WHERE id = ?");
    s.bind(1, utcNowIso()).bind(2, runId);
    if (s.step() != SQLITE_DONE) return s.error(what);
  }
  if (auto c = tx.commit(what + " in " + impl_->path); !c) return c.error();
  cleanup.keep = true;
  return {};
}

Result<void> RecordStore::setPatchStatus(const std::string& resultId, int index, PatchStatus status,
                                         const std::string& message) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("set a patch status"); !w) return w.error();
  if (status == PatchStatus::kDone)
    return makeError(ErrorCode::kInvalidArgument,
                     "a patch becomes done through recordPatch(), with its results");
  auto run = impl_->runRow(resultId);
  if (!run) return run.error();
  Stmt s(impl_->db,
         "UPDATE patches SET status = ?, message = ? WHERE run = ? AND tour_index = ? AND status != 'done'");
  s.bind(1, patchStatusName(status)).bind(2, message).bind(3, run->first).bind(4, index);
  if (s.step() != SQLITE_DONE) return s.error("setting the status of patch " + std::to_string(index));
  if (sqlite3_changes(impl_->db) == 0)
    return makeError(ErrorCode::kInvalidArgument,
                     "run " + resultId + " has no unfinished patch " + std::to_string(index));
  return {};
}

Result<void> RecordStore::finishRun(const std::string& resultId, RunState state, Verdict verdict,
                                    double cycleTimeS, bool partial) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("finish a run"); !w) return w.error();
  if (state == RunState::kProcessing)
    return makeError(ErrorCode::kInvalidArgument, "finishRun: the final state cannot be processing");
  if (!(cycleTimeS >= 0.0))
    return makeError(ErrorCode::kInvalidArgument, "finishRun: cycle time must be >= 0 s");
  Transaction tx(impl_->db);
  const std::string what = "finishing run " + resultId + " in " + impl_->path;
  if (auto b = tx.begin(what); !b) return b.error();
  auto run = impl_->runRow(resultId);
  if (!run) return run.error();
  if (run->second != "processing")
    return makeError(ErrorCode::kInvalidArgument, "run " + resultId + " is already " + run->second);
  Stmt s(impl_->db,
         "UPDATE runs SET result_state = ?, verdict = ?, cycle_time_s = ?, is_partial = ?, end_time = ? "
         "WHERE id = ?");
  s.bind(1, runStateName(state)).bind(2, verdictName(verdict)).bind(3, cycleTimeS).bind(4, partial);
  s.bind(5, utcNowIso()).bind(6, run->first);
  if (s.step() != SQLITE_DONE) return s.error(what);
  auto ev =
      impl_->insertEvent(run->first, EventLevel::kInfo, "state",
                         std::string("run ") + runStateName(state) + ", verdict " + verdictName(verdict));
  if (!ev) return ev.error();
  if (auto c = tx.commit(what); !c) return c.error();
  impl_->release(resultId);
  return {};
}

Result<void> RecordStore::heartbeat(const std::string& resultId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("refresh a heartbeat"); !w) return w.error();
  if (!impl_->held.count(resultId))
    return makeError(ErrorCode::kInvalidArgument, "run " + resultId + " is not held by this store");
  Stmt s(impl_->db, "UPDATE runs SET heartbeat_time = ? WHERE result_id = ?");
  s.bind(1, utcNowIso()).bind(2, resultId);
  if (s.step() != SQLITE_DONE) return s.error("refreshing the heartbeat of run " + resultId);
  return {};
}

Result<void> RecordStore::claimRun(const std::string& resultId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("claim a run"); !w) return w.error();
  if (impl_->held.count(resultId)) return {};
  Transaction tx(impl_->db);
  const std::string what = "claiming run " + resultId + " in " + impl_->path;
  if (auto b = tx.begin(what); !b) return b.error();
  long long runId = 0;
  {
    Stmt s(impl_->db,
           "SELECT id, result_state, owner_pid, owner_host, owner_boot_id, heartbeat_time FROM runs WHERE "
           "result_id = ?");
    s.bind(1, resultId);
    const int rc = s.step();
    if (rc == SQLITE_DONE)
      return makeError(ErrorCode::kNotFound, "no run with result id " + resultId + " in " + impl_->path);
    if (rc != SQLITE_ROW) return s.error(what);
    if (s.text(1) != "processing")
      return makeError(ErrorCode::kInvalidArgument,
                       "run " + resultId + " is " + s.text(1) + " and cannot be resumed");
    if (!impl_->isInterrupted(resultId, s.text(1), s.integer(2), s.text(3), s.text(4), s.text(5)))
      return makeError(ErrorCode::kInvalidArgument, "run " + resultId +
                                                        " is still being recorded by process " +
                                                        std::to_string(s.integer(2)) + " on " + s.text(3));
    runId = s.integer(0);
  }
  Stmt u(impl_->db,
         "UPDATE runs SET owner_pid = ?, owner_host = ?, owner_boot_id = ?, heartbeat_time = ? WHERE id = ?");
  u.bind(1, static_cast<long long>(::getpid()))
      .bind(2, impl_->host)
      .bind(3, impl_->bootId)
      .bind(4, utcNowIso())
      .bind(5, runId);
  if (u.step() != SQLITE_DONE) return u.error(what);
  auto ev = impl_->insertEvent(
      runId, EventLevel::kInfo, "resume",
      "interrupted run resumed by process " + std::to_string(::getpid()) + " on " + impl_->host);
  if (!ev) return ev.error();
  if (auto c = tx.commit(what); !c) return c.error();
  impl_->hold(resultId);
  return {};
}

Result<int> RecordStore::resumePoint(const std::string& resultId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT r.patch_count, (SELECT min(tour_index) FROM patches p WHERE p.run = r.id AND p.status IN "
         "('pending','scanning')) FROM runs r WHERE r.result_id = ?");
  s.bind(1, resultId);
  const int rc = s.step();
  if (rc == SQLITE_DONE)
    return makeError(ErrorCode::kNotFound, "no run with result id " + resultId + " in " + impl_->path);
  if (rc != SQLITE_ROW) return s.error("reading the resume point of run " + resultId);
  return static_cast<int>(s.isNull(1) ? s.integer(0) : s.integer(1));
}

Result<long long> RecordStore::appendEvent(const std::string& resultId, EventLevel level,
                                           const std::string& kind, const std::string& message) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("append an event"); !w) return w.error();
  long long runId = 0;
  if (!resultId.empty()) {
    auto run = impl_->runRow(resultId);
    if (!run) return run.error();
    runId = run->first;
  }
  return impl_->insertEvent(runId, level, kind, message);
}

Result<long long> RecordStore::appendReview(const ReviewRecord& r) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("append a review"); !w) return w.error();
  if (r.user.empty()) return makeError(ErrorCode::kInvalidArgument, "review: the user is empty");
  {
    Stmt q(impl_->db, "SELECT 1 FROM defects WHERE id = ?");
    q.bind(1, r.defectId);
    const int rc = q.step();
    if (rc == SQLITE_DONE)
      return makeError(ErrorCode::kNotFound, "review: no defect " + std::to_string(r.defectId));
    if (rc != SQLITE_ROW) return q.error("reading defect " + std::to_string(r.defectId));
  }
  Stmt s(impl_->db,
         "INSERT INTO reviews(defect, user, time, decision, reason_code, comment) VALUES(?,?,?,?,?,?)");
  s.bind(1, r.defectId).bind(2, r.user).bind(3, utcNowIso()).bind(4, reviewDecisionName(r.decision));
  s.bind(5, r.reasonCode).bind(6, r.comment);
  if (s.step() != SQLITE_DONE) return s.error("appending a review in " + impl_->path);
  return static_cast<long long>(sqlite3_last_insert_rowid(impl_->db));
}

Result<long long> RecordStore::appendAudit(const AuditRecord& a) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("append an audit entry"); !w) return w.error();
  if (a.user.empty() || a.action.empty())
    return makeError(ErrorCode::kInvalidArgument, "audit: user and action must not be empty");
  Stmt s(impl_->db,
         "INSERT INTO audit_log(time, user, action, object, old_value, new_value) VALUES(?,?,?,?,?,?)");
  s.bind(1, utcNowIso())
      .bind(2, a.user)
      .bind(3, a.action)
      .bind(4, a.object)
      .bind(5, a.oldValue)
      .bind(6, a.newValue);
  if (s.step() != SQLITE_DONE) return s.error("appending an audit entry in " + impl_->path);
  return static_cast<long long>(sqlite3_last_insert_rowid(impl_->db));
}

Result<long long> RecordStore::appendRunVerdict(const std::string& resultId, const std::string& user,
                                                Verdict verdict, const std::string& comment) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto w = impl_->requireWritable("append a reviewed verdict"); !w) return w.error();
  if (user.empty()) return makeError(ErrorCode::kInvalidArgument, "reviewed verdict: the user is empty");
  auto run = impl_->runRow(resultId);
  if (!run) return run.error();
  if (run->second == "processing")
    return makeError(ErrorCode::kInvalidArgument, "reviewed verdict: run " + resultId +
                                                      " is still processing; review it once it has ended");
  Stmt s(impl_->db, "INSERT INTO run_verdicts(run, time, user, verdict, comment) VALUES(?,?,?,?,?)");
  s.bind(1, run->first).bind(2, utcNowIso()).bind(3, user).bind(4, verdictName(verdict)).bind(5, comment);
  if (s.step() != SQLITE_DONE) return s.error("appending a reviewed verdict in " + impl_->path);
  return static_cast<long long>(sqlite3_last_insert_rowid(impl_->db));
}

Result<std::vector<RunSummary>> RecordStore::Impl::list(const RunFilter& f, const std::string& onlyResultId) {
  std::string sql =
      "SELECT r.result_id, p.serial_number, p.lot_number, p.product_id, c.recipe_id, c.version, "
      "c.content_hash, "
      "r.job_id, r.software_version, r.device_serials, r.result_state, r.is_simulated, r.is_partial, "
      "r.verdict, "
      "r.creation_time, r.end_time, r.cycle_time_s, r.patch_count, "
      "(SELECT count(*) FROM patches x WHERE x.run = r.id AND x.status = 'done'), "
      "(SELECT count(*) FROM defects d WHERE d.run = r.id), r.plan_hash, r.owner_pid, r.owner_host, "
      "r.owner_boot_id, r.heartbeat_time, rv.verdict, rv.user, rv.time, r.operator "
      "FROM runs r LEFT JOIN run_verdicts rv ON rv.id = (SELECT max(id) FROM run_verdicts WHERE run = r.id) "
      "JOIN parts p ON p.id = r.part LEFT JOIN recipes c ON c.id = r.recipe WHERE 1";

  std::vector<std::string> args;
  if (!onlyResultId.empty()) {
    sql += " AND r.result_id = ?";
    args.push_back(onlyResultId);
  }
  if (!f.serialNumber.empty()) {
    sql += " AND p.serial_number = ?";
    args.push_back(f.serialNumber);
  }
  if (!f.productId.empty()) {
    sql += " AND p.product_id = ?";
    args.push_back(f.productId);
  }
  if (!f.lotNumber.empty()) {
    sql += " AND p.lot_number = ?";
    args.push_back(f.lotNumber);
  }
  if (!f.recipeId.empty()) {
    sql += " AND c.recipe_id = ?";
    args.push_back(f.recipeId);
  }
  if (f.verdict) {
    sql += " AND coalesce(rv.verdict, r.verdict) = ?";
    args.push_back(verdictName(*f.verdict));
  }
  if (f.state) {
    sql += " AND r.result_state = ?";
    args.push_back(runStateName(*f.state));
  }
  if (!f.fromUtc.empty()) {
    sql += " AND r.creation_time >= ?";
    args.push_back(f.fromUtc);
  }
  if (!f.toUtc.empty()) {
    sql += " AND r.creation_time <= ?";
    args.push_back(f.toUtc);
  }
  sql += " ORDER BY r.creation_time DESC, r.id DESC";
  Stmt s(db, sql.c_str());
  for (size_t i = 0; i < args.size(); ++i) s.bind(static_cast<int>(i) + 1, args[i]);
  std::vector<RunSummary> out;
  for (;;) {
    const int rc = s.step();
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return err("listing runs", rc);
    RunSummary r;
    r.resultId = s.text(0);
    r.part = {s.text(1), s.text(2), s.text(3)};
    r.recipeId = s.text(4);
    r.recipeVersion = static_cast<int>(s.integer(5));
    r.recipeHash = s.text(6);
    r.jobId = s.text(7);
    r.softwareVersion = s.text(8);
    r.deviceSerialsJson = s.text(9);
    const std::string state = s.text(10);
    auto st = parseRunState(state);
    r.state = st ? *st : RunState::kFailed;
    r.simulated = s.integer(11) != 0;
    r.partial = s.integer(12) != 0;
    auto v = parseVerdict(s.text(13));
    r.verdict = v ? *v : Verdict::kUndecided;
    r.creationTimeUtc = s.text(14);
    r.endTimeUtc = s.text(15);
    r.cycleTimeS = s.real(16);
    r.patchCount = static_cast<int>(s.integer(17));
    r.patchesDone = static_cast<int>(s.integer(18));
    r.defectCount = static_cast<int>(s.integer(19));
    r.planHash = s.text(20);
    r.interrupted = isInterrupted(r.resultId, state, s.integer(21), s.text(22), s.text(23), s.text(24));
    r.heartbeatTimeUtc = s.text(24);
    if (!s.isNull(25)) {
      auto rv = parseVerdict(s.text(25));
      if (rv) r.reviewedVerdict = *rv;
      r.reviewUser = s.text(26);
      r.reviewTimeUtc = s.text(27);
    }
    r.operatorName = s.text(28);
    if (f.onlyInterrupted && !r.interrupted) continue;
    out.push_back(std::move(r));
    if (f.limit > 0 && static_cast<int>(out.size()) >= f.limit) break;
  }
  return out;
}

Result<std::vector<RunSummary>> RecordStore::listRuns(const RunFilter& filter) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->list(filter, {});
}

Result<RunDetail> RecordStore::loadRun(const std::string& resultId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  sqlite3* db = impl_->db;
  // One read transaction: a consistent snapshot while a scan writes.
  auto b = exec(db, "BEGIN", "reading run " + resultId);
  if (!b) return b.error();
  struct End {
    sqlite3* db;
    ~End() { sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr); }
  } end{db};
  auto runs = impl_->list({}, resultId);
  if (!runs) return runs.error();
  if (runs->empty())
    return makeError(ErrorCode::kNotFound, "no run with result id " + resultId + " in " + impl_->path);
  RunDetail d;
  d.summary = runs->front();
  long long runId = 0;
  {
    Stmt s(db,
           "SELECT r.id, coalesce(c.body, '') FROM runs r LEFT JOIN recipes c ON c.id = r.recipe WHERE "
           "r.result_id = ?");
    s.bind(1, resultId);
    if (s.step() != SQLITE_ROW) return s.error("reading run " + resultId);
    runId = s.integer(0);
    d.recipeBody = s.text(1);
  }
  {
    Stmt s(db,
           "SELECT tour_index, status, retries, coalesce(start_time,''), coalesce(end_time,''), "
           "coalesce(acquisition_s,0), "
           "coalesce(detection_s,0), coalesce(lines,0), coalesce(missing_lines,0), message FROM patches "
           "WHERE run = ? "
           "ORDER BY tour_index");
    s.bind(1, runId);
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) {
      PatchRow p;
      p.index = static_cast<int>(s.integer(0));
      auto st = parsePatchStatus(s.text(1));
      p.status = st ? *st : PatchStatus::kFailed;
      p.retries = static_cast<int>(s.integer(2));
      p.startTimeUtc = s.text(3);
      p.endTimeUtc = s.text(4);
      p.acquisitionS = s.real(5);
      p.detectionS = s.real(6);
      p.lines = s.integer(7);
      p.missingLines = s.integer(8);
      p.message = s.text(9);
      d.patches.push_back(std::move(p));
    }
    if (rc != SQLITE_DONE) return s.error("reading the patches of run " + resultId);
  }
  {
    Stmt s(db,
           "SELECT i.id, p.tour_index, i.path, i.sha256, i.size_bytes, i.width, i.height, i.pose FROM images "
           "i JOIN "
           "patches p ON p.id = i.patch WHERE i.run = ? ORDER BY p.tour_index, i.id");
    s.bind(1, runId);
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) {
      ImageRow r;
      r.id = s.integer(0);
      r.patchIndex = static_cast<int>(s.integer(1));
      r.relativePath = s.text(2);
      r.sha256 = s.text(3);
      r.sizeBytes = s.integer(4);
      r.width = static_cast<int>(s.integer(5));
      r.height = static_cast<int>(s.integer(6));
      r.poseJson = s.text(7);
      d.images.push_back(std::move(r));
    }
    if (rc != SQLITE_DONE) return s.error("reading the images of run " + resultId);
  }
  {
    Stmt s(
        db,
        "SELECT d.id, p.tour_index, coalesce(d.image, 0), d.box_x, d.box_y, d.box_width, d.box_height, "
        "d.has_position, d.x_m, d.y_m, d.z_m, d.nx, d.ny, d.nz, d.size_mm, d.defect_class, d.score, "
        "d.auto_verdict, "
        "v.decision, v.user, v.time, d.axis_a_x_m, d.axis_a_y_m, d.axis_a_z_m, d.axis_b_x_m, d.axis_b_y_m, "
        "d.axis_b_z_m FROM defects d JOIN patches p ON p.id = d.patch "
        "LEFT JOIN reviews v ON v.id = (SELECT max(id) FROM reviews WHERE defect = d.id) "
        "WHERE d.run = ? ORDER BY p.tour_index, d.id");
    s.bind(1, runId);
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) {
      DefectRow r;
      r.id = s.integer(0);
      r.patchIndex = static_cast<int>(s.integer(1));
      r.imageId = s.integer(2);
      auto& x = r.defect;
      x.boxX = static_cast<int>(s.integer(3));
      x.boxY = static_cast<int>(s.integer(4));
      x.boxWidth = static_cast<int>(s.integer(5));
      x.boxHeight = static_cast<int>(s.integer(6));
      x.hasPosition = s.integer(7) != 0;
      x.position = {s.real(8), s.real(9), s.real(10)};
      x.normal = {s.real(11), s.real(12), s.real(13)};
      x.sizeMm = s.real(14);
      x.defectClass = s.text(15);
      x.score = s.real(16);
      auto v = parseVerdict(s.text(17));
      x.autoVerdict = v ? *v : Verdict::kUndecided;
      if (!s.isNull(18)) {
        auto dec = parseReviewDecision(s.text(18));
        if (dec) r.reviewDecision = *dec;
        r.reviewUser = s.text(19);
        r.reviewTimeUtc = s.text(20);
      }
      x.hasAxis = x.hasPosition;
      for (int k = 21; k < 27; ++k) x.hasAxis = x.hasAxis && !s.isNull(k);
      if (x.hasAxis) {
        x.axisA = {s.real(21), s.real(22), s.real(23)};
        x.axisB = {s.real(24), s.real(25), s.real(26)};
      }
      d.defects.push_back(std::move(r));
    }
    if (rc != SQLITE_DONE) return s.error("reading the defects of run " + resultId);
  }
  {
    Stmt s(db, "SELECT id, time, level, kind, message FROM events WHERE run = ? ORDER BY id");
    s.bind(1, runId);
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) {
      EventRow e;
      e.id = s.integer(0);
      e.timeUtc = s.text(1);
      auto l = parseEventLevel(s.text(2));
      e.level = l ? *l : EventLevel::kInfo;
      e.kind = s.text(3);
      e.message = s.text(4);
      d.events.push_back(std::move(e));
    }
    if (rc != SQLITE_DONE) return s.error("reading the events of run " + resultId);
  }
  return d;
}

Result<std::vector<ReviewRow>> RecordStore::reviewsOf(long long defectId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT id, user, time, decision, reason_code, comment FROM reviews WHERE defect = ? ORDER BY id");
  s.bind(1, defectId);
  std::vector<ReviewRow> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    ReviewRow r;
    r.id = s.integer(0);
    r.review.defectId = defectId;
    r.review.user = s.text(1);
    r.timeUtc = s.text(2);
    auto d = parseReviewDecision(s.text(3));
    r.review.decision = d ? *d : ReviewDecision::kUnsure;
    r.review.reasonCode = s.text(4);
    r.review.comment = s.text(5);
    out.push_back(std::move(r));
  }
  if (rc != SQLITE_DONE) return s.error("reading the reviews of defect " + std::to_string(defectId));
  return out;
}

Result<std::vector<AuditRow>> RecordStore::auditLog(int limit) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::string sql =
      "SELECT id, time, user, action, object, old_value, new_value FROM audit_log ORDER BY id DESC";
  if (limit > 0) sql += " LIMIT " + std::to_string(limit);
  Stmt s(impl_->db, sql.c_str());
  std::vector<AuditRow> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    AuditRow a;
    a.id = s.integer(0);
    a.timeUtc = s.text(1);
    a.audit = {s.text(2), s.text(3), s.text(4), s.text(5), s.text(6)};
    out.push_back(std::move(a));
  }
  if (rc != SQLITE_DONE) return s.error("reading the audit log");
  return std::vector<AuditRow>(out.rbegin(), out.rend());
}

namespace {
Result<ImageVerification> verifyRun(sqlite3* db, const std::string& root, long long runId) {
  Stmt s(db, "SELECT path, sha256, size_bytes FROM images WHERE run = ? ORDER BY id");
  s.bind(1, runId);
  ImageVerification v;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    ++v.checked;
    const std::string rel = s.text(0);
    auto h = sha256File(root + "/" + rel);
    if (!h)
      v.missing.push_back(rel);
    else if (*h != s.text(1))
      v.mismatched.push_back(rel);
  }
  if (rc != SQLITE_DONE) return s.error("reading the images");
  return v;
}
}  // namespace

Result<ImageVerification> RecordStore::verifyImages(const std::string& resultId) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto run = impl_->runRow(resultId);
  if (!run) return run.error();
  return verifyRun(impl_->db, imageRoot(), run->first);
}

Result<IntegrityReport> RecordStore::checkIntegrity() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  IntegrityReport report;
  sqlite3* db = impl_->db;
  {
    Stmt s(db, "PRAGMA integrity_check");
    int rc;
    while ((rc = s.step()) == SQLITE_ROW)
      if (s.text(0) != "ok") report.integrityErrors.push_back(s.text(0));
    if (rc != SQLITE_DONE) return impl_->err("checking integrity", rc);
  }
  {
    Stmt s(db, "PRAGMA foreign_key_check");
    int rc;
    while ((rc = s.step()) == SQLITE_ROW)
      report.foreignKeyErrors.push_back("table " + s.text(0) + " row " + s.text(1) + " refers to a missing " +
                                        s.text(2));
    if (rc != SQLITE_DONE) return impl_->err("checking foreign keys", rc);
  }
  std::vector<long long> runs;
  {
    Stmt s(db, "SELECT id FROM runs ORDER BY id");
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) runs.push_back(s.integer(0));
    if (rc != SQLITE_DONE) return impl_->err("listing runs", rc);
  }
  for (long long id : runs) {
    auto v = verifyRun(db, imageRoot(), id);
    if (!v) return v.error();
    report.imagesChecked += v->checked;
    for (const auto& m : v->mismatched) report.imageErrors.push_back("mismatch: " + m);
    for (const auto& m : v->missing) report.imageErrors.push_back("missing: " + m);
  }
  return report;
}

namespace detail {
Result<void> createDatabaseAtVersion(const std::string& path, int version) {
  if (version < 1 || version > RecordStore::kSchemaVersion)
    return makeError(ErrorCode::kInvalidArgument, "schema version must be in [1, " +
                                                      std::to_string(RecordStore::kSchemaVersion) +
                                                      "], got " + std::to_string(version));
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_close_v2(db);
    return makeError(ErrorCode::kIoError, "cannot create " + path + ": " + sqlite3_errstr(rc));
  }
  auto r = migrate(db, 0, version);
  sqlite3_close_v2(db);
  return r;
}
}  // namespace detail

std::string defaultRecordsPath() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  std::string base = xdg && *xdg ? std::string(xdg) : std::string();
  if (base.empty()) {
    const char* home = std::getenv("HOME");
    base = std::string(home && *home ? home : ".") + "/.local/share";
  }
  return base + "/specscan/records.db";
}

}  // namespace specscan::core
