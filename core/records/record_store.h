// Durable inspection records: one SQLite database per cell (runs, patches, images, defects, reviews, events,
// audit trail), images as files beside it with their SHA-256 in the database.
//
// Field names follow the OPC UA Machine Vision result (OPC 40100: ResultId, ProductId, RecipeId,
// CreationTime, ProcessingTimes, ResultState, IsSimulated, IsPartial) and QIF traceability (SerialNumber,
// LotNumber), so an OPC UA server or MES export is a mapping. See docs/records.md for the schema and the
// crash-safety design.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"

namespace specscan::core {

/// How a database is opened.
enum class OpenMode {
  /// Creates the file (and its parent-less image folder) when missing, migrates an older schema.
  kReadWrite,
  /// Browsing (GUI history, `specscan-cli runs`): SQLITE_OPEN_READONLY, never migrates or writes; a missing
  /// file is kNotFound, an older schema kUnsupportedFormat ("open it read-write once to migrate").
  kReadOnly,
};

/// OPC UA ResultState. Stored as lower-case text ("processing", ...).
/// "interrupted" is not stored: a run is interrupted when it is still kProcessing but no live process owns it
/// (RunSummary::interrupted, derived every time runs are read; see RecordStore).
enum class RunState { kProcessing, kCompleted, kAborted, kFailed };

/// State of one patch (one linear pass of the tour). kDone, kFailed and kSkipped are final.
enum class PatchStatus { kPending, kScanning, kDone, kFailed, kSkipped };

/// Verdict of a run (part) or the automatic verdict of one defect: kPass = within the recipe's rule
/// (a tolerated defect), kFail = counts against the part, kUndecided = not (yet) judged.
enum class Verdict { kUndecided, kPass, kFail };

/// A reviewer's decision on one defect.
enum class ReviewDecision { kAccept, kReject, kUnsure };

/// Severity of a run event.
enum class EventLevel { kDebug, kInfo, kWarning, kError };

/// Stable lower-case names: "processing", "completed", "aborted", "failed"; "pending", "scanning", "done",
/// "failed", "skipped"; "undecided", "pass", "fail"; "accept", "reject", "unsure"; "debug", "info",
/// "warning", "error".
const char* runStateName(RunState s);
const char* patchStatusName(PatchStatus s);
const char* verdictName(Verdict v);
const char* reviewDecisionName(ReviewDecision d);
const char* eventLevelName(EventLevel l);
/// Parse the names above; kInvalidArgument listing the accepted names otherwise.
Result<RunState> parseRunState(const std::string& name);
Result<PatchStatus> parsePatchStatus(const std::string& name);
Result<Verdict> parseVerdict(const std::string& name);
Result<ReviewDecision> parseReviewDecision(const std::string& name);
Result<EventLevel> parseEventLevel(const std::string& name);

/// Current UTC time as ISO 8601 with milliseconds: "2026-12-13T03:30:57.123Z" (the format of every stored
/// time, so text order is time order).
std::string utcNowIso();

/// A random (version 4) UUID, lower-case "xxxxxxxx-xxxx-4xxx-yxxx-xxxxxxxxxxxx", from std::random_device
/// seeding a 64-bit Mersenne twister per call. Thread-safe.
std::string makeUuidV4();

/// The part being inspected (QIF SerialNumber / LotNumber, OPC UA ProductId = the part number).
struct PartInfo {
  std::string serialNumber;  ///< may be empty for an unserialised part
  std::string lotNumber;
  std::string productId;  ///< part number; the recipe is chosen by it
};

/// The recipe a run used, stored once per (recipeId, version, contentHash) in table `recipes`.
struct RecipeRef {
  std::string recipeId;     ///< the part number the recipe is for (OPC UA RecipeId)
  int version = 0;          ///< the recipe's own version counter (Recipe::version)
  std::string contentHash;  ///< SHA-256 hex of the canonical recipe (recipeContentHash())
  std::string body;         ///< the recipe JSON as saved (may be empty when only the reference is known)
};

/// What beginRun() needs to know.
struct RunInfo {
  PartInfo part;
  RecipeRef recipe;
  std::string jobId;            ///< OPC UA JobId: an MES order or a free text; may be empty
  std::string softwareVersion;  ///< versionString() of the build that scans
  /// JSON object of device serials / firmware, e.g. {"robot":"20235500123","camera":"ACA2040-..."}.
  /// Must parse as a JSON object ("{}" when none); otherwise kInvalidArgument.
  std::string deviceSerialsJson = "{}";
  bool simulated = false;  ///< OPC UA IsSimulated: the simulated cell produced the data
  int patchCount = 0;      ///< patches in the tour; beginRun creates their rows as kPending (>= 0)
  std::string planHash;    ///< optional: hash of the plan that was executed (freshness checks)
  /// Who started the run: the logged-in user in the GUI, the OS account (or --operator) on the command
  /// line; may be empty (runs stored before schema version 4).
  std::string operatorName;
};

/// Results of one patch, written by recordPatch() in one transaction together with its images and defects.
struct PatchRecord {
  std::string resultId;
  int index = 0;  ///< position in the tour, 0-based, < RunInfo::patchCount
  PatchStatus status = PatchStatus::kDone;
  int retries = 0;           ///< acquisition attempts beyond the first
  std::string startTimeUtc;  ///< ISO 8601 (utcNowIso()); empty = unknown
  std::string endTimeUtc;
  double acquisitionS = 0.0;   ///< time spent acquiring lines (s)
  double detectionS = 0.0;     ///< time spent detecting (s)
  long long lines = 0;         ///< lines received
  long long missingLines = 0;  ///< lines expected but lost (packet loss, dropped frames)
  std::string message;         ///< why it failed / was skipped; empty when done
};

/// One image of a patch as the caller holds it: encoded bytes of a file format.
struct ImageBlob {
  std::string format = "png";  ///< file extension without dot, lower-case [a-z0-9]{1,8}: "png", "pgm", "raw"
  std::vector<uint8_t> bytes;  ///< the whole file content (non-empty)
  int width = 0;               ///< pixels (>= 0; 0 = unknown)
  int height = 0;              ///< lines
  /// JSON of the camera pose(s) while acquiring (e.g. {"T_part_camera_start":[...]}); "{}" when none.
  std::string poseJson = "{}";
};

/// One defect found on a patch.
struct DefectRecord {
  int imageIndex = -1;  ///< index into the images passed with it to recordPatch(); -1 = no image
  int boxX = 0, boxY = 0, boxWidth = 0, boxHeight = 0;  ///< pixel box in that image (half-open)
  bool hasPosition = false;                             ///< whether position/normal were mapped to the part
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< part frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();    ///< part frame, unit
  double sizeMm = 0.0;                                  ///< largest extent on the part, mm
  /// A scratch's long axis on the part (part frame, m; core::MappedDefect::endA/endB), so that a resumed run
  /// merges the stored pieces with new ones by their axes. Needs hasPosition; absent for other defects and
  /// for records made before schema version 5.
  bool hasAxis = false;
  Eigen::Vector3d axisA = Eigen::Vector3d::Zero(), axisB = Eigen::Vector3d::Zero();
  std::string defectClass;               ///< defectClassName(): "scratch", "pit", "dust", "other"
  double score = 0.0;                    ///< [0, 1]
  Verdict autoVerdict = Verdict::kFail;  ///< the recipe's verdict rule applied to this defect
};

/// A review decision (append-only: the current decision on a defect is its newest review).
struct ReviewRecord {
  long long defectId = 0;  ///< DefectRow::id
  std::string user;        ///< non-empty
  ReviewDecision decision = ReviewDecision::kUnsure;
  std::string reasonCode;  ///< e.g. "false_call", "scratch_ok_size"; may be empty
  std::string comment;
};

/// An audit entry (append-only): who changed what.
struct AuditRecord {
  std::string user;      ///< non-empty
  std::string action;    ///< e.g. "recipe.save", "run.resume"; non-empty
  std::string object;    ///< e.g. "recipe:4711-22@7", a result id
  std::string oldValue;  ///< free text or JSON
  std::string newValue;
};

// ---- rows as read back ----

struct PatchRow {
  int index = 0;
  PatchStatus status = PatchStatus::kPending;
  int retries = 0;
  std::string startTimeUtc, endTimeUtc;
  double acquisitionS = 0.0, detectionS = 0.0;
  long long lines = 0, missingLines = 0;
  std::string message;
};

struct ImageRow {
  long long id = 0;
  int patchIndex = 0;
  std::string relativePath;  ///< relative to RecordStore::imageRoot(): "<result_id>/patch_0003_0.png"
  std::string sha256;        ///< lower-case hex of the file bytes
  long long sizeBytes = 0;
  int width = 0, height = 0;
  std::string poseJson;
};

struct DefectRow {
  long long id = 0;
  int patchIndex = 0;
  long long imageId = 0;  ///< 0 = none
  DefectRecord defect;    ///< imageIndex is -1 here; use imageId
  /// The newest review, if any (decision and who/when).
  std::optional<ReviewDecision> reviewDecision;
  std::string reviewUser, reviewTimeUtc;
};

struct ReviewRow {
  long long id = 0;
  ReviewRecord review;
  std::string timeUtc;
};

struct EventRow {
  long long id = 0;
  std::string timeUtc;
  EventLevel level = EventLevel::kInfo;
  std::string kind;  ///< machine-readable category: "state", "protective_stop", "retry", ...
  std::string message;
};

struct AuditRow {
  long long id = 0;
  std::string timeUtc;
  AuditRecord audit;
};

/// One line of the run list (history view, `specscan-cli runs`).
struct RunSummary {
  std::string resultId;  ///< OPC UA ResultId (UUID v4)
  PartInfo part;
  std::string recipeId;
  int recipeVersion = 0;
  std::string recipeHash;
  std::string jobId;
  std::string softwareVersion;
  std::string deviceSerialsJson;
  RunState state = RunState::kProcessing;  ///< as stored
  /// Derived: state is kProcessing but the process that began (or claimed) the run is gone (another boot,
  /// a dead pid on this host, or the owner is this process but no open store holds it). For a run owned by
  /// a process on another host it is judged by the heartbeat: older than kHeartbeatTimeoutS.
  bool interrupted = false;
  bool simulated = false;  ///< IsSimulated
  bool partial = false;    ///< IsPartial: not every patch was scanned
  Verdict verdict = Verdict::kUndecided;
  std::string creationTimeUtc;  ///< CreationTime = start
  std::string endTimeUtc;       ///< empty while processing
  double cycleTimeS = 0.0;      ///< ProcessingTimes: start to finish as measured by the scan run
  int patchCount = 0;
  int patchesDone = 0;  ///< status kDone
  int defectCount = 0;
  std::string planHash;
  std::string operatorName;      ///< who started the run (RunInfo::operatorName)
  std::string heartbeatTimeUtc;  ///< the owner's last heartbeat (empty when none): a live run refreshes it
  /// The newest reviewed verdict (table run_verdicts, written when a review is closed), if any.
  std::optional<Verdict> reviewedVerdict;
  std::string reviewUser, reviewTimeUtc;  ///< who closed the newest review and when (empty when none)
  /// The verdict that counts: the reviewed one when the run was reviewed, otherwise the automatic one.
  Verdict finalVerdict() const;
  /// "processing", "completed", "aborted", "failed" or "interrupted" (for display and filters).
  std::string displayState() const;
};

/// Everything about one run.
struct RunDetail {
  RunSummary summary;
  std::string recipeBody;          ///< the recipe JSON the run used (may be empty)
  std::vector<PatchRow> patches;   ///< by index
  std::vector<ImageRow> images;    ///< by patch, then id
  std::vector<DefectRow> defects;  ///< by patch, then id
  std::vector<EventRow> events;    ///< by id (time order)
};

/// Filter for listRuns(); empty fields do not filter.
struct RunFilter {
  std::string serialNumber;
  std::string productId;
  std::optional<RunState> state;  ///< stored state
  bool onlyInterrupted = false;
  std::string fromUtc, toUtc;      ///< ISO 8601 bounds on CreationTime (inclusive)
  int limit = 0;                   ///< newest first; 0 = all
  std::string lotNumber;           ///< LotNumber, exact match
  std::string recipeId;            ///< RecipeId (part number of the recipe), exact match
  std::optional<Verdict> verdict;  ///< RunSummary::finalVerdict() (reviewed verdict, else automatic)
};

/// Result of verifyImages() for one run.
struct ImageVerification {
  int checked = 0;                      ///< image rows looked at
  std::vector<std::string> mismatched;  ///< relative paths whose bytes no longer hash to the stored SHA-256
  std::vector<std::string> missing;     ///< relative paths with no readable file
  bool ok() const { return mismatched.empty() && missing.empty(); }
};

/// Result of checkIntegrity() over the whole database.
struct IntegrityReport {
  std::vector<std::string> integrityErrors;   ///< PRAGMA integrity_check lines other than "ok"
  std::vector<std::string> foreignKeyErrors;  ///< PRAGMA foreign_key_check rows, as text
  std::vector<std::string> imageErrors;       ///< "mismatch: <path>" / "missing: <path>"
  int imagesChecked = 0;
  bool ok() const { return integrityErrors.empty() && foreignKeyErrors.empty() && imageErrors.empty(); }
};

/// Where the records database lives unless the user names one: $XDG_DATA_HOME/specscan/records.db, or
/// ~/.local/share/specscan/records.db when XDG_DATA_HOME is unset (the CLI and the window share it).
std::string defaultRecordsPath();

/// The store: one SQLite connection to one database file, plus the image folder `<db path>.images/`.
///
/// Durability: WAL journal, synchronous=FULL (each commit is on disk before the call returns; one fsync per
/// patch is negligible against seconds of scanning), foreign keys on, busy timeout 5 s so the GUI may browse
/// (kReadOnly) while a scan writes. Reviews, events and the audit log are append-only: triggers RAISE(ABORT)
/// on UPDATE or DELETE.
///
/// Ownership of processing runs: beginRun() and claimRun() stamp the run with this process's pid, host name,
/// boot id and a heartbeat time; the store keeps it in its set of held runs until finishRun() or destruction.
///
/// Thread-safety: every method locks one internal mutex, so a store may be shared between threads (calls are
/// serialised). Several stores (processes) may open the same file; writers wait up to the busy timeout.
///
/// Errors: kNotFound (missing file in read-only mode, unknown result id / patch), kIoError (read-only file or
/// folder, disk full (SQLITE_FULL, ENOSPC), database locked beyond the timeout, fsync failure; message names
/// the path), kCorruptData (not a database, malformed), kUnsupportedFormat (schema newer than this build, or
/// older in read-only mode), kInvalidArgument (bad field, named). A failed write leaves nothing behind: the
/// transaction rolls back and image files it wrote are removed.
class RecordStore {
 public:
  /// Schema version this build writes (PRAGMA user_version).
  static constexpr int kSchemaVersion = 5;
  /// A processing run owned by a process on another host counts as interrupted after this long without a
  /// heartbeat (s).
  static constexpr double kHeartbeatTimeoutS = 120.0;

  /// Opens (kReadWrite: creates / migrates) the database at `path`. A database with a newer user_version is
  /// rejected with kUnsupportedFormat and not modified.
  static Result<std::unique_ptr<RecordStore>> open(const std::string& path,
                                                   OpenMode mode = OpenMode::kReadWrite);
  ~RecordStore();
  RecordStore(const RecordStore&) = delete;
  RecordStore& operator=(const RecordStore&) = delete;

  const std::string& path() const;
  /// `<path>.images`: image files live in `<imageRoot>/<result_id>/`.
  std::string imageRoot() const;
  OpenMode mode() const;
  /// PRAGMA user_version found on open, before any migration (0 for a new file).
  int schemaVersionOnOpen() const;

  /// Stores the recipe (if not yet stored with the same id, version and hash) and returns its row id.
  Result<long long> storeRecipe(const RecipeRef& recipe);

  /// Starts a run: part row (found or created), recipe row, run row in kProcessing with CreationTime now,
  /// `patchCount` pending patch rows, all in one transaction. Returns the new ResultId (UUID v4).
  Result<std::string> beginRun(const RunInfo& info);

  /// Writes one patch's results in one transaction: each image is written to a temporary name in the run's
  /// image folder, fsynced, renamed and the folder fsynced, then the patch row is updated and the image and
  /// defect rows inserted. On any failure nothing of the patch is committed and its new image files are
  /// removed. A patch already kDone is kInvalidArgument; other states may be recorded again (retry after
  /// resume). The run must be kProcessing.
  Result<void> recordPatch(const PatchRecord& patch, const std::vector<ImageBlob>& images = {},
                           const std::vector<DefectRecord>& defects = {});

  /// Sets a patch's status without results (kScanning when acquisition starts, kSkipped). kDone patches are
  /// final (kInvalidArgument).
  Result<void> setPatchStatus(const std::string& resultId, int index, PatchStatus status,
                              const std::string& message = {});

  /// Ends a run: state (not kProcessing), verdict, cycle time (s, >= 0), IsPartial, end time now.
  Result<void> finishRun(const std::string& resultId, RunState state, Verdict verdict, double cycleTimeS,
                         bool partial = false);

  /// Refreshes the heartbeat of a run this store holds (the scan run calls it every few seconds).
  Result<void> heartbeat(const std::string& resultId);

  /// Takes over an interrupted run for this process (resume): kInvalidArgument when it is not kProcessing or
  /// still owned by a live process. Logs an event "resume".
  Result<void> claimRun(const std::string& resultId);

  /// The tour index to resume at: the lowest patch index whose status is kPending or kScanning (kFailed and
  /// kSkipped are final results). patchCount when every patch is finished. kNotFound for an unknown run.
  Result<int> resumePoint(const std::string& resultId);

  /// Appends a run event (time = now). Returns its id.
  Result<long long> appendEvent(const std::string& resultId, EventLevel level, const std::string& kind,
                                const std::string& message);
  /// Appends a review (time = now); kNotFound for an unknown defect. Returns its id.
  Result<long long> appendReview(const ReviewRecord& review);
  /// Appends an audit entry (time = now). Returns its id.
  Result<long long> appendAudit(const AuditRecord& audit);
  /// Appends a reviewed part verdict (table run_verdicts, append-only; the newest row is
  /// RunSummary::reviewedVerdict). The run must have ended (not kProcessing): kInvalidArgument otherwise;
  /// kNotFound for an unknown run. ReviewSession::close() calls it. Returns the row id.
  Result<long long> appendRunVerdict(const std::string& resultId, const std::string& user, Verdict verdict,
                                     const std::string& comment = {});

  /// Runs matching the filter, newest first.
  Result<std::vector<RunSummary>> listRuns(const RunFilter& filter = {});
  /// One run with its patches, images, defects (with their newest review) and events.
  Result<RunDetail> loadRun(const std::string& resultId);
  /// Every review of a defect, oldest first.
  Result<std::vector<ReviewRow>> reviewsOf(long long defectId);
  /// The audit log, oldest first (limit 0 = all; otherwise the newest `limit`, still oldest first).
  Result<std::vector<AuditRow>> auditLog(int limit = 0);

  /// Absolute path of an image row's file.
  std::string imagePath(const ImageRow& row) const;
  /// Re-hashes every stored image of the run.
  Result<ImageVerification> verifyImages(const std::string& resultId);
  /// PRAGMA integrity_check, PRAGMA foreign_key_check and every image of every run.
  Result<IntegrityReport> checkIntegrity();

  /// Caps the database file at `pages` pages (PRAGMA max_page_count, this connection only): a quota for a
  /// small disk; writes beyond it fail with kIoError "database full" and roll back. Returns the cap in
  /// effect.
  Result<long long> setMaxPageCount(long long pages);

 private:
  struct Impl;
  explicit RecordStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// SHA-256 (libsodium) of bytes / of a file's content, as lower-case hex. The file variant: kNotFound,
/// kUnreadable or kIoError naming the path.
std::string sha256Hex(const void* data, size_t size);
std::string sha256Hex(const std::string& bytes);
Result<std::string> sha256File(const std::string& path);

namespace detail {
/// Creates an empty database at `path` with the schema of an older `version` (1 .. kSchemaVersion), as an
/// earlier build would have written it; for migration tests. kInvalidArgument for another version.
Result<void> createDatabaseAtVersion(const std::string& path, int version);
}  // namespace detail

}  // namespace specscan::core
