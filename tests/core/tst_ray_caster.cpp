// Ray casting through Embree: distances, triangles, bounds, barycentrics, concurrency.
#include <QtTest>

#include <cmath>
#include <thread>
#include <vector>

#include "core/geometry/ray_caster.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

namespace {

// Box [lo, hi] with 12 outward triangles, two per face in this order: -z, +z, -y, +y, -x, +x.
// Vertex index = x + 2y + 4z with x, y, z in {0, 1} (0 = lo, 1 = hi).
Mesh makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  m.computeNormals();
  return m;
}

Mesh unitBox() {
  return makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
}

bool sameHit(const RayHit& a, const RayHit& b) {
  return a.hit == b.hit && a.distance == b.distance && a.triangle == b.triangle && a.u == b.u && a.v == b.v &&
         a.point == b.point;
}

}  // namespace

class TestRayCaster : public QObject {
  Q_OBJECT
 private slots:
  void boxFixtureIsOutward() {
    const Mesh m = unitBox();
    const Eigen::Vector3d expected[6] = {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                                         -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                         -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
    for (int t = 0; t < 12; ++t) QVERIFY((m.faceNormals[t] - expected[t / 2]).norm() < 1e-12);
  }

  void hitsFromOutside() {
    auto rc = RayCaster::build(unitBox());
    QVERIFY(rc.ok());
    // Down onto the top face from z = 3.
    RayHit h = rc->intersect({0.3, 0.6, 3.0}, {0, 0, -1});
    QVERIFY(h.hit);
    QVERIFY(std::abs(h.distance - 2.0) < 1e-6);
    QVERIFY(h.triangle == 2 || h.triangle == 3);
    QVERIFY((h.point - Eigen::Vector3d(0.3, 0.6, 1.0)).norm() < 1e-6);
    // Along +x onto the x = 0 face; the direction need not be unit length.
    h = rc->intersect({-2.0, 0.25, 0.7}, {5.0, 0, 0});
    QVERIFY(h.hit);
    QVERIFY(std::abs(h.distance - 2.0) < 1e-6);
    QVERIFY(h.triangle == 8 || h.triangle == 9);
    // Oblique: from (0.5, -1, 0.5) towards (0.5, 0, 0.5 + 0.25): distance sqrt(1 + 0.0625) to the y = 0 face.
    h = rc->intersect({0.5, -1.0, 0.5}, {0, 1.0, 0.25});
    QVERIFY(h.hit);
    QVERIFY(std::abs(h.distance - std::sqrt(1.0625)) < 1e-6);
    QVERIFY(h.triangle == 4 || h.triangle == 5);
    // From inside: the nearest wall.
    h = rc->intersect({0.5, 0.5, 0.5}, {1, 0, 0});
    QVERIFY(h.hit);
    QVERIFY(std::abs(h.distance - 0.5) < 1e-6);
    QVERIFY(h.triangle == 10 || h.triangle == 11);
  }

  void misses() {
    auto rc = RayCaster::build(unitBox());
    QVERIFY(rc.ok());
    QVERIFY(!rc->intersect({0.5, 0.5, 3.0}, {0, 0, 1}).hit);   // pointing away
    QVERIFY(!rc->intersect({2.0, 2.0, 3.0}, {0, 0, -1}).hit);  // passing beside
    QVERIFY(!rc->intersect({0.5, 0.5, 3.0}, {0, 0, 0}).hit);   // degenerate direction: nothing
    QVERIFY(!rc->occluded({0.5, 0.5, 3.0}, {0, 0, 1}));
    QVERIFY(!rc->occluded({2.0, 2.0, 3.0}, {0, 0, -1}));
    QVERIFY(rc->occluded({0.5, 0.5, 3.0}, {0, 0, -1}));
    QVERIFY(rc->occluded({0.5, 0.5, 0.5}, {0.3, -0.2, 0.9}));  // from inside every ray is blocked
  }

  void nearAndFarBounds() {
    auto rc = RayCaster::build(unitBox());
    QVERIFY(rc.ok());
    const Eigen::Vector3d o(0.5, 0.5, 3.0), d(0, 0, -1);
    QVERIFY(!rc->intersect(o, d, 0.0, 1.5).hit);
    QVERIFY(!rc->occluded(o, d, 0.0, 1.5));
    RayHit h = rc->intersect(o, d, 0.0, 2.5);
    QVERIFY(h.hit && std::abs(h.distance - 2.0) < 1e-6);
    QVERIFY(rc->occluded(o, d, 0.0, 2.5));
    // Skipping the top face: the bottom face at 3.
    h = rc->intersect(o, d, 2.5);
    QVERIFY(h.hit);
    QVERIFY(std::abs(h.distance - 3.0) < 1e-6);
    QVERIFY(h.triangle == 0 || h.triangle == 1);
    QVERIFY(!rc->intersect(o, d, 3.5).hit);
    QVERIFY(!rc->occluded(o, d, 3.5));
    QVERIFY(!rc->intersect(o, d, 2.5, 2.0).hit);  // empty interval
  }

  void barycentricsReconstructTheHit() {
    const Mesh m = unitBox();
    auto rc = RayCaster::build(m);
    QVERIFY(rc.ok());
    Rng rng(11);
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
      const Eigen::Vector3d o = Eigen::Vector3d(0.5, 0.5, 0.5) + 3.0 * rng.unitVector();
      const Eigen::Vector3d target(rng.uniform(), rng.uniform(), rng.uniform());
      const RayHit h = rc->intersect(o, target - o);
      QVERIFY(h.hit);  // every ray aimed inside the box enters it
      ++hits;
      QVERIFY(h.u >= -1e-6 && h.v >= -1e-6 && h.u + h.v <= 1.0 + 1e-6);
      const auto& t = m.triangles[h.triangle];
      const Eigen::Vector3d p =
          (1.0 - h.u - h.v) * m.vertices[t[0]] + h.u * m.vertices[t[1]] + h.v * m.vertices[t[2]];
      QVERIFY2((p - h.point).norm() < 1e-6, qPrintable(QString::number((p - h.point).norm())));
      QVERIFY(std::abs((h.point - o).norm() - h.distance) < 1e-9);
    }
    QCOMPARE(hits, 5000);
  }

  void accurateFarFromTheOrigin() {
    // A part placed in robot-cell coordinates, 1 km out: float vertices would be off by ~6e-5 m there; the
    // caster stores them relative to the box centre, so the error stays at the part's scale.
    const Eigen::Vector3d off(1000.0, -2000.0, 500.0);
    auto rc = RayCaster::build(makeBox(off, off + Eigen::Vector3d(0.1, 0.1, 0.1)));
    QVERIFY(rc.ok());
    const RayHit h = rc->intersect(off + Eigen::Vector3d(0.05, 0.05, 0.3), {0, 0, -1});
    QVERIFY(h.hit);
    QVERIFY2(std::abs(h.distance - 0.2) < 1e-7, qPrintable(QString::number(h.distance - 0.2, 'g', 6)));
  }

  void concurrentQueriesAgree() {
    auto rc = RayCaster::build(unitBox());
    QVERIFY(rc.ok());
    const RayCaster& caster = *rc;
    constexpr int kRays = 40000;
    std::vector<Eigen::Vector3d> origins(kRays), dirs(kRays);
    Rng rng(5);
    for (int i = 0; i < kRays; ++i) {
      origins[i] = Eigen::Vector3d(0.5, 0.5, 0.5) + 2.0 * rng.unitVector();
      dirs[i] =
          Eigen::Vector3d(rng.uniform(), rng.uniform(), rng.uniform()) - origins[i] + 0.3 * rng.unitVector();
    }
    std::vector<RayHit> serial(kRays);
    std::vector<char> serialOcc(kRays);
    for (int i = 0; i < kRays; ++i) {
      serial[i] = caster.intersect(origins[i], dirs[i]);
      serialOcc[i] = caster.occluded(origins[i], dirs[i]) ? 1 : 0;
    }
    std::vector<RayHit> a(kRays), b(kRays);
    std::vector<char> occA(kRays), occB(kRays);
    // Both threads run every ray, interleaving differently, so they hammer the same BVH nodes at once.
    std::thread t1([&] {
      for (int i = 0; i < kRays; ++i) {
        a[i] = caster.intersect(origins[i], dirs[i]);
        occA[i] = caster.occluded(origins[i], dirs[i]) ? 1 : 0;
      }
    });
    std::thread t2([&] {
      for (int i = kRays - 1; i >= 0; --i) {
        b[i] = caster.intersect(origins[i], dirs[i]);
        occB[i] = caster.occluded(origins[i], dirs[i]) ? 1 : 0;
      }
    });
    t1.join();
    t2.join();
    int hits = 0;
    for (int i = 0; i < kRays; ++i) {
      QVERIFY(sameHit(serial[i], a[i]));
      QVERIFY(sameHit(serial[i], b[i]));
      QCOMPARE(occA[i], serialOcc[i]);
      QCOMPARE(occB[i], serialOcc[i]);
      QCOMPARE(serialOcc[i] != 0, serial[i].hit);
      hits += serial[i].hit ? 1 : 0;
    }
    QVERIFY(hits > kRays / 10 && hits < kRays);  // a mix of hits and misses
  }

  void moveKeepsTheScene() {
    auto rc = RayCaster::build(unitBox());
    QVERIFY(rc.ok());
    RayCaster moved(std::move(rc).value());
    QVERIFY(moved.intersect({0.5, 0.5, 3.0}, {0, 0, -1}).hit);
    auto other = RayCaster::build(makeBox({5, 5, 5}, {6, 6, 6}));
    QVERIFY(other.ok());
    moved = std::move(other).value();
    QVERIFY(!moved.intersect({0.5, 0.5, 3.0}, {0, 0, -1}).hit);
    QVERIFY(moved.intersect({5.5, 5.5, 9.0}, {0, 0, -1}).hit);
  }

  void emptyMeshIsAnError() {
    auto rc = RayCaster::build(Mesh{});
    QVERIFY(!rc.ok());
    QCOMPARE(rc.error().code, ErrorCode::kEmpty);
  }

  void badIndicesAreAnError() {
    Mesh m = unitBox();
    m.triangles[3] = Eigen::Vector3i(0, 1, 99);
    auto rc = RayCaster::build(m);
    QVERIFY(!rc.ok());
    QCOMPARE(rc.error().code, ErrorCode::kInvalidArgument);
  }
};

QTEST_GUILESS_MAIN(TestRayCaster)
#include "tst_ray_caster.moc"
