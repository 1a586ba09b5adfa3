// The History and Statistics pages on a records database made through the store's API: six runs with
// several serials, lots, recipes, states and verdicts, one interrupted, two reviewed (one with a rejected
// defect, so the false-alarm rate is not zero). Checks the filters, opening read-only, the key figures
// against computeStatistics(), the Pareto chart's bars, the CSV / JSON exports (parsed back), the PDF report
// (rendered with pdftoppm), export errors, and saves screenshots of both pages. Creation times are set by the
// store (now), so the date filter is checked with whole days around today and with exact bounds taken from
// the stored runs. Needs an X display (run under xvfb-run).
#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QThread>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtTest>
#include <functional>
#include <memory>
#include <set>

#include "core/records/export.h"
#include "core/records/record_store.h"
#include "core/records/statistics.h"
#include "ui/history/history_page.h"
#include "ui/history/statistics_page.h"
#include "ui_test_support.h"

using namespace specscan;
QT_CHARTS_USE_NAMESPACE

namespace {

using specscan::uitest::outputDir;

constexpr int kTimeoutMs = 60000;

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().toString().c_str()); \
  } while (0)

bool waitFor(const std::function<bool()>& condition, int timeoutMs = kTimeoutMs) {
  return specscan::uitest::waitFor(condition, timeoutMs);
}

core::ImageBlob pngBlob() {
  QImage img(240, 120, QImage::Format_Grayscale8);
  img.fill(40);
  for (int y = 40; y < 48; ++y)
    for (int x = 30; x < 170; ++x) img.setPixel(x, y, qRgb(240, 240, 240));
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  img.save(&buf, "PNG");
  core::ImageBlob b;
  b.bytes.assign(bytes.begin(), bytes.end());
  b.width = img.width();
  b.height = img.height();
  return b;
}

core::DefectRecord defect(const std::string& cls, double sizeMm, int imageIndex = -1) {
  core::DefectRecord d;
  d.imageIndex = imageIndex;
  d.boxX = 30;
  d.boxY = 38;
  d.boxWidth = 140;
  d.boxHeight = 12;
  d.sizeMm = sizeMm;
  d.score = 0.8;
  d.defectClass = cls;
  d.hasPosition = true;
  d.position = {0.01, 0.02, 0.003};
  d.autoVerdict = cls == "dust" ? core::Verdict::kPass : core::Verdict::kFail;
  return d;
}

struct RunSpec {
  std::string serial, lot, part;
  int recipeVersion = 1;
  bool simulated = false;
  std::vector<std::vector<core::DefectRecord>> patches;  ///< defects per patch (all patches recorded)
  std::optional<core::RunState> finish;                  ///< none: left processing
  core::Verdict verdict = core::Verdict::kUndecided;
  double cycleS = 0.0;
};

}  // namespace

class TestHistoryPage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void listsNewestFirstWithMarks();
  void filtersSelectTheRightRows();
  void dateFilter();
  void openEmitsReadOnly();
  void statisticsMatchTheCore();
  void paretoChartHasTheBars();
  void csvExportRoundTrips();
  void jsonExport();
  void pdfReportRenders();
  void unwritableExportFails();
  void noStoreIsAClearMessage();
  void screenshots();

 private:
  std::string addRun(core::RecordStore& store, const RunSpec& spec);
  std::vector<std::string> idsOf(const core::RunFilter& filter);
  std::vector<std::string> shownIds() const;
  bool applyFilter(const core::RunFilter& filter);

  QTemporaryDir tmp_;
  std::shared_ptr<core::RecordStore> store_;
  std::vector<std::string> ids_;  ///< in creation order: ids_[0] oldest
  std::unique_ptr<ui::HistoryPage> history_;
  std::unique_ptr<ui::StatisticsPage> stats_;
};

std::string TestHistoryPage::addRun(core::RecordStore& store, const RunSpec& spec) {
  core::RunInfo info;
  info.part = {spec.serial, spec.lot, spec.part};
  info.recipe = {spec.part, spec.recipeVersion, std::string(64, 'a' + static_cast<char>(spec.recipeVersion)),
                 ""};
  info.softwareVersion = "0.1.0";
  info.deviceSerialsJson = R"({"robot":"UR3-20235500123","camera":"LS-4711"})";
  info.simulated = spec.simulated;
  info.patchCount = static_cast<int>(spec.patches.size());
  auto id = store.beginRun(info);
  if (!id) return {};
  for (size_t i = 0; i < spec.patches.size(); ++i) {
    core::PatchRecord p;
    p.resultId = *id;
    p.index = static_cast<int>(i);
    bool withImage = false;
    for (const auto& d : spec.patches[i]) withImage = withImage || d.imageIndex == 0;
    if (!store.recordPatch(
            p, withImage ? std::vector<core::ImageBlob>{pngBlob()} : std::vector<core::ImageBlob>{},
            spec.patches[i]))
      return {};
  }
  if (spec.finish && !store.finishRun(*id, *spec.finish, spec.verdict, spec.cycleS)) return {};
  QThread::msleep(3);  // distinct creation times (ms resolution)
  return *id;
}

void TestHistoryPage::initTestCase() {
  QVERIFY(tmp_.isValid());
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  const std::string db = tmp_.filePath("records.sqlite").toStdString();
  auto opened = core::RecordStore::open(db);
  REQUIRE_OK(opened);
  store_ = std::shared_ptr<core::RecordStore>(std::move(*opened));
  core::RecordStore& s = *store_;
  using core::RunState;
  using core::Verdict;

  // 0: pass, simulated, one tolerated dust particle.
  ids_.push_back(addRun(s, {"SN-001",
                            "LOT-A",
                            "4711-22",
                            3,
                            true,
                            {{defect("dust", 0.2)}, {}, {}},
                            RunState::kCompleted,
                            Verdict::kPass,
                            40.0}));
  // 1: fail; two scratches on patch 0 (one with an image), a pit on patch 1.
  ids_.push_back(addRun(s, {"SN-002",
                            "LOT-A",
                            "4711-22",
                            3,
                            false,
                            {{defect("scratch", 3.0, 0), defect("scratch", 1.5)}, {defect("pit", 0.8)}, {}},
                            RunState::kCompleted,
                            Verdict::kFail,
                            45.0}));
  // 2: automatic fail, reviewed to pass (its scratch rejected as a false alarm).
  ids_.push_back(addRun(s, {"SN-003",
                            "LOT-B",
                            "4711-22",
                            3,
                            false,
                            {{}, {defect("scratch", 0.9)}, {}},
                            RunState::kCompleted,
                            Verdict::kFail,
                            52.0}));
  // 3: aborted, other recipe.
  ids_.push_back(addRun(
      s, {"SN-004", "LOT-B", "0815-01", 1, true, {{}, {}}, RunState::kAborted, Verdict::kUndecided, 10.0}));
  // 4: interrupted: begun by a store that is closed without finishing the run.
  {
    auto other = core::RecordStore::open(db);
    REQUIRE_OK(other);
    ids_.push_back(addRun(**other, {"SN-005", "LOT-C", "0815-01", 1, false, {{}, {}}, std::nullopt}));
  }
  // 5: pass, a pit on patch 2 and a scratch on patch 0.
  ids_.push_back(addRun(s, {"SN-006",
                            "LOT-C",
                            "0815-01",
                            1,
                            true,
                            {{defect("scratch", 0.6)}, {}, {defect("pit", 0.7)}},
                            RunState::kCompleted,
                            Verdict::kPass,
                            61.0}));
  for (const auto& id : ids_) QVERIFY(!id.empty());

  // Reviews: run 1, the second scratch rejected, the others accepted, reviewed fail; run 2, its scratch
  // rejected, reviewed pass.
  auto r1 = s.loadRun(ids_[1]);
  REQUIRE_OK(r1);
  QCOMPARE(r1->defects.size(), size_t(3));
  REQUIRE_OK(s.appendReview({r1->defects[0].id, "olga", core::ReviewDecision::kAccept, "scratch", ""}));
  REQUIRE_OK(
      s.appendReview({r1->defects[1].id, "olga", core::ReviewDecision::kReject, "false_call", "reflex"}));
  REQUIRE_OK(s.appendReview({r1->defects[2].id, "olga", core::ReviewDecision::kAccept, "pit", ""}));
  REQUIRE_OK(s.appendRunVerdict(ids_[1], "olga", Verdict::kFail, "scratch confirmed"));
  auto r2 = s.loadRun(ids_[2]);
  REQUIRE_OK(r2);
  REQUIRE_OK(
      s.appendReview({r2->defects[0].id, "piet", core::ReviewDecision::kReject, "false_call", "lint"}));
  REQUIRE_OK(s.appendRunVerdict(ids_[2], "piet", Verdict::kPass, "false call"));

  history_ = std::make_unique<ui::HistoryPage>();
  history_->resize(1400, 700);
  history_->setStore(store_);
  stats_ = std::make_unique<ui::StatisticsPage>();
  stats_->resize(1400, 950);
  stats_->setStore(store_);
}

std::vector<std::string> TestHistoryPage::idsOf(const core::RunFilter& filter) {
  std::vector<std::string> out;
  auto runs = store_->listRuns(filter);
  if (!runs) return out;
  for (const auto& r : *runs) out.push_back(r.resultId);
  return out;
}

std::vector<std::string> TestHistoryPage::shownIds() const {
  std::vector<std::string> out;
  for (int i = 0; i < history_->rowCount(); ++i) out.push_back(history_->runAt(i)->resultId);
  return out;
}

bool TestHistoryPage::applyFilter(const core::RunFilter& filter) {
  QSignalSpy spy(history_.get(), &ui::HistoryPage::refreshed);
  history_->setFilter(filter);
  return waitFor([&] { return !spy.isEmpty() && history_->jobsRunning() == 0; });
}

void TestHistoryPage::listsNewestFirstWithMarks() {
  QVERIFY(applyFilter({}));
  QCOMPARE(history_->rowCount(), 6);
  const std::vector<std::string> expected(ids_.rbegin(), ids_.rend());
  QCOMPARE(shownIds(), expected);
  // Columns: 1 serial, 4 recipe, 5 state, 6 verdict, 7 defects, 9 cell.
  QCOMPARE(history_->cellText(0, 1), QStringLiteral("SN-006"));
  QCOMPARE(history_->cellText(0, 4), QStringLiteral("0815-01@1"));
  QCOMPARE(history_->cellText(0, 9), QStringLiteral("SIMULATED"));
  QCOMPARE(history_->cellText(1, 5), QStringLiteral("Interrupted"));
  QCOMPARE(history_->cellText(2, 5), QStringLiteral("Aborted"));
  QCOMPARE(history_->cellText(3, 6), QStringLiteral("Pass (reviewed)"));  // automatic fail, reviewed pass
  QCOMPARE(history_->cellText(4, 6), QStringLiteral("FAIL (reviewed)"));
  QCOMPARE(history_->cellText(4, 7), QStringLiteral("3"));
  QCOMPARE(history_->cellText(4, 8), QStringLiteral("45.0 s"));
  QCOMPARE(history_->cellText(4, 9), QStringLiteral("Real"));
  QVERIFY(history_->table()->model()->index(4, 6).data(Qt::ForegroundRole).isValid());  // fail coloured too
  QVERIFY(!history_->table()->model()->index(3, 6).data(Qt::ForegroundRole).isValid());
}

void TestHistoryPage::filtersSelectTheRightRows() {
  struct Case {
    const char* name;
    core::RunFilter filter;
    std::vector<int> expected;  // indices into ids_, newest first
  };
  std::vector<Case> cases;
  core::RunFilter f;
  f.serialNumber = "SN-002";
  cases.push_back({"serial", f, {1}});
  f = {};
  f.lotNumber = "LOT-B";
  cases.push_back({"lot", f, {3, 2}});
  f = {};
  f.recipeId = "0815-01";
  cases.push_back({"recipe", f, {5, 4, 3}});
  f = {};
  f.productId = "4711-22";
  cases.push_back({"part number", f, {2, 1, 0}});
  f = {};
  f.verdict = core::Verdict::kFail;  // the reviewed verdict counts: run 2 was reviewed to pass
  cases.push_back({"verdict fail", f, {1}});
  f.verdict = core::Verdict::kPass;
  cases.push_back({"verdict pass", f, {5, 2, 0}});
  f.verdict = core::Verdict::kUndecided;
  cases.push_back({"verdict undecided", f, {4, 3}});
  f = {};
  f.state = core::RunState::kAborted;
  cases.push_back({"state aborted", f, {3}});
  f = {};
  f.onlyInterrupted = true;
  cases.push_back({"interrupted", f, {4}});
  f = {};
  f.lotNumber = "LOT-A";
  f.verdict = core::Verdict::kPass;
  cases.push_back({"lot and verdict", f, {0}});
  f = {};
  f.serialNumber = "SN-404";
  cases.push_back({"no match", f, {}});
  for (const Case& c : cases) {
    QVERIFY2(applyFilter(c.filter), c.name);
    std::vector<std::string> expected;
    for (int i : c.expected) expected.push_back(ids_[static_cast<size_t>(i)]);
    QVERIFY2(shownIds() == expected, c.name);
    QVERIFY2(shownIds() == idsOf(c.filter), c.name);  // exactly what the store selects
    // The widgets describe the filter that was set.
    const core::RunFilter back = history_->currentFilter();
    QVERIFY2(back.serialNumber == c.filter.serialNumber && back.lotNumber == c.filter.lotNumber &&
                 back.recipeId == c.filter.recipeId && back.verdict == c.filter.verdict &&
                 back.state == c.filter.state && back.onlyInterrupted == c.filter.onlyInterrupted,
             c.name);
  }
}

void TestHistoryPage::dateFilter() {
  // Whole local days: today holds every run, a range last month none.
  QSignalSpy spy(history_.get(), &ui::HistoryPage::refreshed);
  history_->setFilter({});
  QVERIFY(waitFor([&] { return history_->jobsRunning() == 0; }));
  const QDate today = QDate::currentDate();
  history_->setDateRange(today.addDays(-1), today.addDays(1));
  QVERIFY(waitFor([&] { return history_->jobsRunning() == 0 && !spy.isEmpty(); }));
  QCOMPARE(history_->rowCount(), 6);
  const core::RunFilter days = history_->currentFilter();
  QCOMPARE(QString::fromStdString(days.fromUtc), ui::utcIsoDayStart(today.addDays(-1)));
  QVERIFY(QString::fromStdString(days.toUtc).endsWith(QLatin1String(".999Z")));
  history_->setDateRange(today.addDays(-40), today.addDays(-30));
  QVERIFY(waitFor([&] { return history_->jobsRunning() == 0 && history_->rowCount() == 0; }));
  QCOMPARE(history_->rowCount(), 0);

  // Exact bounds from the stored creation times: runs 2 .. 4.
  auto runs = store_->listRuns();
  REQUIRE_OK(runs);
  core::RunFilter f;
  f.fromUtc = runs->at(3).creationTimeUtc;  // newest first: index 3 = run 2
  f.toUtc = runs->at(1).creationTimeUtc;    // run 4
  QVERIFY(applyFilter(f));
  QCOMPARE(shownIds(), (std::vector<std::string>{ids_[4], ids_[3], ids_[2]}));
  QCOMPARE(history_->currentFilter().fromUtc, f.fromUtc);
}

void TestHistoryPage::openEmitsReadOnly() {
  QVERIFY(applyFilter({}));
  QSignalSpy open(history_.get(), &ui::HistoryPage::runOpenRequested);
  history_->openSelected();  // nothing selected: nothing emitted
  QCOMPARE(open.count(), 0);
  QVERIFY(history_->selectResultId(QString::fromStdString(ids_[1])));
  auto* button = history_->findChild<QPushButton*>();
  QVERIFY(button);
  QPushButton* openButton = nullptr;
  for (auto* b : history_->findChildren<QPushButton*>())
    if (b->text().contains(QLatin1String("read-only"))) openButton = b;
  QVERIFY(openButton);
  QVERIFY(openButton->isEnabled());
  QTest::mouseClick(openButton, Qt::LeftButton);
  QCOMPARE(open.count(), 1);
  QCOMPARE(open.at(0).at(0).toString(), QString::fromStdString(ids_[1]));
  QCOMPARE(open.at(0).at(1).toBool(), true);

  // Double-click on a row.
  history_->show();
  QVERIFY(QTest::qWaitForWindowExposed(history_.get()));
  QTableView* table = history_->table();
  const QRect cell = table->visualRect(table->model()->index(0, 1));
  // A view reacts to a double click on the index it saw pressed: press first, as a mouse does.
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  QCOMPARE(open.count(), 2);
  QCOMPARE(open.at(1).at(0).toString(), QString::fromStdString(ids_[5]));
  QCOMPARE(open.at(1).at(1).toBool(), true);
}

void TestHistoryPage::statisticsMatchTheCore() {
  QSignalSpy spy(stats_.get(), &ui::StatisticsPage::refreshed);
  stats_->setLastHours(24);
  QVERIFY(waitFor([&] { return !spy.isEmpty() && !stats_->isRefreshing(); }));
  const core::RunFilter filter = stats_->currentFilter();
  QVERIFY(!filter.fromUtc.empty() && filter.toUtc.empty());  // the last 24 hours up to now: an open end
  auto expected = core::computeStatistics(*store_, filter);
  REQUIRE_OK(expected);
  const core::RunStatistics& got = stats_->snapshot().stats;
  QCOMPARE(got.runs, 6);
  QCOMPARE(got.runs, expected->runs);
  QCOMPARE(got.inspected, expected->inspected);
  QCOMPARE(got.passed, expected->passed);
  QCOMPARE(got.defects, expected->defects);
  QCOMPARE(got.reviewed, expected->reviewed);
  QCOMPARE(got.rejected, expected->rejected);
  QCOMPARE(got.falseAlarmRate, expected->falseAlarmRate);
  QCOMPARE(got.cycleTimeMeanS, expected->cycleTimeMeanS);
  QCOMPARE(got.cycleTimeP95S, expected->cycleTimeP95S);
  // The figures of this data set: 4 inspected (runs 0, 1, 2, 5), 3 passed; 5 defects (rejected ones
  // excluded), 2 rejected of 4 reviewed; cycle times 40, 45, 52, 61 s.
  QCOMPARE(expected->inspected, 4);
  QCOMPARE(expected->passed, 3);
  QCOMPARE(expected->defects, 5);
  QCOMPARE(expected->rejected, 2);
  QCOMPARE(expected->reviewed, 4);
  const QLocale locale;
  QCOMPARE(stats_->kpiText("runs"), QStringLiteral("6"));
  QCOMPARE(stats_->kpiText("inspected"), QStringLiteral("4"));
  QCOMPARE(stats_->kpiText("yield"), QStringLiteral("75.0 %"));
  QCOMPARE(stats_->kpiText("defects"), QStringLiteral("5"));
  QCOMPARE(stats_->kpiText("false_alarm_rate"), QStringLiteral("50.0 %"));
  QCOMPARE(stats_->kpiText("cycle_mean"),
           QStringLiteral("%1 s").arg(locale.toString(expected->cycleTimeMeanS, 'f', 1)));
  QCOMPARE(stats_->kpiText("cycle_p95"), QStringLiteral("61.0 s"));
  QCOMPARE(stats_->snapshot().cycleTimesS.size(), size_t(4));
  // Yield per day: the buckets sum to the period's inspected parts.
  int inspected = 0;
  for (const auto& b : stats_->snapshot().yieldBuckets) inspected += b.inspected;
  QCOMPARE(inspected, 4);

  // A part filter: lot LOT-C holds run 4 (interrupted) and run 5 (pass).
  spy.clear();
  stats_->setPartFilter({}, QStringLiteral("LOT-C"), {}, {});
  QVERIFY(waitFor([&] { return !spy.isEmpty() && !stats_->isRefreshing(); }));
  QCOMPARE(stats_->snapshot().stats.runs, 2);
  QCOMPARE(stats_->kpiText("yield"), QStringLiteral("100.0 %"));
  spy.clear();
  stats_->setPartFilter({}, {}, {}, {});
  QVERIFY(waitFor([&] { return !spy.isEmpty() && !stats_->isRefreshing(); }));
}

void TestHistoryPage::paretoChartHasTheBars() {
  QCOMPARE(stats_->snapshot().stats.runs, 6);
  const auto& byClass = stats_->snapshot().stats.byClass;
  // Not rejected: dust (run 0), scratch (run 1), pit (run 1), scratch + pit (run 5): scratch 2, pit 2,
  // dust 1.
  QCOMPARE(byClass.size(), size_t(3));
  QChart* chart = stats_->paretoClassChart();
  QBarSeries* bars = nullptr;
  QLineSeries* line = nullptr;
  for (QAbstractSeries* s : chart->series()) {
    if (auto* b = qobject_cast<QBarSeries*>(s)) bars = b;
    if (auto* l = qobject_cast<QLineSeries*>(s)) line = l;
  }
  QVERIFY(bars);
  QVERIFY(line);
  QCOMPARE(bars->count(), 1);
  QBarSet* set = bars->barSets().first();
  QCOMPARE(set->count(), 3);
  for (int i = 0; i < 3; ++i) QCOMPARE(set->at(i), double(byClass[static_cast<size_t>(i)].count));
  QCOMPARE(set->at(0), 2.0);
  QCOMPARE(set->at(2), 1.0);
  QCOMPARE(line->count(), 3);
  QCOMPARE(line->at(2).y(), 100.0);
  QCOMPARE(line->at(0).y(), byClass[0].cumulativePercent);
  // Category labels are the translated class names in Pareto order.
  QBarCategoryAxis* axis = nullptr;
  for (QAbstractAxis* a : chart->axes(Qt::Horizontal)) axis = qobject_cast<QBarCategoryAxis*>(a);
  QVERIFY(axis);
  QCOMPARE(axis->count(), 3);
  QCOMPARE(axis->at(2), QStringLiteral("Dust"));
  QCOMPARE(chart->axes(Qt::Vertical).size(), 2);  // counts and cumulative share

  // By region: patch 0: scratch (run 1) + scratch (run 5) + dust (run 0) = 3; patch 1: pit = 1; patch 2: pit
  // = 1.
  QBarSeries* regionBars = nullptr;
  for (QAbstractSeries* s : stats_->paretoRegionChart()->series())
    if (auto* b = qobject_cast<QBarSeries*>(s)) regionBars = b;
  QVERIFY(regionBars);
  QCOMPARE(regionBars->barSets().first()->count(), 3);
  QCOMPARE(regionBars->barSets().first()->at(0), 3.0);
  // The histogram counts every completed run.
  QBarSeries* cycleBars = nullptr;
  for (QAbstractSeries* s : stats_->cycleTimeChart()->series())
    if (auto* b = qobject_cast<QBarSeries*>(s)) cycleBars = b;
  QVERIFY(cycleBars);
  QCOMPARE(cycleBars->barSets().first()->sum(), 4.0);
}

void TestHistoryPage::csvExportRoundTrips() {
  core::RunFilter f;
  f.productId = "4711-22";
  QVERIFY(applyFilter(f));
  QCOMPARE(history_->rowCount(), 3);
  const QString path = tmp_.filePath("runs.csv");
  QSignalSpy done(history_.get(), &ui::HistoryPage::exportFinished);
  QSignalSpy failed(history_.get(), &ui::HistoryPage::exportFailed);
  QVERIFY(history_->exportTo(path, ui::ExportKind::kRuns, ui::ExportFormat::kCsv));
  QVERIFY(waitFor([&] { return !done.isEmpty() || !failed.isEmpty(); }));
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  QCOMPARE(done.first().first().toString(), path);
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QByteArray bytes = file.readAll();
  auto rows = core::parseCsv(bytes.toStdString());
  REQUIRE_OK(rows);
  QCOMPARE(rows->size(), size_t(1 + history_->rowCount()));
  QVERIFY((*rows)[0] == core::runCsvColumns());
  const auto& cols = core::runCsvColumns();
  auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(cols.begin(), cols.end(), std::string(name)) - cols.begin());
  };
  for (int i = 0; i < history_->rowCount(); ++i) {
    const auto& row = (*rows)[static_cast<size_t>(i + 1)];
    const core::RunSummary* run = history_->runAt(i);
    QCOMPARE(row[col("result_id")], run->resultId);
    QCOMPARE(row[col("serial_number")], run->part.serialNumber);
    QCOMPARE(row[col("lot_number")], run->part.lotNumber);
    QCOMPARE(row[col("verdict")], std::string(core::verdictName(run->finalVerdict())));
    QCOMPARE(std::stod(row[col("cycle_time_s")]), run->cycleTimeS);
    QCOMPARE(std::stoi(row[col("defect_count")]), run->defectCount);
  }
  QCOMPARE((*rows)[2][col("reviewed_verdict")], std::string("fail"));  // run 1

  // Defects of the shown runs: 1 + 3 + 1.
  const QString defects = tmp_.filePath("defects.csv");
  done.clear();
  QVERIFY(history_->exportTo(defects, ui::ExportKind::kDefects, ui::ExportFormat::kCsv));
  QVERIFY(waitFor([&] { return !done.isEmpty() || !failed.isEmpty(); }));
  QVERIFY(failed.isEmpty());
  QFile dfile(defects);
  QVERIFY(dfile.open(QIODevice::ReadOnly));
  auto drows = core::parseCsv(dfile.readAll().toStdString());
  REQUIRE_OK(drows);
  QCOMPARE(drows->size(), size_t(1 + 5));
  QVERIFY((*drows)[0] == core::defectCsvColumns());
  std::set<std::string> runIds;
  for (size_t i = 1; i < drows->size(); ++i) runIds.insert((*drows)[i][0]);
  QCOMPARE(runIds, (std::set<std::string>{ids_[0], ids_[1], ids_[2]}));
}

void TestHistoryPage::jsonExport() {
  core::RunFilter f;
  f.lotNumber = "LOT-C";
  QVERIFY(applyFilter(f));
  const QString path = tmp_.filePath("runs.json");
  QSignalSpy done(history_.get(), &ui::HistoryPage::exportFinished);
  QVERIFY(history_->exportTo(path, ui::ExportKind::kRuns, ui::ExportFormat::kJson));
  QVERIFY(waitFor([&] { return !done.isEmpty(); }));
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
  QCOMPARE(error.error, QJsonParseError::NoError);
  QCOMPARE(doc.object().value("format").toString(), QStringLiteral("specscan-export"));
  QCOMPARE(doc.object().value("kind").toString(), QStringLiteral("runs"));
  // The array of runs is whichever array the document holds.
  int runs = -1;
  for (const QJsonValue& v : doc.object())
    if (v.isArray()) runs = v.toArray().size();
  QCOMPARE(runs, 2);
}

void TestHistoryPage::pdfReportRenders() {
  const QString pdftoppm = QStandardPaths::findExecutable("pdftoppm");
  if (pdftoppm.isEmpty()) QSKIP("pdftoppm (poppler-utils) not installed");
  QVERIFY(applyFilter({}));
  QVERIFY(history_->selectResultId(QString::fromStdString(ids_[1])));
  int snapshots = 0;
  history_->setReportSnapshotProvider([&snapshots] {
    ++snapshots;
    QImage img(400, 300, QImage::Format_RGB32);
    img.fill(QColor(190, 200, 215));
    return img;
  });
  const QString pdf = tmp_.filePath("report.pdf");
  history_->setReportPath(pdf);
  QSignalSpy done(history_.get(), &ui::HistoryPage::reportFinished);
  QSignalSpy failed(history_.get(), &ui::HistoryPage::reportFailed);
  QPushButton* reportButton = nullptr;
  for (auto* b : history_->findChildren<QPushButton*>())
    if (b->text().contains(QLatin1String("PDF"))) reportButton = b;
  QVERIFY(reportButton && reportButton->isEnabled());
  QTest::mouseClick(reportButton, Qt::LeftButton);  // the path is set: no dialog
  QVERIFY(waitFor([&] { return !done.isEmpty() || !failed.isEmpty(); }));
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  QCOMPARE(snapshots, 1);
  QVERIFY(QFileInfo(pdf).size() > 1000);
  const QString prefix = tmp_.filePath("page");
  QCOMPARE(QProcess::execute(pdftoppm, {"-r", "50", "-f", "1", "-l", "1", "-png", pdf, prefix}), 0);
  const QStringList pngs = QDir(tmp_.path()).entryList({"page*.png"});
  QCOMPARE(pngs.size(), 1);
  const QImage page(QDir(tmp_.path()).filePath(pngs.first()));
  QVERIFY(!page.isNull());
  QVERIFY(page.width() > 300);
  page.save(outputDir() + "/history_report_page1.png");

  // An unknown run: a clear error.
  failed.clear();
  QVERIFY(history_->writeReport(QStringLiteral("no-such-run"), tmp_.filePath("none.pdf")));
  QVERIFY(waitFor([&] { return !failed.isEmpty(); }));
  QVERIFY(failed.first().first().toString().contains(QLatin1String("no-such-run")));
  QVERIFY(!QFileInfo::exists(tmp_.filePath("none.pdf")));
}

void TestHistoryPage::unwritableExportFails() {
  QVERIFY(applyFilter({}));
  QSignalSpy done(history_.get(), &ui::HistoryPage::exportFinished);
  QSignalSpy failed(history_.get(), &ui::HistoryPage::exportFailed);
  // A folder that does not exist, and a path that is a folder.
  const QString missing = tmp_.filePath("no/such/folder/runs.csv");
  QVERIFY(history_->exportTo(missing, ui::ExportKind::kRuns, ui::ExportFormat::kCsv));
  QVERIFY(waitFor([&] { return !failed.isEmpty() || !done.isEmpty(); }));
  QVERIFY(done.isEmpty());
  const QString message = failed.first().first().toString();
  QVERIFY2(message.contains(missing), qPrintable(message));
  QVERIFY(message.contains(QLatin1String("could not be written")) ||
          message.contains(QLatin1String("not written")));
  QVERIFY(!QFileInfo::exists(missing));
  QVERIFY(history_->messageText().contains(missing));

  failed.clear();
  QVERIFY(history_->exportTo(tmp_.path(), ui::ExportKind::kDefects, ui::ExportFormat::kJson));
  QVERIFY(waitFor([&] { return !failed.isEmpty() || !done.isEmpty(); }));
  QVERIFY(done.isEmpty());
  QVERIFY(QFileInfo(tmp_.path()).isDir());
  // No temporary file is left beside the targets.
  for (const QString& name : QDir(tmp_.path()).entryList(QDir::Files))
    QVERIFY2(!name.contains(QLatin1String(".tmp")) && !name.startsWith(QLatin1String("qt_temp")),
             qPrintable(name));

  // An empty path is refused at once.
  failed.clear();
  QVERIFY(!history_->exportTo(QString(), ui::ExportKind::kRuns, ui::ExportFormat::kCsv));
  QCOMPARE(failed.count(), 1);
}

void TestHistoryPage::noStoreIsAClearMessage() {
  ui::HistoryPage page;
  QSignalSpy failed(&page, &ui::HistoryPage::refreshFailed);
  page.refresh();
  QCOMPARE(failed.count(), 1);
  QVERIFY(page.messageText().contains(QLatin1String("No records database")));
  QSignalSpy reportFailed(&page, &ui::HistoryPage::reportFailed);
  QVERIFY(!page.writeReport(QStringLiteral("x"), tmp_.filePath("x.pdf")));
  QCOMPARE(reportFailed.count(), 1);
  ui::StatisticsPage stats;
  QSignalSpy statsFailed(&stats, &ui::StatisticsPage::refreshFailed);
  stats.refresh();
  QCOMPARE(statsFailed.count(), 1);
  // A page destroyed while its worker runs drops the result without crashing.
  {
    ui::HistoryPage gone;
    gone.setStore(store_);
    gone.refresh();
  }
  QTest::qWait(200);
}

void TestHistoryPage::screenshots() {
  QVERIFY(applyFilter({}));
  history_->selectResultId(QString::fromStdString(ids_[1]));
  history_->show();
  QVERIFY(QTest::qWaitForWindowExposed(history_.get()));
  QTest::qWait(100);
  const QString historyPng = outputDir() + "/history_page.png";
  QVERIFY(history_->grab().save(historyPng));
  QSignalSpy spy(stats_.get(), &ui::StatisticsPage::refreshed);
  stats_->setLastHours(7 * 24);
  QVERIFY(waitFor([&] { return !spy.isEmpty() && !stats_->isRefreshing(); }));
  stats_->show();
  QVERIFY(QTest::qWaitForWindowExposed(stats_.get()));
  QTest::qWait(200);
  const QString statsPng = outputDir() + "/statistics_page.png";
  QVERIFY(stats_->grab().save(statsPng));
  qInfo("screenshots: %s %s", qPrintable(historyPng), qPrintable(statsPng));
}

QTEST_MAIN(TestHistoryPage)
#include "tst_history_page.moc"
