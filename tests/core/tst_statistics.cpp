// History statistics on a crafted database (yield, Pareto, false-alarm rate, cycle time), the extended run
// filter, and the CSV / JSON export (CSV read back field by field, JSON parsed).
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/records/export.h"
#include "core/records/record_store.h"
#include "core/records/statistics.h"

using namespace specscan::core;

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().toString().c_str()); \
  } while (0)

namespace {

DefectRecord defect(const std::string& cls) {
  DefectRecord d;
  d.sizeMm = 1.0;
  d.score = 0.7;
  d.defectClass = cls;
  if (cls == "scratch") {  // mapped, with its axis
    d.hasPosition = true;
    d.position = {0.01, 0.0, 0.0};
    d.hasAxis = true;
    d.axisA = {0.008, 0.0, 0.0};
    d.axisB = {0.012, 0.0, 0.0};
  }
  return d;
}

struct Crafted {
  std::vector<std::string> ids;
};

/// 5 runs: 4 completed (3 pass, 1 fail; cycle times 10, 20, 30, 40 s), 1 aborted. Defects: run 0 none;
/// run 1: 3 scratches on patch 0, 1 pit on patch 1 (comma and quote in the serial); run 2: 1 dust on patch
/// 1; reviews on run 1: scratch accepted, scratch rejected, pit unsure.
Crafted craft(RecordStore& store) {
  Crafted c;
  const char* serials[] = {"SN-1", "SN-2, \"B\"", "SN-3", "SN-4", "SN-5"};
  const char* lots[] = {"L1", "L1", "L2", "L2", "L2"};
  const Verdict verdicts[] = {Verdict::kPass, Verdict::kFail, Verdict::kPass, Verdict::kPass, Verdict::kFail};
  for (int i = 0; i < 5; ++i) {
    RunInfo info;
    info.part = {serials[i], lots[i], i == 3 ? "9000-1" : "4711-22"};
    info.recipe = {info.part.productId, 1, "hash" + std::to_string(i), ""};
    info.softwareVersion = "0.1.0";
    info.deviceSerialsJson = R"({"robot":"UR-1"})";
    info.patchCount = 2;
    auto id = store.beginRun(info);
    if (!id) return {};
    c.ids.push_back(*id);
    PatchRecord p;
    p.resultId = *id;
    p.index = 0;
    std::vector<DefectRecord> d0, d1;
    if (i == 1) {
      d0 = {defect("scratch"), defect("scratch"), defect("scratch")};
      d1 = {defect("pit")};
    }
    if (i == 2) d1 = {defect("dust")};
    if (!store.recordPatch(p, {}, d0)) return {};
    p.index = 1;
    if (!store.recordPatch(p, {}, d1)) return {};
    if (!store.finishRun(*id, i == 4 ? RunState::kAborted : RunState::kCompleted, verdicts[i],
                         10.0 * (i + 1)))
      return {};
  }
  auto d = store.loadRun(c.ids[1]);
  if (!d) return {};
  if (!store.appendReview({d->defects[0].id, "olga", ReviewDecision::kAccept, "scratch", ""})) return {};
  if (!store.appendReview(
          {d->defects[1].id, "olga", ReviewDecision::kReject, "reflection", "glint, \"bright\"\nline 2"}))
    return {};
  if (!store.appendReview({d->defects[3].id, "olga", ReviewDecision::kUnsure, "", ""})) return {};
  return c;
}

}  // namespace

class TestStatistics : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  int n_ = 0;
  std::string freshPath() { return dir_.filePath(QString("stats_%1.sqlite").arg(++n_)).toStdString(); }

 private slots:
  void paretoAndPercentile() {
    auto p = paretoOf({"a", "b", "a", "c", "a", "b"});
    QCOMPARE(p.size(), size_t(3));
    QCOMPARE(p[0].key, std::string("a"));
    QCOMPARE(p[0].count, 3);
    QCOMPARE(p[0].percent, 50.0);
    QCOMPARE(p[1].cumulativePercent, 100.0 * 5 / 6);
    QCOMPARE(p[2].cumulativePercent, 100.0);
    QVERIFY(paretoOf({}).empty());
    QCOMPARE(percentileNearestRank({}, 95), 0.0);
    QCOMPARE(percentileNearestRank({4, 1, 3, 2}, 95), 4.0);
    QCOMPARE(percentileNearestRank({4, 1, 3, 2}, 50), 2.0);
    QCOMPARE(percentileNearestRank({4, 1, 3, 2}, 0), 1.0);
  }

  void statistics() {
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    auto c = craft(**store);
    QCOMPARE(c.ids.size(), size_t(5));
    auto st = computeStatistics(**store);
    REQUIRE_OK(st);
    QCOMPARE(st->runs, 5);
    QCOMPARE(st->inspected, 4);  // the aborted run is not inspected
    QCOMPARE(st->passed, 3);
    QCOMPARE(st->failed, 1);
    QCOMPARE(st->yield, 0.75);
    QCOMPARE(st->defects, 4);  // 5 found, 1 false alarm
    QCOMPARE(st->byClass.size(), size_t(3));
    QCOMPARE(st->byClass[0].key, std::string("scratch"));
    QCOMPARE(st->byClass[0].count, 2);
    QCOMPARE(st->byClass[0].percent, 50.0);
    QCOMPARE(st->byClass.back().cumulativePercent, 100.0);
    QCOMPARE(st->byRegion.size(), size_t(2));
    QCOMPARE(st->byRegion[0].count, 2);
    QCOMPARE(st->reviewed, 2);  // unsure is not a verdict
    QCOMPARE(st->rejected, 1);
    QCOMPARE(st->falseAlarmRate, 0.5);
    QCOMPARE(st->cycleTimeSamples, 4);
    QCOMPARE(st->cycleTimeMeanS, 25.0);
    QCOMPARE(st->cycleTimeP95S, 40.0);

    // A reviewed verdict replaces the automatic one: run 1 becomes a pass -> yield 1.0.
    REQUIRE_OK((*store)->appendRunVerdict(c.ids[1], "olga", Verdict::kPass, ""));
    st = computeStatistics(**store);
    REQUIRE_OK(st);
    QCOMPARE(st->yield, 1.0);

    // Filters: lot, recipe, verdict, date range.
    RunFilter lot;
    lot.lotNumber = "L2";
    QCOMPARE((*store)->listRuns(lot)->size(), size_t(3));
    RunFilter recipe;
    recipe.recipeId = "9000-1";
    QCOMPARE((*store)->listRuns(recipe)->size(), size_t(1));
    RunFilter failed;
    failed.verdict = Verdict::kFail;
    QCOMPARE((*store)->listRuns(failed)->size(), size_t(1));  // only the aborted one now
    RunFilter future;
    future.fromUtc = "2999-01-01";
    auto none = computeStatistics(**store, future);
    REQUIRE_OK(none);
    QCOMPARE(none->runs, 0);
    QCOMPARE(none->yield, 0.0);
    QCOMPARE(none->falseAlarmRate, 0.0);
    QVERIFY(none->byClass.empty());
  }

  void csvRoundTrip() {
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    auto c = craft(**store);
    auto runs = (*store)->listRuns();
    REQUIRE_OK(runs);
    auto csv = runsToCsv(*runs);
    auto rows = parseCsv(csv);
    REQUIRE_OK(rows);
    QCOMPARE(rows->size(), runs->size() + 1);
    QCOMPARE((*rows)[0], runCsvColumns());
    for (size_t i = 0; i < runs->size(); ++i) {
      const auto& r = (*rows)[i + 1];
      QCOMPARE(r.size(), runCsvColumns().size());
      QCOMPARE(r[0], (*runs)[i].resultId);
      QCOMPARE(r[1], (*runs)[i].part.serialNumber);
      QCOMPARE(r[22], (*runs)[i].deviceSerialsJson);
    }
    QVERIFY(csv.find("\"SN-2, \"\"B\"\"\"") != std::string::npos);  // RFC 4180 quoting
    QVERIFY(csv.find("\r\n") != std::string::npos);

    auto defects = collectDefects(**store);
    REQUIRE_OK(defects);
    QCOMPARE(defects->size(), size_t(5));
    auto drows = parseCsv(defectsToCsv(*defects));
    REQUIRE_OK(drows);
    QCOMPARE(drows->size(), size_t(6));
    QCOMPARE((*drows)[0], defectCsvColumns());
    bool sawComment = false;
    for (size_t i = 1; i < drows->size(); ++i) {
      const auto& r = (*drows)[i];
      QCOMPARE(r.size(), defectCsvColumns().size());
      QCOMPARE(r[4], std::to_string((*defects)[i - 1].defect.id));
      // The axis columns: filled for a scratch, empty for the others.
      const bool scratch = r[6] == "scratch";
      QCOMPARE(r[23], std::string(scratch ? "1" : "0"));
      QCOMPARE(r[24], std::string(scratch ? "0.008" : ""));
      QCOMPARE(r[29], std::string(scratch ? "0" : ""));
      if (r[10] == "reject") {
        sawComment = true;
        QCOMPARE(r[11], std::string("reflection"));
        QCOMPARE(r[12], std::string("glint, \"bright\"\nline 2"));
        QCOMPARE(r[13], std::string("olga"));
      }
    }
    QVERIFY(sawComment);

    auto st = computeStatistics(**store);
    REQUIRE_OK(st);
    auto srows = parseCsv(statisticsToCsv(*st));
    REQUIRE_OK(srows);
    bool yield = false;
    for (const auto& r : *srows)
      if (r.size() == 5 && r[0] == "summary" && r[1] == "yield") yield = r[2] == "0.75";
    QVERIFY(yield);
  }

  void jsonValid() {
    auto store = RecordStore::open(freshPath());
    REQUIRE_OK(store);
    craft(**store);
    auto runs = (*store)->listRuns();
    REQUIRE_OK(runs);
    auto j = nlohmann::json::parse(runsToJson(*runs), nullptr, false);
    QVERIFY(!j.is_discarded());
    QCOMPARE(j["format"].get<std::string>(), std::string("specscan-export"));
    QCOMPARE(j["runs"].size(), size_t(5));
    QCOMPARE(j["runs"][0]["device_serials"]["robot"].get<std::string>(), std::string("UR-1"));
    auto defects = collectDefects(**store);
    REQUIRE_OK(defects);
    auto jd = nlohmann::json::parse(defectsToJson(*defects), nullptr, false);
    QVERIFY(!jd.is_discarded());
    QCOMPARE(jd["defects"].size(), size_t(5));
    QVERIFY(jd["defects"][0]["size_mm"].is_number());
    for (const auto& d : jd["defects"]) {
      const bool scratch = d["class"].get<std::string>() == "scratch";
      QCOMPARE(d["has_axis"].get<bool>(), scratch);
      QCOMPARE(d["axis_b_x_m"].is_number(), scratch);
      if (scratch) QCOMPARE(d["axis_b_x_m"].get<double>(), 0.012);
    }
    auto st = computeStatistics(**store);
    REQUIRE_OK(st);
    auto js = nlohmann::json::parse(statisticsToJson(*st), nullptr, false);
    QVERIFY(!js.is_discarded());
    QCOMPARE(js["yield"].get<double>(), 0.75);
    QCOMPARE(js["by_class"][0]["key"].get<std::string>(), std::string("scratch"));
    QCOMPARE(js["false_alarm_rate"].get<double>(), 0.5);
  }

  void badCsv() {
    QVERIFY(!parseCsv("a,\"b").ok());
    auto r = parseCsv("a,b\"c\"\r\n");
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCorruptData);
    QVERIFY(r.error().message.find("line 1") != std::string::npos);
    QVERIFY(!parseCsv("\"a\"x\n").ok());
    auto empty = parseCsv("");
    REQUIRE_OK(empty);
    QVERIFY(empty->empty());
    auto fields = parseCsv("a,,\"\"\nb\n");
    REQUIRE_OK(fields);
    QCOMPARE(fields->size(), size_t(2));
    QCOMPARE((*fields)[0].size(), size_t(3));
    QCOMPARE(csvField("plain"), std::string("plain"));
    QCOMPARE(csvField("a,b"), std::string("\"a,b\""));
  }
};

QTEST_GUILESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
