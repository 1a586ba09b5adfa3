// The whole planning pipeline on the demo parts and real meshes: invariants, coverage, determinism, errors.
#include <QElapsedTimer>
#include <QtTest>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/common/log.h"
#include "core/mesh/demo_parts.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"

using namespace specscan::core;

namespace {

constexpr double kDeg = M_PI / 180.0;

PlanParams practical() {
  PlanParams p;  // automatic sampling, f/16
  return p;
}

void checkInvariants(const ScanPlan& plan) {
  const auto& p = plan.params;
  QCOMPARE(plan.points.size(), plan.stats.exterior - plan.stats.onTable + plan.stats.addedPoints);
  QCOMPARE(plan.regions.labels.size(), plan.points.size());
  // Every region's points lie within gamma of its mean normal.
  for (size_t i = 0; i < plan.points.size(); ++i) {
    const int r = plan.regions.labels[i];
    const double a = std::acos(std::clamp(plan.normals[i].dot(plan.regions.meanNormals[r]), -1.0, 1.0));
    QVERIFY2(a < p.segmentation.gammaRad, qPrintable(QString("point %1: %2 deg").arg(i).arg(a / kDeg)));
  }
  const double w = p.patches.optics.workingDistanceM;
  for (const auto& patch : plan.patches) {
    QVERIFY(patchFitRatio(patch, plan.points, plan.normals, p.patches) <= 1.0 + 1e-9);
    const Eigen::Matrix3d R = patch.T_part_cameraStart.linear();
    QVERIFY((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9);
    QVERIFY(std::abs(R.determinant() - 1) < 1e-9);
    QVERIFY((R.col(2) + patch.normal).norm() < 1e-9);  // looking at the patch
    const double dist =
        (patch.T_part_patch.translation() - patch.T_part_cameraStart.translation()).dot(R.col(2));
    QVERIFY(std::abs(dist - w) < 1e-9);  // at the working distance from the focal plane
  }
  std::vector<int> seen(plan.patches.size(), 0);
  for (int k : plan.tour.order) ++seen[k];
  for (int s : seen) QCOMPARE(s, 1);
  QVERIFY(plan.tour.transferM <= plan.tour.nearestNeighbourTransferM + 1e-9);
  QVERIFY(plan.stats.scanTimeS > 0);
  // The one scan-time definition gives the plan's figure.
  QVERIFY(std::abs(tourScanTime(plan.patches, plan.tour, plan.params) - plan.stats.scanTimeS) < 1e-9);
  // Coverage bookkeeping: the reasons add up, the uncoverable points are a subset of the uncovered ones.
  const Coverage& c = plan.coverage;
  QCOMPARE(c.outsideEveryPass + c.outOfFocus + c.tooOblique, c.uncoveredIndices.size());
  QVERIFY(c.notVisible <= c.uncoveredIndices.size());
  const size_t covered = c.samples - c.uncoveredIndices.size();
  QVERIFY(std::abs(c.coverableFraction - static_cast<double>(covered) / (c.samples - c.notVisible)) < 1e-12);
  QCOMPARE(plan.stats.sampleCoverage, c.fraction);
  // The area figure: covered and uncovered pieces make up the exterior surface, the reasons add up, the
  // stats carry it.
  const AreaCoverage& a = c.area;
  QVERIFY(a.exteriorAreaM2 > 0.0);
  QVERIFY(std::abs(a.coveredAreaM2 + a.uncoveredAreaM2 - a.exteriorAreaM2) <= 1e-9 * a.exteriorAreaM2);
  QVERIFY(std::abs(a.outsideAreaM2 + a.outOfFocusAreaM2 + a.tooObliqueAreaM2 + a.straddlingAreaM2 -
                   a.uncoveredAreaM2) <= 1e-12 + 1e-9 * a.uncoveredAreaM2);
  QVERIFY(a.notVisibleAreaM2 <= a.uncoveredAreaM2 + 1e-15);
  double leaves = 0.0;
  for (const UncoveredPiece& u : a.uncovered) {
    QVERIFY(u.areaM2 > 0.0);
    leaves += u.areaM2;
  }
  QVERIFY(std::abs(leaves - a.uncoveredAreaM2) <= 1e-12 + 1e-9 * a.uncoveredAreaM2);
  QCOMPARE(plan.stats.coverage, a.fraction);
  QCOMPARE(plan.stats.coverageOfCoverable, a.coverableFraction);
  QVERIFY(a.fraction <= a.coverableFraction + 1e-15);
  if (p.gapFill) {
    QCOMPARE(plan.stats.patches, plan.stats.patchesBeforeGapFill + plan.stats.gapFillPatches);
    QVERIFY(plan.stats.gapFillPoints <= plan.stats.addedPoints);
  }
}

// Prints the planner's per-round coverage lines into the test log.
class RoundLog {
 public:
  RoundLog()
      : id_(addLogSink([](const LogRecord& r) {
          if (r.message.rfind("coverage round", 0) == 0) qInfo("  %s", r.message.c_str());
        })) {
    setLogLevel(LogLevel::kDebug);
  }
  ~RoundLog() { removeLogSink(id_); }

 private:
  int id_;
};

}  // namespace

class TestScanPlan : public QObject {
  Q_OBJECT
 private slots:
  void demoParts_data() {
    QTest::addColumn<QString>("part");
    QTest::addColumn<double>("minCoverable");
    // The area figures reached at the defaults (judged on the mesh; gap passes until nothing visible is left
    // or 12 rounds): 100 % for the three demo parts of the paper, at seeds 1, 2 and 3 alike.
    QTest::newRow("mirror") << "demo:mirror" << 1.0;
    QTest::newRow("mouse") << "demo:mouse" << 1.0;
    QTest::newRow("bottle") << "demo:bottle" << 1.0;
    QTest::newRow("ycb-bottle") << "demo:ycb-bottle" << 0.9999;
  }
  void demoParts() {
    QFETCH(QString, part);
    QFETCH(double, minCoverable);
    auto mesh = loadMesh(part.toStdString());
    QVERIFY(mesh.ok());
    JobContext job;
    RoundLog log;
    auto plan = planScan(mesh->mesh, practical(), job);
    QVERIFY2(plan.ok(), plan.ok() ? "" : plan.error().toString().c_str());
    checkInvariants(*plan);
    const auto& st = plan->stats;
    qInfo(
        "%s: N_E %zu N_R %zu passes %zu (%zu + %zu gap) area coverage %.6f of coverable %.6f (%.4f mm^2 "
        "left, %d rounds) sample check %.6f plan %.3f s scan %.0f s",
        qPrintable(part), st.exterior, st.regions, st.patches, st.patchesBeforeGapFill, st.gapFillPatches,
        st.coverage, st.coverageOfCoverable, plan->coverage.area.uncoveredAreaM2 * 1e6, st.coverageRounds,
        st.sampleCoverage, st.totalS, st.scanTimeS);
    QVERIFY2(st.coverageOfCoverable >= minCoverable,
             qPrintable(QString::number(st.coverageOfCoverable, 'f', 6)));
    if (minCoverable == 1.0) {
      // Every piece of the exterior surface provably seen: no random check point can be unseen either.
      QCOMPARE(st.coverage, 1.0);
      QCOMPARE(st.sampleCoverage, 1.0);
    }
  }
  void papersOptics() {
    // The paper's cell at full aperture (V_D = 0.033 mm): the plan is valid, with many short passes.
    auto mesh = loadMesh("demo:mouse");
    QVERIFY(mesh.ok());
    PlanParams p;
    p.sampling.count = 3000;
    p.patches.optics.fNumber = 1.8;
    p.coverageRounds = 1;
    JobContext job;
    auto plan = planScan(mesh->mesh, p, job);
    QVERIFY(plan.ok());
    checkInvariants(*plan);
    qInfo("mouse, paper optics: %zu passes, coverage %.4f", plan->stats.patches, plan->stats.coverage);
  }
  void sharedMeshes() {
    const QString root = SPECSCAN_SHARED_DATA_DIR "/meshes/";
    if (!QFileInfo::exists(root)) QSKIP("shared data not present");
    struct M {
      const char* file;
      LengthUnit unit;
      // The area figure reached at the defaults (coverage of what a camera can see): the gap-pass budget (1.5
      // x the adaptive-ROI passes) stops the fill on round.stl at 99.970 % and on the rough facets of the
      // scanned fuze at 98.26 %.
      double minCoverable;
    };
    for (const M& m : {M{"trimesh/unit_sphere.STL", LengthUnit::kInch, 0.9999},
                       M{"trimesh/capsule.obj", LengthUnit::kInch, 0.9999},
                       M{"trimesh/round.stl", LengthUnit::kMillimetre, 0.9995},
                       M{"trimesh/fuze.obj", LengthUnit::kMetre, 0.98},
                       M{"tri_bell_pepper/yellow_bell_pepper_no_stem_low.gltf", LengthUnit::kMetre, 0.99}}) {
      MeshLoadOptions o;
      o.units = m.unit;
      auto mesh = loadMesh((root + m.file).toStdString(), o);
      QVERIFY(mesh.ok());
      JobContext job;
      PlanParams p = practical();
      p.sampling.count = 20000;  // bounded, so each mesh plans in about a second
      auto plan = planScan(mesh->mesh, p, job);
      QVERIFY2(plan.ok(), qPrintable(QString(m.file) + ": " +
                                     (plan.ok() ? "" : QString::fromStdString(plan.error().toString()))));
      checkInvariants(*plan);
      const auto& st = plan->stats;
      qInfo(
          "%s: passes %zu (%zu + %zu gap) area coverage %.6f of coverable %.6f (%.4f mm^2 not visible) "
          "sample "
          "check %.6f plan %.3f s",
          m.file, st.patches, st.patchesBeforeGapFill, st.gapFillPatches, st.coverage, st.coverageOfCoverable,
          plan->coverage.area.notVisibleAreaM2 * 1e6, st.sampleCoverage, st.totalS);
      QVERIFY2(st.coverageOfCoverable >= m.minCoverable,
               qPrintable(QString("%1: %2").arg(m.file).arg(st.coverageOfCoverable, 0, 'f', 6)));
    }
    // An open mesh cannot be planned: the error says why.
    auto open = loadMesh((root + "trimesh/featuretype.STL").toStdString());
    QVERIFY(open.ok());
    JobContext job;
    auto plan = planScan(open->mesh, practical(), job);
    QVERIFY(!plan.ok());
    QCOMPARE(plan.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(plan.error().message.find("open") != std::string::npos);
  }
  void gapFillOffReplans() {
    // The re-plan of earlier versions stays available and keeps its invariants; gap fill covers more.
    const Mesh m = makeMouseShell(48);
    PlanParams p = practical();
    p.sampling.count = 8000;
    JobContext job;
    auto fill = planScan(m, p, job);
    p.gapFill = false;
    auto replan = planScan(m, p, job);
    QVERIFY(fill.ok() && replan.ok());
    checkInvariants(*replan);
    QCOMPARE(replan->stats.gapFillPatches, size_t(0));
    QCOMPARE(replan->stats.patchesBeforeGapFill, replan->stats.patches);
    qInfo("mouse 48: gap fill %zu passes coverage %.5f; re-plan %zu passes coverage %.5f",
          fill->stats.patches, fill->stats.coverageOfCoverable, replan->stats.patches,
          replan->stats.coverageOfCoverable);
    QVERIFY(fill->stats.coverageOfCoverable >= replan->stats.coverageOfCoverable);
  }
  void sameSeedSamePlan() {
    const Mesh m = makeMouseShell(48);
    JobContext j1, j2;
    auto a = planScan(m, practical(), j1);
    auto b = planScan(m, practical(), j2);
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(a->patches.size(), b->patches.size());
    QVERIFY(a->points == b->points);
    QVERIFY(a->regions.labels == b->regions.labels);
    QVERIFY(a->tour.order == b->tour.order);
    QCOMPARE(a->stats.gapFillPatches, b->stats.gapFillPatches);
    QCOMPARE(a->stats.patchesBeforeGapFill, b->stats.patchesBeforeGapFill);
    QVERIFY(a->coverage.uncoveredIndices == b->coverage.uncoveredIndices);
    QCOMPARE(a->stats.coverageOfCoverable, b->stats.coverageOfCoverable);
    for (size_t k = 0; k < a->patches.size(); ++k)
      QVERIFY(a->patches[k].T_part_cameraStart.matrix() == b->patches[k].T_part_cameraStart.matrix());
  }
  void cancelWithin200ms() {
    const Mesh m = makeBottle(96);
    PlanParams p = practical();
    p.sampling.count = 400000;
    p.segmentation.strategy = SegmentationStrategy::kPaper;
    p.segmentation.gammaRad = 5 * kDeg;  // many K for the paper strategy: the cancel lands mid-segmentation
    JobContext job;
    std::atomic<qint64> cancelledAt{0};
    QElapsedTimer clock;
    clock.start();
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      cancelledAt = clock.elapsed();
      job.cancel();
    });
    auto plan = planScan(m, p, job);
    const qint64 returned = clock.elapsed();
    canceller.join();
    QVERIFY(!plan.ok());
    QCOMPARE(plan.error().code, ErrorCode::kCancelled);
    QVERIFY2(returned - cancelledAt < 200,
             qPrintable(QString("returned %1 ms after the cancel").arg(returned - cancelledAt)));
  }
  void badParameters() {
    const Mesh m = makeMouseShell(32);
    JobContext job;
    auto expectBad = [&](PlanParams p, const char* what) {
      auto r = planScan(m, p, job);
      QVERIFY2(!r.ok(), what);
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
      QVERIFY(!r.error().message.empty());
    };
    PlanParams p = practical();
    p.segmentation.gammaRad = 0;
    expectBad(p, "gamma 0");
    p.segmentation.gammaRad = 90 * kDeg;
    expectBad(p, "gamma 90");
    p = practical();
    p.patches.betaRad = -1 * kDeg;
    expectBad(p, "beta < 0");
    p.patches.betaRad = 95 * kDeg;
    expectBad(p, "beta 95");
    p = practical();
    p.sampling.count = 99;
    expectBad(p, "99 samples");
    p = practical();
    p.patches.optics.workingDistanceM = 0;
    expectBad(p, "w = 0");
    p = practical();
    p.patches.optics.focalLengthM = -0.016;
    expectBad(p, "f < 0");
    p = practical();
    p.patches.speedMps = 2.0;  // 291 kHz line rate: above the camera's maximum
    expectBad(p, "line rate");
    p = practical();
    p.gapNeighbourhoodSpacings = -1;
    expectBad(p, "negative gap neighbourhood");
    Mesh empty;
    QCOMPARE(planScan(empty, practical(), job).error().code, ErrorCode::kEmpty);
  }
};

QTEST_GUILESS_MAIN(TestScanPlan)
#include "tst_scan_plan.moc"
