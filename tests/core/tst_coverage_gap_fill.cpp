// Coverage gap fill: every gap point is covered by the added passes, which satisfy eqs. 6 and 7; the new
// regions keep the gamma bound; deterministic; bad input is refused with a clear error.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/mesh/demo_parts.h"
#include "core/planning/coverage.h"
#include "core/planning/exterior_filter.h"
#include "core/planning/gap_fill.h"
#include "core/planning/normal_estimator.h"
#include "core/planning/point_grid.h"
#include "core/planning/scan_plan.h"
#include "core/planning/surface_sampler.h"

using namespace specscan::core;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Cloud {
  std::vector<Eigen::Vector3d> points, normals;
};

// Samples a mesh with each point's exact face normal.
Cloud sample(const Mesh& mesh, size_t n, uint64_t seed) {
  SamplingParams sp;
  sp.count = n;
  sp.seed = seed;
  auto s = sampleSurface(mesh, sp);
  Cloud c;
  c.points = s->points;
  for (int t : s->triangles) c.normals.push_back(mesh.faceNormals[t]);
  return c;
}

PatchPlanParams practicalPatches(double spacing) {
  PatchPlanParams p;  // f/16 default optics
  p.sampleSpacingM = spacing;
  return p;
}

// An empty planning cloud with no regions: the gap fill alone must plan everything it is given.
struct Plan {
  std::vector<Eigen::Vector3d> points, normals;
  Segmentation regions;
  std::vector<Patch> patches;
};

}  // namespace

class TestCoverageGapFill : public QObject {
  Q_OBJECT
 private slots:
  void everyGapIsCovered() {
    const Mesh m = makeBottle(48);
    const Cloud check = sample(m, 20000, 11);
    // Every other point of the upper half is a gap.
    std::vector<int> gaps;
    for (size_t i = 0; i < check.points.size(); i += 2)
      if (check.points[i].z() > 0.05) gaps.push_back(static_cast<int>(i));
    QVERIFY(gaps.size() > 1000);
    const double spacing = std::sqrt(m.area() / 5000.0);
    const PatchPlanParams pp = practicalPatches(spacing);
    Plan plan;
    auto stats = fillCoverageGaps(check.points, check.normals, gaps, 20 * kDeg, 2.0 * spacing, pp,
                                  plan.points, plan.normals, plan.regions, plan.patches);
    QVERIFY2(stats.ok(), stats.ok() ? "" : stats.error().toString().c_str());
    QCOMPARE(stats->gaps, gaps.size());
    QCOMPARE(stats->patches, plan.patches.size());
    QCOMPARE(stats->clusters, plan.regions.regionCount());
    QCOMPARE(stats->points, plan.points.size());
    QVERIFY(stats->points >= gaps.size());
    qInfo("bottle: %zu gaps -> %zu clusters, %zu passes over %zu points", stats->gaps, stats->clusters,
          stats->patches, stats->points);
    // Eqs. 6 and 7 on every added pass; every point within gamma (and beta) of its region's mean normal.
    for (const Patch& p : plan.patches) {
      QVERIFY(!p.points.empty());
      QVERIFY2(patchFitRatio(p, plan.points, plan.normals, pp) <= 1.0 + 1e-9,
               qPrintable(QString::number(patchFitRatio(p, plan.points, plan.normals, pp))));
      QVERIFY(p.maxAngleRad < pp.betaRad);
      QVERIFY(p.region >= 0 && p.region < static_cast<int>(plan.regions.regionCount()));
    }
    QCOMPARE(plan.regions.labels.size(), plan.points.size());
    for (size_t i = 0; i < plan.points.size(); ++i) {
      const int r = plan.regions.labels[i];
      QVERIFY(std::acos(std::clamp(plan.normals[i].dot(plan.regions.meanNormals[r]), -1.0, 1.0)) <
              pp.betaRad);
    }
    // The gap points themselves are covered now.
    std::vector<Eigen::Vector3d> gp, gn;
    for (int g : gaps) {
      gp.push_back(check.points[g]);
      gn.push_back(check.normals[g]);
    }
    auto cov = measureCoverage(gp, gn, plan.patches, pp);
    QVERIFY(cov.ok());
    QCOMPARE(cov->fraction, 1.0);
  }

  void appendsToAnExistingPlan() {
    const Mesh m = makeMouseShell(32);
    const Cloud check = sample(m, 8000, 5);
    const double spacing = std::sqrt(m.area() / 2000.0);
    const PatchPlanParams pp = practicalPatches(spacing);
    Plan plan;
    plan.points = {Eigen::Vector3d(0, 0, 1)};
    plan.normals = {Eigen::Vector3d(0, 0, 1)};
    plan.regions.labels = {0};
    plan.regions.meanNormals = {Eigen::Vector3d(0, 0, 1)};
    plan.regions.maxAngleRad = {0.0};
    plan.regions.sizes = {1};
    plan.patches.resize(1);
    plan.patches[0].region = 0;
    plan.patches[0].points = {0};
    const std::vector<int> gaps = {7, 3, 3, 100, 2500};  // unsorted with a repeat: taken once each
    auto stats = fillCoverageGaps(check.points, check.normals, gaps, 20 * kDeg, 0.0, pp, plan.points,
                                  plan.normals, plan.regions, plan.patches);
    QVERIFY(stats.ok());
    QCOMPARE(stats->points, size_t(4));  // no neighbourhood: the four distinct gaps
    QCOMPARE(plan.points.size(), size_t(5));
    QCOMPARE(plan.patches.front().points, std::vector<int>{0});  // the existing pass is untouched
    for (size_t k = 1; k < plan.patches.size(); ++k) {
      QVERIFY(plan.patches[k].region >= 1);
      for (int i : plan.patches[k].points) QVERIFY(i >= 1 && i < 5);
    }
  }

  void deterministic() {
    const Mesh m = makeMirrorHousing(32);
    const Cloud check = sample(m, 10000, 9);
    std::vector<int> gaps;
    for (size_t i = 0; i < check.points.size(); i += 7) gaps.push_back(static_cast<int>(i));
    const double spacing = std::sqrt(m.area() / 2500.0);
    const PatchPlanParams pp = practicalPatches(spacing);
    Plan a, b;
    QVERIFY(fillCoverageGaps(check.points, check.normals, gaps, 20 * kDeg, 2 * spacing, pp, a.points,
                             a.normals, a.regions, a.patches)
                .ok());
    QVERIFY(fillCoverageGaps(check.points, check.normals, gaps, 20 * kDeg, 2 * spacing, pp, b.points,
                             b.normals, b.regions, b.patches)
                .ok());
    QVERIFY(a.points == b.points);
    QVERIFY(a.regions.labels == b.regions.labels);
    QCOMPARE(a.patches.size(), b.patches.size());
    for (size_t k = 0; k < a.patches.size(); ++k) {
      QVERIFY(a.patches[k].points == b.patches[k].points);
      QVERIFY(a.patches[k].T_part_cameraStart.matrix() == b.patches[k].T_part_cameraStart.matrix());
    }
  }

  void noGapsNoChange() {
    const Mesh m = makeMouseShell(32);
    const Cloud check = sample(m, 2000, 1);
    Plan plan;
    auto stats = fillCoverageGaps(check.points, check.normals, {}, 20 * kDeg, 0.001, practicalPatches(0.001),
                                  plan.points, plan.normals, plan.regions, plan.patches);
    QVERIFY(stats.ok());
    QCOMPARE(stats->patches, size_t(0));
    QVERIFY(plan.points.empty() && plan.patches.empty() && plan.regions.regionCount() == 0);
  }

  // The shared hash grid finds exactly the points a brute-force search finds, for radii below and above
  // its cell size, and stops when asked.
  void pointGridMatchesBruteForce() {
    const Cloud c = sample(makeMouseShell(32), 3000, 5);
    for (double cell : {0.002, 0.005}) {
      PointGrid grid(c.points, cell);
      grid.insertAll();
      for (double radius : {0.001, 0.002, 0.0045, 0.011}) {
        for (size_t q = 0; q < c.points.size(); q += 97) {
          std::vector<int> found, expected;
          grid.forEachWithin(c.points[q], radius, [&](int i) {
            found.push_back(i);
            return true;
          });
          for (size_t i = 0; i < c.points.size(); ++i)
            if ((c.points[i] - c.points[q]).squaredNorm() <= radius * radius)
              expected.push_back(static_cast<int>(i));
          std::sort(found.begin(), found.end());
          QCOMPARE(found, expected);
          QVERIFY(grid.anyWithin(c.points[q], radius));
        }
      }
      int visited = 0;
      QVERIFY(!grid.forEachWithin(c.points[0], 0.05, [&](int) { return ++visited < 3; }));
      QCOMPARE(visited, 3);
      QVERIFY(!grid.anyWithin(Eigen::Vector3d(10.0, 10.0, 10.0), 0.01));
    }
  }
  // measureCoverage's pass grid is only a shortcut: a point is covered exactly when a brute-force test of
  // every pass covers it, and the reasons add up to the uncovered points.
  void coverageGridMatchesBruteForce() {
    const Mesh m = makeMouseShell(32);
    PlanParams params;
    params.sampling.count = 4000;
    params.coverageRounds = 1;
    JobContext job;
    auto plan = planScan(m, params, job);
    QVERIFY2(plan.ok(), plan.ok() ? "" : plan.error().message.c_str());
    const Cloud check = sample(m, 30000, 21);
    auto cov = measureCoverage(check.points, check.normals, plan->patches, params.patches, &job);
    QVERIFY(cov.ok());
    const double halfDepth = 0.5 * params.patches.optics.depthOfViewM();
    const double kappa = params.patches.optics.pixelFootprintM();
    const double cosBeta = std::cos(params.patches.betaRad);
    std::vector<int> expected;
    for (size_t i = 0; i < check.points.size(); ++i) {
      bool seen = false;
      for (const Patch& p : plan->patches) {
        const Eigen::Vector3d q = p.T_part_patch.inverse() * check.points[i];
        if (q.x() >= -1e-9 && q.x() <= p.lengthM + 1e-9 && std::abs(q.y()) <= 0.5 * p.roiWidthPx * kappa &&
            std::abs(q.z()) <= halfDepth && check.normals[i].dot(p.normal) > cosBeta) {
          seen = true;
          break;
        }
      }
      if (!seen) expected.push_back(static_cast<int>(i));
    }
    QVERIFY(!expected.empty());  // a sample of the whole part, table face included: not all covered
    QCOMPARE(cov->uncoveredIndices, expected);
    QCOMPARE(cov->outsideEveryPass + cov->outOfFocus + cov->tooOblique, expected.size());
    QCOMPARE(cov->samples, check.points.size());
    QVERIFY(std::abs(cov->fraction - (1.0 - static_cast<double>(expected.size()) / check.points.size())) <
            1e-12);
    // No passes: nothing is covered, everything is outside.
    auto none = measureCoverage(check.points, check.normals, {}, params.patches);
    QVERIFY(none.ok());
    QCOMPARE(none->outsideEveryPass, check.points.size());
    QCOMPARE(none->fraction, 0.0);
    // Cancelled: an error, not a partial figure.
    JobContext cancelled;
    cancelled.cancel();
    auto c = measureCoverage(check.points, check.normals, plan->patches, params.patches, &cancelled);
    QVERIFY(!c.ok());
    QCOMPARE(c.error().code, ErrorCode::kCancelled);
  }

  // The in-place sampler and normals give bit for bit what the allocating ones give, into a reused buffer
  // of another size too.
  void inPlaceSamplingMatches() {
    const Mesh m = makeMirrorHousing(32);
    SurfaceSamples buffer;
    std::vector<Eigen::Vector3d> normals;
    for (size_t count : {size_t{200000}, size_t{70001}, size_t{150}}) {
      SamplingParams sp;
      sp.count = count;
      sp.seed = 17 + count;
      auto fresh = sampleSurface(m, sp);
      QVERIFY(fresh.ok());
      QVERIFY(sampleSurfaceInto(m, sp, buffer).ok());
      QCOMPARE(buffer.size(), count);
      QVERIFY(buffer.points == fresh->points);
      QVERIFY(buffer.triangles == fresh->triangles);
      std::vector<int> indices;
      for (int i = 0; i < static_cast<int>(count); i += 2) indices.push_back(i);
      auto n = estimateNormals(m, *fresh, indices, NormalSource::kMeshInterpolated, 0);
      QVERIFY(n.ok());
      QVERIFY(meshNormalsInto(m, buffer, indices, NormalSource::kMeshInterpolated, normals).ok());
      QVERIFY(normals == *n);
    }
    auto pcl = meshNormalsInto(m, buffer, {0}, NormalSource::kPcl, normals);
    QVERIFY(!pcl.ok());
    QCOMPARE(pcl.error().code, ErrorCode::kInvalidArgument);
    auto bad = meshNormalsInto(m, buffer, {-1}, NormalSource::kMeshFace, normals);
    QVERIFY(!bad.ok());
    QCOMPARE(bad.error().code, ErrorCode::kInvalidArgument);
  }

  void badInput() {
    const Mesh m = makeMouseShell(32);
    const Cloud check = sample(m, 2000, 1);
    const PatchPlanParams pp = practicalPatches(0.001);
    auto expectBad = [&](const std::vector<Eigen::Vector3d>& cp, const std::vector<Eigen::Vector3d>& cn,
                         const std::vector<int>& gaps, double gamma, double reach, const PatchPlanParams& p,
                         const char* what) {
      Plan plan;
      auto r = fillCoverageGaps(cp, cn, gaps, gamma, reach, p, plan.points, plan.normals, plan.regions,
                                plan.patches);
      QVERIFY2(!r.ok(), what);
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
      QVERIFY(!r.error().message.empty());
      QVERIFY(plan.patches.empty());
    };
    std::vector<Eigen::Vector3d> fewer(check.normals.begin(), check.normals.end() - 1);
    expectBad(check.points, fewer, {0}, 20 * kDeg, 0.001, pp, "sizes differ");
    expectBad(check.points, check.normals, {-1}, 20 * kDeg, 0.001, pp, "negative index");
    expectBad(check.points, check.normals, {static_cast<int>(check.points.size())}, 20 * kDeg, 0.001, pp,
              "index past the end");
    expectBad(check.points, check.normals, {0}, 0.0, 0.001, pp, "gamma 0");
    expectBad(check.points, check.normals, {0}, 20 * kDeg, -1.0, pp, "negative neighbourhood");
    expectBad(check.points, check.normals, {0}, 20 * kDeg, std::nan(""), pp, "NaN neighbourhood");
    PatchPlanParams badBeta = pp;
    badBeta.betaRad = 0.0;
    expectBad(check.points, check.normals, {0}, 20 * kDeg, 0.001, badBeta, "beta 0");
    PatchPlanParams badOptics = pp;
    badOptics.optics.workingDistanceM = -1.0;
    expectBad(check.points, check.normals, {0}, 20 * kDeg, 0.001, badOptics, "w < 0");
    // Output arrays that do not match each other.
    Plan plan;
    plan.points = {Eigen::Vector3d::Zero()};
    auto r = fillCoverageGaps(check.points, check.normals, {0}, 20 * kDeg, 0.001, pp, plan.points,
                              plan.normals, plan.regions, plan.patches);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    // The plan parameter is checked too.
    PlanParams params;
    params.gapNeighbourhoodSpacings = -1.0;
    QVERIFY(!params.validate().ok());
  }
};

QTEST_GUILESS_MAIN(TestCoverageGapFill)
#include "tst_coverage_gap_fill.moc"
