#include "app/cli/cli_resume.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/cli_scan.h"
#include "core/records/record_store.h"

namespace specscan::app {

int runResume(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Continues an interrupted inspection run from its first unfinished patch; finished patches are kept.");
  parser.addHelpOption();
  parser.addPositionalArgument("result_id", "The run to resume (see specscan-cli runs).");
  parser.addOption({"db", "Records database (default: " + defaultRecordsDb() + ").", "path"});
  parser.addOption(
      {"inject", "Test only: inject a simulated fault (as scan --inject). Repeatable.", "fault"});
  parser.addOption({"json", "Print the summary as one JSON object."});
  if (!parser.parse(QStringList{"specscan-cli resume"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (parser.positionalArguments().size() != 1) return reportUsageError("resume takes one RESULT_ID");
  const std::string id = parser.positionalArguments().front().toStdString();
  const QString db = parser.isSet("db") ? parser.value("db") : defaultRecordsDb();
  std::string recipe, serial;
  SimScanSetup setup;
  {
    auto store = core::RecordStore::open(db.toStdString(), core::OpenMode::kReadOnly);
    if (!store) return reportError(core::Error(store.error()).withContext("opening the records database"));
    auto run = (*store)->loadRun(id);
    if (!run) return reportError(run.error());
    if (!run->summary.interrupted)
      return reportError(core::makeError(core::ErrorCode::kInvalidArgument,
                                         "run " + id + " is " + run->summary.displayState() +
                                             ", not interrupted: only interrupted runs can be resumed"));
    recipe = run->recipeBody;
    serial = run->summary.part.serialNumber;
    const QJsonObject serials =
        QJsonDocument::fromJson(QByteArray::fromStdString(run->summary.deviceSerialsJson)).object();
    const QJsonObject sim = serials["sim"].toObject();
    if (recipe.empty() || sim.isEmpty() || !serials.contains("cell"))
      return reportError(core::makeError(core::ErrorCode::kCorruptData,
                                         "run " + id +
                                             " does not hold its recipe and simulated cell; it was not "
                                             "recorded by specscan-cli scan and cannot be resumed here"));
    setup = simSetupFromJson(sim, serials["cell"].toObject());
  }
  ScanOutput output;
  output.json = parser.isSet("json");
  return executeSimScan(recipe, setup, serial, db, id, parser.values("inject"), output);
}

}  // namespace specscan::app
