// Region segmentation by normals (paper Sec. III.B): the angle guarantee, determinism, region counts,
// connected pieces, input validation and cancellation. Normals come from shapes generated here with seeded
// RNGs.
#include <QElapsedTimer>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <thread>

#include "core/mesh/demo_parts.h"
#include "core/planning/region_segmenter.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

Q_DECLARE_METATYPE(SegmentationStrategy)

namespace {

double deg(double d) {
  return d * M_PI / 180.0;
}

std::vector<Eigen::Vector3d> sphereNormals(size_t n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> out(n);
  for (auto& v : out) v = rng.unitVector();
  return out;
}

std::vector<Eigen::Vector3d> hemisphereNormals(size_t n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> out(n);
  for (auto& v : out) {
    v = rng.unitVector();
    v.z() = std::abs(v.z());
  }
  return out;
}

std::vector<Eigen::Vector3d> cylinderNormals(size_t n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> out(n);
  for (auto& v : out) {
    const double phi = 2.0 * M_PI * rng.uniform();
    v = {std::cos(phi), std::sin(phi), 0.0};
  }
  return out;
}

// The six face normals of a box, each perturbed by up to about 1.1 degrees.
std::vector<Eigen::Vector3d> boxNormals(size_t n, uint64_t seed) {
  Rng rng(seed);
  const Eigen::Vector3d faces[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Eigen::Vector3d> out(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d f = faces[i % 6];
    out[i] = (f + 0.02 * rng.uniform() * rng.unitVector()).normalized();
  }
  return out;
}

std::vector<Eigen::Vector3d> shapeNormals(const QString& shape, size_t n, uint64_t seed) {
  if (shape == "sphere") return sphereNormals(n, seed);
  if (shape == "hemisphere") return hemisphereNormals(n, seed);
  if (shape == "cylinder") return cylinderNormals(n, seed);
  return boxNormals(n, seed);
}

// Points and normals on a demo part: area-uniform samples, each with its triangle's normal.
void demoCloud(const Mesh& mesh, size_t n, std::vector<Eigen::Vector3d>& points,
               std::vector<Eigen::Vector3d>& normals) {
  SamplingParams sp;
  sp.count = n;
  sp.seed = 3;
  auto s = sampleSurface(mesh, sp);
  QVERIFY(s.ok());
  points = s->points;
  normals.resize(n);
  for (size_t i = 0; i < n; ++i)
    normals[i] = mesh.faceNormals[static_cast<size_t>(s->triangles[i])].normalized();
}

// Independent check of a segmentation: labels in range, sizes, eq. 4 means recomputed here, and every point's
// angle to its region's mean below `bound` (strictly). Returns an empty string when everything holds.
QString checkGuarantee(const std::vector<Eigen::Vector3d>& normals, const Segmentation& s, double bound) {
  const size_t k = s.regionCount();
  if (s.labels.size() != normals.size()) return "label count differs from the normal count";
  if (s.sizes.size() != k || s.maxAngleRad.size() != k) return "per-region arrays have different lengths";
  std::vector<Eigen::Vector3d> sums(k, Eigen::Vector3d::Zero());
  std::vector<int> sizes(k, 0);
  for (size_t i = 0; i < normals.size(); ++i) {
    const int l = s.labels[i];
    if (l < 0 || static_cast<size_t>(l) >= k)
      return QString("label %1 of point %2 out of range").arg(l).arg(i);
    sums[static_cast<size_t>(l)] += normals[i].normalized();
    ++sizes[static_cast<size_t>(l)];
  }
  if (std::accumulate(s.sizes.begin(), s.sizes.end(), size_t{0}) != normals.size())
    return "sizes do not sum to N";
  std::vector<double> maxAngle(k, 0.0);
  for (size_t j = 0; j < k; ++j) {
    if (sizes[j] != s.sizes[j]) return QString("size of region %1 is wrong").arg(j);
    if (sizes[j] == 0) return QString("region %1 is empty").arg(j);
    const Eigen::Vector3d mean = sums[j].normalized();
    if ((mean - s.meanNormals[j]).norm() > 1e-9)
      return QString("mean normal of region %1 is not eq. 4").arg(j);
  }
  for (size_t i = 0; i < normals.size(); ++i) {
    const auto j = static_cast<size_t>(s.labels[i]);
    const Eigen::Vector3d mean = sums[j].normalized();
    const double c = normals[i].dot(mean) / (normals[i].norm() * mean.norm());
    const double a = std::acos(std::clamp(c, -1.0, 1.0));
    maxAngle[j] = std::max(maxAngle[j], a);
    if (!(a < bound))
      return QString("point %1 is %2 deg from its region mean (bound %3 deg)")
          .arg(i)
          .arg(a * 180 / M_PI, 0, 'f', 6)
          .arg(bound * 180 / M_PI, 0, 'f', 6);
  }
  for (size_t j = 0; j < k; ++j)
    if (std::abs(maxAngle[j] - s.maxAngleRad[j]) > 1e-7)
      return QString("maxAngleRad of region %1 is wrong").arg(j);
  return {};
}

Result<Segmentation> segment(const std::vector<Eigen::Vector3d>& n, double gamma,
                             SegmentationStrategy strategy, uint64_t seed = 1, JobContext* job = nullptr) {
  SegmentationParams p;
  p.gammaRad = gamma;
  p.strategy = strategy;
  p.seed = seed;
  return segmentByNormals(n, p, job);
}

const char* strategyName(SegmentationStrategy s) {
  return s == SegmentationStrategy::kPaper ? "paper" : "fast";
}

// Connected components by brute force (O(n^2)) as a component id per point, to check the split independently.
std::vector<int> bruteForcePieces(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& labels,
                                  double link) {
  std::vector<int> parent(pts.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[static_cast<size_t>(i)] != i) i = parent[static_cast<size_t>(i)];
    return i;
  };
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j)
      if (labels[i] == labels[j] && (pts[i] - pts[j]).squaredNorm() < link * link) {
        const int a = root(static_cast<int>(i)), b = root(static_cast<int>(j));
        if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      }
  std::vector<int> piece(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) piece[i] = root(static_cast<int>(i));
  return piece;
}

// Max angle of each piece (keyed by its root) to the piece's own eq. 4 mean.
std::map<int, double> pieceMaxAngles(const std::vector<Eigen::Vector3d>& normals,
                                     const std::vector<int>& piece) {
  std::map<int, Eigen::Vector3d> sums;
  for (size_t i = 0; i < normals.size(); ++i) {
    sums.try_emplace(piece[i], Eigen::Vector3d::Zero()).first->second += normals[i].normalized();
  }
  std::map<int, double> maxAngle;
  for (size_t i = 0; i < normals.size(); ++i) {
    const Eigen::Vector3d mean = sums[piece[i]].normalized();
    const double a = std::acos(std::clamp(normals[i].normalized().dot(mean), -1.0, 1.0));
    maxAngle[piece[i]] = std::max(maxAngle[piece[i]], a);
  }
  return maxAngle;
}

}  // namespace

class TestRegionSegmenter : public QObject {
  Q_OBJECT
 private slots:
  void guaranteeOnShapes_data() {
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("gammaDeg");
    QTest::addColumn<SegmentationStrategy>("strategy");
    for (const char* shape : {"sphere", "hemisphere", "cylinder", "box"})
      for (double g : {15.0, 18.0, 20.0})
        for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast})
          QTest::addRow("%s/%g/%s", shape, g, strategyName(s)) << QString(shape) << g << s;
  }
  void guaranteeOnShapes() {
    QFETCH(QString, shape);
    QFETCH(double, gammaDeg);
    QFETCH(SegmentationStrategy, strategy);
    const auto normals = shapeNormals(shape, 3000, 11);
    auto a = segment(normals, deg(gammaDeg), strategy, 5);
    QVERIFY2(a.ok(), a.ok() ? "" : a.error().toString().c_str());
    const QString err = checkGuarantee(normals, *a, deg(gammaDeg));
    QVERIFY2(err.isEmpty(), qPrintable(err));
    // Same seed, same result.
    auto b = segment(normals, deg(gammaDeg), strategy, 5);
    QVERIFY(b.ok());
    QCOMPARE(b->labels, a->labels);
    QCOMPARE(b->iterations, a->iterations);
    // Another seed: possibly other regions, same guarantee.
    auto c = segment(normals, deg(gammaDeg), strategy, 12345);
    QVERIFY(c.ok());
    const QString errC = checkGuarantee(normals, *c, deg(gammaDeg));
    QVERIFY2(errC.isEmpty(), qPrintable(errC));
  }

  void boxFacesGiveSixRegions() {
    const auto normals = boxNormals(6000, 4);
    for (double g : {15.0, 18.0, 20.0}) {
      for (uint64_t seed : {1, 2, 3}) {
        auto r = segment(normals, deg(g), SegmentationStrategy::kFast, seed);
        QVERIFY(r.ok());
        QCOMPARE(static_cast<int>(r->regionCount()), 6);
        QVERIFY(checkGuarantee(normals, *r, deg(g)).isEmpty());
      }
    }
  }

  void fastRegionCountNearPaper() {
    const auto normals = sphereNormals(4807, 21);
    for (double g : {15.0, 18.0, 20.0}) {
      auto paper = segment(normals, deg(g), SegmentationStrategy::kPaper);
      auto fast = segment(normals, deg(g), SegmentationStrategy::kFast);
      QVERIFY(paper.ok() && fast.ok());
      qInfo("sphere 4807, gamma %g: paper N_R %d (K %d, %d passes), fast N_R %d (%d passes)", g,
            static_cast<int>(paper->regionCount()), paper->finalK, paper->iterations,
            static_cast<int>(fast->regionCount()), fast->iterations);
      QVERIFY2(fast->regionCount() <= 1.3 * paper->regionCount(),
               qPrintable(QString("fast %1 vs paper %2").arg(fast->regionCount()).arg(paper->regionCount())));
    }
  }

  void normalsNeedNotBeExactlyUnit() {
    auto normals = sphereNormals(2000, 8);
    for (size_t i = 0; i < normals.size(); ++i) normals[i] *= 1.0 + ((i % 3) - 1.0) * 9e-4;
    for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
      auto r = segment(normals, deg(20), s);
      QVERIFY(r.ok());
      QVERIFY(checkGuarantee(normals, *r, deg(20)).isEmpty());
    }
  }

  void largeInputUsesBinsAndKeepsGuarantee() {
    // 300k normals take the binned path of the fast strategy; the guarantee must still hold point by point.
    const auto normals = sphereNormals(300000, 5);
    auto r = segment(normals, deg(18), SegmentationStrategy::kFast);
    QVERIFY(r.ok());
    const QString err = checkGuarantee(normals, *r, deg(18));
    QVERIFY2(err.isEmpty(), qPrintable(err));
  }

  void smallGammaKeepsGuarantee() {
    // Many regions, and the fast strategy's sparse (hashed) cell table: the grid is far larger than the
    // cloud. (The paper strategy needs ~30 s here: ~1,000 regions, K grown one at a time.)
    const auto normals = hemisphereNormals(5000, 6);
    for (SegmentationStrategy s : {SegmentationStrategy::kFast}) {
      QElapsedTimer t;
      t.start();
      auto r = segment(normals, deg(4), s);
      QVERIFY(r.ok());
      const QString err = checkGuarantee(normals, *r, deg(4));
      QVERIFY2(err.isEmpty(), qPrintable(err));
      qInfo("hemisphere 5000, gamma 4, %s: N_R %d in %.1f ms", strategyName(s),
            static_cast<int>(r->regionCount()), t.nsecsElapsed() * 1e-6);
    }
  }

  void singleDirection() {
    const std::vector<Eigen::Vector3d> normals(100, Eigen::Vector3d(0, 0, 1));
    for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
      auto r = segment(normals, deg(10), s);
      QVERIFY(r.ok());
      QCOMPARE(static_cast<int>(r->regionCount()), 1);
      QVERIFY(r->maxAngleRad[0] < 1e-6);
    }
  }

  void splitSeparatesPatchesWithTheSameNormal() {
    std::vector<Eigen::Vector3d> points, normals;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        points.emplace_back(0.1 * i, 0.1 * j, 0.0);
        points.emplace_back(3.0 + 0.1 * i, 0.1 * j, 0.0);
      }
    normals.assign(points.size(), Eigen::Vector3d(0, 0, 1));
    auto seg = segment(normals, deg(10), SegmentationStrategy::kFast);
    QVERIFY(seg.ok());
    QCOMPARE(static_cast<int>(seg->regionCount()), 1);
    auto split = splitDisconnectedRegions(points, normals, *seg, 0.15);
    QVERIFY(split.ok());
    QCOMPARE(static_cast<int>(split->regionCount()), 2);
    QCOMPARE(split->sizes[0], 100);
    QCOMPARE(split->sizes[1], 100);
    for (size_t i = 0; i < points.size(); ++i) QCOMPARE(split->labels[i], points[i].x() < 2.0 ? 0 : 1);
    // A link distance shorter than the spacing leaves every point alone.
    auto apart = splitDisconnectedRegions(points, normals, *seg, 0.05);
    QVERIFY(apart.ok());
    QCOMPARE(apart->regionCount(), points.size());
  }

  void splitKeepsGuaranteeOnDemoParts() {
    struct Part {
      const char* name;
      Mesh mesh;
      size_t n;
    };
    const Part parts[] = {{"mirror", makeMirrorHousing(48), 4807},
                          {"mouse", makeMouseShell(48), 3855},
                          {"bottle", makeBottle(48), 7823}};
    int overBound = 0, overGamma = 0, totalPieces = 0;
    for (const Part& part : parts) {
      std::vector<Eigen::Vector3d> points, normals;
      demoCloud(part.mesh, part.n, points, normals);
      // Link distance: a few times the mean spacing of an area-uniform sample.
      double area = 0.0;
      for (size_t t = 0; t < part.mesh.triangles.size(); ++t) area += part.mesh.triangleArea(t);
      const double link = 2.5 * std::sqrt(area / static_cast<double>(part.n));
      for (double g : {15.0, 18.0, 20.0}) {
        for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
          QElapsedTimer t;
          t.start();
          auto seg = segment(normals, deg(g), s);
          const double ms = t.nsecsElapsed() * 1e-6;
          QVERIFY(seg.ok());
          QVERIFY(checkGuarantee(normals, *seg, deg(g)).isEmpty());
          auto split = splitDisconnectedRegions(points, normals, *seg, link);
          QVERIFY(split.ok());
          const QString err = checkGuarantee(normals, *split, deg(g));
          QVERIFY2(err.isEmpty(), qPrintable(err));
          double bound = 0.0;
          for (double a : seg->maxAngleRad) bound = std::max(bound, a);
          for (double a : split->maxAngleRad) QVERIFY(a <= bound + 1e-12);
          // Independent pieces: the split must separate them all (it may split further where it repaired).
          const std::vector<int> piece = bruteForcePieces(points, seg->labels, link);
          std::map<int, int> regionPiece;
          for (size_t i = 0; i < piece.size(); ++i) {
            const auto entry = regionPiece.try_emplace(split->labels[i], piece[i]).first;
            QVERIFY2(entry->second == piece[i], "a split region spans two connected pieces");
          }
          const auto angles = pieceMaxAngles(normals, piece);
          int runOverBound = 0;
          for (const auto& [root, a] : angles) {
            runOverBound += a > bound + 1e-12 ? 1 : 0;
            overGamma += a >= deg(g) ? 1 : 0;
          }
          overBound += runOverBound;
          totalPieces += static_cast<int>(angles.size());
          qInfo(
              "%s N=%zu gamma %g %s: N_R %d in %.2f ms (%d passes); split -> %d regions (%d connected "
              "pieces, "
              "%d repaired)",
              part.name, part.n, g, strategyName(s), static_cast<int>(seg->regionCount()), ms,
              seg->iterations, static_cast<int>(split->regionCount()), static_cast<int>(angles.size()),
              runOverBound);
        }
      }
    }
    qInfo(
        "split: %d of %d connected pieces exceeded the input's largest max angle and were repaired; %d of "
        "them "
        "exceeded gamma itself",
        overBound, totalPieces, overGamma);
  }

  void badInputs() {
    const auto normals = sphereNormals(100, 1);
    for (double g : {0.0, M_PI / 2, -0.1, std::nan(""), 2.0}) {
      auto r = segment(normals, g, SegmentationStrategy::kFast);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    }
    for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
      auto empty = segment({}, deg(20), s);
      QVERIFY(!empty.ok());
      QCOMPARE(empty.error().code, ErrorCode::kInvalidArgument);
      auto withNan = normals;
      withNan[17] = {std::nan(""), 0, 1};
      auto r = segment(withNan, deg(20), s);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
      QVERIFY2(r.error().message.find("17") != std::string::npos, r.error().message.c_str());
      auto withZero = normals;
      withZero[3] = Eigen::Vector3d::Zero();
      r = segment(withZero, deg(20), s);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
      QVERIFY2(r.error().message.find("3") != std::string::npos, r.error().message.c_str());
      auto tooLong = normals;
      tooLong[42] *= 1.01;
      r = segment(tooLong, deg(20), s);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
      QVERIFY2(r.error().message.find("42") != std::string::npos, r.error().message.c_str());
      // More regions needed than allowed.
      SegmentationParams p;
      p.gammaRad = deg(5);
      p.strategy = s;
      p.maxRegions = 10;
      r = segmentByNormals(sphereNormals(2000, 2), p);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kLimitExceeded);
    }
    // Split: sizes that do not match, bad link distance, labels out of range.
    Segmentation seg;
    seg.labels.assign(100, 0);
    seg.meanNormals = {Eigen::Vector3d(0, 0, 1)};
    seg.sizes = {100};
    seg.maxAngleRad = {1.0};
    std::vector<Eigen::Vector3d> pts(100, Eigen::Vector3d::Zero());
    auto r = splitDisconnectedRegions(std::vector<Eigen::Vector3d>(99), normals, seg, 0.1);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    r = splitDisconnectedRegions(pts, normals, seg, 0.0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    seg.labels[5] = 1;
    r = splitDisconnectedRegions(pts, normals, seg, 0.1);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
  }

  void preCancelled() {
    const auto normals = sphereNormals(1000, 1);
    JobContext job;
    job.cancel();
    for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
      auto r = segment(normals, deg(20), s, 1, &job);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kCancelled);
    }
    auto seg = segment(normals, deg(20), SegmentationStrategy::kFast);
    QVERIFY(seg.ok());
    auto split = splitDisconnectedRegions(normals, normals, *seg, 0.1, &job);
    QVERIFY(!split.ok());
    QCOMPARE(split.error().code, ErrorCode::kCancelled);
  }

  void cancelFromAnotherThread() {
    const auto normals = sphereNormals(200000, 9);
    JobContext job;
    QElapsedTimer clock;
    std::atomic<qint64> cancelledAtNs{-1};
    clock.start();
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      cancelledAtNs = clock.nsecsElapsed();
      job.cancel();
    });
    auto r = segment(normals, deg(5), SegmentationStrategy::kPaper, 1, &job);
    const qint64 returnedAtNs = clock.nsecsElapsed();
    canceller.join();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCancelled);
    const double latencyMs = (returnedAtNs - cancelledAtNs.load()) * 1e-6;
    qInfo("cancel honoured %.2f ms after the request", latencyMs);
    QVERIFY2(latencyMs < 200.0, qPrintable(QString::number(latencyMs)));
  }

  void timings() {
    // Indicative only (depends on the machine); the product's benchmark measures the targets.
    const auto small = sphereNormals(4807, 21);
    for (SegmentationStrategy s : {SegmentationStrategy::kPaper, SegmentationStrategy::kFast}) {
      double best = 1e300;
      int regions = 0;
      for (int rep = 0; rep < (s == SegmentationStrategy::kFast ? 5 : 1); ++rep) {
        QElapsedTimer t;
        t.start();
        auto r = segment(small, deg(20), s);
        best = std::min(best, t.nsecsElapsed() * 1e-6);
        QVERIFY(r.ok());
        regions = static_cast<int>(r->regionCount());
      }
      qInfo("sphere 4807 normals, gamma 20, %s: N_R %d in %.2f ms", strategyName(s), regions, best);
    }
    const auto large = sphereNormals(1000000, 22);
    QElapsedTimer t;
    t.start();
    auto r = segment(large, deg(20), SegmentationStrategy::kFast);
    const double ms = t.nsecsElapsed() * 1e-6;
    QVERIFY(r.ok());
    qInfo("sphere 1M normals, gamma 20, fast: N_R %d in %.1f ms (%d passes)",
          static_cast<int>(r->regionCount()), ms, r->iterations);
    const QString err = checkGuarantee(large, *r, deg(20));
    QVERIFY2(err.isEmpty(), qPrintable(err));
  }
};

QTEST_GUILESS_MAIN(TestRegionSegmenter)
#include "tst_region_segmenter.moc"
