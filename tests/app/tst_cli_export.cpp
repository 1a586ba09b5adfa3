// `specscan-cli export` as a user runs it: runs / defects / stats as CSV and JSON, date bounds, --out, and
// clear errors for bad arguments.
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/records/export.h"
#include "core/records/record_store.h"
#include "tests/app/cli_runner.h"

using namespace specscan::core;
using specscan::tests::runCli;

class TestCliExport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString db_;

 private slots:
  void initTestCase() {
    db_ = dir_.filePath("records.sqlite");
    auto store = RecordStore::open(db_.toStdString());
    QVERIFY(store.ok());
    for (int i = 0; i < 3; ++i) {
      RunInfo info;
      info.part = {"SN-" + std::to_string(i), "LOT-A", "4711-22"};
      info.recipe = {"4711-22", 1, "h", ""};
      info.patchCount = 1;
      auto id = (*store)->beginRun(info);
      QVERIFY(id.ok());
      PatchRecord p;
      p.resultId = *id;
      DefectRecord d;
      d.defectClass = i == 0 ? "scratch" : "dust";
      d.sizeMm = 1.0;
      d.score = 0.5;
      QVERIFY((*store)->recordPatch(p, {}, {d}).ok());
      QVERIFY((*store)
                  ->finishRun(*id, RunState::kCompleted, i == 2 ? Verdict::kFail : Verdict::kPass, 5.0 + i)
                  .ok());
    }
  }

  void runsCsv() {
    auto r = runCli({"export", "--db", db_, "--runs"});
    QCOMPARE(r.exitCode, 0);
    auto rows = parseCsv(r.out.toStdString());
    QVERIFY(rows.ok());
    QCOMPARE(rows->size(), size_t(4));
    QCOMPARE((*rows)[0][0], std::string("result_id"));
  }

  void defectsJsonToFile() {
    const QString out = dir_.filePath("defects.json");
    auto r = runCli({"export", "--db", db_, "--defects", "--format", "json", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.isEmpty());
    std::ifstream in(out.toStdString());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto j = nlohmann::json::parse(text, nullptr, false);
    QVERIFY(!j.is_discarded());
    QCOMPARE(j["defects"].size(), size_t(3));
  }

  void statsWithDates() {
    auto r = runCli(
        {"export", "--db", db_, "--stats", "--format", "json", "--from", "2000-01-01", "--to", "2999-12-31"});
    QCOMPARE(r.exitCode, 0);
    auto j = nlohmann::json::parse(r.out.toStdString(), nullptr, false);
    QVERIFY(!j.is_discarded());
    QCOMPARE(j["inspected"].get<int>(), 3);
    QCOMPARE(j["passed"].get<int>(), 2);
    QCOMPARE(j["by_class"][0]["key"].get<std::string>(), std::string("dust"));
    auto none = runCli({"export", "--db", db_, "--runs", "--to", "2000-01-01"});
    QCOMPARE(none.exitCode, 0);
    QCOMPARE(parseCsv(none.out.toStdString())->size(), size_t(1));  // header only
    auto failed = runCli({"export", "--db", db_, "--runs", "--verdict", "fail", "--format", "json"});
    QCOMPARE(failed.exitCode, 0);
    QCOMPARE(nlohmann::json::parse(failed.out.toStdString())["runs"].size(), size_t(1));
  }

  void badArguments() {
    const QList<QStringList> bad{
        {"export", "--db", db_},
        {"export", "--db", db_, "--runs", "--defects"},
        {"export", "--db", db_, "--runs", "--format", "xml"},
        {"export", "--db", db_, "--runs", "--from", "yesterday"},
        {"export", "--db", db_, "--runs", "--from", "2026-12-02", "--to", "2026-12-01"},
        {"export", "--db", db_, "--runs", "--verdict", "maybe"},
        {"export", "--db", dir_.filePath("missing.sqlite"), "--runs"},
        {"export", "--db", db_, "--runs", "--out", dir_.filePath("no/such/dir/x.csv")},
        {"export", "--db", db_, "--runs", "stray"},
    };
    for (const QStringList& args : bad) {
      auto r = runCli(args);
      QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ') + " -> " + QString::number(r.exitCode)));
      QVERIFY2(r.err.contains("error"), qPrintable(args.join(' ')));
    }
    auto missing = runCli({"export", "--db", dir_.filePath("missing.sqlite"), "--runs"});
    QVERIFY(missing.err.contains("missing.sqlite"));
    auto help = runCli({"export", "--help"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY(help.out.contains("--stats"));
  }
};

QTEST_GUILESS_MAIN(TestCliExport)
#include "tst_cli_export.moc"
