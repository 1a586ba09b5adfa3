// CSV and JSON export of runs, defects and statistics from the records database, for quality engineers'
// spreadsheets and MES imports. CSV: RFC 4180 (comma separator, CRLF line ends, a header row, fields with a
// comma, quote, CR or LF in double quotes with quotes doubled), UTF-8 without BOM. JSON: one object
// {"format": "specscan-export", "kind": ..., ...}. Column names are documented in docs/review-and-users.md.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/records/record_store.h"
#include "core/records/statistics.h"

namespace specscan::core {

/// One defect with the run it belongs to.
struct DefectExportRow {
  RunSummary run;
  DefectRow defect;
  std::string reasonCode, comment;  ///< of the newest review (empty when none)
};

/// The defects of the runs a filter selects (limit honoured on runs), newest run first, then by patch / id.
Result<std::vector<DefectExportRow>> collectDefects(RecordStore& store, const RunFilter& filter = {});

/// The header names of runsToCsv() / defectsToCsv().
const std::vector<std::string>& runCsvColumns();
const std::vector<std::string>& defectCsvColumns();

std::string runsToCsv(const std::vector<RunSummary>& runs);
std::string defectsToCsv(const std::vector<DefectExportRow>& defects);
/// Two sections in one table: "section,key,count,percent,cumulative_percent" rows of kind "summary"
/// (key = metric name, count = value), "class" and "region".
std::string statisticsToCsv(const RunStatistics& stats);

std::string runsToJson(const std::vector<RunSummary>& runs);
std::string defectsToJson(const std::vector<DefectExportRow>& defects);
std::string statisticsToJson(const RunStatistics& stats);

/// One CSV field, quoted when needed (RFC 4180).
std::string csvField(const std::string& value);
/// Parses RFC 4180 text (CRLF or LF line ends) into rows of fields. kCorruptData naming the line for an
/// unterminated quote or a quote inside an unquoted field.
Result<std::vector<std::vector<std::string>>> parseCsv(const std::string& text);

}  // namespace specscan::core
