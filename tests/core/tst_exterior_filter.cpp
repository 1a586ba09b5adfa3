// Exterior filter: the paper's line ejection against its brute-force definition, the ray-cast mode against
// ground truth on parts with a real interior, and both measured on the demo parts.
#include <QElapsedTimer>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "core/geometry/ray_caster.h"
#include "core/mesh/demo_parts.h"
#include "core/planning/exterior_filter.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A test part whose triangles carry a label: which sub-surface each came from and whether that sub-surface
// is exterior (visible from outside) by construction.
struct LabelledPart {
  Mesh mesh;
  std::vector<int> surfaceOfTriangle;
  std::vector<bool> surfaceIsExterior;
  std::vector<std::string> surfaceNames;

  int addSurface(const std::string& name, bool exterior) {
    surfaceNames.push_back(name);
    surfaceIsExterior.push_back(exterior);
    return static_cast<int>(surfaceNames.size()) - 1;
  }
  void addTriangle(int a, int b, int c, int surface) {
    mesh.triangles.emplace_back(a, b, c);
    surfaceOfTriangle.push_back(surface);
  }
  int addVertex(const Eigen::Vector3d& v) {
    mesh.vertices.push_back(v);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  // Closed box; `outward` false reverses every triangle (the wall of a cavity faces into the cavity).
  void addBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool outward, int surface) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (int i = 0; i < 8; ++i)
      addVertex({(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      if (outward) {
        addTriangle(base + q[0], base + q[1], base + q[2], surface);
        addTriangle(base + q[0], base + q[2], base + q[3], surface);
      } else {
        addTriangle(base + q[0], base + q[2], base + q[1], surface);
        addTriangle(base + q[0], base + q[3], base + q[2], surface);
      }
    }
  }
};

// Thick-walled hollow box: 100 mm outside, 60 mm closed cavity in the middle. The cavity wall is interior.
LabelledPart hollowBox() {
  LabelledPart p;
  p.addBox({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}, true, p.addSurface("outer", true));
  p.addBox({-0.03, -0.03, -0.03}, {0.03, 0.03, 0.03}, false, p.addSurface("cavity", false));
  p.mesh.computeNormals();
  return p;
}

// A housing (100 x 80 x 60 mm, 5 mm walls) with a loose insert sitting off-centre in its cavity, as in a CAD
// assembly exported whole: the insert's outward faces are interior, and they are farther from the centroid
// than parts of the housing in some directions.
LabelledPart housingWithInsert() {
  LabelledPart p;
  const int outer = p.addSurface("housing outside", true);
  const int cavity = p.addSurface("housing cavity", false);
  const int insert = p.addSurface("insert", false);
  p.addBox({0.0, 0.0, 0.0}, {0.1, 0.08, 0.06}, true, outer);
  p.addBox({0.005, 0.005, 0.005}, {0.095, 0.075, 0.055}, false, cavity);
  p.addBox({0.06, 0.04, 0.01}, {0.09, 0.07, 0.05}, true, insert);
  p.mesh.computeNormals();
  return p;
}

// Open-top cup: outer radius 40 mm, inner 34 mm, 100 mm tall, 8 mm floor. Every face, the inner wall and
// floor included, can be seen from outside (through the opening), so all of it is exterior.
LabelledPart cup(int segments = 96) {
  LabelledPart p;
  const int outerWall = p.addSurface("outer wall", true);
  const int bottom = p.addSurface("bottom", true);
  const int rim = p.addSurface("rim", true);
  const int innerWall = p.addSurface("inner wall", true);
  const int floor = p.addSurface("inner floor", true);
  const double ro = 0.04, ri = 0.034, h = 0.1, f = 0.008;
  const int rings = 24;  // keeps wall triangles roughly square so sampling is even
  const auto ring = [&](double r, double z) {
    const int base = static_cast<int>(p.mesh.vertices.size());
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * kPi * k / segments;
      p.addVertex({r * std::cos(a), r * std::sin(a), z});
    }
    return base;
  };
  // Quad strip between two rings; `flip` chooses which side faces out.
  const auto strip = [&](int lo, int hi, bool flip, int surface) {
    for (int k = 0; k < segments; ++k) {
      const int k1 = (k + 1) % segments;
      if (!flip) {
        p.addTriangle(lo + k, lo + k1, hi + k1, surface);
        p.addTriangle(lo + k, hi + k1, hi + k, surface);
      } else {
        p.addTriangle(lo + k, hi + k1, lo + k1, surface);
        p.addTriangle(lo + k, hi + k, hi + k1, surface);
      }
    }
  };
  // Outer wall, z = 0 .. h, normal away from the axis.
  std::vector<int> outerRings;
  for (int i = 0; i <= rings; ++i) outerRings.push_back(ring(ro, h * i / rings));
  for (int i = 0; i < rings; ++i) strip(outerRings[i], outerRings[i + 1], false, outerWall);
  // Inner wall, z = f .. h, normal towards the axis.
  std::vector<int> innerRings;
  for (int i = 0; i <= rings; ++i) innerRings.push_back(ring(ri, f + (h - f) * i / rings));
  for (int i = 0; i < rings; ++i) strip(innerRings[i], innerRings[i + 1], true, innerWall);
  // Rim annulus at z = h between the inner and outer top rings, normal +z.
  strip(innerRings[rings], outerRings[rings], true, rim);
  // Bottom disc at z = 0 (normal -z) and inner floor at z = f (normal +z), as fans.
  const int c0 = p.addVertex({0, 0, 0});
  const int cf = p.addVertex({0, 0, f});
  for (int k = 0; k < segments; ++k) {
    const int k1 = (k + 1) % segments;
    p.addTriangle(c0, outerRings[0] + k1, outerRings[0] + k, bottom);
    p.addTriangle(cf, innerRings[0] + k, innerRings[0] + k1, floor);
  }
  p.mesh.computeNormals();
  return p;
}

// A convex demo part: every sub-surface is exterior.
LabelledPart allExterior(Mesh m) {
  LabelledPart p;
  p.mesh = std::move(m);
  p.addSurface("all", true);
  p.surfaceOfTriangle.assign(p.mesh.triangles.size(), 0);
  return p;
}

SurfaceSamples sample(const Mesh& m, size_t n, uint64_t seed = 3) {
  SamplingParams sp;
  sp.count = n;
  sp.seed = seed;
  auto r = sampleSurface(m, sp);
  return r.ok() ? std::move(r).value() : SurfaceSamples{};
}

// The paper's definition, written out with no acceleration: every point against every line.
std::vector<int> bruteForceLineEjection(const SurfaceSamples& s, const ExteriorParams& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& m : s.points) c += m;
  c /= static_cast<double>(s.size());
  const double cosTol = std::cos(p.lineToleranceRad);
  std::vector<int> best(static_cast<size_t>(p.polarSteps) * p.azimuthSteps, -1);
  std::vector<double> bestD2(best.size(), -1.0);
  std::vector<Eigen::Vector3d> unit(s.size());
  std::vector<double> d2(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d q = s.points[i] - c;
    d2[i] = q.squaredNorm();
    unit[i] = d2[i] > 0.0 ? Eigen::Vector3d(q / std::sqrt(d2[i])) : Eigen::Vector3d::Zero();
  }
  for (int j = 0; j < p.polarSteps; ++j) {
    const double theta = (j + 0.5) * kPi / p.polarSteps;
    for (int k = 0; k < p.azimuthSteps; ++k) {
      const double phi = k * (2.0 * kPi / p.azimuthSteps);
      const Eigen::Vector3d l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      const size_t li = static_cast<size_t>(j) * p.azimuthSteps + k;
      for (size_t i = 0; i < s.size(); ++i)
        if (d2[i] > 0.0 && unit[i].dot(l) > cosTol && d2[i] > bestD2[li]) {
          bestD2[li] = d2[i];
          best[li] = static_cast<int>(i);
        }
    }
  }
  std::set<int> kept;
  for (int b : best)
    if (b >= 0) kept.insert(b);
  return {kept.begin(), kept.end()};
}

struct Tally {
  size_t n = 0, kept = 0, trueExterior = 0, exteriorDropped = 0, interiorLeaked = 0;
  double ms = 0.0;
};

Tally tally(const LabelledPart& part, const SurfaceSamples& s, const std::vector<int>& kept, double ms) {
  Tally t;
  t.n = s.size();
  t.kept = kept.size();
  t.ms = ms;
  std::vector<char> isKept(s.size(), 0);
  for (int i : kept) isKept[static_cast<size_t>(i)] = 1;
  for (size_t i = 0; i < s.size(); ++i) {
    const bool ext = part.surfaceIsExterior[static_cast<size_t>(part.surfaceOfTriangle[s.triangles[i]])];
    t.trueExterior += ext ? 1 : 0;
    if (ext && !isKept[i]) ++t.exteriorDropped;
    if (!ext && isKept[i]) ++t.interiorLeaked;
  }
  return t;
}

const char* modeName(ExteriorMode m) {
  return m == ExteriorMode::kRayCast ? "ray-cast" : "line-eject";
}

Tally run(const char* name, const LabelledPart& part, const SurfaceSamples& s, const ExteriorParams& p) {
  QElapsedTimer timer;
  timer.start();
  auto r = filterExterior(part.mesh, s, p);
  const double ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  if (!r.ok()) {
    qWarning("%s: %s", name, r.error().toString().c_str());
    return {};
  }
  const Tally t = tally(part, s, *r, ms);
  qInfo(
      "%-18s %-10s N=%7zu trueExt=%7zu kept=%7zu (%5.1f%%) extDropped=%7zu (%5.1f%%) intLeaked=%6zu  %8.1f "
      "ms",
      name, modeName(p.mode), t.n, t.trueExterior, t.kept, 100.0 * t.kept / t.n, t.exteriorDropped,
      t.trueExterior ? 100.0 * t.exteriorDropped / t.trueExterior : 0.0, t.interiorLeaked, t.ms);
  return t;
}

// Dropped exterior points per sub-surface, to see where a mode fails.
void printDroppedBySurface(const LabelledPart& part, const SurfaceSamples& s, const std::vector<int>& kept) {
  std::vector<size_t> total(part.surfaceNames.size(), 0), keptBy(part.surfaceNames.size(), 0);
  std::vector<char> isKept(s.size(), 0);
  for (int i : kept) isKept[static_cast<size_t>(i)] = 1;
  for (size_t i = 0; i < s.size(); ++i) {
    const int surf = part.surfaceOfTriangle[s.triangles[i]];
    ++total[surf];
    keptBy[surf] += isKept[i];
  }
  for (size_t k = 0; k < total.size(); ++k)
    qInfo("    %-16s %s  kept %6zu of %6zu", part.surfaceNames[k].c_str(),
          part.surfaceIsExterior[k] ? "exterior" : "interior", keptBy[k], total[k]);
}

}  // namespace

class TestExteriorFilter : public QObject {
  Q_OBJECT
 private slots:
  void fixturesAreClosedAndOriented() {
    // Divergence theorem: sum of (centroid . n) * area / 3 is the enclosed volume for consistent normals.
    const auto volume = [](const Mesh& m) {
      double v = 0.0;
      for (size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& f = m.triangles[t];
        v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]])) / 6.0;
      }
      return v;
    };
    QVERIFY(std::abs(volume(hollowBox().mesh) - (0.1 * 0.1 * 0.1 - 0.06 * 0.06 * 0.06)) < 1e-12);
    const double housing = 0.1 * 0.08 * 0.06 - 0.09 * 0.07 * 0.05 + 0.03 * 0.03 * 0.04;
    QVERIFY(std::abs(volume(housingWithInsert().mesh) - housing) < 1e-12);
    // Cup: polygonal prisms, outer minus inner.
    const double poly = 0.5 * 96 * std::sin(2.0 * kPi / 96);
    const double cupVolume = poly * (0.04 * 0.04 * 0.1 - 0.034 * 0.034 * 0.092);
    QVERIFY2(std::abs(volume(cup().mesh) - cupVolume) < 1e-12,
             qPrintable(QString::number(volume(cup().mesh))));
  }

  void lineEjectionMatchesBruteForce_data() {
    QTest::addColumn<int>("part");
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("polar");
    QTest::addColumn<int>("azimuth");
    QTest::addColumn<double>("tol");
    QTest::newRow("hollow box, coarse grid, wide cones") << 0 << 3000 << 12 << 24 << 0.2;
    QTest::newRow("cup, default grid") << 1 << 3000 << 180 << 360 << 0.0087;
    QTest::newRow("mirror, odd grid") << 2 << 4000 << 37 << 53 << 0.03;
    QTest::newRow("bottle, fine grid, narrow cones") << 3 << 2000 << 300 << 500 << 0.002;
    QTest::newRow("mouse, few lines, near-max tolerance") << 4 << 2000 << 4 << 4 << 0.78;
  }
  void lineEjectionMatchesBruteForce() {
    QFETCH(int, part);
    QFETCH(int, n);
    QFETCH(int, polar);
    QFETCH(int, azimuth);
    QFETCH(double, tol);
    const Mesh m = part == 0   ? hollowBox().mesh
                   : part == 1 ? cup().mesh
                   : part == 2 ? makeMirrorHousing(48)
                   : part == 3 ? makeBottle(48)
                               : makeMouseShell(48);
    const SurfaceSamples s = sample(m, static_cast<size_t>(n), 17);
    ExteriorParams p;
    p.mode = ExteriorMode::kLineEjection;
    p.polarSteps = polar;
    p.azimuthSteps = azimuth;
    p.lineToleranceRad = tol;
    auto r = filterExterior(m, s, p);
    QVERIFY(r.ok());
    const std::vector<int> ref = bruteForceLineEjection(s, p);
    QCOMPARE(r->size(), ref.size());
    QVERIFY(*r == ref);
    QVERIFY(std::is_sorted(r->begin(), r->end()));
    QVERIFY(std::adjacent_find(r->begin(), r->end()) == r->end());
  }

  void lineEjectionMatchesBruteForceAtThePoles() {
    // Points straight above/below the centroid and in a ring just inside the first row of lines: the
    // cases where the azimuth window must open to the whole circle.
    Mesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    SurfaceSamples s;
    Rng rng(9);
    for (int i = 0; i < 3000; ++i) {
      const double theta = (i % 3 == 0)   ? 0.02 * rng.uniform()
                           : (i % 3 == 1) ? kPi - 0.02 * rng.uniform()
                                          : kPi * rng.uniform();
      const double phi = 2.0 * kPi * rng.uniform();
      const double r = 0.5 + rng.uniform();
      s.points.emplace_back(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                            r * std::cos(theta));
      s.triangles.push_back(0);
    }
    s.points.emplace_back(0, 0, 3.0);  // exactly on the axis (after the centroid shift it is near it)
    s.triangles.push_back(0);
    for (const double tol : {0.0087, 0.05, 0.3}) {
      ExteriorParams p;
      p.mode = ExteriorMode::kLineEjection;
      p.polarSteps = 90;
      p.azimuthSteps = 180;
      p.lineToleranceRad = tol;
      auto r = filterExterior(m, s, p);
      QVERIFY(r.ok());
      QVERIFY(*r == bruteForceLineEjection(s, p));
    }
  }

  void rayCastOnConvexDemoPartsKeepsEverything_data() {
    QTest::addColumn<int>("part");
    QTest::newRow("mirror") << 0;
    QTest::newRow("mouse") << 1;
    QTest::newRow("bottle") << 2;
  }
  void rayCastOnConvexDemoPartsKeepsEverything() {
    QFETCH(int, part);
    const Mesh m = part == 0 ? makeMirrorHousing() : part == 1 ? makeMouseShell() : makeBottle();
    const SurfaceSamples s = sample(m, 20000);
    ExteriorParams p;
    p.mode = ExteriorMode::kRayCast;
    auto r = filterExterior(m, s, p);
    QVERIFY(r.ok());
    QCOMPARE(r->size(), s.size());
    // Without precomputed normals the filter computes its own and agrees.
    Mesh bare = m;
    bare.faceNormals.clear();
    bare.vertexNormals.clear();
    auto r2 = filterExterior(bare, s, p);
    QVERIFY(r2.ok());
    QVERIFY(*r2 == *r);
  }

  void rayCastDropsEveryInteriorPoint() {
    for (const LabelledPart& part : {hollowBox(), housingWithInsert()}) {
      const SurfaceSamples s = sample(part.mesh, 20000);
      ExteriorParams p;
      p.mode = ExteriorMode::kRayCast;
      auto r = filterExterior(part.mesh, s, p);
      QVERIFY(r.ok());
      const Tally t = tally(part, s, *r, 0.0);
      QCOMPARE(t.interiorLeaked, size_t(0));
      QCOMPARE(t.exteriorDropped, size_t(0));  // the outside of a box is fully visible
    }
  }

  void rayCastKeepsTheCupsInside() {
    const LabelledPart part = cup();
    const SurfaceSamples s = sample(part.mesh, 20000);
    ExteriorParams p;
    p.mode = ExteriorMode::kRayCast;
    auto r = filterExterior(part.mesh, s, p);
    QVERIFY(r.ok());
    const Tally t = tally(part, s, *r, 0.0);
    printDroppedBySurface(part, s, *r);
    // The deepest corner of the inner wall sees the opening in ~5% of the hemisphere: with 64 stratified
    // rays a point there may still miss it. Allow a small loss, none of it outside the cup.
    QVERIFY2(t.exteriorDropped * 200 < t.n, qPrintable(QString::number(t.exteriorDropped)));
    for (size_t i = 0, j = 0; i < s.size(); ++i) {
      while (j < r->size() && static_cast<size_t>((*r)[j]) < i) ++j;
      const bool kept = j < r->size() && static_cast<size_t>((*r)[j]) == i;
      const int surf = part.surfaceOfTriangle[s.triangles[i]];
      if (surf <= 2) QVERIFY(kept);  // outer wall, bottom, rim
    }
  }

  void measureBothModes() {
    struct Named {
      const char* name;
      LabelledPart part;
    };
    const std::vector<Named> parts = {
        {"mirror", allExterior(makeMirrorHousing())}, {"mouse", allExterior(makeMouseShell())},
        {"bottle", allExterior(makeBottle())},        {"hollow box", hollowBox()},
        {"housing+insert", housingWithInsert()},      {"cup", cup()}};
    for (const size_t n : {size_t(10000), size_t(100000)}) {
      for (const auto& np : parts) {
        const SurfaceSamples s = sample(np.part.mesh, n);
        for (const ExteriorMode mode : {ExteriorMode::kLineEjection, ExteriorMode::kRayCast}) {
          ExteriorParams p;
          p.mode = mode;
          const Tally t = run(np.name, np.part, s, p);
          QCOMPARE(t.n, n);
          if (mode == ExteriorMode::kLineEjection) QVERIFY(t.kept <= size_t(p.polarSteps) * p.azimuthSteps);
        }
      }
    }
    for (const auto& np : parts) {
      QElapsedTimer timer;
      timer.start();
      auto caster = RayCaster::build(np.part.mesh);
      QVERIFY(caster.ok());
      qInfo("%-18s %7zu triangles, BVH build %.1f ms", np.name, np.part.mesh.triangles.size(),
            static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    }
    // Where line ejection fails, by sub-surface.
    for (const size_t n : {size_t(10000), size_t(100000)}) {
      for (const LabelledPart& part : {hollowBox(), cup()}) {
        const SurfaceSamples s = sample(part.mesh, n);
        ExteriorParams p;
        p.mode = ExteriorMode::kLineEjection;
        auto r = filterExterior(part.mesh, s, p);
        QVERIFY(r.ok());
        qInfo("line ejection, N = %zu, by sub-surface:", n);
        printDroppedBySurface(part, s, *r);
      }
    }
    // How many rays the cup's deep inner wall needs.
    const LabelledPart c = cup();
    const SurfaceSamples s = sample(c.mesh, 100000);
    for (const int rays : {1, 2, 4, 8, 16, 32, 64}) {
      ExteriorParams p;
      p.mode = ExteriorMode::kRayCast;
      p.raysPerPoint = rays;
      auto r = filterExterior(c.mesh, s, p);
      QVERIFY(r.ok());
      qInfo("cup, ray cast, %2d rays/point: %zu of %zu exterior points dropped", rays, s.size() - r->size(),
            s.size());
    }
  }

  void deterministicForASeed() {
    const LabelledPart part = cup(48);
    const SurfaceSamples s = sample(part.mesh, 8000);
    for (const ExteriorMode mode : {ExteriorMode::kLineEjection, ExteriorMode::kRayCast}) {
      ExteriorParams p;
      p.mode = mode;
      p.raysPerPoint = 4;  // few rays: the random directions decide many deep inner-wall points
      p.seed = 42;
      auto a = filterExterior(part.mesh, s, p);
      auto b = filterExterior(part.mesh, s, p);
      QVERIFY(a.ok() && b.ok());
      QVERIFY(*a == *b);
      if (mode == ExteriorMode::kRayCast) {
        // The seed does steer the directions: another seed decides some deep inner-wall points otherwise.
        p.seed = 43;
        auto other = filterExterior(part.mesh, s, p);
        QVERIFY(other.ok());
        QVERIFY(*other != *a);
      }
    }
  }

  void badParameters() {
    const LabelledPart part = hollowBox();
    const SurfaceSamples s = sample(part.mesh, 500);
    const auto code = [&](const ExteriorParams& p, const SurfaceSamples& ss) {
      auto r = filterExterior(part.mesh, ss, p);
      return r.ok() ? ErrorCode::kInternal : r.error().code;
    };
    ExteriorParams le;
    le.mode = ExteriorMode::kLineEjection;
    QVERIFY(filterExterior(part.mesh, s, le).ok());
    for (const auto& edit : std::vector<std::function<void(ExteriorParams&)>>{
             [](ExteriorParams& p) { p.polarSteps = 3; }, [](ExteriorParams& p) { p.azimuthSteps = 3; },
             [](ExteriorParams& p) { p.polarSteps = -10; },
             [](ExteriorParams& p) { p.lineToleranceRad = 0.0; },
             [](ExteriorParams& p) { p.lineToleranceRad = -0.1; },
             [](ExteriorParams& p) { p.lineToleranceRad = kPi / 4; },
             [](ExteriorParams& p) { p.lineToleranceRad = std::nan(""); },
             [](ExteriorParams& p) { p.polarSteps = 100000; }}) {
      ExteriorParams p = le;
      edit(p);
      QCOMPARE(code(p, s), ErrorCode::kInvalidArgument);
    }
    ExteriorParams rc;
    rc.mode = ExteriorMode::kRayCast;
    QVERIFY(filterExterior(part.mesh, s, rc).ok());
    rc.raysPerPoint = 0;
    QCOMPARE(code(rc, s), ErrorCode::kInvalidArgument);
    rc.raysPerPoint = 64;
    ExteriorParams badMode;
    badMode.mode = static_cast<ExteriorMode>(7);
    QCOMPARE(code(badMode, s), ErrorCode::kInvalidArgument);

    for (const ExteriorParams& p : {le, rc}) {
      SurfaceSamples mismatched = s;
      mismatched.triangles.pop_back();
      QCOMPARE(code(p, mismatched), ErrorCode::kInvalidArgument);
      SurfaceSamples outOfRange = s;
      outOfRange.triangles[7] = static_cast<int>(part.mesh.triangles.size());
      QCOMPARE(code(p, outOfRange), ErrorCode::kInvalidArgument);
      outOfRange.triangles[7] = -1;
      QCOMPARE(code(p, outOfRange), ErrorCode::kInvalidArgument);
      SurfaceSamples notFinite = s;
      notFinite.points[3].x() = std::nan("");
      QCOMPARE(code(p, notFinite), ErrorCode::kInvalidArgument);
      QCOMPARE(code(p, SurfaceSamples{}), ErrorCode::kEmpty);
    }
  }

  void nothingKeptIsEmpty() {
    // Only cavity points: no ray escapes.
    const LabelledPart part = hollowBox();
    const SurfaceSamples all = sample(part.mesh, 2000);
    SurfaceSamples inner;
    for (size_t i = 0; i < all.size(); ++i)
      if (part.surfaceOfTriangle[all.triangles[i]] == 1) {
        inner.points.push_back(all.points[i]);
        inner.triangles.push_back(all.triangles[i]);
      }
    QVERIFY(inner.size() > 100);
    ExteriorParams p;
    p.mode = ExteriorMode::kRayCast;
    auto r = filterExterior(part.mesh, inner, p);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kEmpty);
  }

  void cancelled() {
    const LabelledPart part = hollowBox();
    const SurfaceSamples s = sample(part.mesh, 5000);
    for (const ExteriorMode mode : {ExteriorMode::kLineEjection, ExteriorMode::kRayCast}) {
      JobContext job;
      job.cancel();
      ExteriorParams p;
      p.mode = mode;
      auto r = filterExterior(part.mesh, s, p, &job);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kCancelled);
    }
  }

  void cancelledWhileRunning() {
    // Cancel from the progress callback once the rays are under way; the workers must stop early.
    const LabelledPart part = hollowBox();
    const SurfaceSamples s = sample(part.mesh, 200000);
    auto token = std::make_shared<CancelToken>();
    double lastFraction = 0.0;
    JobContext job(
        [&](double f, const std::string&) {
          lastFraction = f;
          if (f > 0.1) token->cancel();
        },
        token);
    ExteriorParams p;
    p.mode = ExteriorMode::kRayCast;
    p.raysPerPoint = 256;
    QElapsedTimer timer;
    timer.start();
    auto r = filterExterior(part.mesh, s, p, &job);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCancelled);
    QVERIFY(lastFraction < 1.0);
    qInfo("cancelled at %.2f after %lld ms", lastFraction, static_cast<long long>(timer.elapsed()));
  }

  void reportsProgress() {
    const LabelledPart part = hollowBox();
    const SurfaceSamples s = sample(part.mesh, 20000);
    for (const ExteriorMode mode : {ExteriorMode::kLineEjection, ExteriorMode::kRayCast}) {
      std::vector<double> fractions;
      JobContext job([&](double f, const std::string& stage) {
        QCOMPARE(stage, std::string("exterior filter"));
        fractions.push_back(f);
      });
      ExteriorParams p;
      p.mode = mode;
      auto r = filterExterior(part.mesh, s, p, &job);
      QVERIFY(r.ok());
      QVERIFY(!fractions.empty());
      QCOMPARE(fractions.back(), 1.0);
      QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    }
  }
};

QTEST_GUILESS_MAIN(TestExteriorFilter)
#include "tst_exterior_filter.moc"
