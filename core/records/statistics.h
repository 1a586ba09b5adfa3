// History statistics over a period: yield, defect Pareto per class and per region, false-alarm rate from
// the reviews, cycle time. Computed from the records database (RecordStore); see docs/review-and-users.md.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/records/record_store.h"

namespace specscan::core {

/// One bar of a Pareto chart: counts sorted descending (ties by key), with the running share.
struct ParetoEntry {
  std::string key;
  int count = 0;
  double percent = 0.0;            ///< count / total x 100
  double cumulativePercent = 0.0;  ///< running sum of percent, 100 at the last entry
};

/// Statistics over the runs a filter selects.
struct RunStatistics {
  std::string fromUtc, toUtc;  ///< the filter's bounds (empty = open)
  int runs = 0;                ///< runs selected (any state)
  /// Inspected parts: runs that completed with a pass or fail verdict (RunSummary::finalVerdict(), so a
  /// reviewed verdict replaces the automatic one). Aborted, failed, processing and undecided runs are not
  /// inspected.
  int inspected = 0;
  int passed = 0;
  int failed = 0;
  double yield = 0.0;                 ///< passed / inspected, 0 when none inspected
  int defects = 0;                    ///< defects of the selected runs, false alarms (rejected) excluded
  std::vector<ParetoEntry> byClass;   ///< defect class ("scratch", "pit", ...)
  std::vector<ParetoEntry> byRegion;  ///< tour patch ("patch 3"): each patch scans one region of the part
  /// Reviews: a defect is reviewed when its newest decision is accept or reject (unsure is not a verdict).
  int reviewed = 0;
  int rejected = 0;
  double falseAlarmRate = 0.0;  ///< rejected / reviewed, 0 when nothing reviewed
  /// Cycle time of the completed runs (s): mean and 95th percentile (nearest rank).
  int cycleTimeSamples = 0;
  double cycleTimeMeanS = 0.0;
  double cycleTimeP95S = 0.0;
};

/// Pareto of a list of keys.
std::vector<ParetoEntry> paretoOf(const std::vector<std::string>& keys);
/// Nearest-rank percentile (p in [0, 100]) of the values; 0 for none.
double percentileNearestRank(std::vector<double> values, double p);

/// Reads the runs of the filter (limit ignored) and their defects and reviews. Errors of the store pass
/// through.
Result<RunStatistics> computeStatistics(RecordStore& store, const RunFilter& filter = {});

}  // namespace specscan::core
