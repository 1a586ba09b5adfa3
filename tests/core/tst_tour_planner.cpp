// Scan order of the passes: the paper's nearest-neighbour region order, then 2-opt with reversible passes.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/planning/tour_planner.h"

using namespace specscan::core;

namespace {

// A pass from camera position a to b, camera looking along `view` (default: down the part's -z).
Patch makePass(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int region = 0,
               const Eigen::Vector3d& view = Eigen::Vector3d(0, 0, -1)) {
  Patch p;
  p.region = region;
  Eigen::Vector3d x = (b - a).norm() > 0 ? (b - a).normalized() : Eigen::Vector3d(1, 0, 0);
  Eigen::Vector3d z = (view - view.dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  p.T_part_cameraStart.linear() = R;
  p.T_part_cameraStart.translation() = a;
  p.T_part_cameraEnd.linear() = R;
  p.T_part_cameraEnd.translation() = b;
  p.lengthM = (b - a).norm();
  p.normal = -z;
  return p;
}

// Sum of the transfers of a tour, recomputed from the public pose functions.
double transferOf(const std::vector<Patch>& patches, const Tour& t) {
  double sum = 0;
  for (size_t k = 0; k + 1 < t.order.size(); ++k)
    sum += (tourEndPose(patches, t, k).translation() - tourStartPose(patches, t, k + 1).translation()).norm();
  return sum;
}

bool isPermutation(const Tour& t, size_t n) {
  if (t.order.size() != n || t.reversed.size() != n) return false;
  std::vector<int> seen(n, 0);
  for (int id : t.order) {
    if (id < 0 || static_cast<size_t>(id) >= n || seen[id]++) return false;
  }
  return true;
}

std::vector<Patch> randomPasses(size_t n, uint32_t seed, int regions = 1, double cube = 0.3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Patch> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a(u(rng) * cube, u(rng) * cube, u(rng) * cube);
    const double phi = u(rng) * 2 * M_PI, len = 0.01 + 0.04 * u(rng);
    const Eigen::Vector3d b = a + len * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    out.push_back(makePass(a, b, static_cast<int>(i % regions)));
  }
  return out;
}

// Passes on the six faces of a 0.2 m box (one region per face), k x k per face, camera 16 mm off the surface.
std::vector<Patch> boxPasses(int k, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  std::vector<Patch> out;
  const double h = 0.1, w = 0.016, step = 2 * h / k;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 ? 1.0 : -1.0;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = sign;
    const Eigen::Vector3d u = Eigen::Vector3d::Unit((axis + 1) % 3),
                          v = Eigen::Vector3d::Unit((axis + 2) % 3);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const Eigen::Vector3d c = (h + w) * n + (-h + (i + 0.5) * step + jitter(rng)) * u +
                                  (-h + (j + 0.5) * step + jitter(rng)) * v;
        out.push_back(makePass(c - 0.4 * step * u, c + 0.4 * step * u, face, -n));
      }
  }
  return out;
}

}  // namespace

class TestTourPlanner : public QObject {
  Q_OBJECT

 private slots:
  void emptyIsInvalid() {
    auto r = planTour({});
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    TourParams p;
    p.maxTwoOptPasses = -1;
    auto r2 = planTour({makePass({0, 0, 0}, {0.1, 0, 0})}, p);
    QVERIFY(!r2.ok());
    QCOMPARE(r2.error().code, ErrorCode::kInvalidArgument);
  }

  void nonFiniteIsInvalid() {
    auto r = planTour({makePass({0, 0, 0}, {0.1, 0, 0}), makePass({0, std::nan(""), 0}, {0.1, 0, 0})});
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
  }

  void preCancelled() {
    JobContext job;
    job.cancel();
    auto r = planTour(randomPasses(100, 1), {}, &job);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCancelled);
  }

  void cancelledWhileRunning() {
    auto token = std::make_shared<CancelToken>();
    int calls = 0;
    JobContext job(
        [&](double, const std::string&) {
          ++calls;
          token->cancel();
        },
        token);
    auto r = planTour(randomPasses(10000, 2), {}, &job);
    QVERIFY(calls > 0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCancelled);
  }

  void onePatch() {
    const std::vector<Patch> ps{makePass({0, 0, 0.1}, {0.08, 0, 0.1})};
    auto r = planTour(ps);
    QVERIFY(r.ok());
    QCOMPARE(r->order, std::vector<int>{0});
    QCOMPARE(r->reversed.size(), size_t(1));
    QCOMPARE(int(r->reversed[0]), 0);  // level pass: starts at its start (lower index end on a tie)
    QCOMPARE(r->transferM, 0.0);
    QCOMPARE(r->nearestNeighbourTransferM, 0.0);
    QCOMPARE(r->scanM, 0.08);

    // Its end is higher: the tour starts there, so the pass is reversed.
    const std::vector<Patch> up{makePass({0, 0, 0.1}, {0.08, 0, 0.12})};
    auto r2 = planTour(up);
    QVERIFY(r2.ok());
    QCOMPARE(int(r2->reversed[0]), 1);
  }

  void twoPatches() {
    // NN starts at A's start (highest), exits at A's end and goes on to B: 0.15 m. The best is to end B at
    // -0.05 and enter A at its start: the distance between those two ends.
    const Eigen::Vector3d as(0, 0, 0.11), ae(0.1, 0, 0.1), bs(-0.05, 0, 0.1), be(-0.1, 0, 0.1);
    const std::vector<Patch> ps{makePass(as, ae), makePass(bs, be)};
    TourParams nn;
    nn.twoOpt = false;
    auto r0 = planTour(ps, nn);
    QVERIFY(r0.ok());
    QCOMPARE(r0->order, (std::vector<int>{0, 1}));
    QCOMPARE(int(r0->reversed[1]), 0);
    QVERIFY(std::abs(r0->transferM - 0.15) < 1e-12);
    QCOMPARE(r0->transferM, r0->nearestNeighbourTransferM);

    auto r = planTour(ps);
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, 2));
    QVERIFY(std::abs(r->nearestNeighbourTransferM - 0.15) < 1e-12);
    QVERIFY(std::abs(r->transferM - (as - bs).norm()) < 1e-12);
    QVERIFY(std::abs(transferOf(ps, *r) - r->transferM) < 1e-12);
    QVERIFY(r->twoOptMoves > 0);
  }

  void passesOnALine() {
    // Ten 5 cm passes along x with 5 cm gaps: NN takes them in order, 9 gaps of 5 cm; 2-opt keeps it.
    std::vector<Patch> ps;
    for (int i = 0; i < 10; ++i) ps.push_back(makePass({0.1 * i, 0, 0.1}, {0.1 * i + 0.05, 0, 0.1}));
    for (bool twoOpt : {false, true}) {
      TourParams p;
      p.twoOpt = twoOpt;
      auto r = planTour(ps, p);
      QVERIFY(r.ok());
      QCOMPARE(r->order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
      for (char rev : r->reversed) QCOMPARE(int(rev), 0);
      QVERIFY(std::abs(r->nearestNeighbourTransferM - 0.45) < 1e-12);
      QVERIFY(std::abs(r->transferM - 0.45) < 1e-12);
      QVERIFY(std::abs(r->scanM - 0.5) < 1e-12);
      QCOMPARE(r->twoOptMoves, 0);
    }
  }

  void gridIsBoustrophedon() {
    // 3 x 3 passes of 4 cm, 10 cm pitch. From patch 0 (lowest index on the tie for the top): along row 0,
    // 10 cm up to row 1's far end (reversed), back along row 1, 10 cm up, along row 2:
    // 6 x 6 cm + 2 x 10 cm = 0.56 m. Nothing for 2-opt to improve.
    std::vector<Patch> ps;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col)
        ps.push_back(makePass({0.1 * col, 0.1 * row, 0.1}, {0.1 * col + 0.04, 0.1 * row, 0.1}));
    auto r = planTour(ps);
    QVERIFY(r.ok());
    QCOMPARE(r->order, (std::vector<int>{0, 1, 2, 5, 4, 3, 6, 7, 8}));
    QCOMPARE(r->reversed, (std::vector<char>{0, 0, 0, 1, 1, 1, 0, 0, 0}));
    QVERIFY(std::abs(r->nearestNeighbourTransferM - 0.56) < 1e-12);
    QVERIFY(std::abs(r->transferM - 0.56) < 1e-12);
    QVERIFY(std::abs(r->scanM - 0.36) < 1e-12);
    QVERIFY(std::abs(transferOf(ps, *r) - r->transferM) < 1e-12);
  }

  void regionsAreFinishedFirst() {
    // Region 0 has passes at x = 0 and x = 0.5, region 1 one pass at x = 0.1, in between. The paper's rule
    // finishes region 0 before going to region 1 (0 -> 1 -> 2, pass 2 entered from its end), although pass 2
    // is nearer to pass 0. That order crosses back; 2-opt fixes it: strictly shorter.
    const std::vector<Patch> ps{makePass({0, 0, 0.11}, {0.04, 0, 0.1}, 0),
                                makePass({0.5, 0, 0.1}, {0.54, 0, 0.1}, 0),
                                makePass({0.1, 0, 0.1}, {0.14, 0, 0.1}, 1)};
    TourParams nn;
    nn.twoOpt = false;
    auto r0 = planTour(ps, nn);
    QVERIFY(r0.ok());
    QCOMPARE(r0->order, (std::vector<int>{0, 1, 2}));
    QCOMPARE(r0->reversed, (std::vector<char>{0, 0, 1}));
    const double expected = 0.46 + 0.4;
    QVERIFY(std::abs(r0->nearestNeighbourTransferM - expected) < 1e-12);

    auto r = planTour(ps);
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, 3));
    QVERIFY(std::abs(r->nearestNeighbourTransferM - expected) < 1e-12);
    QVERIFY(r->transferM < r->nearestNeighbourTransferM - 0.1);
    QVERIFY(std::abs(r->transferM - 0.42) < 1e-12);  // 0 -> 2 -> 1, all forward: 6 cm + 36 cm
    QVERIFY(std::abs(transferOf(ps, *r) - r->transferM) < 1e-12);
  }

  void crossingIsUncrossed() {
    // Four passes in a row with the NN order forced to zig-zag by regions; 2-opt must be strictly shorter.
    std::vector<Patch> ps{
        makePass({0, 0, 0.2}, {0.01, 0, 0.2}, 0), makePass({0.3, 0, 0.2}, {0.31, 0, 0.2}, 0),
        makePass({0.1, 0, 0.2}, {0.11, 0, 0.2}, 1), makePass({0.4, 0, 0.2}, {0.41, 0, 0.2}, 1),
        makePass({0.2, 0, 0.2}, {0.21, 0, 0.2}, 2)};
    auto r = planTour(ps);
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, ps.size()));
    QVERIFY(r->transferM < r->nearestNeighbourTransferM - 1e-3);
    QVERIFY(std::abs(r->transferM - 0.36) < 1e-12);  // 0.41 span minus the 5 x 1 cm passes
  }

  void coincidentPasses() {
    // Degenerate input: many passes on top of each other, some of zero length. Ties go to the lower index.
    std::vector<Patch> ps;
    for (int i = 0; i < 500; ++i)
      ps.push_back(makePass({0.1, 0.1, 0.1}, {i % 2 ? 0.1 : 0.15, 0.1, 0.1}, i % 3));
    auto r = planTour(ps);
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, ps.size()));
    QVERIFY(r->transferM <= r->nearestNeighbourTransferM);
    QVERIFY(std::abs(transferOf(ps, *r) - r->transferM) < 1e-9);
    auto again = planTour(ps);
    QCOMPARE(again->order, r->order);
  }

  void reversedPassPoses() {
    auto ps = randomPasses(300, 7, 5);
    auto r = planTour(ps);
    QVERIFY(r.ok());
    int reversedCount = 0;
    for (size_t k = 0; k < r->order.size(); ++k) {
      const Patch& p = ps[r->order[k]];
      const Eigen::Isometry3d s = tourStartPose(ps, *r, k), e = tourEndPose(ps, *r, k);
      for (const auto& T : {s, e}) {
        QVERIFY((T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        QVERIFY(std::abs(T.linear().determinant() - 1.0) < 1e-12);
        // The view axis never changes.
        QVERIFY((T.linear().col(2) - p.T_part_cameraStart.linear().col(2)).norm() < 1e-12);
      }
      // The camera always travels along its own +x.
      QVERIFY((e.translation() - s.translation()).dot(s.linear().col(0)) > 0.0);
      if (r->reversed[k]) {
        ++reversedCount;
        QCOMPARE(s.translation(), p.T_part_cameraEnd.translation());
        QCOMPARE(e.translation(), p.T_part_cameraStart.translation());
        QVERIFY((s.linear().col(0) + p.T_part_cameraStart.linear().col(0)).norm() < 1e-12);
        QVERIFY((s.linear().col(1) + p.T_part_cameraStart.linear().col(1)).norm() < 1e-12);
      } else {
        QVERIFY(s.isApprox(p.T_part_cameraStart));
        QVERIFY(e.isApprox(p.T_part_cameraEnd));
      }
    }
    QVERIFY(reversedCount > 0);
  }

  void neverLongerAndConsistent() {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
      const auto ps = randomPasses(20 + 15 * seed, seed, 1 + seed % 7);
      auto r = planTour(ps);
      QVERIFY(r.ok());
      QVERIFY(isPermutation(*r, ps.size()));
      QVERIFY(r->transferM <= r->nearestNeighbourTransferM + 1e-12);
      QVERIFY(std::abs(transferOf(ps, *r) - r->transferM) < 1e-9);
      double scan = 0;
      for (const auto& p : ps) scan += p.lengthM;
      QVERIFY(std::abs(r->scanM - scan) < 1e-12);
      TourParams nn;
      nn.twoOpt = false;
      auto r0 = planTour(ps, nn);
      QVERIFY(r0.ok());
      QCOMPARE(r0->nearestNeighbourTransferM, r->nearestNeighbourTransferM);
      QVERIFY(std::abs(transferOf(ps, *r0) - r0->nearestNeighbourTransferM) < 1e-9);
      // A region is visited in one go in the nearest-neighbour order.
      std::vector<int> done(8, 0);
      int current = ps[r0->order[0]].region;
      for (int id : r0->order) {
        if (ps[id].region != current) {
          done[current] = 1;
          current = ps[id].region;
          QVERIFY(!done[current]);
        }
      }
    }
  }

  void deterministic() {
    const auto ps = randomPasses(1500, 11, 9);
    auto a = planTour(ps), b = planTour(ps);
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(a->order, b->order);
    QCOMPARE(a->reversed, b->reversed);
    QCOMPARE(a->transferM, b->transferM);
    QCOMPARE(a->twoOptMoves, b->twoOptMoves);
  }

  void boxFaces() {
    const auto ps = boxPasses(12, 5);  // 6 x 144 passes
    QElapsedTimer timer;
    timer.start();
    auto r = planTour(ps);
    const qint64 ms = timer.elapsed();
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, ps.size()));
    QVERIFY(r->transferM <= r->nearestNeighbourTransferM);
    qInfo("box, %zu passes: NN %.4f m, 2-opt %.4f m (%.1f %% shorter, %d moves), scan %.4f m, %lld ms",
          ps.size(), r->nearestNeighbourTransferM, r->transferM,
          100.0 * (1.0 - r->transferM / r->nearestNeighbourTransferM), r->twoOptMoves, r->scanM, ms);
  }

  void random2000() {
    const auto ps = randomPasses(2000, 3, 20);
    QElapsedTimer timer;
    timer.start();
    auto r = planTour(ps);
    const qint64 ms = timer.elapsed();
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, ps.size()));
    QVERIFY(r->transferM < r->nearestNeighbourTransferM);
    qInfo("random, 2000 passes in 20 regions: NN %.4f m, 2-opt %.4f m (%.1f %% shorter, %d moves), %lld ms",
          r->nearestNeighbourTransferM, r->transferM,
          100.0 * (1.0 - r->transferM / r->nearestNeighbourTransferM), r->twoOptMoves, ms);
#ifdef NDEBUG
    QVERIFY2(ms < 1000, "2,000 passes must be ordered well under a second");
#endif
  }

  void random10000() {
    const auto ps = randomPasses(10000, 4, 50);
    QElapsedTimer timer;
    timer.start();
    auto r = planTour(ps);
    const qint64 ms = timer.elapsed();
    QVERIFY(r.ok());
    QVERIFY(isPermutation(*r, ps.size()));
    QVERIFY(r->transferM < r->nearestNeighbourTransferM);
    qInfo("random, 10000 passes in 50 regions: NN %.4f m, 2-opt %.4f m (%.1f %% shorter, %d moves), %lld ms",
          r->nearestNeighbourTransferM, r->transferM,
          100.0 * (1.0 - r->transferM / r->nearestNeighbourTransferM), r->twoOptMoves, ms);
  }
};

QTEST_GUILESS_MAIN(TestTourPlanner)
#include "tst_tour_planner.moc"
