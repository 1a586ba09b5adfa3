// Surface sampling: area-weighted, on the surface, reproducible for a seed.
#include <QtTest>
#include <cmath>

#include "core/mesh/demo_parts.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

namespace {
Mesh twoSquares() {
  // Two unit squares in z = 0: the second is 3 times larger in area (sqrt(3) side).
  Mesh m;
  const double s = std::sqrt(3.0);
  m.vertices = {{0, 0, 0}, {1, 0, 0},     {1, 1, 0},     {0, 1, 0},
                {2, 0, 0}, {2 + s, 0, 0}, {2 + s, s, 0}, {2, s, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  m.computeNormals();
  return m;
}
}  // namespace

class TestSurfaceSampler : public QObject {
  Q_OBJECT
 private slots:
  void areaWeighted() {
    const Mesh m = twoSquares();
    SamplingParams p;
    p.count = 200000;
    auto r = sampleSurface(m, p);
    QVERIFY(r.ok());
    size_t big = 0;
    for (const auto& pt : r->points) big += pt.x() >= 2.0 ? 1 : 0;
    const double frac = static_cast<double>(big) / p.count;
    QVERIFY2(std::abs(frac - 0.75) < 0.005, qPrintable(QString::number(frac)));
    // Uniform inside a square: the mean of x over the unit square is 0.5.
    double sx = 0;
    size_t n = 0;
    for (const auto& pt : r->points)
      if (pt.x() < 1.5) {
        sx += pt.x();
        ++n;
      }
    QVERIFY(std::abs(sx / n - 0.5) < 0.01);
  }
  void pointsLieOnTheirTriangle() {
    const Mesh m = makeBottle(48);
    SamplingParams p;
    p.count = 20000;
    p.seed = 7;
    auto r = sampleSurface(m, p);
    QVERIFY(r.ok());
    for (size_t i = 0; i < r->size(); ++i) {
      const auto& tri = m.triangles[r->triangles[i]];
      const Eigen::Vector3d n = m.faceNormals[r->triangles[i]];
      QVERIFY(std::abs(n.dot(r->points[i] - m.vertices[tri[0]])) < 1e-12);
    }
  }
  void deterministicForSeed() {
    const Mesh m = makeMirrorHousing(48);
    SamplingParams p;
    p.count = 5000;
    p.seed = 42;
    auto a = sampleSurface(m, p), b = sampleSurface(m, p);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a->points == b->points);
    QVERIFY(a->triangles == b->triangles);
    p.seed = 43;
    auto c = sampleSurface(m, p);
    QVERIFY(c->points != a->points);
    // A fixed value pins the generator: the same seed gives the same cloud on every machine and build.
    Rng rng(1);
    QCOMPARE(rng.next(), Rng(1).next());
    Rng fixed(12345);
    QCOMPARE(fixed.next(), Q_UINT64_C(0xbe6a36374160d49b));
  }
  void density() {
    const Mesh m = makeMouseShell(48);
    SamplingParams p;
    p.densityPerMm2 = 0.5;
    auto r = sampleSurface(m, p);
    QVERIFY(r.ok());
    const double expected = 0.5 * m.area() * 1e6;
    QVERIFY(std::abs(static_cast<double>(r->size()) - expected) <= 1.0);
  }
  void badInput() {
    const Mesh m = makeMouseShell(32);
    QCOMPARE(sampleSurface(m, SamplingParams{}).error().code, ErrorCode::kInvalidArgument);
    SamplingParams p;
    p.densityPerMm2 = -1;
    QCOMPARE(sampleSurface(m, p).error().code, ErrorCode::kInvalidArgument);
    p.densityPerMm2 = 1e9;
    QCOMPARE(sampleSurface(m, p).error().code, ErrorCode::kInvalidArgument);
    p = SamplingParams{};
    p.count = 10;
    QCOMPARE(sampleSurface(Mesh{}, p).error().code, ErrorCode::kEmpty);
    JobContext job;
    job.cancel();
    QCOMPARE(sampleSurface(m, p, &job).error().code, ErrorCode::kCancelled);
  }
};

QTEST_GUILESS_MAIN(TestSurfaceSampler)
#include "tst_surface_sampler.moc"
