// Pass variants for reachability: a pass fixed by reversing it, tilted passes that keep eq. 6 / eq. 7 and
// the working distance, passes no variant can fix, the demo parts before / after, determinism, bad inputs.
#include <QElapsedTimer>
#include <QtTest>
#include <cmath>
#include <memory>

#include "core/kinematics/pass_variants.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"
#include "core/planning/tour_planner.h"

using namespace specscan::core;

namespace {

// A plan with one pass whose run-up start is the camera pose of joints q (default cell).
ScanPlan onePassPlan(const CellDescription& cell, const JointVector& q, double lengthM) {
  ScanPlan plan;
  plan.partName = "synthetic";
  const double v = plan.params.patches.speedMps, a = plan.params.patches.accelerationMps2;
  const double runUp = v * v / (2 * a);
  UrKinematics kin(cell.robotModel, cell.T_flange_camera);
  Eigen::Isometry3d start = cell.T_base_part.inverse() * kin.forwardTool(q);
  start.translation() += runUp * start.linear().col(0);
  Patch p;
  p.normal = -start.linear().col(2);
  p.T_part_cameraStart = start;
  p.T_part_cameraEnd = start;
  p.T_part_cameraEnd.translation() += lengthM * start.linear().col(0);
  p.T_part_patch = start;
  p.T_part_patch.translation() += plan.params.patches.optics.workingDistanceM * start.linear().col(2);
  p.lengthM = lengthM;
  plan.patches.push_back(p);
  plan.tour.order = {0};
  plan.tour.reversed = {0};
  return plan;
}

ScanPlan demoPlan(const char* name) {
  auto mesh = loadMesh(name);
  if (!mesh) qFatal("%s", mesh.error().toString().c_str());
  JobContext job;
  PlanParams params;
  params.gapFill = false;  // the adaptive-ROI passes (the figures in the brief)
  auto plan = planScan(mesh->mesh, params, job);
  if (!plan) qFatal("%s", plan.error().toString().c_str());
  return std::move(*plan);
}

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12;
}

}  // namespace

class TestPassVariants : public QObject {
  Q_OBJECT
  std::unique_ptr<ScanPlan> mirror_;

 private slots:
  void initTestCase() { mirror_ = std::make_unique<ScanPlan>(demoPlan("demo:mirror")); }

  void reversedPassIsFixed() {
    // The camera mounted 80 mm off the flange axis: turning it 180 deg about its optical axis moves the
    // flange by 160 mm. Hand-made passes near the edge of the reach: reachable (R) from a stretched arm, and
    // the same strip planned the other way round (P = R reversed, camera turned), whose flange lies 160 mm
    // farther out. P must be fixed by the reversed variant.
    CellDescription cell;
    cell.T_flange_camera = Eigen::Isometry3d::Identity();
    cell.T_flange_camera.translation() = Eigen::Vector3d(0.0, 0.08, 0.10);
    UrKinematics kin(cell.robotModel, cell.T_flange_camera);
    int tried = 0;
    for (double shoulder : {-0.9, -0.7, -0.5, -0.3})
      for (double wrist3 : {0.0, 1.5708, 3.1416, -1.5708}) {
        const JointVector q = (JointVector() << 1.5708, shoulder, 0.5, -1.5708, -1.2, wrist3).finished();
        const ScanPlan reachablePlan = onePassPlan(cell, q, 0.05);
        ScanPlan plan = reachablePlan;
        Patch& p = plan.patches.front();
        const Patch& r = reachablePlan.patches.front();
        auto turned = [](const Eigen::Isometry3d& T) {
          Eigen::Isometry3d out = T;
          out.linear().col(0) = -T.linear().col(0);
          out.linear().col(1) = -T.linear().col(1);
          return out;
        };
        p.T_part_cameraStart = turned(r.T_part_cameraEnd);
        p.T_part_cameraEnd = turned(r.T_part_cameraStart);
        PassVariantParams params;
        params.reachability.home = q;
        JobContext job;
        auto ok = checkReachability(reachablePlan, cell, params.reachability, job);
        QVERIFY(ok);
        if (!ok->patches.front().reachable) continue;
        const ScanPlan original = plan;
        auto v = improveReachability(plan, cell, params, job);
        QVERIFY2(v, v ? "" : v.error().toString().c_str());
        if (v->before.reachable != 0) continue;  // both ways reachable: not this test's case
        ++tried;
        qInfo("shoulder %.1f, wrist 3 %.2f: as planned %s", shoulder, wrist3,
              reachFaultName(v->before.patches.front().fault));
        QCOMPARE(v->after.reachable, size_t(1));
        QCOMPARE(v->passes.front().variant, PassVariant::kReversed);
        QCOMPARE(QString(passVariantName(v->passes.front().variant)), QString("reversed"));
        QCOMPARE(v->passes.front().variantsTried, 1);
        QCOMPARE(v->reversed, size_t(1));
        QCOMPARE(v->fixed, size_t(1));
        QCOMPARE(v->disagreements, size_t(0));
        // Only the tour's flag changed; the patch's poses are as planned.
        QCOMPARE(int(plan.tour.reversed.front()), 1);
        QVERIFY(
            samePose(plan.patches.front().T_part_cameraStart, original.patches.front().T_part_cameraStart));
        QVERIFY(samePose(plan.patches.front().T_part_cameraEnd, original.patches.front().T_part_cameraEnd));
        auto check = checkReachability(plan, cell, params.reachability, job);
        QVERIFY(check);
        QCOMPARE(check->reachable, size_t(1));
      }
    QVERIFY2(tried > 0, "no hand-made pass was unreachable as planned and reachable reversed");
  }

  void demoPartsBeforeAfter() {
    const CellDescription cell;
    for (const char* name : {"demo:mirror", "demo:mouse", "demo:bottle"}) {
      ScanPlan plan = std::string(name) == "demo:mirror" ? *mirror_ : demoPlan(name);
      const ScanPlan original = plan;
      JobContext job;
      QElapsedTimer timer;
      timer.start();
      auto r = improveReachability(plan, cell, PassVariantParams{}, job);
      const double seconds = timer.nsecsElapsed() * 1e-9;
      QVERIFY2(r, r ? "" : r.error().toString().c_str());
      qInfo(
          "%s: %zu -> %zu of %zu passes reachable (reversed %zu, tilted %zu, tilted+reversed %zu; fixed %zu, "
          "lost %zu; %zu without an allowed tilt); %zu single-pass checks in %.2f s",
          name, r->before.reachable, r->after.reachable, r->passes.size(), r->reversed, r->tilted,
          r->tiltedReversed, r->fixed, r->lost, r->tiltUnavailable, r->checks, seconds);
      QCOMPARE(r->disagreements, size_t(0));
      QVERIFY(r->after.reachable >= r->before.reachable);
      // An independent check of the returned plan finds what the report says.
      JobContext again;
      auto recheck = checkReachability(plan, cell, PassVariantParams{}.reachability, again);
      QVERIFY(recheck);
      QCOMPARE(recheck->reachable, r->after.reachable);
      QCOMPARE(plan.tour.order, original.tour.order);  // the tour order is kept
      const PatchPlanParams& pp = plan.params.patches;
      const double w = pp.optics.workingDistanceM;
      for (const PassVariantChoice& c : r->passes) {
        const Patch& now = plan.patches[c.patch];
        const Patch& was = original.patches[c.patch];
        if (c.variant == PassVariant::kAsPlanned || c.variant == PassVariant::kReversed) {
          QVERIFY(samePose(now.T_part_cameraStart, was.T_part_cameraStart));
          QVERIFY(samePose(now.T_part_cameraEnd, was.T_part_cameraEnd));
          QCOMPARE(plan.tour.reversed[c.tourIndex] != original.tour.reversed[c.tourIndex],
                   c.variant == PassVariant::kReversed);
          continue;
        }
        QVERIFY(c.reachableAfter);
        QVERIFY(std::abs(c.tiltRad) > 0 && std::abs(c.tiltRad) < pp.betaRad - was.maxAngleRad);
        // Eq. 7: every point within beta of the new camera axis; eq. 6: inside the tilted pass volume.
        const Eigen::Vector3d axis = now.T_part_cameraStart.linear().col(2);
        QVERIFY((axis + now.normal).norm() < 1e-9);
        for (int i : now.points) QVERIFY(std::acos(plan.normals[i].dot(-axis)) < pp.betaRad);
        QVERIFY(patchFitRatio(now, plan.points, plan.normals, pp) <= 1.0);
        // The camera at w from the centre line along its axis; the travel unchanged.
        for (const Eigen::Isometry3d* T : {&now.T_part_cameraStart, &now.T_part_cameraEnd}) {
          const Eigen::Vector3d d = now.T_part_patch.inverse() * T->translation();
          QVERIFY(std::abs(d.z() - w) < 1e-9 && std::abs(d.y()) < 1e-9);
        }
        QVERIFY((now.T_part_cameraStart.linear().col(0) - was.T_part_cameraStart.linear().col(0)).norm() <
                1e-9);
        QVERIFY(std::abs(std::acos(std::clamp(now.normal.dot(was.normal), -1.0, 1.0)) - std::abs(c.tiltRad)) <
                1e-6);
      }
    }
  }

  void unfixablePassStaysUnreachable() {
    CellDescription cell;
    cell.T_base_part.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
    ScanPlan plan = *mirror_;
    plan.patches.resize(40);  // keep it short: the first passes of the tour that exist
    plan.tour.order.clear();
    plan.tour.reversed.clear();
    for (int i = 0; i < 40; ++i) {
      plan.tour.order.push_back(i);
      plan.tour.reversed.push_back(0);
    }
    const ScanPlan original = plan;
    JobContext job;
    auto r = improveReachability(plan, cell, PassVariantParams{}, job);
    QVERIFY2(r, r ? "" : r.error().toString().c_str());
    QCOMPARE(r->after.reachable, size_t(0));
    QCOMPARE(r->after.noIk, size_t(40));
    for (size_t k = 0; k < r->passes.size(); ++k) {
      QCOMPARE(r->passes[k].variant, PassVariant::kAsPlanned);
      QVERIFY(r->passes[k].variantsTried >= 1);
      QCOMPARE(r->after.patches[k].fault, ReachFault::kNoIk);
      QVERIFY(r->after.patches[k].message.find("out of reach") != std::string::npos);
      QVERIFY(samePose(plan.patches[k].T_part_cameraStart, original.patches[k].T_part_cameraStart));
    }
    QCOMPARE(plan.tour.reversed, original.tour.reversed);
  }

  void deterministic() {
    const CellDescription cell;
    ScanPlan a = *mirror_, b = *mirror_;
    JobContext job;
    auto ra = improveReachability(a, cell, PassVariantParams{}, job);
    auto rb = improveReachability(b, cell, PassVariantParams{}, job);
    QVERIFY(ra && rb);
    QCOMPARE(ra->after.reachable, rb->after.reachable);
    QCOMPARE(a.tour.reversed, b.tour.reversed);
    for (size_t k = 0; k < ra->passes.size(); ++k) {
      QCOMPARE(ra->passes[k].variant, rb->passes[k].variant);
      QCOMPARE(ra->passes[k].tiltRad, rb->passes[k].tiltRad);
    }
    for (size_t i = 0; i < a.patches.size(); ++i)
      QVERIFY(a.patches[i].T_part_cameraStart.matrix() == b.patches[i].T_part_cameraStart.matrix());
  }

  void withoutPointsNoTilt() {
    // A plan without its cloud (as loaded from a file without points) gets no tilts.
    const CellDescription cell;
    ScanPlan plan = *mirror_;
    plan.points.clear();
    plan.normals.clear();
    JobContext job;
    auto r = improveReachability(plan, cell, PassVariantParams{}, job);
    QVERIFY(r);
    QCOMPARE(r->tilted + r->tiltedReversed, size_t(0));
    QVERIFY(r->tiltUnavailable > 0);
  }

  void badInputs() {
    const CellDescription cell;
    JobContext job;
    ScanPlan empty;
    auto r1 = improveReachability(empty, cell, PassVariantParams{}, job);
    QVERIFY(!r1);
    QCOMPARE(r1.error().code, ErrorCode::kEmpty);
    QVERIFY(r1.error().message.find("no passes") != std::string::npos);

    ScanPlan noTour = *mirror_;
    noTour.tour.order.clear();
    noTour.tour.reversed.clear();
    auto r2 = improveReachability(noTour, cell, PassVariantParams{}, job);
    QVERIFY(!r2);
    QCOMPARE(r2.error().code, ErrorCode::kEmpty);

    ScanPlan noPoses;
    noPoses.patches.resize(3);
    noPoses.tour.order = {0, 1, 2};
    noPoses.tour.reversed = {0, 0, 0};
    auto r3 = improveReachability(noPoses, cell, PassVariantParams{}, job);
    QVERIFY(!r3);
    QCOMPARE(r3.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(r3.error().message.find("no camera poses") != std::string::npos);

    ScanPlan nanPose = *mirror_;
    nanPose.patches[5].T_part_cameraEnd.translation().x() = std::nan("");
    auto r4 = improveReachability(nanPose, cell, PassVariantParams{}, job);
    QVERIFY(!r4);
    QVERIFY(r4.error().message.find("patch 5") != std::string::npos);

    ScanPlan badTour = *mirror_;
    badTour.tour.reversed.pop_back();
    QVERIFY(!improveReachability(badTour, cell, PassVariantParams{}, job));
    badTour = *mirror_;
    badTour.tour.order.front() = -1;
    QVERIFY(!improveReachability(badTour, cell, PassVariantParams{}, job));

    PassVariantParams params;
    params.tiltSteps = 0;
    ScanPlan plan = *mirror_;
    auto r5 = improveReachability(plan, cell, params, job);
    QVERIFY(!r5);
    QVERIFY(r5.error().message.find("tiltSteps") != std::string::npos);
    params = PassVariantParams{};
    params.reachability.sampleStepM = -1;
    QVERIFY(!improveReachability(plan, cell, params, job));

    // A cancel leaves the plan as it was.
    JobContext cancelled;
    cancelled.cancel();
    auto r6 = improveReachability(plan, cell, PassVariantParams{}, cancelled);
    QVERIFY(!r6);
    QCOMPARE(r6.error().code, ErrorCode::kCancelled);
    QCOMPARE(plan.tour.reversed, mirror_->tour.reversed);
    for (size_t i = 0; i < plan.patches.size(); ++i)
      QVERIFY(plan.patches[i].T_part_cameraStart.matrix() == mirror_->patches[i].T_part_cameraStart.matrix());
  }
};

QTEST_GUILESS_MAIN(TestPassVariants)
#include "tst_pass_variants.moc"
