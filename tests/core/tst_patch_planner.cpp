// Adaptive-ROI patches: completeness (eq. 6), normal similarity (eq. 7), poses (eq. 10), ROI and line rate.
#include <QtTest>
#include <cmath>

#include "core/mesh/demo_parts.h"
#include "core/planning/patch_planner.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

namespace {

struct Cloud {
  std::vector<Eigen::Vector3d> points, normals;
};

// Samples a mesh and takes the exact face normal of each point's triangle.
Cloud sampleWithFaceNormals(const Mesh& mesh, size_t n, uint64_t seed = 3) {
  SamplingParams sp;
  sp.count = n;
  sp.seed = seed;
  auto s = sampleSurface(mesh, sp);
  Cloud c;
  c.points = s->points;
  for (int t : s->triangles) c.normals.push_back(mesh.faceNormals[t]);
  return c;
}

// Regions by the nearest of 26 grid directions: not a gamma guarantee, but patches must fit beta regardless.
Segmentation binByDirection(const std::vector<Eigen::Vector3d>& normals) {
  std::vector<Eigen::Vector3d> dirs;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) dirs.push_back(Eigen::Vector3d(x, y, z).normalized());
  Segmentation s;
  std::vector<int> map(dirs.size(), -1);
  for (const auto& n : normals) {
    int best = 0;
    for (size_t d = 1; d < dirs.size(); ++d)
      if (n.dot(dirs[d]) > n.dot(dirs[best])) best = static_cast<int>(d);
    if (map[best] < 0) {
      map[best] = static_cast<int>(s.meanNormals.size());
      s.meanNormals.push_back(Eigen::Vector3d::Zero());
      s.sizes.push_back(0);
      s.maxAngleRad.push_back(0);
    }
    s.labels.push_back(map[best]);
    s.meanNormals[map[best]] += n;
    ++s.sizes[map[best]];
  }
  for (auto& m : s.meanNormals) m.normalize();
  return s;
}

void checkPatches(const std::vector<Patch>& patches, const Cloud& c, const PatchPlanParams& p) {
  const double w = p.optics.workingDistanceM;
  std::vector<int> seen(c.points.size(), 0);
  for (const auto& patch : patches) {
    QVERIFY(!patch.points.empty());
    QVERIFY2(patchFitRatio(patch, c.points, c.normals, p) <= 1.0 + 1e-9,
             qPrintable(QString::number(patchFitRatio(patch, c.points, c.normals, p))));
    QVERIFY(patch.maxAngleRad < p.betaRad);
    QVERIFY(patch.widthM <= p.optics.fieldOfViewM() + 1e-12);
    QVERIFY(patch.depthM <= p.optics.depthOfViewM() + 1e-12);
    QVERIFY(patch.lengthM <= p.maxScanLengthM + 1e-12);
    for (const auto* T : {&patch.T_part_cameraStart, &patch.T_part_cameraEnd, &patch.T_part_patch}) {
      const Eigen::Matrix3d R = T->linear();
      QVERIFY((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9);
      QVERIFY(std::abs(R.determinant() - 1.0) < 1e-9);
    }
    // The camera looks at the patch along -normal from the working distance, and travels along the patch x.
    const Eigen::Vector3d view = patch.T_part_cameraStart.linear().col(2);
    QVERIFY((view + patch.normal).norm() < 1e-9);
    const Eigen::Vector3d toFocal = patch.T_part_patch.translation() - patch.T_part_cameraStart.translation();
    QVERIFY(std::abs(toFocal.norm() - w) < 1e-9);
    QVERIFY((toFocal.normalized() - view).norm() < 1e-9);
    const Eigen::Vector3d travel =
        patch.T_part_cameraEnd.translation() - patch.T_part_cameraStart.translation();
    QVERIFY(std::abs(travel.norm() - patch.lengthM) < 1e-9);
    if (patch.lengthM > 0) QVERIFY((travel.normalized() - patch.T_part_patch.linear().col(0)).norm() < 1e-9);
    QVERIFY(std::abs(patch.lineRateHz - p.optics.lineRateHz(p.speedMps)) < 1e-9);
    QVERIFY(patch.roiWidthPx > 0 && patch.roiWidthPx <= p.optics.pixels && patch.roiWidthPx % 8 == 0);
    QVERIFY(patch.roiOffsetPx >= 0 && patch.roiOffsetPx + patch.roiWidthPx <= p.optics.pixels);
    QCOMPARE(patch.roiOffsetPx % 8, 0);  // GigE cameras take offsets in steps of 8 px
    QVERIFY(patch.roiWidthPx * p.optics.pixelFootprintM() >= patch.widthM);
    for (int i : patch.points) ++seen[i];
  }
  for (size_t i = 0; i < seen.size(); ++i) QVERIFY2(seen[i] >= 1, "every planning point lies in a patch");
}

}  // namespace

class TestPatchPlanner : public QObject {
  Q_OBJECT
 private slots:
  void flatPlate() {
    Mesh plate;
    plate.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.04, 0}, {0, 0.04, 0}};
    plate.triangles = {{0, 1, 2}, {0, 2, 3}};
    plate.computeNormals();
    const Cloud c = sampleWithFaceNormals(plate, 20000);
    Segmentation one;
    one.labels.assign(c.points.size(), 0);
    one.meanNormals = {Eigen::Vector3d::UnitZ()};
    one.sizes = {static_cast<int>(c.points.size())};
    one.maxAngleRad = {0};
    PatchPlanParams p;
    auto patches = planPatches(c.points, c.normals, one, p);
    QVERIFY(patches.ok());
    // 40 mm across with a 14.07 mm line and 5% overlap on each side: ceil(40 / 12.66) = 4 passes along x.
    QCOMPARE(patches->size(), size_t(4));
    checkPatches(*patches, c, p);
    for (const auto& patch : *patches) {
      QVERIFY(std::abs(patch.T_part_patch.linear().col(0).x()) > 0.999);  // travel along the 100 mm side
      QVERIFY(patch.lengthM > 0.099);
    }
  }
  void mirrorFitsEverywhere() {
    const Mesh mirror = makeMirrorHousing(64);
    const Cloud c = sampleWithFaceNormals(mirror, 6000);
    const Segmentation s = binByDirection(c.normals);
    PatchPlanParams p;  // f/16: V_D = 0.29 mm
    auto patches = planPatches(c.points, c.normals, s, p);
    QVERIFY(patches.ok());
    checkPatches(*patches, c, p);
    qInfo("mirror, 6000 points, f/16: %zu patches", patches->size());
    p.paperUniformSplit = true;
    PatchPlanStats stats;
    auto paper = planPatches(c.points, c.normals, s, p, nullptr, &stats);
    QVERIFY(paper.ok());
    checkPatches(*paper, c, p);
    qInfo("paper uniform split: %zu patches, %d regions uniform, %d fell back", paper->size(),
          stats.uniformSplitRegions, stats.fallbackRegions);
  }
  void papersDepthOfViewStillCompletes() {
    const Mesh bottle = makeBottle(48);
    const Cloud c = sampleWithFaceNormals(bottle, 3000);
    const Segmentation s = binByDirection(c.normals);
    PatchPlanParams p;
    p.optics.fNumber = 1.8;  // V_D = 0.033 mm: many small patches, but every one fits
    auto patches = planPatches(c.points, c.normals, s, p);
    QVERIFY(patches.ok());
    checkPatches(*patches, c, p);
    qInfo("bottle, 3000 points, paper optics: %zu patches", patches->size());
  }
  void shortestEdgeMode() {
    const Cloud c = sampleWithFaceNormals(makeMouseShell(48), 3000);
    const Segmentation s = binByDirection(c.normals);
    PatchPlanParams p;
    p.direction = ScanDirection::kPaperShortestEdge;
    auto patches = planPatches(c.points, c.normals, s, p);
    QVERIFY(patches.ok());
    checkPatches(*patches, c, p);
  }
  void borderOverlap() {
    // Every pass reaches half a sample spacing beyond its cell (within V_F and V_L); 0 turns it off. The
    // points and the fit (eqs. 6 and 7) are the same either way.
    const Mesh m = makeMirrorHousing(32);
    const Cloud c = sampleWithFaceNormals(m, 4000);
    const Segmentation s = binByDirection(c.normals);
    PatchPlanParams p;
    p.sampleSpacingM = std::sqrt(m.area() / 4000.0);
    auto grown = planPatches(c.points, c.normals, s, p);
    p.borderOverlapM = 0.0;
    auto bare = planPatches(c.points, c.normals, s, p);
    QVERIFY(grown.ok() && bare.ok());
    QCOMPARE(grown->size(), bare->size());
    const double o = 0.5 * p.sampleSpacingM;
    const double usable = (p.optics.pixels - 2) * p.optics.pixelFootprintM();
    for (size_t k = 0; k < grown->size(); ++k) {
      const Patch &g = (*grown)[k], &b = (*bare)[k];
      QVERIFY(g.points == b.points);
      QVERIFY(patchFitRatio(g, c.points, c.normals, p) <= 1.0 + 1e-9);
      QVERIFY(std::abs(g.lengthM - std::min(b.lengthM + 2.0 * o, p.maxScanLengthM)) < 1e-9);
      QVERIFY(std::abs(g.widthM - std::max(b.widthM, std::min(b.widthM + 2.0 * o, usable))) < 1e-9);
      QVERIFY(g.roiWidthPx * p.optics.pixelFootprintM() >= g.widthM);
    }
    checkPatches(*grown, c, p);
  }
  void badParameters() {
    const Cloud c = sampleWithFaceNormals(makeMouseShell(32), 500);
    const Segmentation s = binByDirection(c.normals);
    PatchPlanParams p;
    p.betaRad = 0;
    QCOMPARE(planPatches(c.points, c.normals, s, p).error().code, ErrorCode::kInvalidArgument);
    p = PatchPlanParams{};
    p.betaRad = M_PI / 2;
    QVERIFY(!planPatches(c.points, c.normals, s, p).ok());
    p = PatchPlanParams{};
    p.optics.focalLengthM = -1;
    QVERIFY(!planPatches(c.points, c.normals, s, p).ok());
    p = PatchPlanParams{};
    p.speedMps = 0;
    QVERIFY(!planPatches(c.points, c.normals, s, p).ok());
    Segmentation bad = s;
    bad.labels.pop_back();
    QVERIFY(!planPatches(c.points, c.normals, bad, PatchPlanParams{}).ok());
    JobContext job;
    job.cancel();
    QCOMPARE(planPatches(c.points, c.normals, s, PatchPlanParams{}, &job).error().code,
             ErrorCode::kCancelled);
  }
};

QTEST_GUILESS_MAIN(TestPatchPlanner)
#include "tst_patch_planner.moc"
