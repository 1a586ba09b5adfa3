// Inspection records: schema and migration, append-only tables, a run round trip, image checksums,
// read-only and full disks, and a process killed while recording.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <random>
#include <thread>

#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/records/record_store.h"

using namespace specscan::core;

namespace {

RunInfo sampleRun(int patches) {
  RunInfo info;
  info.part = {"SN-0001", "LOT-7", "4711-22"};
  info.recipe = {"4711-22", 3, std::string(64, 'a'), R"({"format":"specscan-recipe"})"};
  info.jobId = "JOB-1";
  info.softwareVersion = "0.1.0";
  info.deviceSerialsJson = R"({"robot":"UR3-123","camera":"LS-9"})";
  info.simulated = true;
  info.patchCount = patches;
  return info;
}

ImageBlob blob(int seed, size_t size = 4096) {
  ImageBlob b;
  b.format = "pgm";
  std::mt19937 rng(static_cast<unsigned>(seed));
  const std::string header = "P5\n64 " + std::to_string(size / 64) + "\n255\n";
  b.bytes.assign(header.begin(), header.end());
  for (size_t i = 0; i < size; ++i) b.bytes.push_back(static_cast<uint8_t>(rng()));
  b.width = 64;
  b.height = static_cast<int>(size / 64);
  b.poseJson = R"({"T_part_camera_start":[0,0,0.1,0,0,0]})";
  return b;
}

DefectRecord defect(int imageIndex, double score) {
  DefectRecord d;
  d.imageIndex = imageIndex;
  d.boxX = 10;
  d.boxY = 20;
  d.boxWidth = 5;
  d.boxHeight = 30;
  d.hasPosition = true;
  d.position = {0.01, 0.02, 0.03};
  d.normal = {0, 0, 1};
  d.sizeMm = 1.5;
  d.defectClass = "scratch";
  d.score = score;
  d.autoVerdict = Verdict::kFail;
  return d;
}

PatchRecord patchRec(const std::string& id, int index) {
  PatchRecord p;
  p.resultId = id;
  p.index = index;
  p.status = PatchStatus::kDone;
  p.startTimeUtc = utcNowIso();
  p.endTimeUtc = utcNowIso();
  p.acquisitionS = 1.25;
  p.detectionS = 0.5;
  p.lines = 4000;
  p.missingLines = 3;
  return p;
}

/// Runs SQL directly (to test what the store must refuse); returns the SQLite result code.
int rawExec(const std::string& path, const std::string& sql, std::string* message = nullptr) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  char* msg = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
  if (message) *message = msg ? msg : "";
  sqlite3_free(msg);
  sqlite3_close(db);
  return rc;
}

long long rawCount(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr);
  long long n = -1;
  if (sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

int userVersion(const std::string& path) {
  return static_cast<int>(rawCount(path, "PRAGMA user_version"));
}

QString msgOf(const Error& e) {
  return QString::fromStdString(e.toString());
}

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : qPrintable(msgOf(r_.error()))); \
  } while (false)

// The child of killedWhileRecording: records patches until killed. Never returns.
[[noreturn]] void recordForever(const std::string& dbPath, int writeFd) {
  auto store = RecordStore::open(dbPath);
  if (!store) _exit(2);
  auto id = (*store)->beginRun(sampleRun(100000));
  if (!id) _exit(3);
  const std::string text = *id + "\n";
  if (::write(writeFd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) _exit(4);
  ::close(writeFd);
  for (int i = 0;; ++i) {
    auto r = (*store)->recordPatch(patchRec(*id, i), {blob(i, 2048), blob(i + 1000000, 1024)},
                                   {defect(0, 0.5), defect(1, 0.7), defect(-1, 0.1)});
    if (!r) _exit(5);
  }
}

}  // namespace

class TestRecordStore : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  int n_ = 0;
  std::string freshPath() { return dir_.filePath(QString("db%1.sqlite").arg(++n_)).toStdString(); }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void uuidAndTime() {
    const std::string a = makeUuidV4(), b = makeUuidV4();
    QCOMPARE(a.size(), size_t(36));
    QVERIFY(a != b);
    QCOMPARE(a[14], '4');
    QVERIFY(QString("89ab").contains(QChar(a[19])));
    QVERIFY(QRegularExpression("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}Z$")
                .match(QString::fromStdString(utcNowIso()))
                .hasMatch());
    QCOMPARE(sha256Hex(std::string("abc")),
             std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
  }

  void schemaCreated() {
    const std::string path = freshPath();
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    QCOMPARE((*store)->schemaVersionOnOpen(), 0);
    QCOMPARE(userVersion(path), RecordStore::kSchemaVersion);
    QCOMPARE(rawCount(path,
                      "SELECT count(*) FROM sqlite_master WHERE type='table' AND name IN ('parts','recipes',"
                      "'runs','patches','images','defects','reviews','events','audit_log')"),
             9LL);
    // Version 3: accounts and reviewed verdicts (append-only like reviews, events and the audit log).
    QCOMPARE(rawCount(path,
                      "SELECT count(*) FROM sqlite_master WHERE type='table' AND name IN ('users',"
                      "'run_verdicts')"),
             2LL);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM sqlite_master WHERE type='trigger'"), 8LL);
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr);
    QCOMPARE(sqlite3_step(st), SQLITE_ROW);
    QCOMPARE(QString(reinterpret_cast<const char*>(sqlite3_column_text(st, 0))), QString("wal"));
    sqlite3_finalize(st);
    sqlite3_close(db);
    QVERIFY(QFileInfo(QString::fromStdString((*store)->imageRoot())).isDir());
  }

  void migratesOlderVersion() {
    const std::string path = freshPath();
    REQUIRE_OK(detail::createDatabaseAtVersion(path, 1));
    QCOMPARE(userVersion(path), 1);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM pragma_table_info('runs') WHERE name='plan_hash'"), 0LL);
    // Read-only browsing does not migrate.
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    QVERIFY(!ro);
    QCOMPARE(ro.error().code, ErrorCode::kUnsupportedFormat);
    QVERIFY(msgOf(ro.error()).contains("read-write once to migrate"));
    QCOMPARE(userVersion(path), 1);
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    QCOMPARE((*store)->schemaVersionOnOpen(), 1);
    QCOMPARE(userVersion(path), RecordStore::kSchemaVersion);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM pragma_table_info('runs') WHERE name='plan_hash'"), 1LL);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM pragma_table_info('runs') WHERE name='operator'"), 1LL);
    auto id = (*store)->beginRun(sampleRun(2));
    REQUIRE_OK(id);
    auto migrated = (*store)->loadRun(*id);
    REQUIRE_OK(migrated);
    QVERIFY(migrated->summary.operatorName.empty());
    QCOMPARE(rawCount(path, "SELECT count(*) FROM pragma_table_info('defects') WHERE name LIKE 'axis_%'"),
             6LL);
    QVERIFY(!detail::createDatabaseAtVersion(freshPath(), 99));
  }

  void newerVersionRejectedUntouched() {
    const std::string path = freshPath();
    { REQUIRE_OK(RecordStore::open(path)); }
    QCOMPARE(rawExec(path, "PRAGMA journal_mode=DELETE; PRAGMA user_version = 42"), SQLITE_OK);
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    auto store = RecordStore::open(path);
    QVERIFY(!store);
    QCOMPARE(store.error().code, ErrorCode::kUnsupportedFormat);
    QVERIFY(msgOf(store.error()).contains("newer"));
    QVERIFY(msgOf(store.error()).contains(QString::fromStdString(path)));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QVERIFY(!QFileInfo::exists(QString::fromStdString(path + "-wal")));
  }

  void notADatabase() {
    const std::string path = freshPath();
    {
      std::ofstream out(path, std::ios::binary);
      out << std::string(8192, 'x');
    }
    auto store = RecordStore::open(path);
    QVERIFY(!store);
    QCOMPARE(store.error().code, ErrorCode::kCorruptData);
    QVERIFY(msgOf(store.error()).contains(QString::fromStdString(path)));
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    QVERIFY(!ro);
    QCOMPARE(ro.error().code, ErrorCode::kCorruptData);
    // Another application's SQLite database is refused, not adopted.
    const std::string other = freshPath();
    QCOMPARE(rawExec(other, "CREATE TABLE t(x)"), SQLITE_OK);
    auto o = RecordStore::open(other);
    QVERIFY(!o);
    QCOMPARE(o.error().code, ErrorCode::kUnsupportedFormat);
    auto missing = RecordStore::open(dir_.filePath("missing.sqlite").toStdString(), OpenMode::kReadOnly);
    QVERIFY(!missing);
    QCOMPARE(missing.error().code, ErrorCode::kNotFound);
    QVERIFY(!RecordStore::open(""));
  }

  void appendOnlyEnforced() {
    const std::string path = freshPath();
    long long reviewId = 0, defectId = 0;
    {
      auto store = RecordStore::open(path);
      REQUIRE_OK(store);
      auto id = (*store)->beginRun(sampleRun(1));
      REQUIRE_OK(id);
      REQUIRE_OK((*store)->recordPatch(patchRec(*id, 0), {blob(1)}, {defect(0, 0.9)}));
      auto run = (*store)->loadRun(*id);
      REQUIRE_OK(run);
      defectId = run->defects.at(0).id;
      auto rv = (*store)->appendReview({defectId, "anna", ReviewDecision::kReject, "scratch", "deep"});
      REQUIRE_OK(rv);
      reviewId = *rv;
      REQUIRE_OK((*store)->appendReview({defectId, "bert", ReviewDecision::kAccept, "false_call", ""}));
      REQUIRE_OK((*store)->appendAudit({"anna", "recipe.save", "recipe:4711-22@3", "2", "3"}));
      REQUIRE_OK((*store)->appendEvent(*id, EventLevel::kWarning, "retry", "packet loss"));
      QVERIFY(!(*store)->appendRunVerdict(*id, "anna", Verdict::kPass).ok());  // still processing
      REQUIRE_OK((*store)->finishRun(*id, RunState::kCompleted, Verdict::kFail, 1.0));
      REQUIRE_OK((*store)->appendRunVerdict(*id, "anna", Verdict::kPass, "reviewed"));
      QCOMPARE((*store)->appendRunVerdict("no-such-run", "anna", Verdict::kPass).error().code,
               ErrorCode::kNotFound);
      auto newest = (*store)->loadRun(*id);
      REQUIRE_OK(newest);
      QVERIFY(newest->defects.at(0).reviewDecision.has_value());
      QCOMPARE(*newest->defects.at(0).reviewDecision, ReviewDecision::kAccept);
      QCOMPARE(newest->defects.at(0).reviewUser, std::string("bert"));
      auto all = (*store)->reviewsOf(defectId);
      REQUIRE_OK(all);
      QCOMPARE(int(all->size()), 2);
      QCOMPARE(all->at(0).review.user, std::string("anna"));
      auto bad = (*store)->appendReview({defectId + 100, "anna", ReviewDecision::kAccept, "", ""});
      QVERIFY(!bad);
      QCOMPARE(bad.error().code, ErrorCode::kNotFound);
      QVERIFY(!(*store)->appendReview({defectId, "", ReviewDecision::kAccept, "", ""}));
      auto audit = (*store)->auditLog();
      REQUIRE_OK(audit);
      QCOMPARE(int(audit->size()), 1);
    }
    std::string msg;
    QCOMPARE(rawExec(path, "UPDATE reviews SET decision='accept' WHERE id=" + std::to_string(reviewId), &msg),
             SQLITE_CONSTRAINT);
    QVERIFY(QString::fromStdString(msg).contains("append-only"));
    QCOMPARE(rawExec(path, "DELETE FROM reviews", &msg), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "UPDATE events SET message='x'"), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "DELETE FROM events"), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "UPDATE audit_log SET user='x'"), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "DELETE FROM audit_log"), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "UPDATE run_verdicts SET verdict='fail'"), SQLITE_CONSTRAINT);
    QCOMPARE(rawExec(path, "DELETE FROM run_verdicts"), SQLITE_CONSTRAINT);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM reviews"), 2LL);
    // Foreign keys: a defect with reviews cannot disappear.
    QCOMPARE(rawExec(path, "PRAGMA foreign_keys=ON; DELETE FROM defects"), SQLITE_CONSTRAINT);
  }

  void fullRunRoundTrip() {
    const std::string path = freshPath();
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    RecordStore& s = **store;
    RunInfo info = sampleRun(3);
    info.planHash = "plan-1";
    info.operatorName = "anna.k";
    auto id = s.beginRun(info);
    REQUIRE_OK(id);
    QCOMPARE(*s.resumePoint(*id), 0);
    {
      auto started = s.loadRun(*id);
      REQUIRE_OK(started);
      QCOMPARE(started->summary.operatorName, std::string("anna.k"));
    }
    REQUIRE_OK(s.setPatchStatus(*id, 0, PatchStatus::kScanning));
    DefectRecord withAxis = defect(0, 0.9);
    withAxis.hasAxis = true;
    withAxis.axisA = {0.008, 0.02, 0.03};
    withAxis.axisB = {0.012, 0.021, 0.0299};
    REQUIRE_OK(
        s.recordPatch(patchRec(*id, 0), {blob(1), blob(2)}, {withAxis, defect(1, 0.4), defect(-1, 0.2)}));
    QCOMPARE(*s.resumePoint(*id), 1);
    PatchRecord failed = patchRec(*id, 1);
    failed.status = PatchStatus::kFailed;
    failed.retries = 2;
    failed.message = "protective stop";
    REQUIRE_OK(s.recordPatch(failed));
    REQUIRE_OK(s.setPatchStatus(*id, 2, PatchStatus::kSkipped, "unreachable"));
    QCOMPARE(*s.resumePoint(*id), 3);
    // Done is final.
    auto again = s.recordPatch(patchRec(*id, 0), {blob(3)}, {});
    QVERIFY(!again);
    QCOMPARE(again.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(!s.recordPatch(patchRec(*id, 7)));
    QVERIFY(!s.recordPatch(patchRec("no-such-run", 0)));
    QVERIFY(!s.recordPatch(patchRec(*id, 2), {}, {defect(3, 0.5)}));  // image index out of range
    // An axis needs a position and finite ends.
    DefectRecord badAxis = defect(-1, 0.5);
    badAxis.hasAxis = true;
    badAxis.axisB.x() = std::nan("");
    auto refused = s.recordPatch(patchRec(*id, 2), {}, {badAxis});
    QVERIFY(!refused);
    QCOMPARE(refused.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(msgOf(refused.error()).contains("axis"));
    badAxis.axisB.x() = 0.0;
    badAxis.hasPosition = false;
    QVERIFY(!s.recordPatch(patchRec(*id, 2), {}, {badAxis}));
    REQUIRE_OK(s.appendEvent(*id, EventLevel::kInfo, "stage", "detect"));
    REQUIRE_OK(s.heartbeat(*id));
    {
      auto listed = s.listRuns();
      REQUIRE_OK(listed);
      QCOMPARE(int(listed->size()), 1);
      QCOMPARE(listed->at(0).displayState(), std::string("processing"));
      QVERIFY(!listed->at(0).interrupted);
    }
    REQUIRE_OK(s.finishRun(*id, RunState::kCompleted, Verdict::kFail, 42.5, true));
    QVERIFY(!s.finishRun(*id, RunState::kAborted, Verdict::kFail, 1.0));
    QVERIFY(!s.recordPatch(patchRec(*id, 2)));  // the run is finished

    // A second, read-only store (the GUI) sees everything.
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    REQUIRE_OK(ro);
    auto detail = (*ro)->loadRun(*id);
    REQUIRE_OK(detail);
    const RunSummary& sum = detail->summary;
    QCOMPARE(sum.resultId, *id);
    QCOMPARE(sum.part.serialNumber, std::string("SN-0001"));
    QCOMPARE(sum.part.lotNumber, std::string("LOT-7"));
    QCOMPARE(sum.part.productId, std::string("4711-22"));
    QCOMPARE(sum.recipeId, std::string("4711-22"));
    QCOMPARE(sum.recipeVersion, 3);
    QCOMPARE(sum.jobId, std::string("JOB-1"));
    QCOMPARE(sum.softwareVersion, std::string("0.1.0"));
    QCOMPARE(sum.deviceSerialsJson, info.deviceSerialsJson);
    QCOMPARE(sum.state, RunState::kCompleted);
    QCOMPARE(sum.verdict, Verdict::kFail);
    QVERIFY(sum.simulated);
    QVERIFY(sum.partial);
    QCOMPARE(sum.cycleTimeS, 42.5);
    QCOMPARE(sum.patchCount, 3);
    QCOMPARE(sum.patchesDone, 1);
    QCOMPARE(sum.defectCount, 3);
    QCOMPARE(sum.planHash, std::string("plan-1"));
    QVERIFY(!sum.endTimeUtc.empty());
    QVERIFY(sum.creationTimeUtc <= sum.endTimeUtc);
    QCOMPARE(detail->recipeBody, info.recipe.body);
    QCOMPARE(int(detail->patches.size()), 3);
    QCOMPARE(detail->patches[0].status, PatchStatus::kDone);
    QCOMPARE(detail->patches[0].lines, 4000LL);
    QCOMPARE(detail->patches[0].missingLines, 3LL);
    QCOMPARE(detail->patches[0].acquisitionS, 1.25);
    QCOMPARE(detail->patches[1].status, PatchStatus::kFailed);
    QCOMPARE(detail->patches[1].retries, 2);
    QCOMPARE(detail->patches[1].message, std::string("protective stop"));
    QCOMPARE(detail->patches[2].status, PatchStatus::kSkipped);
    QCOMPARE(int(detail->images.size()), 2);
    const ImageRow& img = detail->images[0];
    QCOMPARE(img.relativePath, *id + "/patch_0000_0.pgm");
    const ImageBlob b1 = blob(1);
    QCOMPARE(img.sha256, sha256Hex(b1.bytes.data(), b1.bytes.size()));
    QCOMPARE(img.sizeBytes, static_cast<long long>(b1.bytes.size()));
    QCOMPARE(img.width, 64);
    QCOMPARE(img.poseJson, b1.poseJson);
    QCOMPARE(*sha256File((*ro)->imagePath(img)), img.sha256);
    QVERIFY(!QFileInfo::exists(QString::fromStdString((*ro)->imagePath(img) + ".tmp")));
    QCOMPARE(int(detail->defects.size()), 3);
    QCOMPARE(detail->defects[0].imageId, detail->images[0].id);
    QCOMPARE(detail->defects[1].imageId, detail->images[1].id);
    QCOMPARE(detail->defects[2].imageId, 0LL);
    QCOMPARE(detail->defects[0].defect.defectClass, std::string("scratch"));
    QCOMPARE(detail->defects[0].defect.score, 0.9);
    QCOMPARE(detail->defects[0].defect.position.y(), 0.02);
    QCOMPARE(detail->defects[0].defect.autoVerdict, Verdict::kFail);
    QVERIFY(detail->defects[0].defect.hasAxis);
    QCOMPARE(detail->defects[0].defect.axisA, withAxis.axisA);
    QCOMPARE(detail->defects[0].defect.axisB, withAxis.axisB);
    QVERIFY(!detail->defects[1].defect.hasAxis);
    QVERIFY(detail->events.size() >= 3);
    QCOMPARE(detail->events.front().kind, std::string("state"));
    // Read-only stores refuse writes with a clear error.
    auto w = (*ro)->appendEvent(*id, EventLevel::kInfo, "x", "y");
    QVERIFY(!w);
    QCOMPARE(w.error().code, ErrorCode::kIoError);
    QVERIFY(msgOf(w.error()).contains("read-only"));
    // Filters.
    RunFilter f;
    f.serialNumber = "SN-0001";
    QCOMPARE(int((*ro)->listRuns(f)->size()), 1);
    f.serialNumber = "SN-9";
    QCOMPARE(int((*ro)->listRuns(f)->size()), 0);
    RunFilter byState;
    byState.state = RunState::kCompleted;
    QCOMPARE(int((*ro)->listRuns(byState)->size()), 1);
    auto unknown = (*ro)->loadRun("nope");
    QVERIFY(!unknown);
    QCOMPARE(unknown.error().code, ErrorCode::kNotFound);
    // Bad input to beginRun.
    RunInfo bad = sampleRun(1);
    bad.deviceSerialsJson = "[1]";
    QVERIFY(!s.beginRun(bad));
    bad = sampleRun(-1);
    QVERIFY(!s.beginRun(bad));
    auto integrity = s.checkIntegrity();
    REQUIRE_OK(integrity);
    QVERIFY(integrity->ok());
    QCOMPARE(integrity->imagesChecked, 2);
  }

  void checksumDetectsModifiedFile() {
    const std::string path = freshPath();
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    auto id = (*store)->beginRun(sampleRun(2));
    REQUIRE_OK(id);
    REQUIRE_OK((*store)->recordPatch(patchRec(*id, 0), {blob(1), blob(2)}, {}));
    REQUIRE_OK((*store)->recordPatch(patchRec(*id, 1), {blob(3)}, {}));
    auto v = (*store)->verifyImages(*id);
    REQUIRE_OK(v);
    QVERIFY(v->ok());
    QCOMPARE(v->checked, 3);
    auto run = (*store)->loadRun(*id);
    REQUIRE_OK(run);
    {
      // Flip one byte in the middle of the first image.
      const std::string p = (*store)->imagePath(run->images[0]);
      std::fstream io(p, std::ios::in | std::ios::out | std::ios::binary);
      io.seekg(100);
      char c = 0;
      io.read(&c, 1);
      io.seekp(100);
      c = static_cast<char>(c ^ 0x01);
      io.write(&c, 1);
    }
    QVERIFY(QFile::remove(QString::fromStdString((*store)->imagePath(run->images[2]))));
    auto v2 = (*store)->verifyImages(*id);
    REQUIRE_OK(v2);
    QVERIFY(!v2->ok());
    QCOMPARE(int(v2->mismatched.size()), 1);
    QCOMPARE(v2->mismatched[0], run->images[0].relativePath);
    QCOMPARE(int(v2->missing.size()), 1);
    QCOMPARE(v2->missing[0], run->images[2].relativePath);
    auto integrity = (*store)->checkIntegrity();
    REQUIRE_OK(integrity);
    QVERIFY(!integrity->ok());
    QVERIFY(integrity->integrityErrors.empty());
    QCOMPARE(int(integrity->imageErrors.size()), 2);
  }

  void readOnlyDatabase() {
    // Tests may run as root, where chmod does not stop writes; the read-only cases are therefore:
    //  (1) the store opened with OpenMode::kReadOnly (SQLITE_OPEN_READONLY) refuses every write;
    //  (2) a database path whose folder is actually a regular file cannot be created;
    //  (3) when not root, a chmod 0444 file is refused for writing at open.
    const std::string path = freshPath();
    std::string id;
    {
      auto store = RecordStore::open(path);
      REQUIRE_OK(store);
      auto r = (*store)->beginRun(sampleRun(1));
      REQUIRE_OK(r);
      id = *r;
    }
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    REQUIRE_OK(ro);
    for (auto res : {(*ro)->recordPatch(patchRec(id, 0), {blob(1)}, {}),
                     (*ro)->finishRun(id, RunState::kAborted, Verdict::kUndecided, 1.0)}) {
      QVERIFY(!res);
      QCOMPARE(res.error().code, ErrorCode::kIoError);
      QVERIFY(msgOf(res.error()).contains(QString::fromStdString(path)));
    }
    QVERIFY(!(*ro)->beginRun(sampleRun(1)));
    QCOMPARE(rawCount(path, "SELECT count(*) FROM images"), 0LL);

    const std::string fileAsDir = dir_.filePath("plainfile").toStdString();
    {
      std::ofstream out(fileAsDir);
      out << "x";
    }
    auto bad = RecordStore::open(fileAsDir + "/records.sqlite");
    QVERIFY(!bad);
    QCOMPARE(bad.error().code, ErrorCode::kIoError);
    QVERIFY(msgOf(bad.error()).contains(QString::fromStdString(fileAsDir)));
    auto folder = RecordStore::open(dir_.path().toStdString());
    QVERIFY(!folder);
    QCOMPARE(folder.error().code, ErrorCode::kIoError);

    if (::geteuid() != 0) {
      const std::string p2 = freshPath();
      { REQUIRE_OK(RecordStore::open(p2)); }
      QVERIFY(::chmod(p2.c_str(), 0444) == 0);
      auto r2 = RecordStore::open(p2);
      QVERIFY(!r2);
      QCOMPARE(r2.error().code, ErrorCode::kIoError);
      QVERIFY(msgOf(r2.error()).contains("read-only"));
      ::chmod(p2.c_str(), 0644);
    }
  }

  void databaseFull() {
    const std::string path = freshPath();
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    auto id = (*store)->beginRun(sampleRun(1000));
    REQUIRE_OK(id);
    auto pages = rawCount(path, "PRAGMA page_count");
    QVERIFY(pages > 0);
    auto cap = (*store)->setMaxPageCount(pages + 2);
    REQUIRE_OK(cap);
    // Defect rows until the file cannot grow: each patch with many defects.
    std::vector<DefectRecord> many(400, defect(0, 0.5));
    Result<void> last;
    int recorded = 0;
    for (int i = 0; i < 1000 && last.ok(); ++i) {
      last = (*store)->recordPatch(patchRec(*id, i), {blob(i, 256)}, many);
      if (last) ++recorded;
    }
    QVERIFY(!last.ok());
    QCOMPARE(last.error().code, ErrorCode::kIoError);
    QVERIFY2(msgOf(last.error()).contains("full"), qPrintable(msgOf(last.error())));
    QVERIFY(msgOf(last.error()).contains(QString::fromStdString(path)));
    // Nothing of the failed patch: its status, rows and image file are gone.
    auto resume = (*store)->resumePoint(*id);
    REQUIRE_OK(resume);
    QCOMPARE(*resume, recorded);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM images"), static_cast<long long>(recorded));
    QCOMPARE(rawCount(path, "SELECT count(*) FROM defects"), 400LL * recorded);
    const QString runDir = QString::fromStdString((*store)->imageRoot() + "/" + *id);
    QCOMPARE(int(QDir(runDir).entryList(QDir::Files).size()), recorded);
    auto integrity = (*store)->checkIntegrity();
    REQUIRE_OK(integrity);
    QVERIFY(integrity->ok());
  }

  void imageWriteFailsOnFullDevice() {
    // The temporary name of the next image is a symbolic link to /dev/full: write() fails with ENOSPC.
    const std::string path = freshPath();
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    auto id = (*store)->beginRun(sampleRun(2));
    REQUIRE_OK(id);
    REQUIRE_OK((*store)->recordPatch(patchRec(*id, 0), {blob(1)}, {defect(0, 0.5)}));
    const std::string runDir = (*store)->imageRoot() + "/" + *id;
    const std::string tmp0 = runDir + "/patch_0001_0.pgm.tmp";
    const std::string tmp1 = runDir + "/patch_0001_1.pgm.tmp";
    QVERIFY(::symlink("/dev/full", tmp1.c_str()) == 0);
    auto r = (*store)->recordPatch(patchRec(*id, 1), {blob(2), blob(3)}, {defect(1, 0.5)});
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::kIoError);
    QVERIFY2(msgOf(r.error()).contains("disk is full"), qPrintable(msgOf(r.error())));
    QVERIFY(msgOf(r.error()).contains(QString::fromStdString(tmp1)));
    // No partial record: no rows, the first image of the patch removed again, the temporary file removed.
    QCOMPARE(*(*store)->resumePoint(*id), 1);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM images"), 1LL);
    QCOMPARE(rawCount(path, "SELECT count(*) FROM defects"), 1LL);
    QVERIFY(!QFileInfo::exists(QString::fromStdString(runDir + "/patch_0001_0.pgm")));
    QVERIFY(!QFileInfo::exists(QString::fromStdString(tmp0)));
    QVERIFY(!QFileInfo(QString::fromStdString(tmp1)).isSymLink());
    auto integrity = (*store)->checkIntegrity();
    REQUIRE_OK(integrity);
    QVERIFY(integrity->ok());
    // The retry succeeds.
    REQUIRE_OK((*store)->recordPatch(patchRec(*id, 1), {blob(2), blob(3)}, {defect(1, 0.5)}));
    QCOMPARE(*(*store)->resumePoint(*id), 2);
  }

  void interruptedRunOfThisProcess() {
    // A run begun by a store that was closed without finishing it counts as interrupted; a live store's run
    // does not, also not to a second store in the same process.
    const std::string path = freshPath();
    std::string id;
    {
      auto store = RecordStore::open(path);
      REQUIRE_OK(store);
      id = *(*store)->beginRun(sampleRun(3));
      auto other = RecordStore::open(path, OpenMode::kReadOnly);
      REQUIRE_OK(other);
      QVERIFY(!(*other)->listRuns()->at(0).interrupted);
      auto claim = RecordStore::open(path);
      REQUIRE_OK(claim);
      QVERIFY(!(*claim)->claimRun(id));  // still held
    }
    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    RunFilter f;
    f.onlyInterrupted = true;
    auto listed = (*store)->listRuns(f);
    REQUIRE_OK(listed);
    QCOMPARE(int(listed->size()), 1);
    QCOMPARE(listed->at(0).displayState(), std::string("interrupted"));
    REQUIRE_OK((*store)->claimRun(id));
    QVERIFY(!(*store)->listRuns()->at(0).interrupted);
    REQUIRE_OK((*store)->recordPatch(patchRec(id, 0)));
    REQUIRE_OK((*store)->finishRun(id, RunState::kAborted, Verdict::kUndecided, 3.0, true));
    QVERIFY(!(*store)->claimRun(id));  // finished runs are not resumed
  }

  void killedWhileRecording() {
    const std::string path = freshPath();
    { REQUIRE_OK(RecordStore::open(path)); }  // the schema exists before the child starts
    int fds[2];
    QVERIFY(::pipe(fds) == 0);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      ::close(fds[0]);
      recordForever(path, fds[1]);
    }
    ::close(fds[1]);
    std::string id;
    char c = 0;
    while (::read(fds[0], &c, 1) == 1 && c != '\n') id += c;
    ::close(fds[0]);
    QCOMPARE(id.size(), size_t(36));
    // Let it commit some patches, then kill it at an arbitrary moment.
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    REQUIRE_OK(ro);
    for (int i = 0; i < 500; ++i) {
      auto rp = (*ro)->resumePoint(id);
      if (rp && *rp >= 20) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::mt19937 rng(12345);
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % 20000));
    QVERIFY(::kill(child, SIGKILL) == 0);
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QVERIFY(WIFSIGNALED(status));
    QCOMPARE(WTERMSIG(status), SIGKILL);
    ro = Result<std::unique_ptr<RecordStore>>(makeError(ErrorCode::kInternal, "closed"));

    auto store = RecordStore::open(path);
    REQUIRE_OK(store);
    auto integrity = (*store)->checkIntegrity();
    REQUIRE_OK(integrity);
    QVERIFY2(integrity->ok(), integrity->integrityErrors.empty() ? "image or key error"
                                                                 : integrity->integrityErrors[0].c_str());
    auto verify = (*store)->verifyImages(id);
    REQUIRE_OK(verify);
    QVERIFY(verify->ok());
    auto listed = (*store)->listRuns();
    REQUIRE_OK(listed);
    QCOMPARE(int(listed->size()), 1);
    QVERIFY(listed->at(0).interrupted);
    QCOMPARE(listed->at(0).displayState(), std::string("interrupted"));
    auto detail = (*store)->loadRun(id);
    REQUIRE_OK(detail);
    int lastDone = -1;
    for (const auto& p : detail->patches)
      if (p.status == PatchStatus::kDone) lastDone = std::max(lastDone, p.index);
    QVERIFY(lastDone >= 19);
    auto resume = (*store)->resumePoint(id);
    REQUIRE_OK(resume);
    QCOMPARE(*resume, lastDone + 1);
    // Every committed patch is whole (2 images, 3 defects), every later one empty.
    QCOMPARE(int(detail->images.size()), 2 * (lastDone + 1));
    QCOMPARE(int(detail->defects.size()), 3 * (lastDone + 1));
    for (const auto& img : detail->images) QVERIFY(img.patchIndex <= lastDone);
    qInfo("killed after %d committed patches; images verified: %d", lastDone + 1, verify->checked);
    // Resume: claim and continue.
    REQUIRE_OK((*store)->claimRun(id));
    REQUIRE_OK((*store)->recordPatch(patchRec(id, *resume), {blob(7)}, {}));
    QCOMPARE(*(*store)->resumePoint(id), *resume + 1);
  }
};

QTEST_GUILESS_MAIN(TestRecordStore)
#include "tst_record_store.moc"
