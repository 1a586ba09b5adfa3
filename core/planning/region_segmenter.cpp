#include "core/planning/region_segmenter.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include "core/planning/surface_sampler.h"

// Notes on the paper (Sec. III.B, Algorithm 1) and the choices made where it is silent or ambiguous:
//  * "while sigma_t > sigma_{t-1}" with sigma_{-1} = -1: the inner loop is a do-while, so every K gets at
//  least one
//    assign + update pass, and it stops at the first pass that does not increase sigma (equal counts as "no
//    increase", the paper's "smaller than" read together with the strict '>' of the pseudo-code).
//  * sigma_t counts non-empty regions whose max alpha_ij (measured against the region's *updated* mean, eq.
//  4) is
//    below gamma. An empty region keeps its r_j, does not count towards sigma, and is dropped from the
//    output.
//  * The "until" test (max alpha_ij < gamma over all points) is evaluated on the state the inner loop ended
//  in, i.e.
//    after its last update. That state is what is returned, even when an earlier pass of the same K had a
//    larger sigma: only the returned state needs to, and does, satisfy the criterion. finalK is that K.
//  * The random r_j of every K come from one Rng(seed) stream, so a run is reproducible for a seed.
//  * Eq. 4 and 5 are applied to the normalised input normals (inputs are accepted within 1e-3 of unit
//  length).
//  * "alpha < gamma" is tested as n.r > cos(gamma) + kCosMargin: the tiny margin keeps the guarantee true for
//  an
//    independent acos-based check that sums the means in another order.
namespace specscan::core {
namespace {

constexpr double kUnitTolerance = 1e-3;
constexpr double kCosMargin = 1e-12;
constexpr size_t kBlock = 64;
constexpr char kStage[] = "segmenting by normals";
constexpr char kSplitStage[] = "splitting disconnected regions";

/// Unit directions in structure-of-arrays form so the assignment loops vectorise.
struct Directions {
  std::vector<double> x, y, z;
  size_t size() const { return x.size(); }
  void resize(size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
  }
  void set(size_t i, const Eigen::Vector3d& v) {
    x[i] = v.x();
    y[i] = v.y();
    z[i] = v.z();
  }
  void push(const Eigen::Vector3d& v) {
    x.push_back(v.x());
    y.push_back(v.y());
    z.push_back(v.z());
  }
  Eigen::Vector3d at(size_t i) const { return {x[i], y[i], z[i]}; }
  double dot(size_t i, const Eigen::Vector3d& v) const { return x[i] * v.x() + y[i] * v.y() + z[i] * v.z(); }
};

bool isCancelled(const JobContext* job) {
  return job != nullptr && job->cancelled();
}

/// Read-only view of the input normals as unit vectors, normalised on access: the fast path never copies the
/// whole input (on large clouds, first-touching a copy costs more than the arithmetic it saves).
class UnitView {
 public:
  explicit UnitView(const std::vector<Eigen::Vector3d>& v) : v_(v) {}
  size_t size() const { return v_.size(); }
  Eigen::Vector3d at(size_t i) const { return v_[i] / v_[i].norm(); }
  double dot(size_t i, const Eigen::Vector3d& r) const { return v_[i].dot(r) / v_[i].norm(); }

 private:
  const std::vector<Eigen::Vector3d>& v_;
};

std::optional<Error> checkNormals(const std::vector<Eigen::Vector3d>& normals) {
  if (normals.empty()) return Error(ErrorCode::kInvalidArgument, "there are no normals to segment");
  for (size_t i = 0; i < normals.size(); ++i) {
    const Eigen::Vector3d& n = normals[i];
    if (!n.allFinite())
      return Error(ErrorCode::kInvalidArgument, "normal " + std::to_string(i) + " is not finite");
    const double len = n.norm();
    if (!(std::abs(len - 1.0) <= kUnitTolerance))
      return Error(
          ErrorCode::kInvalidArgument,
          "normal " + std::to_string(i) + " is not a unit vector (length " + std::to_string(len) + ")");
  }
  return std::nullopt;
}

Directions toDirections(const UnitView& n) {
  Directions d;
  d.resize(n.size());
  for (size_t i = 0; i < n.size(); ++i) d.set(i, n.at(i));
  return d;
}

// Best centre (largest dot = smallest angle, eq. 5) for one block of kBlock points; ties go to the lower
// index, as a sequential argmin would. The centre loop is outside so the loop over the block is branch-free.
// GCC does not if-convert the compare-select under the default -ftrapping-math, so GCC/Clang get explicit
// 2-lane vectors (4x faster than the branchy scalar loop); other compilers get the portable loop.
#if defined(__GNUC__)
using Vec2d = double __attribute__((vector_size(16)));
using Vec2l = int64_t __attribute__((vector_size(16)));

void assignBlock(const double* px, const double* py, const double* pz, const Directions& cen, int* label) {
  Vec2d best[kBlock / 2];
  Vec2l bestIdx[kBlock / 2];
  for (size_t p = 0; p < kBlock / 2; ++p) {
    best[p] = Vec2d{-3.0, -3.0};
    bestIdx[p] = Vec2l{0, 0};
  }
  for (size_t j = 0; j < cen.size(); ++j) {
    const Vec2d cx = {cen.x[j], cen.x[j]}, cy = {cen.y[j], cen.y[j]}, cz = {cen.z[j], cen.z[j]};
    const Vec2l jj = {static_cast<int64_t>(j), static_cast<int64_t>(j)};
    for (size_t p = 0; p < kBlock / 2; ++p) {
      Vec2d x, y, z;
      std::memcpy(&x, px + 2 * p, sizeof x);
      std::memcpy(&y, py + 2 * p, sizeof y);
      std::memcpy(&z, pz + 2 * p, sizeof z);
      const Vec2d d = x * cx + y * cy + z * cz;
      const Vec2l better = d > best[p];
      bestIdx[p] = (better & jj) | (~better & bestIdx[p]);
      best[p] = better ? d : best[p];
    }
  }
  for (size_t p = 0; p < kBlock / 2; ++p) {
    label[2 * p] = static_cast<int>(bestIdx[p][0]);
    label[2 * p + 1] = static_cast<int>(bestIdx[p][1]);
  }
}
#else
void assignBlock(const double* px, const double* py, const double* pz, const Directions& cen, int* label) {
  double best[kBlock];
  int64_t bestIdx[kBlock];
  for (size_t p = 0; p < kBlock; ++p) {
    best[p] = -3.0;
    bestIdx[p] = 0;
  }
  for (size_t j = 0; j < cen.size(); ++j) {
    const double cx = cen.x[j], cy = cen.y[j], cz = cen.z[j];
    for (size_t p = 0; p < kBlock; ++p) {
      const double d = px[p] * cx + py[p] * cy + pz[p] * cz;
      const bool better = d > best[p];
      bestIdx[p] = better ? static_cast<int64_t>(j) : bestIdx[p];
      best[p] = better ? d : best[p];
    }
  }
  for (size_t p = 0; p < kBlock; ++p) label[p] = static_cast<int>(bestIdx[p]);
}
#endif

void assignRange(const Directions& pts, size_t begin, size_t end, const Directions& cen, int* label) {
  size_t b = begin;
  for (; b + kBlock <= end; b += kBlock) assignBlock(&pts.x[b], &pts.y[b], &pts.z[b], cen, label + b);
  if (b == end) return;
  // Tail: pad a copy to a full block.
  double x[kBlock] = {}, y[kBlock] = {}, z[kBlock] = {};
  int out[kBlock];
  const size_t m = end - b;
  std::copy_n(&pts.x[b], m, x);
  std::copy_n(&pts.y[b], m, y);
  std::copy_n(&pts.z[b], m, z);
  assignBlock(x, y, z, cen, out);
  std::copy_n(out, m, label + b);
}

// Assigns every point to its nearest centre. Work is handed out in chunks of about a million dot products (~1
// ms) so a cancel is seen quickly; two threads share the chunks when the pass is large enough to pay for a
// thread. Returns false when the job was cancelled (labels are then partial).
bool assignNearest(const Directions& pts, const Directions& cen, std::vector<int>& label, JobContext* job) {
  const size_t n = pts.size();
  const size_t k = std::max<size_t>(1, cen.size());
  label.resize(n);
  size_t chunk = ((size_t{1} << 20) / k + kBlock - 1) / kBlock * kBlock;
  chunk = std::max(chunk, kBlock * 4);
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  auto worker = [&] {
    for (;;) {
      if (isCancelled(job)) {
        stop.store(true);
        return;
      }
      const size_t b = next.fetch_add(chunk);
      if (b >= n) return;
      assignRange(pts, b, std::min(n, b + chunk), cen, label.data());
    }
  };
  const bool twoThreads = n * k >= (size_t{1} << 21) && n > chunk && std::thread::hardware_concurrency() >= 2;
  if (twoThreads) {
    try {
      std::thread helper(worker);
      worker();
      helper.join();
    } catch (const std::system_error&) {
      worker();  // no thread available: finish on this one
    }
  } else {
    worker();
  }
  return !stop.load();
}

double safeAcos(double c) {
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// Builds the output from a per-point cluster id: regions renumbered by first appearance in point order, means
// by eq. 4 over the final members, max angles measured point by point.
Segmentation finalise(const UnitView& n, std::vector<int> cluster, int clusterCount) {
  Segmentation s;
  std::vector<int> remap(static_cast<size_t>(clusterCount), -1);
  s.labels = std::move(cluster);
  int next = 0;
  for (int& l : s.labels) {
    int& r = remap[static_cast<size_t>(l)];
    if (r < 0) r = next++;
    l = r;
  }
  std::vector<Eigen::Vector3d> sums(static_cast<size_t>(next), Eigen::Vector3d::Zero());
  s.sizes.assign(static_cast<size_t>(next), 0);
  for (size_t i = 0; i < n.size(); ++i) {
    sums[static_cast<size_t>(s.labels[i])] += n.at(i);
    ++s.sizes[static_cast<size_t>(s.labels[i])];
  }
  s.meanNormals.resize(static_cast<size_t>(next));
  for (int j = 0; j < next; ++j)
    s.meanNormals[static_cast<size_t>(j)] = sums[static_cast<size_t>(j)].normalized();
  std::vector<double> minDot(static_cast<size_t>(next), 2.0);
  for (size_t i = 0; i < n.size(); ++i) {
    const auto j = static_cast<size_t>(s.labels[i]);
    minDot[j] = std::min(minDot[j], n.dot(i, s.meanNormals[j]));
  }
  s.maxAngleRad.resize(static_cast<size_t>(next));
  for (int j = 0; j < next; ++j)
    s.maxAngleRad[static_cast<size_t>(j)] = safeAcos(minDot[static_cast<size_t>(j)]);
  return s;
}

// ---------------------------------------------------------------------------------------------------------------
// Paper strategy (Algorithm 1)

Result<Segmentation> segmentPaper(const UnitView& unit, const SegmentationParams& params, JobContext* job) {
  const Directions n = toDirections(unit);
  const double cosLimit = std::cos(params.gammaRad) + kCosMargin;
  const size_t count = n.size();
  Rng rng(params.seed);
  Directions centres;
  std::vector<int> label;
  std::vector<Eigen::Vector3d> sums;
  std::vector<size_t> sizes;
  std::vector<double> minDot;
  int passes = 0;
  for (int k = 1;; ++k) {
    if (k > params.maxRegions)
      return Error(ErrorCode::kLimitExceeded,
                   "the paper's K-means needs more than " + std::to_string(params.maxRegions) + " regions")
          .withContext(kStage);
    const auto kk = static_cast<size_t>(k);
    centres.resize(kk);
    for (size_t j = 0; j < kk; ++j) centres.set(j, rng.unitVector());
    int sigma = -1;
    int sigmaPrev = -1;
    bool converged = false;
    do {
      sigmaPrev = sigma;
      if (!assignNearest(n, centres, label, job)) return JobContext::cancelledError(kStage);
      ++passes;
      sums.assign(kk, Eigen::Vector3d::Zero());
      sizes.assign(kk, 0);
      for (size_t i = 0; i < count; ++i) {
        sums[static_cast<size_t>(label[i])] += n.at(i);
        ++sizes[static_cast<size_t>(label[i])];
      }
      for (size_t j = 0; j < kk; ++j) {
        const double len = sums[j].norm();
        // A zero sum (perfectly opposed members) has no mean; r_j is kept and the region cannot meet gamma.
        if (sizes[j] > 0 && len > 0.0) centres.set(j, sums[j] / len);
      }
      minDot.assign(kk, 2.0);
      for (size_t i = 0; i < count; ++i) {
        const auto j = static_cast<size_t>(label[i]);
        minDot[j] =
            std::min(minDot[j], centres.x[j] * n.x[i] + centres.y[j] * n.y[i] + centres.z[j] * n.z[i]);
      }
      sigma = 0;
      int nonEmpty = 0;
      size_t satisfiedPoints = 0;
      for (size_t j = 0; j < kk; ++j) {
        if (sizes[j] == 0) continue;
        ++nonEmpty;
        if (sums[j].norm() > 0.0 && minDot[j] > cosLimit) {
          ++sigma;
          satisfiedPoints += sizes[j];
        }
      }
      converged = sigma == nonEmpty;
      if (job)
        job->progress(0.99 * static_cast<double>(satisfiedPoints) / static_cast<double>(count), "segmenting");
    } while (sigma > sigmaPrev);
    if (converged) {
      Segmentation s = finalise(unit, std::move(label), k);
      s.iterations = passes;
      s.finalK = k;
      if (job) job->progress(1.0, "segmenting");
      return s;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Fast strategy
//
// 1. Items. Normals are binned on a gnomonic cube map with cells about gamma/6 wide (a dense table for small
// grids,
//    a hash table sized by the point count otherwise). Sampled CAD surfaces repeat normals a lot (the demo
//    bottle: 7,823 points, ~550 items at 15 deg), and a million points on a sphere give ~7,000 items. An item
//    carries the sum of its normals (so every mean below is exactly eq. 4 over points), its unit mean u, and
//    its spread e (max angle of its points to u). By the triangle inequality u.r > cos(gamma - e) proves all
//    its points are within gamma of r; only items that fail this are checked point by point, so every
//    validity test below is exact for the actual points. One item always satisfies gamma (its cell is far
//    narrower than gamma), which makes the repair terminate.
// 2. Seeding: farthest-point traversal from a seed-chosen item, stopping once every item is within
//    kSeedSpacing * gamma of a seed: deterministic, spread like a packing, and close to the final count.
// 3. A few rounds of weighted spherical k-means (Lloyd, assignment by max dot, vectorised, 2 threads when
// large);
//    after each round every region that violates gamma gets one extra centre at its worst item (warm start).
// 4. Guaranteed repair: any region still violating is bisected (2-means seeded by its worst item and the item
//    farthest from that) recursively until every piece satisfies gamma.
// 5. Merge: pairs of regions whose means are within 2 gamma (necessary for a valid union) are merged, closest
//    first, when the union, with the union's own mean, still satisfies gamma. Repeated until nothing merges.
// 6. Dissolve: smallest first, a region is removed when all of its items can move to nearby regions that
// still
//    satisfy gamma with their new means. Steps 5-6 are what bring N_R below the paper's; every change is
//    checked exactly, so the guarantee holds for the final members.
// The constants below were tuned on uniform spheres and the three demo parts at 15/18/20 deg: more Lloyd
// passes or other seed spacings change N_R by a few percent either way and only cost time.

constexpr double kSeedSpacing = 1.2;
constexpr int kMaxRounds = 6;
constexpr int kFirstLloydPasses = 4;
constexpr int kLaterLloydPasses = 2;
constexpr double kCellsPerGamma = 6.0;
// A cell's angular diameter is at most 2 sqrt(2) / res <= sqrt(2) gamma / kCellsPerGamma; it must stay below
// gamma for a one-item region to always meet gamma, which is what makes the repair terminate.
static_assert(kCellsPerGamma > 2.0, "cube-map cells must be much narrower than gamma");

struct Items {
  Directions u;                      ///< unit mean of each item
  std::vector<Eigen::Vector3d> sum;  ///< sum of the item's normals
  std::vector<double> cosSafe;       ///< u.r above this: every point of the item is within gamma of r
  std::vector<char> single;          ///< item is one direction (u itself): no point check needed
  std::vector<size_t> start;         ///< CSR: points of item i are order[start[i] .. start[i+1])
  std::vector<int> order;
  std::vector<int> itemOf;  ///< item of each point
  size_t size() const { return u.size(); }
};

uint64_t cubeCell(double x, double y, double z, uint64_t res) {
  const double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
  uint64_t face;
  double a, b, inv;
  if (ax >= ay && ax >= az) {
    face = x > 0 ? 0 : 1;
    inv = 1.0 / ax;
    a = y;
    b = z;
  } else if (ay >= az) {
    face = y > 0 ? 2 : 3;
    inv = 1.0 / ay;
    a = x;
    b = z;
  } else {
    face = z > 0 ? 4 : 5;
    inv = 1.0 / az;
    a = x;
    b = y;
  }
  const double half = 0.5 * static_cast<double>(res);
  const auto top = static_cast<double>(res - 1);
  const auto iu = static_cast<uint64_t>(std::clamp((a * inv + 1.0) * half, 0.0, top));
  const auto iv = static_cast<uint64_t>(std::clamp((b * inv + 1.0) * half, 0.0, top));
  return (face * res + iu) * res + iv;
}

/// Maps occupied cube-map cells to item ids: a dense table when the grid is small, else open addressing sized
/// by the point count, so memory stays linear in the number of points.
class CellTable {
 public:
  CellTable(uint64_t cells, size_t points) {
    if (cells <= std::max<uint64_t>(4 * points, 1 << 16)) {
      dense_.assign(static_cast<size_t>(cells), -1);
    } else {
      size_t cap = 16;
      while (cap < 2 * points) cap <<= 1;
      keys_.assign(cap, kEmpty);
      values_.assign(cap, -1);
      mask_ = cap - 1;
    }
  }
  /// The item of a cell, creating it as `next` when the cell is new.
  int& operator[](uint64_t key) {
    if (!dense_.empty()) return dense_[static_cast<size_t>(key)];
    uint64_t h = key * 0x9E3779B97F4A7C15ULL;
    for (size_t slot = static_cast<size_t>(h >> 20) & mask_;; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key) return values_[slot];
      if (keys_[slot] == kEmpty) {
        keys_[slot] = key;
        return values_[slot];
      }
    }
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  std::vector<int> dense_;
  std::vector<uint64_t> keys_;
  std::vector<int> values_;
  size_t mask_ = 0;
};

Items buildItems(const UnitView& n, double gamma, JobContext* job, bool& cancelled) {
  cancelled = false;
  Items it;
  const size_t count = n.size();
  const double cosLimit = std::cos(gamma) + kCosMargin;
  // Cell width in face coordinates 2/res bounds its angular width (the gnomonic map only shrinks towards the
  // face edges), so a cell's diagonal is below sqrt(2) * gamma / kCellsPerGamma: far below gamma.
  const double resD = std::ceil(2.0 * kCellsPerGamma / gamma);
  it.itemOf.resize(count);
  if (resD > static_cast<double>(1 << 20)) {  // absurdly small gamma: keys would overflow; one item per point
    it.u = toDirections(n);
    it.sum.resize(count);
    for (size_t i = 0; i < count; ++i) it.sum[i] = n.at(i);
    it.cosSafe.assign(count, cosLimit);
    it.single.assign(count, 1);
    it.start.resize(count + 1);
    std::iota(it.start.begin(), it.start.end(), size_t{0});
    it.order.resize(count);
    std::iota(it.order.begin(), it.order.end(), 0);
    std::iota(it.itemOf.begin(), it.itemOf.end(), 0);
    return it;
  }
  const auto res = static_cast<uint64_t>(resD);
  CellTable table(6 * res * res, count);
  std::vector<size_t> counts;
  for (size_t i = 0; i < count; ++i) {
    if ((i & 0xFFFF) == 0 && isCancelled(job)) {
      cancelled = true;
      return it;
    }
    const Eigen::Vector3d v = n.at(i);
    int& item = table[cubeCell(v.x(), v.y(), v.z(), res)];
    if (item < 0) {
      item = static_cast<int>(counts.size());
      counts.push_back(0);
      it.sum.emplace_back(Eigen::Vector3d::Zero());
    }
    it.itemOf[i] = item;
    ++counts[static_cast<size_t>(item)];
    it.sum[static_cast<size_t>(item)] += v;
  }
  const size_t m = counts.size();
  it.start.assign(m + 1, 0);
  for (size_t j = 0; j < m; ++j) it.start[j + 1] = it.start[j] + counts[j];
  it.order.resize(count);
  std::vector<size_t> fill(it.start.begin(), it.start.end() - 1);
  for (size_t i = 0; i < count; ++i)
    it.order[fill[static_cast<size_t>(it.itemOf[i])]++] = static_cast<int>(i);
  it.u.resize(m);
  for (size_t j = 0; j < m; ++j) it.u.set(j, it.sum[j].normalized());
  std::vector<double> minDot(m, 2.0);
  for (size_t i = 0; i < count; ++i) {
    const auto j = static_cast<size_t>(it.itemOf[i]);
    minDot[j] = std::min(minDot[j], n.dot(i, it.u.at(j)));
  }
  it.cosSafe.resize(m);
  it.single.resize(m);
  for (size_t j = 0; j < m; ++j) {
    it.single[j] = counts[j] == 1 ? 1 : 0;
    const double spread = safeAcos(minDot[j]) + 1e-12;
    it.cosSafe[j] = it.single[j] ? cosLimit : std::cos(gamma - spread) + kCosMargin;
  }
  return it;
}

struct ClusterCheck {
  bool ok = true;
  int worstItem = -1;
  double worstDot = 2.0;
};

// Exact test of "every point of these items is within gamma of normalise(sum)".
ClusterCheck checkCluster(const Items& it, const UnitView& n, const std::vector<int>& members,
                          const Eigen::Vector3d& sum, double cosLimit, bool stopAtFirst) {
  ClusterCheck c;
  const double len = sum.norm();
  if (!(len > 1e-12)) {  // no mean direction: cannot satisfy gamma (gamma < 90 deg)
    c.ok = false;
    c.worstItem = members.front();
    c.worstDot = -1.0;
    return c;
  }
  const Eigen::Vector3d r = sum / len;
  for (int i : members) {
    const auto ii = static_cast<size_t>(i);
    const double d = it.u.dot(ii, r);
    if (d > it.cosSafe[ii]) continue;
    double pd = d;
    if (!it.single[ii]) {
      pd = 2.0;
      for (size_t k = it.start[ii]; k < it.start[ii + 1]; ++k)
        pd = std::min(pd, n.dot(static_cast<size_t>(it.order[k]), r));
    }
    if (pd <= cosLimit) {
      c.ok = false;
      if (pd < c.worstDot) {
        c.worstDot = pd;
        c.worstItem = i;
      }
      if (stopAtFirst) return c;
    }
  }
  return c;
}

struct Partition {
  std::vector<std::vector<int>> members;
  std::vector<Eigen::Vector3d> sums;
};

// Keeps the regions whose `alive` flag is set, in order.
void dropDead(Partition& part, const std::vector<char>& alive) {
  Partition next;
  for (size_t c = 0; c < part.members.size(); ++c) {
    if (!alive[c]) continue;
    next.members.push_back(std::move(part.members[c]));
    next.sums.push_back(part.sums[c]);
  }
  part = std::move(next);
}

// Splits one cluster in two by 2-means seeded at its worst item and the item farthest from it. Both halves
// are non-empty: the seeds differ in direction (a cluster of one direction always satisfies gamma).
std::pair<std::vector<int>, std::vector<int>> bisect(const Items& it, const std::vector<int>& members,
                                                     int worstItem) {
  const auto w = static_cast<size_t>(worstItem);
  const Eigen::Vector3d a0 = it.u.at(w);
  int far = members.front();
  double farDot = 2.0;
  for (int i : members) {
    const double d = it.u.dot(static_cast<size_t>(i), a0);
    if (d < farDot) {
      farDot = d;
      far = i;
    }
  }
  Eigen::Vector3d ca = a0, cb = it.u.at(static_cast<size_t>(far));
  std::vector<char> side(members.size(), 0), best;
  for (int pass = 0; pass < 8; ++pass) {
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), sb = Eigen::Vector3d::Zero();
    size_t na = 0;
    bool changed = false;
    for (size_t k = 0; k < members.size(); ++k) {
      const auto i = static_cast<size_t>(members[k]);
      const char s = it.u.dot(i, cb) > it.u.dot(i, ca) ? 1 : 0;
      changed |= s != side[k];
      side[k] = s;
      if (s) {
        sb += it.sum[i];
      } else {
        sa += it.sum[i];
        ++na;
      }
    }
    if (na == 0 || na == members.size()) break;  // degenerate update: keep the last good split
    best = side;
    if (!changed && pass > 0) break;
    ca = sa.normalized();
    cb = sb.normalized();
  }
  if (best.empty()) {  // cannot happen with distinct seeds; split by the seeds' half-spaces to be safe
    best.assign(members.size(), 0);
    for (size_t k = 0; k < members.size(); ++k) best[k] = members[k] == worstItem ? 0 : 1;
  }
  std::pair<std::vector<int>, std::vector<int>> out;
  for (size_t k = 0; k < members.size(); ++k) (best[k] ? out.second : out.first).push_back(members[k]);
  return out;
}

Eigen::Vector3d sumOf(const Items& it, const std::vector<int>& members) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int i : members) s += it.sum[static_cast<size_t>(i)];
  return s;
}

// Recursively bisects every violating cluster. Returns false when cancelled.
bool repair(const Items& it, const UnitView& n, Partition& part, double cosLimit, JobContext* job) {
  Partition out;
  std::vector<std::vector<int>> stack;
  for (size_t c = 0; c < part.members.size(); ++c) {
    stack.push_back(std::move(part.members[c]));
    while (!stack.empty()) {
      if (isCancelled(job)) return false;
      std::vector<int> m = std::move(stack.back());
      stack.pop_back();
      const Eigen::Vector3d s = sumOf(it, m);
      const ClusterCheck check = checkCluster(it, n, m, s, cosLimit, false);
      if (check.ok) {
        out.members.push_back(std::move(m));
        out.sums.push_back(s);
        continue;
      }
      auto halves = bisect(it, m, check.worstItem);
      stack.push_back(std::move(halves.second));
      stack.push_back(std::move(halves.first));
    }
  }
  part = std::move(out);
  return true;
}

// Greedy merging of neighbouring regions whose union still satisfies gamma. Returns false when cancelled.
bool mergeRegions(const Items& it, const UnitView& n, Partition& part, double gamma, double cosLimit,
                  JobContext* job) {
  const double cosTwoGamma = std::cos(2.0 * gamma);
  std::vector<int> scratch;
  for (int sweep = 0; sweep < 16; ++sweep) {
    const size_t k = part.members.size();
    std::vector<Eigen::Vector3d> means(k);
    for (size_t c = 0; c < k; ++c) means[c] = part.sums[c].normalized();
    struct Pair {
      double dot;
      int a, b;
    };
    std::vector<Pair> pairs;
    for (size_t a = 0; a < k; ++a) {
      if (isCancelled(job)) return false;
      for (size_t b = a + 1; b < k; ++b) {
        const double d = means[a].dot(means[b]);
        if (d > cosTwoGamma) pairs.push_back({d, static_cast<int>(a), static_cast<int>(b)});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
      if (p.dot != q.dot) return p.dot > q.dot;
      return p.a != q.a ? p.a < q.a : p.b < q.b;
    });
    std::vector<char> alive(k, 1);
    bool merged = false;
    for (const Pair& p : pairs) {
      if (isCancelled(job)) return false;
      const auto a = static_cast<size_t>(p.a), b = static_cast<size_t>(p.b);
      if (!alive[a] || !alive[b]) continue;
      const Eigen::Vector3d s = part.sums[a] + part.sums[b];
      // Quick necessary test on the means before touching members.
      const Eigen::Vector3d r = s.normalized();
      if (r.dot(means[a]) <= cosLimit || r.dot(means[b]) <= cosLimit) continue;
      scratch = part.members[a];
      scratch.insert(scratch.end(), part.members[b].begin(), part.members[b].end());
      if (!checkCluster(it, n, scratch, s, cosLimit, true).ok) continue;
      part.members[a] = std::move(scratch);
      part.sums[a] = s;
      means[a] = r;
      part.members[b].clear();
      alive[b] = 0;
      merged = true;
    }
    dropDead(part, alive);
    if (!merged) break;
  }
  return true;
}

// Tries to remove regions one at a time, smallest first: each item of the region moves to the nearby region
// whose mean is closest, and the move is kept only if every receiving region still satisfies gamma with its
// new mean. Catches what pairwise merging cannot (a region that straddles several neighbours). Returns false
// when cancelled.
bool dissolveRegions(const Items& it, const UnitView& n, Partition& part, double gamma, double cosLimit,
                     JobContext* job) {
  const double cosNear = std::cos(std::min(3.0 * gamma, M_PI));
  std::vector<int> target;
  std::vector<int> touched;
  std::vector<Eigen::Vector3d> newSum;
  std::vector<std::vector<int>> incoming;
  for (int sweep = 0; sweep < 4; ++sweep) {
    const size_t k = part.members.size();
    std::vector<Eigen::Vector3d> means(k);
    for (size_t c = 0; c < k; ++c) means[c] = part.sums[c].normalized();
    std::vector<size_t> order(k);
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return part.members[a].size() < part.members[b].size(); });
    std::vector<char> alive(k, 1);
    newSum.assign(k, Eigen::Vector3d::Zero());
    incoming.assign(k, {});
    bool removed = false;
    for (size_t c : order) {
      if (isCancelled(job)) return false;
      std::vector<int> near;
      for (size_t d = 0; d < k; ++d)
        if (d != c && alive[d] && means[c].dot(means[d]) > cosNear) near.push_back(static_cast<int>(d));
      if (near.empty()) continue;
      touched.clear();
      target.resize(part.members[c].size());
      for (size_t k2 = 0; k2 < part.members[c].size(); ++k2) {
        const auto i = static_cast<size_t>(part.members[c][k2]);
        int best = near.front();
        double bestDot = -3.0;
        for (int d : near) {
          const double dd = it.u.dot(i, means[static_cast<size_t>(d)]);
          if (dd > bestDot) {
            bestDot = dd;
            best = d;
          }
        }
        target[k2] = best;
        const auto b = static_cast<size_t>(best);
        if (incoming[b].empty()) {
          touched.push_back(best);
          newSum[b] = part.sums[b];
        }
        incoming[b].push_back(static_cast<int>(i));
        newSum[b] += it.sum[i];
      }
      bool ok = true;
      std::vector<int> merged;
      for (int d : touched) {
        const auto dd = static_cast<size_t>(d);
        merged = part.members[dd];
        merged.insert(merged.end(), incoming[dd].begin(), incoming[dd].end());
        if (!checkCluster(it, n, merged, newSum[dd], cosLimit, true).ok) {
          ok = false;
          break;
        }
      }
      if (ok) {
        for (int d : touched) {
          const auto dd = static_cast<size_t>(d);
          part.members[dd].insert(part.members[dd].end(), incoming[dd].begin(), incoming[dd].end());
          part.sums[dd] = newSum[dd];
          means[dd] = newSum[dd].normalized();
        }
        part.members[c].clear();
        alive[c] = 0;
        removed = true;
      }
      for (int d : touched) incoming[static_cast<size_t>(d)].clear();
    }
    dropDead(part, alive);
    if (!removed) break;
  }
  return true;
}

// Weighted spherical k-means on the items from the given centres. Ends after an update, so the centres are
// the eq. 4 means of the labels. Returns false when cancelled.
bool lloyd(const Items& it, Directions& centres, std::vector<int>& label, int maxPasses, int& passes,
           JobContext* job) {
  std::vector<int> previous;
  std::vector<Eigen::Vector3d> sums;
  for (int pass = 0; pass < maxPasses; ++pass) {
    previous = label;
    if (!assignNearest(it.u, centres, label, job)) return false;
    ++passes;
    sums.assign(centres.size(), Eigen::Vector3d::Zero());
    for (size_t i = 0; i < it.size(); ++i) sums[static_cast<size_t>(label[i])] += it.sum[i];
    for (size_t j = 0; j < centres.size(); ++j) {
      const double len = sums[j].norm();
      if (len > 0.0) centres.set(j, sums[j] / len);
    }
    if (label == previous) break;
  }
  return true;
}

Partition partitionFromLabels(const Items& it, const std::vector<int>& label, size_t k) {
  Partition part;
  part.members.resize(k);
  part.sums.assign(k, Eigen::Vector3d::Zero());
  for (size_t i = 0; i < it.size(); ++i) {
    const auto c = static_cast<size_t>(label[i]);
    part.members[c].push_back(static_cast<int>(i));
    part.sums[c] += it.sum[i];
  }
  Partition out;
  for (size_t c = 0; c < k; ++c) {
    if (part.members[c].empty()) continue;
    out.members.push_back(std::move(part.members[c]));
    out.sums.push_back(part.sums[c]);
  }
  return out;
}

Result<Segmentation> segmentFast(const UnitView& n, const SegmentationParams& params, JobContext* job) {
  const double gamma = params.gammaRad;
  const double cosLimit = std::cos(gamma) + kCosMargin;
  bool cancelled = false;
  Items it = buildItems(n, gamma, job, cancelled);
  if (cancelled || isCancelled(job)) return JobContext::cancelledError(kStage);
  const size_t m = it.size();
  if (job) job->progress(0.05, "segmenting");

  // Farthest-point seeding.
  Rng rng(params.seed);
  const auto first = std::min(m - 1, static_cast<size_t>(rng.uniform() * static_cast<double>(m)));
  Directions centres;
  centres.push(it.u.at(first));
  std::vector<double> nearest(m);
  for (size_t i = 0; i < m; ++i) nearest[i] = it.u.dot(i, centres.at(0));
  const double cosSpacing = std::cos(std::min(kSeedSpacing * gamma, M_PI));
  const auto seedLimit = static_cast<size_t>(params.maxRegions) * 4 + 16;
  for (;;) {
    const auto far = static_cast<size_t>(std::min_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (nearest[far] > cosSpacing) break;
    if (centres.size() >= seedLimit)
      return Error(ErrorCode::kLimitExceeded,
                   "more than " + std::to_string(params.maxRegions) + " regions are needed at this gamma")
          .withContext(kStage);
    if (isCancelled(job)) return JobContext::cancelledError(kStage);
    const Eigen::Vector3d c = it.u.at(far);
    centres.push(c);
    for (size_t i = 0; i < m; ++i) nearest[i] = std::max(nearest[i], it.u.dot(i, c));
  }

  // Lloyd rounds with one new centre per violating region.
  std::vector<int> label;
  int passes = 0;
  Partition part;
  bool allOk = false;
  for (int round = 0; round < kMaxRounds; ++round) {
    if (!lloyd(it, centres, label, round == 0 ? kFirstLloydPasses : kLaterLloydPasses, passes, job))
      return JobContext::cancelledError(kStage);
    part = partitionFromLabels(it, label, centres.size());
    Directions nextCentres;
    allOk = true;
    for (size_t c = 0; c < part.members.size(); ++c) {
      nextCentres.push(part.sums[c].normalized());
      const ClusterCheck check = checkCluster(it, n, part.members[c], part.sums[c], cosLimit, false);
      if (!check.ok) {
        allOk = false;
        nextCentres.push(it.u.at(static_cast<size_t>(check.worstItem)));
      }
    }
    if (job) job->progress(0.1 + 0.6 * (round + 1) / kMaxRounds, "segmenting");
    if (allOk) break;
    if (nextCentres.size() > seedLimit)
      return Error(ErrorCode::kLimitExceeded,
                   "more than " + std::to_string(params.maxRegions) + " regions are needed at this gamma")
          .withContext(kStage);
    centres = std::move(nextCentres);
    label.clear();
  }
  if (!allOk && !repair(it, n, part, cosLimit, job)) return JobContext::cancelledError(kStage);
  if (job) job->progress(0.8, "segmenting");
  if (!mergeRegions(it, n, part, gamma, cosLimit, job)) return JobContext::cancelledError(kStage);
  if (!dissolveRegions(it, n, part, gamma, cosLimit, job)) return JobContext::cancelledError(kStage);
  if (part.members.size() > static_cast<size_t>(params.maxRegions))
    return Error(ErrorCode::kLimitExceeded, std::to_string(part.members.size()) +
                                                " regions exceed the limit of " +
                                                std::to_string(params.maxRegions))
        .withContext(kStage);

  std::vector<int> itemCluster(m);
  for (size_t c = 0; c < part.members.size(); ++c)
    for (int i : part.members[c]) itemCluster[static_cast<size_t>(i)] = static_cast<int>(c);
  std::vector<int> pointCluster = std::move(it.itemOf);  // reused in place: no second per-point array
  for (int& c : pointCluster) c = itemCluster[static_cast<size_t>(c)];
  Segmentation s = finalise(n, std::move(pointCluster), static_cast<int>(part.members.size()));
  s.iterations = passes;
  s.finalK = static_cast<int>(s.regionCount());
  if (job) job->progress(1.0, "segmenting");
  return s;
}

// ---------------------------------------------------------------------------------------------------------------
// Connected pieces

/// Uniform voxel hash grid over a subset of points (cell = link distance), open addressing.
class VoxelGrid {
 public:
  VoxelGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& subset, double cell)
      : inv_(1.0 / cell) {
    size_t cap = 16;
    while (cap < subset.size() * 2) cap <<= 1;
    mask_ = cap - 1;
    slots_.assign(cap, -1);
    cellOf_.resize(subset.size());
    for (size_t k = 0; k < subset.size(); ++k) {
      const Eigen::Vector3d& p = points[static_cast<size_t>(subset[k])];
      const Key key = keyOf(p);
      cellOf_[k] = insert(key);
    }
    start_.assign(keys_.size() + 1, 0);
    for (int c : cellOf_) ++start_[static_cast<size_t>(c) + 1];
    for (size_t c = 0; c < keys_.size(); ++c) start_[c + 1] += start_[c];
    members_.resize(subset.size());
    std::vector<size_t> fill(start_.begin(), start_.end() - 1);
    for (size_t k = 0; k < subset.size(); ++k)
      members_[fill[static_cast<size_t>(cellOf_[k])]++] = static_cast<int>(k);
  }

  struct Key {
    int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };

  size_t cellCount() const { return keys_.size(); }
  const Key& key(size_t c) const { return keys_[c]; }
  int find(const Key& k) const {
    for (size_t s = hash(k) & mask_;; s = (s + 1) & mask_) {
      const int c = slots_[s];
      if (c < 0) return -1;
      if (keys_[static_cast<size_t>(c)] == k) return c;
    }
  }
  /// Local indices (into the subset) of the points in cell c.
  const int* begin(size_t c) const { return members_.data() + start_[c]; }
  const int* end(size_t c) const { return members_.data() + start_[c + 1]; }

 private:
  Key keyOf(const Eigen::Vector3d& p) const {
    return {static_cast<int64_t>(std::floor(p.x() * inv_)), static_cast<int64_t>(std::floor(p.y() * inv_)),
            static_cast<int64_t>(std::floor(p.z() * inv_))};
  }
  static size_t hash(const Key& k) {
    uint64_t h = static_cast<uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<uint64_t>(k.y) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(k.z) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
    h ^= h >> 29;
    return static_cast<size_t>(h);
  }
  int insert(const Key& k) {
    for (size_t s = hash(k) & mask_;; s = (s + 1) & mask_) {
      const int c = slots_[s];
      if (c < 0) {
        slots_[s] = static_cast<int>(keys_.size());
        keys_.push_back(k);
        return slots_[s];
      }
      if (keys_[static_cast<size_t>(c)] == k) return c;
    }
  }

  double inv_;
  size_t mask_ = 0;
  std::vector<int> slots_;
  std::vector<Key> keys_;
  std::vector<int> cellOf_;
  std::vector<size_t> start_;
  std::vector<int> members_;
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

// Connected components of a subset (ascending point indices) under "closer than link"; each component comes
// out in ascending order, components ordered by their first point. Returns false when cancelled.
bool components(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& subset, double link,
                std::vector<std::vector<int>>& out, JobContext* job) {
  out.clear();
  if (subset.empty()) return true;
  const VoxelGrid grid(points, subset, link);
  std::vector<int> parent(subset.size());
  std::iota(parent.begin(), parent.end(), 0);
  const double link2 = link * link;
  size_t work = 0;
  for (size_t c = 0; c < grid.cellCount(); ++c) {
    const VoxelGrid::Key& k = grid.key(c);
    for (int dx = 0; dx <= 1; ++dx) {
      for (int dy = (dx == 0 ? 0 : -1); dy <= 1; ++dy) {
        for (int dz = (dx == 0 && dy == 0 ? 0 : -1); dz <= 1; ++dz) {
          // Half of the 27-neighbourhood (plus the cell itself), so each cell pair is visited once.
          const bool self = dx == 0 && dy == 0 && dz == 0;
          const int nb = self ? static_cast<int>(c) : grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (nb < 0) continue;
          for (const int* p = grid.begin(c); p != grid.end(c); ++p) {
            const Eigen::Vector3d& pp = points[static_cast<size_t>(subset[static_cast<size_t>(*p)])];
            for (const int* q = self ? p + 1 : grid.begin(static_cast<size_t>(nb));
                 q != grid.end(static_cast<size_t>(nb)); ++q) {
              if ((++work & 0xFFFFF) == 0 && isCancelled(job)) return false;
              const int rp = findRoot(parent, *p), rq = findRoot(parent, *q);
              if (rp == rq) continue;
              if ((points[static_cast<size_t>(subset[static_cast<size_t>(*q)])] - pp).squaredNorm() < link2)
                parent[static_cast<size_t>(std::max(rp, rq))] = std::min(rp, rq);
            }
          }
        }
      }
    }
  }
  // Roots are the smallest local index of their component, so components come out ordered by first point.
  std::vector<int> compOf(subset.size(), -1);
  for (size_t k = 0; k < subset.size(); ++k) {
    const auto r = static_cast<size_t>(findRoot(parent, static_cast<int>(k)));
    if (compOf[r] < 0) {
      compOf[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<size_t>(compOf[r])].push_back(subset[k]);
  }
  return true;
}

// Point-level 2-means bisection (seeds: the worst point and the point farthest from it).
std::pair<std::vector<int>, std::vector<int>> bisectPoints(const UnitView& n, const std::vector<int>& members,
                                                           size_t worst) {
  const Eigen::Vector3d a0 = n.at(worst);
  size_t far = worst;
  double farDot = 2.0;
  for (int i : members) {
    const double d = n.dot(static_cast<size_t>(i), a0);
    if (d < farDot) {
      farDot = d;
      far = static_cast<size_t>(i);
    }
  }
  Eigen::Vector3d ca = a0, cb = n.at(far);
  std::vector<char> side(members.size(), 0), best;
  for (int pass = 0; pass < 8; ++pass) {
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), sb = Eigen::Vector3d::Zero();
    size_t na = 0;
    bool changed = false;
    for (size_t k = 0; k < members.size(); ++k) {
      const auto i = static_cast<size_t>(members[k]);
      const char s = n.dot(i, cb) > n.dot(i, ca) ? 1 : 0;
      changed |= s != side[k];
      side[k] = s;
      if (s) {
        sb += n.at(i);
      } else {
        sa += n.at(i);
        ++na;
      }
    }
    if (na == 0 || na == members.size()) break;
    best = side;
    if (!changed && pass > 0) break;
    ca = sa.normalized();
    cb = sb.normalized();
  }
  if (best.empty()) {
    best.assign(members.size(), 1);
    for (size_t k = 0; k < members.size(); ++k)
      if (static_cast<size_t>(members[k]) == worst) best[k] = 0;
  }
  std::pair<std::vector<int>, std::vector<int>> out;
  for (size_t k = 0; k < members.size(); ++k) (best[k] ? out.second : out.first).push_back(members[k]);
  return out;
}

}  // namespace

Result<Segmentation> segmentByNormals(const std::vector<Eigen::Vector3d>& normals,
                                      const SegmentationParams& params, JobContext* job) {
  if (!(params.gammaRad > 0.0 && params.gammaRad < M_PI / 2))
    return Error(ErrorCode::kInvalidArgument, "gamma must be between 0 and 90 degrees (exclusive), got " +
                                                  std::to_string(params.gammaRad) + " rad")
        .withContext(kStage);
  if (params.maxRegions < 1)
    return Error(ErrorCode::kInvalidArgument, "maxRegions must be at least 1").withContext(kStage);
  if (auto bad = checkNormals(normals)) return std::move(bad->withContext(kStage));
  if (isCancelled(job)) return JobContext::cancelledError(kStage);
  const UnitView unit(normals);
  if (params.strategy == SegmentationStrategy::kPaper) return segmentPaper(unit, params, job);
  return segmentFast(unit, params, job);
}

Result<Segmentation> splitDisconnectedRegions(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& normals,
                                              const Segmentation& in, double linkDistance, JobContext* job) {
  if (points.size() != normals.size() || in.labels.size() != points.size())
    return Error(ErrorCode::kInvalidArgument, "points (" + std::to_string(points.size()) + "), normals (" +
                                                  std::to_string(normals.size()) + ") and labels (" +
                                                  std::to_string(in.labels.size()) + ") differ in number")
        .withContext(kSplitStage);
  if (!(linkDistance > 0.0) || !std::isfinite(linkDistance))
    return Error(ErrorCode::kInvalidArgument, "the link distance must be positive and finite")
        .withContext(kSplitStage);
  Segmentation out;
  out.iterations = in.iterations;
  out.finalK = in.finalK;
  if (points.empty()) return out;
  const auto regions = in.regionCount();
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      return Error(ErrorCode::kInvalidArgument, "point " + std::to_string(i) + " is not finite")
          .withContext(kSplitStage);
    if ((points[i].cwiseAbs() / linkDistance).maxCoeff() > 1e15)
      return Error(ErrorCode::kInvalidArgument, "the link distance is too small for the extent of the points")
          .withContext(kSplitStage);
    if (in.labels[i] < 0 || static_cast<size_t>(in.labels[i]) >= regions)
      return Error(ErrorCode::kInvalidArgument, "label " + std::to_string(in.labels[i]) + " of point " +
                                                    std::to_string(i) + " is out of range")
          .withContext(kSplitStage);
  }
  if (auto bad = checkNormals(normals)) return std::move(bad->withContext(kSplitStage));
  const UnitView n(normals);

  std::vector<std::vector<int>> members(regions);
  for (size_t i = 0; i < points.size(); ++i)
    members[static_cast<size_t>(in.labels[i])].push_back(static_cast<int>(i));

  // The threshold the input was built with is not part of Segmentation, so pieces are held to the tightest
  // bound the input is known to meet: the largest max angle of its regions (measured here, not taken on
  // trust). Any gamma the input satisfied is then satisfied by the pieces too.
  auto measure = [&](const std::vector<int>& m, Eigen::Vector3d& mean, double& minDot, size_t& worst) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (int i : m) s += n.at(static_cast<size_t>(i));
    mean = s.normalized();
    minDot = 2.0;
    worst = static_cast<size_t>(m.front());
    for (int i : m) {
      const double d = n.dot(static_cast<size_t>(i), mean);
      if (d < minDot) {
        minDot = d;
        worst = static_cast<size_t>(i);
      }
    }
  };
  double cosBound = 2.0;
  for (const auto& m : members) {
    if (m.empty()) continue;
    Eigen::Vector3d mean;
    double minDot;
    size_t worst;
    measure(m, mean, minDot, worst);
    cosBound = std::min(cosBound, minDot);
  }
  cosBound -= 1e-15;  // a piece equal to its whole region recomputes the same numbers; allow rounding only

  std::vector<int> label(points.size(), -1);
  std::vector<std::vector<int>> pieces, comps, queue;
  int next = 0;
  for (size_t r = 0; r < regions; ++r) {
    if (members[r].empty()) continue;
    if (isCancelled(job)) return JobContext::cancelledError(kSplitStage);
    pieces.clear();
    queue.clear();
    queue.push_back(std::move(members[r]));
    // A piece's own mean differs from its region's, so a piece can exceed the bound; it is then bisected by
    // normal and the halves go back through the connectivity test (a half need not be connected).
    while (!queue.empty()) {
      std::vector<int> set = std::move(queue.back());
      queue.pop_back();
      std::sort(set.begin(), set.end());
      if (!components(points, set, linkDistance, comps, job)) return JobContext::cancelledError(kSplitStage);
      for (auto& comp : comps) {
        Eigen::Vector3d mean;
        double minDot;
        size_t worst;
        measure(comp, mean, minDot, worst);
        if (minDot >= cosBound) {
          pieces.push_back(std::move(comp));
          continue;
        }
        auto halves = bisectPoints(n, comp, worst);
        queue.push_back(std::move(halves.first));
        queue.push_back(std::move(halves.second));
      }
    }
    for (const auto& piece : pieces) {
      for (int i : piece) label[static_cast<size_t>(i)] = next;
      ++next;
    }
    if (job) job->progress(static_cast<double>(r + 1) / static_cast<double>(regions), "splitting");
  }
  // finalise() renumbers by first appearance in point order, like segmentByNormals().
  Segmentation s = finalise(n, std::move(label), next);
  s.iterations = in.iterations;
  s.finalK = in.finalK;
  return s;
}

}  // namespace specscan::core
