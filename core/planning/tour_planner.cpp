#include "core/planning/tour_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

// Choices this file makes beyond the header (kept here because the header is the contract others read):
//
// * Start. The tour starts at the pass end whose camera is highest along the part's +z (within 1 nm; ties go
//   to the lower patch index, start before end). The robot comes from above the part, so that is the cheapest
//   first approach, and unlike "patch 0" it does not depend on the order the patch planner emitted.
// * Region order (the paper, §III.C): from where the camera is, the next region is the unvisited one holding
//   the closest pass end (either end: a pass may be entered from either end). Inside a region, nearest
//   neighbour over the unvisited passes' ends. A pass entered at its end is `reversed`.
//   Patches are grouped by their `region` value as it is (-1 included, as one group).
// * 2-opt runs over the whole open sequence (its two ends are free: the transfer from the robot's home to the
//   first pass is not part of the plan, so 2-opt may also change which pass comes first). Reversing positions
//   s..t reverses their order and flips every pass in it, so only the two transfers at the segment's borders
//   change: O(1) per move evaluation. Candidate moves come from neighbour lists (the kNeighbours closest pass
//   ends of every pass end): an improving move must create at least one transfer shorter than a transfer it
//   removes, so only ends closer than the current out- (or in-) transfer are tried. This is the standard
//   neighbour-list 2-opt; it can miss improvements a full O(n^2) sweep would find, but costs O(n k) per pass.
//   No time cap: the result is deterministic. A move is taken only when it saves more than 1e-12 m, so 2-opt
//   never lengthens the tour and always terminates.
// * Nearest-neighbour queries use a small static k-d tree with per-node live counts (removal is O(log n)), so
//   the whole tour is O(n log n) and 10,000 patches take milliseconds.

namespace specscan::core {
namespace {

constexpr int kNeighbours = 12;
constexpr double kMinGainM = 1e-12;
constexpr double kTopToleranceM = 1e-9;
const char* const kStage = "ordering patches";

// Static k-d tree over points with per-node live counts, for nearest-live-point queries (with removal) and
// k-nearest queries over all points. Ties on distance go to the lower point index, so results are
// deterministic.
class PointTree {
 public:
  explicit PointTree(std::vector<Eigen::Vector3d> points)
      : points_(std::move(points)), leafOf_(points_.size(), -1), alive_(points_.size(), 1) {
    order_.resize(points_.size());
    std::iota(order_.begin(), order_.end(), 0);
    if (!points_.empty()) build(0, static_cast<int>(points_.size()), -1);
  }

  bool alive(int i) const { return alive_[i] != 0; }

  void remove(int i) {
    if (!alive_[i]) return;
    alive_[i] = 0;
    for (int node = leafOf_[i]; node >= 0; node = nodes_[node].parent) --nodes_[node].live;
  }

  /// The closest live point to q, or -1 when none is left.
  int nearestAlive(const Eigen::Vector3d& q) const {
    if (nodes_.empty() || nodes_[0].live == 0) return -1;
    Best best{std::numeric_limits<double>::infinity(), -1};
    nearest(0, q, best);
    return best.index;
  }

  /// Up to k closest points to q (live or not) other than `self`, closest first.
  void knn(const Eigen::Vector3d& q, int k, int self, std::vector<int>& out) const {
    out.clear();
    if (nodes_.empty() || k <= 0) return;
    Heap heap;
    knnVisit(0, q, static_cast<size_t>(k), self, heap);
    out.resize(heap.size());
    for (size_t i = heap.size(); i-- > 0;) {
      out[i] = heap.top().second;
      heap.pop();
    }
  }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int begin = 0, end = 0;
    int left = -1, right = -1, parent = -1;
    int live = 0;
  };
  struct Best {
    double d2;
    int index;
  };
  using Entry = std::pair<double, int>;  // (squared distance, index): lexicographic = deterministic ties
  using Heap = std::priority_queue<Entry>;

  static constexpr int kLeafSize = 8;

  int build(int begin, int end, int parent) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Node node;
    node.begin = begin;
    node.end = end;
    node.parent = parent;
    node.live = end - begin;
    node.lo = node.hi = points_[order_[begin]];
    for (int i = begin + 1; i < end; ++i) {
      node.lo = node.lo.cwiseMin(points_[order_[i]]);
      node.hi = node.hi.cwiseMax(points_[order_[i]]);
    }
    if (end - begin <= kLeafSize) {
      for (int i = begin; i < end; ++i) leafOf_[order_[i]] = id;
      nodes_[id] = node;
      return id;
    }
    int axis = 0;
    (node.hi - node.lo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
      const double ca = points_[a][axis], cb = points_[b][axis];
      return ca < cb || (ca == cb && a < b);
    });
    nodes_[id] = node;
    const int left = build(begin, mid, id);
    const int right = build(mid, end, id);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
  }

  static double boxDistance2(const Node& n, const Eigen::Vector3d& q) {
    const Eigen::Vector3d d = (n.lo - q).cwiseMax(q - n.hi).cwiseMax(0.0);
    return d.squaredNorm();
  }

  void nearest(int id, const Eigen::Vector3d& q, Best& best) const {
    const Node& n = nodes_[id];
    if (n.live == 0 || boxDistance2(n, q) > best.d2) return;
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        const int p = order_[i];
        if (!alive_[p]) continue;
        const double d2 = (points_[p] - q).squaredNorm();
        if (d2 < best.d2 || (d2 == best.d2 && p < best.index)) best = {d2, p};
      }
      return;
    }
    const double dl = boxDistance2(nodes_[n.left], q), dr = boxDistance2(nodes_[n.right], q);
    if (dl <= dr) {
      nearest(n.left, q, best);
      nearest(n.right, q, best);
    } else {
      nearest(n.right, q, best);
      nearest(n.left, q, best);
    }
  }

  void knnVisit(int id, const Eigen::Vector3d& q, size_t k, int self, Heap& heap) const {
    const Node& n = nodes_[id];
    if (heap.size() == k && boxDistance2(n, q) > heap.top().first) return;
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        const int p = order_[i];
        if (p == self) continue;
        const Entry e{(points_[p] - q).squaredNorm(), p};
        if (heap.size() < k) {
          heap.push(e);
        } else if (e < heap.top()) {
          heap.pop();
          heap.push(e);
        }
      }
      return;
    }
    const double dl = boxDistance2(nodes_[n.left], q), dr = boxDistance2(nodes_[n.right], q);
    if (dl <= dr) {
      knnVisit(n.left, q, k, self, heap);
      knnVisit(n.right, q, k, self, heap);
    } else {
      knnVisit(n.right, q, k, self, heap);
      knnVisit(n.left, q, k, self, heap);
    }
  }

  std::vector<Eigen::Vector3d> points_;
  std::vector<int> order_;
  std::vector<int> leafOf_;
  std::vector<char> alive_;
  std::vector<Node> nodes_;
};

Eigen::Isometry3d turnedAboutView(const Eigen::Isometry3d& T) {
  // 180 deg about the camera's own z: the view axis stays, +x (travel) and +y flip, so a pass scanned from
  // its end still travels along the camera's +x.
  Eigen::Isometry3d out = T;
  out.linear().col(0) = -T.linear().col(0);
  out.linear().col(1) = -T.linear().col(1);
  return out;
}

// The sequence being improved. Pass ends are numbered 2*patch (start) and 2*patch+1 (end).
class Sequence {
 public:
  Sequence(const std::vector<Eigen::Vector3d>& ends, std::vector<int> order,
           std::vector<char> reversedByPatch)
      : ends_(ends), order_(std::move(order)), rev_(std::move(reversedByPatch)), pos_(rev_.size(), -1) {
    for (size_t i = 0; i < order_.size(); ++i) pos_[order_[i]] = static_cast<int>(i);
  }

  int size() const { return static_cast<int>(order_.size()); }
  const std::vector<int>& order() const { return order_; }
  char reversedPatch(int patch) const { return rev_[patch]; }
  int position(int patch) const { return pos_[patch]; }

  int entryEnd(int position) const { return 2 * order_[position] + (rev_[order_[position]] ? 1 : 0); }
  int exitEnd(int position) const { return 2 * order_[position] + (rev_[order_[position]] ? 0 : 1); }
  bool isExit(int end) const { return (end & 1) != rev_[end >> 1]; }
  const Eigen::Vector3d& at(int end) const { return ends_[end]; }
  double dist(int a, int b) const { return (ends_[a] - ends_[b]).norm(); }

  /// Change of the total transfer when positions s..t are reversed (and their passes flipped).
  double delta(int s, int t) const {
    const int n = size();
    double d = 0.0;
    if (s > 0) d += dist(exitEnd(s - 1), exitEnd(t)) - dist(exitEnd(s - 1), entryEnd(s));
    if (t < n - 1) d += dist(entryEnd(s), entryEnd(t + 1)) - dist(exitEnd(t), entryEnd(t + 1));
    return d;
  }

  void reverse(int s, int t) {
    std::reverse(order_.begin() + s, order_.begin() + t + 1);
    for (int i = s; i <= t; ++i) {
      rev_[order_[i]] = rev_[order_[i]] ? 0 : 1;
      pos_[order_[i]] = i;
    }
  }

  double transfer() const {
    double sum = 0.0;
    for (int i = 0; i + 1 < size(); ++i) sum += dist(exitEnd(i), entryEnd(i + 1));
    return sum;
  }

 private:
  const std::vector<Eigen::Vector3d>& ends_;
  std::vector<int> order_;
  std::vector<char> rev_;  // per patch
  std::vector<int> pos_;   // per patch
};

}  // namespace

Result<Tour> planTour(const std::vector<Patch>& patches, const TourParams& params, JobContext* job) {
  if (patches.empty())
    return Error(ErrorCode::kInvalidArgument, "there are no patches to order").withContext(kStage);
  if (params.maxTwoOptPasses < 0)
    return Error(ErrorCode::kInvalidArgument, "maxTwoOptPasses must not be negative").withContext(kStage);
  if (job && job->cancelled()) return JobContext::cancelledError(kStage);

  const int n = static_cast<int>(patches.size());
  if (n > std::numeric_limits<int>::max() / 2 - 1)
    return Error(ErrorCode::kLimitExceeded, "too many patches to order").withContext(kStage);
  std::vector<Eigen::Vector3d> ends(2 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    ends[2 * i] = patches[i].T_part_cameraStart.translation();
    ends[2 * i + 1] = patches[i].T_part_cameraEnd.translation();
    if (!ends[2 * i].allFinite() || !ends[2 * i + 1].allFinite())
      return Error(ErrorCode::kInvalidArgument,
                   "patch " + std::to_string(i) + " has a non-finite camera position")
          .withContext(kStage);
  }

  // Regions as dense groups, in ascending region value.
  std::vector<int> regionValues;
  regionValues.reserve(patches.size());
  for (const Patch& p : patches) regionValues.push_back(p.region);
  std::sort(regionValues.begin(), regionValues.end());
  regionValues.erase(std::unique(regionValues.begin(), regionValues.end()), regionValues.end());
  const int regionCount = static_cast<int>(regionValues.size());
  std::vector<int> groupOf(n);
  std::vector<std::vector<int>> groupEnds(regionCount);  // global end ids, ascending
  for (int i = 0; i < n; ++i) {
    groupOf[i] = static_cast<int>(
        std::lower_bound(regionValues.begin(), regionValues.end(), patches[i].region) - regionValues.begin());
    groupEnds[groupOf[i]].push_back(2 * i);
    groupEnds[groupOf[i]].push_back(2 * i + 1);
  }

  // --- Nearest neighbour: regions (the paper's rule), then passes inside each region.
  int startEnd = 0;
  {
    double topZ = -std::numeric_limits<double>::infinity();
    for (const auto& e : ends) topZ = std::max(topZ, e.z());
    while (ends[startEnd].z() < topZ - kTopToleranceM) ++startEnd;
  }

  PointTree regionTree(ends);  // live = in a region not yet visited
  std::vector<int> order;
  std::vector<char> revByPatch(n, 0);
  order.reserve(n);
  double nnTransfer = 0.0;
  int steps = 0;
  int next = startEnd;
  Eigen::Vector3d here = ends[startEnd];
  while (next >= 0) {
    const int group = groupOf[next >> 1];
    for (int e : groupEnds[group]) regionTree.remove(e);
    std::vector<Eigen::Vector3d> local;
    local.reserve(groupEnds[group].size());
    for (int e : groupEnds[group]) local.push_back(ends[e]);
    PointTree passTree(
        std::move(local));  // live = pass not yet scanned; local index k <-> groupEnds[group][k]
    int localNext = static_cast<int>(
        std::lower_bound(groupEnds[group].begin(), groupEnds[group].end(), next) - groupEnds[group].begin());
    while (localNext >= 0) {
      const int entry = groupEnds[group][localNext];
      const int patch = entry >> 1;
      const bool reversed = (entry & 1) != 0;
      if (!order.empty()) nnTransfer += (ends[entry] - here).norm();
      order.push_back(patch);
      revByPatch[patch] = reversed ? 1 : 0;
      passTree.remove(localNext);
      passTree.remove(localNext ^ 1);  // ends are pushed in pairs, so the partner is the neighbouring index
      here = ends[entry ^ 1];
      if (job && (++steps & 1023) == 0) {
        if (job->cancelled()) return JobContext::cancelledError(kStage);
        job->progress(0.5 * static_cast<double>(order.size()) / n, kStage);
      }
      localNext = passTree.nearestAlive(here);
    }
    next = regionTree.nearestAlive(here);
  }

  Tour tour;
  tour.nearestNeighbourTransferM = nnTransfer;
  for (const Patch& p : patches) tour.scanM += p.lengthM;

  Sequence seq(ends, std::move(order), std::move(revByPatch));

  // --- 2-opt with neighbour lists.
  if (params.twoOpt && n > 1 && params.maxTwoOptPasses > 0) {
    const int k = std::min(kNeighbours, 2 * n - 1);
    std::vector<int> neighbours(static_cast<size_t>(2 * n) * k, -1);
    std::vector<int> tmp;
    for (int e = 0; e < 2 * n; ++e) {
      regionTree.knn(ends[e], k, e, tmp);
      std::copy(tmp.begin(), tmp.end(), neighbours.begin() + static_cast<size_t>(e) * k);
      if (job && (e & 4095) == 4095 && job->cancelled()) return JobContext::cancelledError(kStage);
    }

    for (int pass = 0; pass < params.maxTwoOptPasses; ++pass) {
      bool improved = false;
      for (int p = 0; p < n; ++p) {
        if (job && (p & 255) == 255 && job->cancelled()) return JobContext::cancelledError(kStage);
        double bestDelta = -kMinGainM;
        int bestS = -1, bestT = -1;
        // New exit-to-exit transfer from the exit at p, shorter than p's current out-transfer.
        if (p < n - 1) {
          const int a = seq.exitEnd(p);
          const double gap = seq.dist(a, seq.entryEnd(p + 1));
          for (int j = 0; j < k; ++j) {
            const int c = neighbours[static_cast<size_t>(a) * k + j];
            if (c < 0 || seq.dist(a, c) >= gap) break;
            if (!seq.isExit(c)) continue;
            const int q = seq.position(c >> 1);
            if (q == p) continue;
            const int s = q > p ? p + 1 : q + 1, t = q > p ? q : p;
            const double d = seq.delta(s, t);
            if (d < bestDelta) bestDelta = d, bestS = s, bestT = t;
          }
        }
        // New entry-to-entry transfer into the entry at p, shorter than p's current in-transfer.
        if (p > 0) {
          const int a = seq.entryEnd(p);
          const double gap = seq.dist(seq.exitEnd(p - 1), a);
          for (int j = 0; j < k; ++j) {
            const int c = neighbours[static_cast<size_t>(a) * k + j];
            if (c < 0 || seq.dist(a, c) >= gap) break;
            if (seq.isExit(c)) continue;
            const int q = seq.position(c >> 1);
            if (q == p) continue;
            const int s = q > p ? p : q, t = q > p ? q - 1 : p - 1;
            const double d = seq.delta(s, t);
            if (d < bestDelta) bestDelta = d, bestS = s, bestT = t;
          }
        }
        if (bestS >= 0) {
          seq.reverse(bestS, bestT);
          ++tour.twoOptMoves;
          improved = true;
        }
      }
      if (job) job->progress(0.5 + 0.5 * (pass + 1) / params.maxTwoOptPasses, kStage);
      if (!improved) break;
    }
  }

  tour.order = seq.order();
  tour.reversed.resize(n);
  for (int i = 0; i < n; ++i) tour.reversed[i] = seq.reversedPatch(tour.order[i]);
  tour.transferM = seq.transfer();
  if (job) job->progress(1.0, kStage);
  return tour;
}

Eigen::Isometry3d tourStartPose(const std::vector<Patch>& patches, const Tour& tour, size_t k) {
  assert(k < tour.order.size());
  const Patch& p = patches[tour.order[k]];
  const bool reversed = k < tour.reversed.size() && tour.reversed[k];
  return reversed ? turnedAboutView(p.T_part_cameraEnd) : p.T_part_cameraStart;
}

Eigen::Isometry3d tourEndPose(const std::vector<Patch>& patches, const Tour& tour, size_t k) {
  assert(k < tour.order.size());
  const Patch& p = patches[tour.order[k]];
  const bool reversed = k < tour.reversed.size() && tour.reversed[k];
  return reversed ? turnedAboutView(p.T_part_cameraStart) : p.T_part_cameraEnd;
}

}  // namespace specscan::core
