#include "app/cli/cli_runs.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/cli_scan.h"
#include "core/records/record_store.h"

namespace specscan::app {

int runRuns(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Lists the inspection runs of a records database, newest first.");
  parser.addHelpOption();
  parser.addOption({"db", "Records database (default: " + defaultRecordsDb() + ").", "path"});
  parser.addOption({"json", "Print one JSON object {\"runs\": [...]}."});
  if (!parser.parse(QStringList{"specscan-cli runs"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty()) return reportUsageError("runs takes no positional arguments");
  const QString db = parser.isSet("db") ? parser.value("db") : defaultRecordsDb();
  auto store = core::RecordStore::open(db.toStdString(), core::OpenMode::kReadOnly);
  if (!store) return reportError(core::Error(store.error()).withContext("opening the records database"));
  auto runs = (*store)->listRuns();
  if (!runs) return reportError(runs.error());
  QJsonArray list;
  for (const core::RunSummary& r : *runs) {
    QJsonObject o;
    o["result_id"] = QString::fromStdString(r.resultId);
    o["state"] = QString::fromStdString(r.displayState());
    o["interrupted"] = r.interrupted;
    o["serial"] = QString::fromStdString(r.part.serialNumber);
    o["part"] = QString::fromStdString(r.part.productId);
    o["patches"] = r.patchCount;
    o["patches_done"] = r.patchesDone;
    o["defects"] = r.defectCount;
    o["verdict"] = core::verdictName(r.verdict);
    o["partial"] = r.partial;
    o["simulated"] = r.simulated;
    o["created"] = QString::fromStdString(r.creationTimeUtc);
    o["cycle_time_s"] = r.cycleTimeS;
    list.append(o);
  }
  if (parser.isSet("json")) {
    QJsonObject o;
    o["db"] = db;
    o["runs"] = list;
    printJsonLine(o);
    return kExitOk;
  }
  if (runs->empty()) std::printf("no runs in %s\n", db.toLocal8Bit().constData());
  for (const core::RunSummary& r : *runs)
    std::printf("%s  %-11s  %-9s  %-16s  %-14s  %d/%d patches  %d defects  %s\n", r.resultId.c_str(),
                r.displayState().c_str(), core::verdictName(r.verdict), r.part.serialNumber.c_str(),
                r.part.productId.c_str(), r.patchesDone, r.patchCount, r.defectCount,
                r.creationTimeUtc.c_str());
  return kExitOk;
}

}  // namespace specscan::app
