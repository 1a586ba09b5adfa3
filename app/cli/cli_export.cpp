#include "app/cli/cli_export.h"

#include <QCommandLineParser>
#include <QRegularExpression>

#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/cli_scan.h"
#include "core/planning/plan_export.h"
#include "core/records/export.h"
#include "core/records/record_store.h"
#include "core/records/statistics.h"

namespace specscan::app {

namespace {

/// "2026-12-01" or a full ISO 8601 UTC time; a date alone as an upper bound means the whole day.
core::Result<std::string> parseBound(const QString& value, bool upper, const char* option) {
  static const QRegularExpression date("^\\d{4}-\\d{2}-\\d{2}$");
  static const QRegularExpression time("^\\d{4}-\\d{2}-\\d{2}T\\d{2}:\\d{2}(:\\d{2}(\\.\\d{1,3})?)?Z?$");
  if (date.match(value).hasMatch())
    return value.toStdString() + (upper ? "T23:59:59.999Z" : "T00:00:00.000Z");
  if (time.match(value).hasMatch()) return value.toStdString();
  return core::makeError(core::ErrorCode::kInvalidArgument,
                         std::string("--") + option + " must be a date YYYY-MM-DD or a UTC time " +
                             "YYYY-MM-DDTHH:MM:SSZ, got '" + value.toStdString() + "'");
}

}  // namespace

int runExport(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Exports the runs or defects of a records database, or statistics over a period (yield, defect Pareto "
      "by class and region, false-alarm rate, cycle time), as CSV (RFC 4180, header row) or JSON.");
  parser.addHelpOption();
  parser.addOption({"db", "Records database (default: " + defaultRecordsDb() + ").", "path"});
  parser.addOption({"runs", "Export one row per run."});
  parser.addOption({"defects", "Export one row per defect, with its newest review."});
  parser.addOption({"stats", "Export statistics over the selected runs."});
  parser.addOption({"from", "First day (YYYY-MM-DD, UTC) or time of the runs' creation time.", "date"});
  parser.addOption({"to", "Last day (inclusive) or time.", "date"});
  parser.addOption({"serial", "Only runs of this serial number.", "serial"});
  parser.addOption({"lot", "Only runs of this lot.", "lot"});
  parser.addOption({"recipe", "Only runs of this recipe (part number).", "id"});
  parser.addOption({"verdict", "Only runs with this final verdict: pass, fail, undecided.", "verdict"});
  parser.addOption({"format", "csv (default) or json.", "format", "csv"});
  parser.addOption({"out", "Write to this file (atomically) instead of stdout.", "file"});
  if (!parser.parse(QStringList{"specscan-cli export"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty())
    return reportUsageError("export takes no positional arguments, got '" +
                            parser.positionalArguments().first() + "'");
  const int kinds = int(parser.isSet("runs")) + int(parser.isSet("defects")) + int(parser.isSet("stats"));
  if (kinds != 1) return reportUsageError("export needs exactly one of --runs, --defects, --stats");
  const QString format = parser.value("format");
  if (format != "csv" && format != "json")
    return reportUsageError("--format must be csv or json, got '" + format + "'");

  core::RunFilter filter;
  if (parser.isSet("from")) {
    auto b = parseBound(parser.value("from"), false, "from");
    if (!b) return reportError(b.error());
    filter.fromUtc = *b;
  }
  if (parser.isSet("to")) {
    auto b = parseBound(parser.value("to"), true, "to");
    if (!b) return reportError(b.error());
    filter.toUtc = *b;
  }
  if (!filter.fromUtc.empty() && !filter.toUtc.empty() && filter.fromUtc > filter.toUtc)
    return reportUsageError("--from is after --to");
  filter.serialNumber = parser.value("serial").toStdString();
  filter.lotNumber = parser.value("lot").toStdString();
  filter.recipeId = parser.value("recipe").toStdString();
  if (parser.isSet("verdict")) {
    auto v = core::parseVerdict(parser.value("verdict").toStdString());
    if (!v) return reportError(core::Error(v.error()).withContext("reading --verdict"));
    filter.verdict = *v;
  }

  const QString db = parser.isSet("db") ? parser.value("db") : defaultRecordsDb();
  auto store = core::RecordStore::open(db.toStdString(), core::OpenMode::kReadOnly);
  if (!store) return reportError(core::Error(store.error()).withContext("opening the records database"));
  const bool json = format == "json";
  std::string text;
  if (parser.isSet("runs")) {
    auto runs = (*store)->listRuns(filter);
    if (!runs) return reportError(runs.error());
    text = json ? core::runsToJson(*runs) : core::runsToCsv(*runs);
  } else if (parser.isSet("defects")) {
    auto defects = core::collectDefects(**store, filter);
    if (!defects) return reportError(defects.error());
    text = json ? core::defectsToJson(*defects) : core::defectsToCsv(*defects);
  } else {
    auto stats = core::computeStatistics(**store, filter);
    if (!stats) return reportError(stats.error());
    text = json ? core::statisticsToJson(*stats) : core::statisticsToCsv(*stats);
  }
  if (parser.isSet("out")) {
    auto w = core::writeFileAtomically(parser.value("out").toStdString(), text);
    if (!w) return reportError(core::Error(w.error()).withContext("writing the export"));
    return kExitOk;
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace specscan::app
