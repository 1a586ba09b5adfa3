#include "core/inspection/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <numeric>

namespace specscan::core {

double DetectionCounts::precision() const {
  return tp + fp == 0 ? 1.0 : static_cast<double>(tp) / (tp + fp);
}
double DetectionCounts::recall() const {
  return tp + fn == 0 ? 1.0 : static_cast<double>(tp) / (tp + fn);
}
double DetectionCounts::f1() const {
  const double p = precision(), r = recall();
  return p + r <= 0.0 ? 0.0 : 2.0 * p * r / (p + r);
}

double boxIou(const PixelBox& d, const BoxF& t) {
  const double dx0 = d.x, dy0 = d.y, dx1 = d.x + d.width, dy1 = d.y + d.height;
  const double iw = std::min(dx1, t.x1) - std::max(dx0, t.x0);
  const double ih = std::min(dy1, t.y1) - std::max(dy0, t.y0);
  if (iw <= 0.0 || ih <= 0.0) return 0.0;
  const double inter = iw * ih;
  const double uni = static_cast<double>(d.area()) + t.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

ImageEvaluation evaluateImage(const std::vector<Detection>& dets, const GroundTruth& truth,
                              const MatchOptions& o) {
  const int nd = static_cast<int>(dets.size());
  const int nt = static_cast<int>(truth.regions.size());
  // Candidate pairs with a preference weight: IoU, plus 1 when the centre is inside (the stronger evidence).
  std::vector<std::vector<std::pair<double, int>>> adj(static_cast<size_t>(nd));
  for (int i = 0; i < nd; ++i) {
    const PixelBox& b = dets[i].box;
    const PointF centre{b.x + b.width / 2.0, b.y + b.height / 2.0};
    for (int j = 0; j < nt; ++j) {
      const TruthRegion& r = truth.regions[j];
      const double iou = boxIou(b, r.box);
      const bool inside = o.centreInside && r.contains(centre);
      if (iou >= o.minIou || inside) adj[i].push_back({iou + (inside ? 1.0 : 0.0), j});
    }
    std::sort(adj[i].begin(), adj[i].end(), [](const auto& a, const auto& c) { return a.first > c.first; });
  }
  // Maximum-cardinality bipartite matching (Kuhn), detections tried in order of their best candidate so that
  // strong pairs claim their regions first.
  std::vector<int> order(static_cast<size_t>(nd));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double wa = adj[a].empty() ? -1.0 : adj[a].front().first;
    const double wb = adj[b].empty() ? -1.0 : adj[b].front().first;
    return wa > wb;
  });
  ImageEvaluation ev;
  ev.truthOfDetection.assign(static_cast<size_t>(nd), -1);
  ev.detectionOfTruth.assign(static_cast<size_t>(nt), -1);
  std::vector<int> seen(static_cast<size_t>(nt), -1);
  std::function<bool(int, int)> augment = [&](int i, int stamp) -> bool {
    for (const auto& [w, j] : adj[i]) {
      if (seen[j] == stamp) continue;
      seen[j] = stamp;
      if (ev.detectionOfTruth[j] < 0 || augment(ev.detectionOfTruth[j], stamp)) {
        ev.detectionOfTruth[j] = i;
        ev.truthOfDetection[i] = j;
        return true;
      }
    }
    return false;
  };
  for (int k = 0; k < nd; ++k)
    if (!adj[order[k]].empty()) augment(order[k], k);
  for (int i = 0; i < nd; ++i) (ev.truthOfDetection[i] >= 0 ? ev.counts.tp : ev.counts.fp)++;
  for (int j = 0; j < nt; ++j)
    if (ev.detectionOfTruth[j] < 0) ev.counts.fn++;
  return ev;
}

DetectionCounts EvaluationTable::total() const {
  DetectionCounts t;
  for (const auto& r : rows) t += r.counts;
  return t;
}

std::string EvaluationTable::format() const {
  size_t nameWidth = 5;
  for (const auto& r : rows) nameWidth = std::max(nameWidth, r.name.size());
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s %6s %6s %6s %9s %9s %9s\n", static_cast<int>(nameWidth), "Part", "TP",
                "FP", "FN", "Precision", "Recall", "F-meas");
  out += buf;
  auto line = [&](const std::string& name, const DetectionCounts& c) {
    std::snprintf(buf, sizeof buf, "%-*s %6d %6d %6d %9.3f %9.3f %9.3f\n", static_cast<int>(nameWidth),
                  name.c_str(), c.tp, c.fp, c.fn, c.precision(), c.recall(), c.f1());
    out += buf;
  };
  for (const auto& r : rows) line(r.name, r.counts);
  line("total", total());
  return out;
}

}  // namespace specscan::core
