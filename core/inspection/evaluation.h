// Scoring detections against ground truth: one-to-one matching, TP/FP/FN, precision, recall, F (the paper's
// Table II).
#pragma once

#include <string>
#include <vector>

#include "core/inspection/defect_detector.h"
#include "core/inspection/ground_truth.h"

namespace specscan::core {

/// When a detection may match a truth region. A pair qualifies when EITHER test passes:
/// - box IoU: intersection over union of the detection's box and the region's box (continuous coordinates;
///   the detection's pixel box [x, x + w) x [y, y + h)) is >= minIou (disable with minIou > 1);
/// - centre inside: the centre of the detection's box lies inside the region's exact shape (polygon, mask or
///   box), when centreInside is set.
/// Matching is one-to-one and maximises the number of matched pairs; among equally many, pairs with higher
/// IoU are preferred. A second detection on an already matched region is a false positive (fragments count
/// against precision), a region without a detection is a false negative.
struct MatchOptions {
  double minIou = 0.1;
  bool centreInside = true;
};

/// Counts and the metrics derived from them. Zero-division convention: precision = 1 when there are no
/// detections (TP + FP = 0: nothing was claimed falsely), recall = 1 when there is no truth (TP + FN = 0:
/// nothing was missed), F = 0 when precision + recall = 0. So a defect-free image with no detections scores
/// P = R = F = 1, a missed defect with no detections P = 1, R = 0, F = 0.
struct DetectionCounts {
  int tp = 0;
  int fp = 0;
  int fn = 0;
  double precision() const;
  double recall() const;
  double f1() const;
  DetectionCounts& operator+=(const DetectionCounts& o) {
    tp += o.tp;
    fp += o.fp;
    fn += o.fn;
    return *this;
  }
};

/// The matching of one image.
struct ImageEvaluation {
  DetectionCounts counts;
  std::vector<int> truthOfDetection;  ///< per detection: index of its matched region, or -1 (false positive)
  std::vector<int> detectionOfTruth;  ///< per region: index of its detection, or -1 (false negative)
};

/// Matches detections to the truth of one image. Pure; thread-safe.
ImageEvaluation evaluateImage(const std::vector<Detection>& detections, const GroundTruth& truth,
                              const MatchOptions& options = {});

/// IoU of a detection box and a continuous box (0 when either is empty).
double boxIou(const PixelBox& detection, const BoxF& truth);

/// One row of the paper's Table II ("Part | TP | FP | FN | Precision | Recall | F-meas").
struct EvaluationRow {
  std::string name;
  DetectionCounts counts;
};

/// Rows plus their total. The total sums counts first, then derives the metrics (micro average), as Table
/// II's rows do per region.
struct EvaluationTable {
  std::vector<EvaluationRow> rows;
  void add(const std::string& name, const DetectionCounts& c) { rows.push_back({name, c}); }
  DetectionCounts total() const;
  /// Fixed-width text in the paper's layout, metrics with three decimals, a "total" row last.
  std::string format() const;
};

}  // namespace specscan::core
