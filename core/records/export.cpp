#include "core/records/export.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace specscan::core {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string row(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csvField(fields[i]);
  }
  return out + "\r\n";
}

std::string reviewedVerdictName(const RunSummary& r) {
  return r.reviewedVerdict ? verdictName(*r.reviewedVerdict) : "";
}

std::vector<std::string> runFields(const RunSummary& r) {
  return {r.resultId,
          r.part.serialNumber,
          r.part.lotNumber,
          r.part.productId,
          r.recipeId,
          std::to_string(r.recipeVersion),
          r.recipeHash,
          r.jobId,
          r.softwareVersion,
          r.displayState(),
          verdictName(r.verdict),
          reviewedVerdictName(r),
          verdictName(r.finalVerdict()),
          r.reviewUser,
          r.creationTimeUtc,
          r.endTimeUtc,
          num(r.cycleTimeS),
          std::to_string(r.patchCount),
          std::to_string(r.patchesDone),
          std::to_string(r.defectCount),
          r.simulated ? "1" : "0",
          r.partial ? "1" : "0",
          r.deviceSerialsJson,
          r.operatorName};
}

nlohmann::json runJson(const RunSummary& r) {
  const auto& cols = runCsvColumns();
  const auto f = runFields(r);
  nlohmann::json j = nlohmann::json::object();
  for (size_t i = 0; i < cols.size(); ++i) j[cols[i]] = f[i];
  j["recipe_version"] = r.recipeVersion;
  j["cycle_time_s"] = r.cycleTimeS;
  j["patch_count"] = r.patchCount;
  j["patches_done"] = r.patchesDone;
  j["defect_count"] = r.defectCount;
  j["simulated"] = r.simulated;
  j["partial"] = r.partial;
  auto serials = nlohmann::json::parse(r.deviceSerialsJson, nullptr, false);
  j["device_serials"] = serials.is_discarded() ? nlohmann::json::object() : serials;
  return j;
}

std::vector<std::string> defectFields(const DefectExportRow& d) {
  const DefectRecord& x = d.defect.defect;
  return {d.run.resultId,
          d.run.part.serialNumber,
          d.run.part.lotNumber,
          d.run.part.productId,
          std::to_string(d.defect.id),
          std::to_string(d.defect.patchIndex),
          x.defectClass,
          num(x.sizeMm),
          num(x.score),
          verdictName(x.autoVerdict),
          d.defect.reviewDecision ? reviewDecisionName(*d.defect.reviewDecision) : "",
          d.reasonCode,
          d.comment,
          d.defect.reviewUser,
          d.defect.reviewTimeUtc,
          x.hasPosition ? "1" : "0",
          num(x.position.x()),
          num(x.position.y()),
          num(x.position.z()),
          std::to_string(x.boxX),
          std::to_string(x.boxY),
          std::to_string(x.boxWidth),
          std::to_string(x.boxHeight),
          x.hasAxis ? "1" : "0",
          x.hasAxis ? num(x.axisA.x()) : "",
          x.hasAxis ? num(x.axisA.y()) : "",
          x.hasAxis ? num(x.axisA.z()) : "",
          x.hasAxis ? num(x.axisB.x()) : "",
          x.hasAxis ? num(x.axisB.y()) : "",
          x.hasAxis ? num(x.axisB.z()) : ""};
}

nlohmann::json paretoJson(const std::vector<ParetoEntry>& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : p)
    a.push_back({{"key", e.key},
                 {"count", e.count},
                 {"percent", e.percent},
                 {"cumulative_percent", e.cumulativePercent}});
  return a;
}

nlohmann::json envelope(const char* kind) {
  return {{"format", "specscan-export"}, {"format_version", 1}, {"kind", kind}, {"created", utcNowIso()}};
}

}  // namespace

Result<std::vector<DefectExportRow>> collectDefects(RecordStore& store, const RunFilter& filter) {
  auto runs = store.listRuns(filter);
  if (!runs) return runs.error();
  std::vector<DefectExportRow> out;
  for (const RunSummary& r : *runs) {
    if (r.defectCount == 0) continue;
    auto d = store.loadRun(r.resultId);
    if (!d) return d.error();
    for (const DefectRow& def : d->defects) {
      DefectExportRow row{r, def, {}, {}};
      if (def.reviewDecision) {
        auto h = store.reviewsOf(def.id);
        if (!h) return h.error();
        if (!h->empty()) {
          row.reasonCode = h->back().review.reasonCode;
          row.comment = h->back().review.comment;
        }
      }
      out.push_back(std::move(row));
    }
  }
  return out;
}

const std::vector<std::string>& runCsvColumns() {
  static const std::vector<std::string> c{
      "result_id",    "serial_number", "lot_number",       "product_id", "recipe_id",      "recipe_version",
      "recipe_hash",  "job_id",        "software_version", "state",      "auto_verdict",   "reviewed_verdict",
      "verdict",      "reviewed_by",   "creation_time",    "end_time",   "cycle_time_s",   "patch_count",
      "patches_done", "defect_count",  "simulated",        "partial",    "device_serials", "operator"};
  return c;
}

const std::vector<std::string>& defectCsvColumns() {
  static const std::vector<std::string> c{
      "result_id",  "serial_number", "lot_number",  "product_id",   "defect_id",  "patch",
      "class",      "size_mm",       "score",       "auto_verdict", "decision",   "reason_code",
      "comment",    "reviewer",      "review_time", "has_position", "x_m",        "y_m",
      "z_m",        "box_x",         "box_y",       "box_width",    "box_height", "has_axis",
      "axis_a_x_m", "axis_a_y_m",    "axis_a_z_m",  "axis_b_x_m",   "axis_b_y_m", "axis_b_z_m"};
  return c;
}

std::string runsToCsv(const std::vector<RunSummary>& runs) {
  std::string out = row(runCsvColumns());
  for (const auto& r : runs) out += row(runFields(r));
  return out;
}

std::string defectsToCsv(const std::vector<DefectExportRow>& defects) {
  std::string out = row(defectCsvColumns());
  for (const auto& d : defects) out += row(defectFields(d));
  return out;
}

std::string statisticsToCsv(const RunStatistics& s) {
  std::string out = row({"section", "key", "count", "percent", "cumulative_percent"});
  auto metric = [&](const char* k, const std::string& v) { out += row({"summary", k, v, "", ""}); };
  metric("from", s.fromUtc);
  metric("to", s.toUtc);
  metric("runs", std::to_string(s.runs));
  metric("inspected", std::to_string(s.inspected));
  metric("passed", std::to_string(s.passed));
  metric("failed", std::to_string(s.failed));
  metric("yield", num(s.yield));
  metric("defects", std::to_string(s.defects));
  metric("reviewed", std::to_string(s.reviewed));
  metric("rejected", std::to_string(s.rejected));
  metric("false_alarm_rate", num(s.falseAlarmRate));
  metric("cycle_time_mean_s", num(s.cycleTimeMeanS));
  metric("cycle_time_p95_s", num(s.cycleTimeP95S));
  for (const auto& e : s.byClass)
    out += row({"class", e.key, std::to_string(e.count), num(e.percent), num(e.cumulativePercent)});
  for (const auto& e : s.byRegion)
    out += row({"region", e.key, std::to_string(e.count), num(e.percent), num(e.cumulativePercent)});
  return out;
}

std::string runsToJson(const std::vector<RunSummary>& runs) {
  nlohmann::json j = envelope("runs");
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) j["runs"].push_back(runJson(r));
  return j.dump(2) + "\n";
}

std::string defectsToJson(const std::vector<DefectExportRow>& defects) {
  nlohmann::json j = envelope("defects");
  j["defects"] = nlohmann::json::array();
  const auto& cols = defectCsvColumns();
  for (const auto& d : defects) {
    const auto f = defectFields(d);
    nlohmann::json o = nlohmann::json::object();
    for (size_t i = 0; i < cols.size(); ++i) o[cols[i]] = f[i];
    const DefectRecord& x = d.defect.defect;
    o["defect_id"] = d.defect.id;
    o["patch"] = d.defect.patchIndex;
    o["size_mm"] = x.sizeMm;
    o["score"] = x.score;
    o["has_position"] = x.hasPosition;
    o["x_m"] = x.position.x();
    o["y_m"] = x.position.y();
    o["z_m"] = x.position.z();
    o["box_x"] = x.boxX;
    o["box_y"] = x.boxY;
    o["box_width"] = x.boxWidth;
    o["box_height"] = x.boxHeight;
    o["has_axis"] = x.hasAxis;
    for (const char* k : {"axis_a_x_m", "axis_a_y_m", "axis_a_z_m", "axis_b_x_m", "axis_b_y_m", "axis_b_z_m"})
      o[k] = nullptr;
    if (x.hasAxis) {
      o["axis_a_x_m"] = x.axisA.x();
      o["axis_a_y_m"] = x.axisA.y();
      o["axis_a_z_m"] = x.axisA.z();
      o["axis_b_x_m"] = x.axisB.x();
      o["axis_b_y_m"] = x.axisB.y();
      o["axis_b_z_m"] = x.axisB.z();
    }
    j["defects"].push_back(o);
  }
  return j.dump(2) + "\n";
}

std::string statisticsToJson(const RunStatistics& s) {
  nlohmann::json j = envelope("statistics");
  j["from"] = s.fromUtc;
  j["to"] = s.toUtc;
  j["runs"] = s.runs;
  j["inspected"] = s.inspected;
  j["passed"] = s.passed;
  j["failed"] = s.failed;
  j["yield"] = s.yield;
  j["defects"] = s.defects;
  j["reviewed"] = s.reviewed;
  j["rejected"] = s.rejected;
  j["false_alarm_rate"] = s.falseAlarmRate;
  j["cycle_time"] = {
      {"samples", s.cycleTimeSamples}, {"mean_s", s.cycleTimeMeanS}, {"p95_s", s.cycleTimeP95S}};
  j["by_class"] = paretoJson(s.byClass);
  j["by_region"] = paretoJson(s.byRegion);
  return j.dump(2) + "\n";
}

std::string csvField(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

Result<std::vector<std::vector<std::string>>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;     // inside a quoted field
  bool wasQuoted = false;  // the current field started with a quote
  bool any = false;        // the current row has content
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || wasQuoted)
        return makeError(ErrorCode::kCorruptData,
                         "CSV line " + std::to_string(line) + ": a quote inside an unquoted field");
      quoted = wasQuoted = any = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
      wasQuoted = false;
      any = true;
    } else if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        fields.push_back(std::move(field));
        rows.push_back(std::move(fields));
      }
      fields.clear();
      field.clear();
      wasQuoted = any = false;
      ++line;
    } else {
      if (wasQuoted)
        return makeError(ErrorCode::kCorruptData,
                         "CSV line " + std::to_string(line) + ": text after the closing quote of a field");
      field += c;
      any = true;
    }
  }
  if (quoted)
    return makeError(ErrorCode::kCorruptData,
                     "CSV line " + std::to_string(line) + ": unterminated quoted field");
  if (any || !field.empty()) {
    fields.push_back(std::move(field));
    rows.push_back(std::move(fields));
  }
  return rows;
}

}  // namespace specscan::core
