#include "core/records/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace specscan::core {

std::vector<ParetoEntry> paretoOf(const std::vector<std::string>& keys) {
  std::map<std::string, int> counts;
  for (const auto& k : keys) ++counts[k];
  std::vector<ParetoEntry> out;
  for (const auto& [k, n] : counts) out.push_back({k, n, 0.0, 0.0});
  std::stable_sort(out.begin(), out.end(),
                   [](const ParetoEntry& a, const ParetoEntry& b) { return a.count > b.count; });
  const double total = static_cast<double>(keys.size());
  int running = 0;
  for (ParetoEntry& e : out) {
    running += e.count;
    e.percent = 100.0 * e.count / total;
    e.cumulativePercent = 100.0 * running / total;
  }
  return out;
}

double percentileNearestRank(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size()));
  const size_t i = rank < 1.0 ? 0 : static_cast<size_t>(rank) - 1;
  return values[std::min(i, values.size() - 1)];
}

Result<RunStatistics> computeStatistics(RecordStore& store, const RunFilter& filter) {
  RunFilter f = filter;
  f.limit = 0;
  auto runs = store.listRuns(f);
  if (!runs) return runs.error();
  RunStatistics st;
  st.fromUtc = filter.fromUtc;
  st.toUtc = filter.toUtc;
  st.runs = static_cast<int>(runs->size());
  std::vector<std::string> classes, regions;
  std::vector<double> cycles;
  for (const RunSummary& r : *runs) {
    const Verdict v = r.finalVerdict();
    if (r.state == RunState::kCompleted) {
      if (v == Verdict::kPass) ++st.passed;
      if (v == Verdict::kFail) ++st.failed;
      cycles.push_back(r.cycleTimeS);
    }
    if (r.defectCount == 0) continue;
    auto d = store.loadRun(r.resultId);
    if (!d) return d.error();
    for (const DefectRow& def : d->defects) {
      if (def.reviewDecision && *def.reviewDecision != ReviewDecision::kUnsure) {
        ++st.reviewed;
        if (*def.reviewDecision == ReviewDecision::kReject) {
          ++st.rejected;
          continue;  // a false alarm is not a defect
        }
      }
      classes.push_back(def.defect.defectClass.empty() ? std::string("other") : def.defect.defectClass);
      regions.push_back("patch " + std::to_string(def.patchIndex));
    }
  }
  st.inspected = st.passed + st.failed;
  st.yield = st.inspected > 0 ? static_cast<double>(st.passed) / st.inspected : 0.0;
  st.defects = static_cast<int>(classes.size());
  st.byClass = paretoOf(classes);
  st.byRegion = paretoOf(regions);
  st.falseAlarmRate = st.reviewed > 0 ? static_cast<double>(st.rejected) / st.reviewed : 0.0;
  st.cycleTimeSamples = static_cast<int>(cycles.size());
  if (!cycles.empty()) {
    double sum = 0.0;
    for (double c : cycles) sum += c;
    st.cycleTimeMeanS = sum / static_cast<double>(cycles.size());
    st.cycleTimeP95S = percentileNearestRank(cycles, 95.0);
  }
  return st;
}

}  // namespace specscan::core
