// Area coverage judged on the mesh: pieces wholly inside one pass count, the rest is located and explained;
// sharp-edge pieces need a pass per normal; earlier figures are reused only where valid; bad input errors.
#include <QtTest>
#include <cmath>
#include <limits>

#include "core/geometry/ray_caster.h"
#include "core/mesh/demo_parts.h"
#include "core/planning/surface_coverage.h"

using namespace specscan::core;

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

// A flat rectangle [x0, x1] x [y0, y1] at height z, two triangles, facing +z.
Mesh plate(double x0, double x1, double y0, double y1, double z = 0.0) {
  Mesh m;
  m.vertices = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.computeNormals();
  return m;
}

// The same as a grid of 1 mm squares (nx x ny), from the origin, at z = 0.
Mesh gridPlate(int nx, int ny) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.vertices.push_back({i * 1e-3, j * 1e-3 - 0.5e-3 * ny, 0.0});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  m.computeNormals();
  return m;
}

// An axis-aligned box of half size h around c, outward triangles.
void addBox(Mesh& m, const Eigen::Vector3d& c, double h) {
  const int b = static_cast<int>(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(c + h * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({b + t[0], b + t[1], b + t[2]});
}

std::vector<SurfacePiece> wholeMesh(const Mesh& m) {
  std::vector<SurfacePiece> out;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    SurfacePiece p;
    for (int k = 0; k < 3; ++k) {
      p.corners[k] = m.vertices[m.triangles[t][k]];
      p.normals[k] = m.vertexNormals[m.triangles[t][k]];
    }
    p.triangle = static_cast<int>(t);
    out.push_back(p);
  }
  return out;
}

// A pass starting at `origin`, travelling along `travel`, looking along -axis, `length` long and `widthM`
// wide.
Patch pass(const Eigen::Vector3d& origin, const Eigen::Vector3d& travel, const Eigen::Vector3d& axis,
           double length, double widthM, const PatchPlanParams& pp) {
  Patch p;
  Eigen::Matrix3d R;
  R.col(2) = axis.normalized();
  R.col(0) = (travel - travel.dot(R.col(2)) * R.col(2)).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  p.T_part_patch = Eigen::Isometry3d::Identity();
  p.T_part_patch.linear() = R;
  p.T_part_patch.translation() = origin;
  p.normal = R.col(2);
  p.lengthM = length;
  p.roiWidthPx = static_cast<int>(std::ceil(widthM / pp.optics.pixelFootprintM()));
  p.widthM = p.roiWidthPx * pp.optics.pixelFootprintM();
  return p;
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kZ = Eigen::Vector3d::UnitZ();

}  // namespace

class TestSurfaceCoverage : public QObject {
  Q_OBJECT
 private slots:
  void pieceInsideOnePassIsCovered() {
    const PatchPlanParams pp;
    const Mesh m = plate(0, 10 * kMm, -4 * kMm, 4 * kMm);
    const std::vector<Patch> passes = {pass({0, 0, 0}, kX, kZ, 10 * kMm, 9 * kMm, pp)};
    auto c = measureAreaCoverage(m, wholeMesh(m), passes, pp, 0.1 * kMm);
    QVERIFY(c.ok());
    QCOMPARE(c->fraction, 1.0);
    QVERIFY(c->uncovered.empty());
    QCOMPARE(c->pieces, size_t(2));  // judged whole, never split
    QVERIFY(std::abs(c->exteriorAreaM2 - 80e-6) < 1e-12);
  }
  void halfOutsideIsLocatedAndBounded() {
    const PatchPlanParams pp;
    const Mesh m = plate(0, 10 * kMm, -4 * kMm, 4 * kMm);
    const std::vector<Patch> passes = {pass({0, 0, 0}, kX, kZ, 5 * kMm, 9 * kMm, pp)};
    const double res = 0.1 * kMm;
    auto c = measureAreaCoverage(m, wholeMesh(m), passes, pp, res);
    QVERIFY(c.ok());
    // A lower bound of the true half, short of it by at most the leaves along the 8 mm border.
    QVERIFY(c->coveredAreaM2 <= 40e-6 + 1e-15);
    QVERIFY(c->coveredAreaM2 >= 40e-6 - 8 * kMm * res);
    QVERIFY(std::abs(c->coveredAreaM2 + c->uncoveredAreaM2 - c->exteriorAreaM2) < 1e-15);
    // Every uncovered leaf is beyond the pass or on its end line, small, and its reason adds up.
    for (const UncoveredPiece& u : c->uncovered) {
      QVERIFY(u.piece.centroid().x() > 5 * kMm - res);
      QVERIFY(u.areaM2 <= 0.5 * res * res + 1e-18 || u.gap == PieceGap::kOutside);
    }
    QVERIFY(c->outsideAreaM2 > 39e-6);
    QVERIFY(std::abs(c->outsideAreaM2 + c->outOfFocusAreaM2 + c->tooObliqueAreaM2 + c->straddlingAreaM2 -
                     c->uncoveredAreaM2) < 1e-15);
  }
  void outOfFocusAndTooOblique() {
    const PatchPlanParams pp;
    const double half = 0.5 * pp.optics.depthOfViewM();
    {  // the plate lies twice the half depth of view above the focal plane
      const Mesh m = plate(0, 10 * kMm, -4 * kMm, 4 * kMm, 2 * half);
      auto c = measureAreaCoverage(m, wholeMesh(m), {pass({0, 0, 0}, kX, kZ, 10 * kMm, 9 * kMm, pp)}, pp,
                                   0.2 * kMm);
      QVERIFY(c.ok());
      QCOMPARE(c->fraction, 0.0);
      QVERIFY(std::abs(c->outOfFocusAreaM2 - c->exteriorAreaM2) < 1e-15);
    }
    {  // the pass axis leans 15 degrees from the plate's normal (beta 10)
      const Mesh m = plate(0, 4 * kMm, -2 * kMm, 2 * kMm);
      const Eigen::Vector3d axis = Eigen::AngleAxisd(15 * kDeg, kX) * kZ;
      auto c = measureAreaCoverage(m, wholeMesh(m), {pass({0, 0, 0}, kX, axis, 4 * kMm, 9 * kMm, pp)}, pp,
                                   0.2 * kMm);
      QVERIFY(c.ok());
      QCOMPARE(c->fraction, 0.0);
      // Inside the slab only near the axis line (the plate is tilted in the pass frame): the rest is out of
      // focus, the centre line too oblique.
      QVERIFY(c->tooObliqueAreaM2 > 0.0);
      QVERIFY(std::abs(c->tooObliqueAreaM2 + c->outOfFocusAreaM2 - c->exteriorAreaM2) < 1e-15);
    }
  }
  void passBordersNeedOverlap() {
    const PatchPlanParams pp;
    const Mesh m = plate(0, 10 * kMm, -4 * kMm, 4 * kMm);
    const double res = 0.1 * kMm;
    // Two passes meeting exactly at x = 4.3 mm (off the pieces' split lines): the leaves across the line
    // straddle both, none holds them.
    const std::vector<Patch> abutting = {pass({0, 0, 0}, kX, kZ, 4.3 * kMm, 9 * kMm, pp),
                                         pass({4.3 * kMm, 0, 0}, kX, kZ, 5.7 * kMm, 9 * kMm, pp)};
    auto c = measureAreaCoverage(m, wholeMesh(m), abutting, pp, res);
    QVERIFY(c.ok());
    QVERIFY(c->fraction < 1.0);
    QVERIFY(c->straddlingAreaM2 > 0.0);
    QVERIFY(c->uncoveredAreaM2 <= 8 * kMm * 2 * res);
    // Overlapping by a resolution: all of it provably seen.
    const std::vector<Patch> overlapping = {
        pass({0, 0, 0}, kX, kZ, 4.3 * kMm + res, 9 * kMm, pp),
        pass({4.3 * kMm - res, 0, 0}, kX, kZ, 5.7 * kMm + res, 9 * kMm, pp)};
    auto d = measureAreaCoverage(m, wholeMesh(m), overlapping, pp, res);
    QVERIFY(d.ok());
    QCOMPARE(d->fraction, 1.0);
  }
  void sharpEdgePieceNeedsAPassPerNormal() {
    // A thin sliver (1 mm x 0.05 mm) facing +z whose vertex-normal blends lean 55, 55 and 65 degrees towards
    // +y: the blend holds where it leans under 60 degrees, the face normal elsewhere (SurfacePiece::normals).
    // A pass facing it and one leaning 60 degrees both hold its corners in their slabs; it takes both.
    const PatchPlanParams pp;
    const Mesh m = plate(0, 1 * kMm, 0, 1 * kMm);
    const auto lean = [](double deg) { return Eigen::AngleAxisd(-deg * kDeg, kX) * kZ; };
    SurfacePiece p;
    p.corners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(kMm, 0, 0),
                 Eigen::Vector3d(0.5 * kMm, 0.05 * kMm, 0)};
    p.normals = {lean(55), lean(55), lean(65)};
    p.triangle = 0;
    const Patch faceOn = pass({-kMm, 0.5 * kMm, 0}, kX, kZ, 3 * kMm, 3 * kMm, pp);
    const Patch leaning = pass({-kMm, 0, 0}, kX, lean(60), 3 * kMm, 3 * kMm, pp);
    const double res = 2 * kMm;  // the piece is a leaf
    auto faceOnly = measureAreaCoverage(m, {p}, {faceOn}, pp, res);
    auto leanOnly = measureAreaCoverage(m, {p}, {leaning}, pp, res);
    auto both = measureAreaCoverage(m, {p}, {faceOn, leaning}, pp, res);
    QVERIFY(faceOnly.ok() && leanOnly.ok() && both.ok());
    QCOMPARE(faceOnly->fraction, 0.0);
    QCOMPARE(leanOnly->fraction, 0.0);
    QCOMPARE(both->fraction, 1.0);
  }
  void reusesOnlyWhatStaysValid() {
    const PatchPlanParams pp;
    const Mesh m = gridPlate(10, 8);
    const std::vector<SurfacePiece> pieces = wholeMesh(m);
    std::vector<Patch> passes = {pass({0, 0, 0}, kX, kZ, 4.3 * kMm, 9 * kMm, pp)};
    auto first = measureAreaCoverage(m, pieces, passes, pp, 0.2 * kMm);
    QVERIFY(first.ok());
    QVERIFY(first->fraction > 0.0 && first->fraction < 1.0);
    passes.push_back(pass({4.2 * kMm, 0, 0}, kX, kZ, 3 * kMm, 9 * kMm, pp));
    auto fresh = measureAreaCoverage(m, pieces, passes, pp, 0.2 * kMm);
    auto reused = measureAreaCoverage(m, pieces, passes, pp, 0.2 * kMm, nullptr, &*first);
    QVERIFY(fresh.ok() && reused.ok());
    QVERIFY(fresh->coveredAreaM2 > first->coveredAreaM2);
    QVERIFY(std::abs(fresh->coveredAreaM2 - reused->coveredAreaM2) < 1e-12);
    QCOMPARE(fresh->uncovered.size(), reused->uncovered.size());
    QVERIFY(reused->pieces < fresh->pieces);
    // Deterministic: the same call gives the same leaves in the same order.
    auto again = measureAreaCoverage(m, pieces, passes, pp, 0.2 * kMm);
    QVERIFY(again.ok());
    QCOMPARE(again->uncovered.size(), fresh->uncovered.size());
    for (size_t k = 0; k < fresh->uncovered.size(); ++k)
      QVERIFY(again->uncovered[k].piece.corners == fresh->uncovered[k].piece.corners);
  }
  void exteriorSurfaceDropsInsideAndTable() {
    Mesh m;
    addBox(m, {0, 0, 10 * kMm}, 10 * kMm);  // rests on z = 0
    addBox(m, {0, 0, 10 * kMm}, 3 * kMm);   // a cavity wall inside it
    m.computeNormals();
    auto s = exteriorSurface(m, ExteriorParams{}, 0.5 * kMm);
    QVERIFY(s.ok());
    double area = 0.0;
    for (const SurfacePiece& p : *s) {
      QVERIFY(p.triangle < 12);  // only the outer box
      area += p.area();
    }
    // Five faces of 20 x 20 mm (the bottom rests on the table).
    QVERIFY(std::abs(area - 5 * 400e-6) < 1e-12);
  }
  void hiddenPiecesAreNotVisible() {
    // A plate with a roof 5 mm above it (inside the working distance): the uncovered plate cannot be seen.
    const PatchPlanParams pp;
    Mesh m = plate(0, 4 * kMm, 0, 4 * kMm);
    const Mesh roof = plate(-2 * kMm, 6 * kMm, -2 * kMm, 6 * kMm, 5 * kMm);
    m.vertices.insert(m.vertices.end(), roof.vertices.begin(), roof.vertices.end());
    for (auto t : roof.triangles) m.triangles.push_back({t[0] + 4, t[2] + 4, t[1] + 4});
    m.computeNormals();
    auto caster = RayCaster::build(m);
    QVERIFY(caster.ok());
    std::vector<SurfacePiece> base = wholeMesh(m);
    base.resize(2);  // the plate
    auto c = measureAreaCoverage(m, base, {}, pp, 1 * kMm);
    QVERIFY(c.ok());
    QCOMPARE(c->fraction, 0.0);
    classifyAreaVisibility(*caster, m, pp.optics.workingDistanceM, 1e-6, *c);
    QVERIFY(std::abs(c->notVisibleAreaM2 - c->uncoveredAreaM2) < 1e-15);
    QCOMPARE(c->coverableFraction, 1.0);  // nothing the method can cover is left
    for (const UncoveredPiece& u : c->uncovered) QVERIFY(!u.visible);
  }
  void badInputIsRefused() {
    const PatchPlanParams pp;
    const Mesh m = plate(0, kMm, 0, kMm);
    for (double res : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
      auto c = measureAreaCoverage(m, wholeMesh(m), {}, pp, res);
      QVERIFY(!c.ok());
      QCOMPARE(c.error().code, ErrorCode::kInvalidArgument);
      QVERIFY(c.error().message.find("resolution") != std::string::npos);
    }
    std::vector<SurfacePiece> bad = wholeMesh(m);
    bad[1].triangle = 7;
    auto c = measureAreaCoverage(m, bad, {}, pp, kMm);
    QVERIFY(!c.ok());
    QVERIFY(c.error().message.find("triangle 7") != std::string::npos);
    Mesh noNormals = m;
    noNormals.faceNormals.clear();
    QVERIFY(!measureAreaCoverage(noNormals, wholeMesh(m), {}, pp, kMm).ok());
    QVERIFY(!exteriorSurface(noNormals, ExteriorParams{}, 0.0).ok());
    auto tol = exteriorSurface(m, ExteriorParams{}, -1.0);
    QVERIFY(!tol.ok());
    QVERIFY(tol.error().message.find("table") != std::string::npos);
    // Nothing to judge: all of nothing is covered.
    auto none = measureAreaCoverage(m, {}, {}, pp, kMm);
    QVERIFY(none.ok());
    QCOMPARE(none->fraction, 1.0);
  }
  void cancels() {
    const PatchPlanParams pp;
    const Mesh m = makeMouseShell(24);
    JobContext job;
    job.cancel();
    auto c = measureAreaCoverage(m, wholeMesh(m), {}, pp, 0.05 * kMm, &job);
    QVERIFY(!c.ok());
    QCOMPARE(c.error().code, ErrorCode::kCancelled);
  }
};

QTEST_GUILESS_MAIN(TestSurfaceCoverage)
#include "tst_surface_coverage.moc"
