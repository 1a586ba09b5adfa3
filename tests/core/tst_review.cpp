// The review workflow on a recorded run: severity order, decisions appended (newest wins), the verdict from
// the decisions and the recipe rule, closing the review, read-only reopening.
#include <QTemporaryDir>
#include <QtTest>

#include "core/records/recipe.h"
#include "core/records/record_store.h"
#include "core/records/review.h"

using namespace specscan::core;

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().toString().c_str()); \
  } while (0)

namespace {

DefectRecord defect(const char* cls, double sizeMm, double score, Verdict autoVerdict = Verdict::kFail) {
  DefectRecord d;
  d.imageIndex = 0;
  d.boxX = 4;
  d.boxY = 6;
  d.boxWidth = 8;
  d.boxHeight = 8;
  d.sizeMm = sizeMm;
  d.defectClass = cls;
  d.score = score;
  d.autoVerdict = autoVerdict;
  return d;
}

/// A finished run with 4 flagged defects and 1 tolerated one; the recipe allows one scratch, no pit and any
/// amount of dust.
std::string recordRun(RecordStore& store) {
  Recipe recipe;
  recipe.partNumber = "4711-22";
  recipe.cad.reference = "demo:mirror";
  recipe.version = 2;
  recipe.verdict.maxDefects = 0;
  recipe.verdict.maxDefectsPerClass["scratch"] = 1;
  recipe.verdict.maxDefectsPerClass["dust"] = -1;
  RunInfo info;
  info.part = {"SN-42", "LOT-1", "4711-22"};
  info.recipe = {"4711-22", 2, recipeContentHash(recipe), recipeToJson(recipe)};
  info.softwareVersion = "0.1.0";
  info.patchCount = 2;
  auto id = store.beginRun(info);
  if (!id) return {};
  ImageBlob img;
  img.format = "pgm";
  const std::string pgm = "P5\n16 16\n255\n" + std::string(256, '\x40');
  img.bytes.assign(pgm.begin(), pgm.end());
  img.width = img.height = 16;
  PatchRecord p0;
  p0.resultId = *id;
  p0.index = 0;
  if (!store.recordPatch(p0, {img}, {defect("scratch", 2.0, 0.9), defect("dust", 3.0, 0.5)})) return {};
  PatchRecord p1 = p0;
  p1.index = 1;
  if (!store.recordPatch(
          p1, {img},
          {defect("pit", 0.5, 0.8), defect("scratch", 0.4, 0.6), defect("dust", 0.1, 0.2, Verdict::kPass)}))
    return {};
  if (!store.finishRun(*id, RunState::kCompleted, Verdict::kFail, 12.5)) return {};
  return *id;
}

}  // namespace

class TestReview : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  int n_ = 0;
  std::string freshPath() { return dir_.filePath(QString("review_%1.sqlite").arg(++n_)).toStdString(); }

 private slots:
  void severityOrder() {
    QCOMPARE(defectClassWeight("scratch"), 1.0);
    QCOMPARE(defectClassWeight("dust"), 0.2);
    QCOMPARE(defectClassWeight("unknown"), 0.5);
    QCOMPARE(defectSeverity(defect("scratch", 2.0, 0.5)), 1.0);
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    const std::string id = recordRun(**store);
    QVERIFY(!id.empty());
    auto s = ReviewSession::open(**store, id, "olga");
    REQUIRE_OK(s);
    const auto& items = s->items();
    QCOMPARE(items.size(), size_t(4));  // the tolerated dust is not listed
    // scratch 2.0 x 0.9 = 1.8; pit 0.5 x 0.8 = 0.4; dust 0.2 x 3 x 0.5 = 0.3; scratch 0.4 x 0.6 = 0.24
    QCOMPARE(items[0].defect.defect.defectClass, std::string("scratch"));
    QCOMPARE(items[1].defect.defect.defectClass, std::string("pit"));
    QCOMPARE(items[2].defect.defect.defectClass, std::string("dust"));
    QCOMPARE(items[3].defect.defect.sizeMm, 0.4);
    for (size_t i = 1; i < items.size(); ++i) QVERIFY(items[i - 1].severity >= items[i].severity);
    QVERIFY(items[0].image.has_value());
    QCOMPARE(s->rule().maxDefectsPerClass.at("scratch"), 1);

    ReviewOptions all;
    all.onlyFlagged = false;
    auto every = ReviewSession::open(**store, id, "olga", ReviewMode::kEdit, all);
    REQUIRE_OK(every);
    QCOMPARE(every->items().size(), size_t(5));
  }

  void decisionFlow() {
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    const std::string id = recordRun(**store);
    auto s = ReviewSession::open(**store, id, "olga");
    REQUIRE_OK(s);
    QCOMPARE(s->verdict(), Verdict::kUndecided);
    QVERIFY(!s->complete());
    QCOMPARE(s->progress().open, 4);
    QCOMPARE(s->current(), 0);
    QCOMPARE(s->previous(), 0);

    // A (accept) the worst scratch, R (reject) the pit as a reflection, U (unsure) the dust.
    REQUIRE_OK(s->decide(0, ReviewDecision::kAccept, "scratch", "clearly visible"));
    QCOMPARE(s->next(), 1);
    REQUIRE_OK(s->decide(1, ReviewDecision::kReject, "reflection", "edge glint"));
    REQUIRE_OK(s->decide(2, ReviewDecision::kUnsure, "dust"));
    QCOMPARE(s->progress().accepted, 1);
    QCOMPARE(s->progress().rejected, 1);
    QCOMPARE(s->progress().unsure, 1);
    QCOMPARE(s->progress().open, 1);
    QVERIFY(!s->complete());
    QCOMPARE(s->verdict(), Verdict::kUndecided);
    s->setCurrent(1);
    QCOMPARE(s->nextOpen(), 2);  // unsure is not final
    QVERIFY(!s->close().ok());

    // Bad inputs.
    QVERIFY(!s->decide(-1, ReviewDecision::kAccept).ok());
    QVERIFY(!s->decide(4, ReviewDecision::kAccept).ok());
    auto badReason = s->decide(3, ReviewDecision::kAccept, "rust");
    QVERIFY(!badReason.ok());
    QVERIFY(badReason.error().message.find("rust") != std::string::npos);
    QVERIFY(!s->decide(3, ReviewDecision::kReject).ok());  // a false alarm needs a reason

    // Changing a decision appends a row; the newest wins.
    const long long dustId = s->items()[2].defect.id;
    REQUIRE_OK(s->decide(2, ReviewDecision::kReject, "dust", "wiped off"));
    auto history = (*store)->reviewsOf(dustId);
    REQUIRE_OK(history);
    QCOMPARE(history->size(), size_t(2));
    QCOMPARE((*history)[0].review.decision, ReviewDecision::kUnsure);
    QCOMPARE((*history)[1].review.decision, ReviewDecision::kReject);
    QCOMPARE((*history)[1].review.user, std::string("olga"));
    QVERIFY((*history)[1].timeUtc.back() == 'Z');
    QCOMPARE(s->items()[2].history.size(), size_t(2));
    QCOMPARE(s->items()[2].reasonCode, std::string("dust"));

    // Last one: accept the small scratch -> 2 scratches against a limit of 1 -> fail.
    REQUIRE_OK(s->decide(3, ReviewDecision::kAccept, "scratch"));
    QVERIFY(s->complete());
    QCOMPARE(s->nextOpen(), -1);
    QCOMPARE(s->verdict(), Verdict::kFail);
    // Change it to a false alarm: one real scratch is allowed, the tolerated dust does not count -> pass.
    REQUIRE_OK(s->decide(3, ReviewDecision::kReject, "edge"));
    QCOMPARE(s->verdict(), Verdict::kPass);

    // A second reviewer sees the decisions.
    auto other = ReviewSession::open(**store, id, "erik");
    REQUIRE_OK(other);
    QVERIFY(other->complete());
    QCOMPARE(other->verdict(), Verdict::kPass);
    QCOMPARE(other->items()[0].defect.reviewUser, std::string("olga"));

    // Close: the reviewed verdict replaces the automatic one in the run list.
    auto closed = s->close("reviewed at the cell");
    REQUIRE_OK(closed);
    QCOMPARE(*closed, Verdict::kPass);
    auto runs = (*store)->listRuns();
    REQUIRE_OK(runs);
    QCOMPARE(runs->front().verdict, Verdict::kFail);
    QVERIFY(runs->front().reviewedVerdict.has_value());
    QCOMPARE(runs->front().finalVerdict(), Verdict::kPass);
    QCOMPARE(runs->front().reviewUser, std::string("olga"));
    auto log = (*store)->auditLog();
    REQUIRE_OK(log);
    QCOMPARE(log->back().audit.action, std::string("run.review"));
    QCOMPARE(log->back().audit.oldValue, std::string("fail"));
    QCOMPARE(log->back().audit.newValue, std::string("pass"));
    auto detail = (*store)->loadRun(id);
    REQUIRE_OK(detail);
    QCOMPARE(detail->events.back().kind, std::string("review"));
    RunFilter passed;
    passed.verdict = Verdict::kPass;
    QCOMPARE((*store)->listRuns(passed)->size(), size_t(1));
  }

  void readOnlyRefusesWrites() {
    const std::string path = freshPath();
    std::string id;
    {
      auto store = RecordStore::open(path);
      REQUIRE_OK(store);
      id = recordRun(**store);
      auto s = ReviewSession::open(**store, id, "olga");
      REQUIRE_OK(s);
      REQUIRE_OK(s->decide(0, ReviewDecision::kAccept, "scratch"));
    }
    auto store = RecordStore::open(path, OpenMode::kReadOnly);
    REQUIRE_OK(store);
    QVERIFY(!ReviewSession::open(**store, id, "olga", ReviewMode::kEdit).ok());
    auto s = ReviewSession::open(**store, id, "", ReviewMode::kReadOnly);
    REQUIRE_OK(s);
    QVERIFY(s->readOnly());
    QCOMPARE(s->items()[0].defect.reviewDecision.value(), ReviewDecision::kAccept);
    auto refused = s->decide(1, ReviewDecision::kAccept, "scratch");
    QVERIFY(!refused.ok());
    QVERIFY(refused.error().message.find("read-only") != std::string::npos);
    QVERIFY(!s->close().ok());
    // Read-only on a writable store refuses as well, and leaves no row.
    auto rw = RecordStore::open(path);
    REQUIRE_OK(rw);
    auto s2 = ReviewSession::open(**rw, id, "olga", ReviewMode::kReadOnly);
    REQUIRE_OK(s2);
    QVERIFY(!s2->decide(1, ReviewDecision::kAccept, "scratch").ok());
    QCOMPARE((*rw)->reviewsOf(s2->items()[1].defect.id)->size(), size_t(0));
  }

  void badRuns() {
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    auto missing = ReviewSession::open(**store, "no-such-run", "olga");
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, ErrorCode::kNotFound);
    RunInfo info;
    info.part = {"SN-1", "", "P"};
    info.recipe = {"P", 1, "h", ""};
    info.patchCount = 1;
    auto id = (*store)->beginRun(info);
    REQUIRE_OK(id);
    auto processing = ReviewSession::open(**store, *id, "olga");
    QVERIFY(!processing.ok());
    QVERIFY(processing.error().message.find("still processing") != std::string::npos);
    QVERIFY(!ReviewSession::open(**store, *id, "").ok());
    QVERIFY(!(*store)->appendRunVerdict(*id, "olga", Verdict::kPass).ok());
    REQUIRE_OK((*store)->finishRun(*id, RunState::kCompleted, Verdict::kPass, 1.0));
    // No defects, no recipe body: complete at once, the default rule passes.
    auto empty = ReviewSession::open(**store, *id, "olga");
    REQUIRE_OK(empty);
    QVERIFY(empty->complete());
    QCOMPARE(empty->verdict(), Verdict::kPass);
    QCOMPARE(empty->nextOpen(), -1);
    QCOMPARE(empty->next(), 0);
  }
};

QTEST_GUILESS_MAIN(TestReview)
#include "tst_review.moc"
