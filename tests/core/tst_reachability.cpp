// Reachability of scan plans on the cell's UR3: the demo mirror in the default cell, a part out of reach, a
// part sunk into the table, a wrist singularity, determinism, timing and bad inputs.
#include <QElapsedTimer>
#include <QtTest>
#include <cmath>
#include <memory>

#include "core/kinematics/reachability.h"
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
  p.lengthM = lengthM;
  plan.patches.push_back(p);
  plan.tour.order = {0};
  plan.tour.reversed = {0};
  return plan;
}

}  // namespace

class TestReachability : public QObject {
  Q_OBJECT
  std::unique_ptr<ScanPlan> mirror_;

 private slots:
  void initTestCase() {
    auto mesh = loadMesh("demo:mirror");
    QVERIFY2(mesh, mesh ? "" : mesh.error().toString().c_str());
    JobContext job;
    // The adaptive-ROI passes alone (the figures below): gap-fill passes lie mostly on the far and low
    // flanks.
    PlanParams params;
    params.gapFill = false;
    auto plan = planScan(mesh->mesh, params, job);
    QVERIFY2(plan, plan ? "" : plan.error().toString().c_str());
    mirror_ = std::make_unique<ScanPlan>(std::move(*plan));
  }

  void homeIsASensibleStart() {
    // Home: elbow up, the flange pointing down, the wrist above the default part's side of the base (-y).
    const ReachabilityParams params;
    UrKinematics kin(UrModel::kUr3);
    const Eigen::Isometry3d T = kin.forward(params.home);
    QVERIFY(T.linear().col(2).z() < -0.99);
    QVERIFY(T.translation().y() < -0.1);
    QVERIFY(T.translation().z() > 0.1);
    QVERIFY(!kin.flagSingularities(kin.singularityMargins(params.home)).any());
    // Its link volumes are clear of the table and of each other.
    const auto caps = armCapsules(kin, params.home, params.volumes);
    QCOMPARE(static_cast<int>(caps.size()), kArmLinkCount);
    for (int i = 1; i < kArmLinkCount; ++i)
      QVERIFY2(std::min(caps[i].a.z(), caps[i].b.z()) - caps[i].radiusM > 0, armLinkName(i));
  }

  void defaultMirrorIsMostlyReachable() {
    const CellDescription cell;
    JobContext job;
    QElapsedTimer timer;
    timer.start();
    auto report = checkReachability(*mirror_, cell, ReachabilityParams{}, job);
    const double seconds = timer.nsecsElapsed() * 1e-9;
    QVERIFY2(report, report ? "" : report.error().toString().c_str());
    QCOMPARE(report->patches.size(), mirror_->tour.order.size());  // every pass reported
    QCOMPARE(report->reachable + report->unreachable, report->patches.size());
    QCOMPARE(report->noIk + report->jointLimit + report->singularity + report->tableCollision +
                 report->selfCollision + report->jointFlip,
             report->unreachable);
    qInfo(
        "demo mirror, default cell: %zu of %zu passes reachable (%.1f %%); no_ik %zu, joint_limit %zu, "
        "singularity %zu, table %zu, self %zu, flip %zu; %zu IK samples in %.3f s; joint-space time %.1f s "
        "(transfers %.1f s) vs Cartesian %.1f s",
        report->reachable, report->patches.size(), 100.0 * report->reachableFraction(), report->noIk,
        report->jointLimit, report->singularity, report->tableCollision, report->selfCollision,
        report->jointFlip, report->samples, seconds, report->jointSpaceScanTimeS, report->transferTimeS,
        report->cartesianScanTimeS);
    for (const auto& r : report->patches)
      if (!r.reachable) qInfo("  %s: %s", reachFaultName(r.fault), r.message.c_str());
    // Measured: 30.7 % of all 2551 passes. The misses are physical: the default part stands only 0.30 m from
    // the base, so passes on its far sides need more than the UR3's 0.457 m elbow span (no_ik) and passes
    // on the low flanks need the camera or wrist below the table top (table_collision). Passes looking down
    // on the top of the part are (almost) all reachable.
    size_t down = 0, downReachable = 0;
    for (const auto& r : report->patches) {
      const Eigen::Vector3d view =
          (cell.T_base_part * mirror_->patches[r.patch].T_part_cameraStart).linear().col(2);
      if (view.z() < -0.7) {
        ++down;
        downReachable += r.reachable ? 1 : 0;
      }
    }
    qInfo("passes looking down (view within 45 deg of -z): %zu of %zu reachable", downReachable, down);
    QVERIFY(down > 0);
    QVERIFY(static_cast<double>(downReachable) >= 0.9 * static_cast<double>(down));
    QVERIFY(report->reachableFraction() >= 0.25);
    QVERIFY(report->transferTimeS > 0 && report->passTimeS > 0);
    QVERIFY(seconds < 10.0);  // about 0.1 s on an idle core; generous for a loaded build machine

    // The joint paths reproduce the plan's camera poses: run-up start first, run-out end last.
    UrKinematics kin(cell.robotModel, cell.T_flange_camera);
    const double v = mirror_->params.patches.speedMps, a = mirror_->params.patches.accelerationMps2;
    const double runUp = v * v / (2 * a);
    for (const auto& r : report->patches) {
      QCOMPARE(r.patch, mirror_->tour.order[r.tourIndex]);
      if (!r.reachable) {
        QVERIFY(!r.message.empty());
        QVERIFY(r.fault != ReachFault::kNone);
        continue;
      }
      QVERIFY(r.joints.size() >= 2);
      Eigen::Isometry3d start = tourStartPose(mirror_->patches, mirror_->tour, r.tourIndex);
      start.translation() -= runUp * start.linear().col(0);
      Eigen::Isometry3d end = tourEndPose(mirror_->patches, mirror_->tour, r.tourIndex);
      end.translation() += runUp * end.linear().col(0);
      const Eigen::Isometry3d fs = kin.forwardTool(r.joints.front()), fe = kin.forwardTool(r.joints.back());
      QVERIFY(((cell.T_base_part * start).matrix() - fs.matrix()).norm() < 1e-6);
      QVERIFY(((cell.T_base_part * end).matrix() - fe.matrix()).norm() < 1e-6);
      for (size_t i = 1; i < r.joints.size(); ++i)
        QVERIFY((r.joints[i] - r.joints[i - 1]).cwiseAbs().maxCoeff() <= 0.1 + 1e-12);
      QVERIFY(r.minMargins.wrist >= 0.05 && r.minMargins.elbow >= 0.05);
      QVERIFY(r.minTableClearanceM >= 0.005);
    }
  }

  void partFarAwayHasNoIk() {
    CellDescription cell;
    cell.T_base_part.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
    JobContext job;
    auto report = checkReachability(*mirror_, cell, ReachabilityParams{}, job);
    QVERIFY(report);
    QCOMPARE(report->reachable, size_t(0));
    QCOMPARE(report->noIk, report->patches.size());
    for (const auto& r : report->patches) {
      QCOMPARE(r.fault, ReachFault::kNoIk);
      QVERIFY(r.message.find("out of reach") != std::string::npos);
      QVERIFY(r.T_base_camera.translation().x() > 1.5);
      QCOMPARE(r.transferS, 0.0);
    }
    QCOMPARE(report->transferTimeS, 0.0);
  }

  void partBelowTheTableCollides() {
    // The part sunk 0.2 m into the table: passes over it bring the camera below the table top.
    CellDescription cell;
    cell.T_base_part.translation() = Eigen::Vector3d(0.0, -0.30, -0.20);
    JobContext job;
    auto report = checkReachability(*mirror_, cell, ReachabilityParams{}, job);
    QVERIFY(report);
    qInfo("part 0.2 m below the table: %zu reachable, %zu table collisions, %zu no IK, %zu other",
          report->reachable, report->tableCollision, report->noIk,
          report->unreachable - report->tableCollision - report->noIk);
    QVERIFY(report->tableCollision > 0);
    bool sawCamera = false;
    for (const auto& r : report->patches) {
      if (r.fault == ReachFault::kTableCollision) {
        QVERIFY(r.linkA > 0 && r.linkA < kArmLinkCount);
        QCOMPARE(r.linkB, -1);
        QVERIFY(r.message.find("table") != std::string::npos);
        sawCamera = sawCamera || std::string(armLinkName(r.linkA)) == "camera";
      }
      // No reachable pass has its camera below the table.
      if (r.reachable)
        for (const auto& q : r.joints)
          QVERIFY(UrKinematics(cell.robotModel, cell.T_flange_camera).forwardTool(q).translation().z() > 0);
    }
    QVERIFY(sawCamera);
  }

  void wristSingularityIsFlagged() {
    const CellDescription cell;
    // q5 = 0: wrist 1 and wrist 3 axes parallel.
    const JointVector q = (JointVector() << 1.5708, -1.3, 1.2, -1.5708, 0.0, 0.0).finished();
    const ScanPlan plan = onePassPlan(cell, q, 0.05);
    ReachabilityParams params;
    params.home = q;
    params.tryOtherSolutions = false;  // stay on the branch the robot is on
    JobContext job;
    auto report = checkReachability(plan, cell, params, job);
    QVERIFY(report);
    QCOMPARE(report->patches.size(), size_t(1));
    const auto& r = report->patches.front();
    QCOMPARE(r.fault, ReachFault::kSingularity);
    QCOMPARE(QString::fromStdString(r.singularity), QString("wrist"));
    QCOMPARE(r.sample, 0);
    QVERIFY(r.message.find("wrist") != std::string::npos);
    QCOMPARE(report->singularity, size_t(1));

    // The same pass a little off the singularity is reachable.
    const JointVector q2 = (JointVector() << 1.5708, -1.3, 1.2, -1.5708, -0.6, 0.0).finished();
    params.home = q2;
    auto ok = checkReachability(onePassPlan(cell, q2, 0.05), cell, params, job);
    QVERIFY(ok);
    QVERIFY2(ok->patches.front().reachable, ok->patches.front().message.c_str());
  }

  void deterministic() {
    const CellDescription cell;
    JobContext job;
    auto a = checkReachability(*mirror_, cell, ReachabilityParams{}, job);
    auto b = checkReachability(*mirror_, cell, ReachabilityParams{}, job);
    QVERIFY(a && b);
    QCOMPARE(a->patches.size(), b->patches.size());
    for (size_t k = 0; k < a->patches.size(); ++k) {
      const auto &x = a->patches[k], &y = b->patches[k];
      QCOMPARE(x.fault, y.fault);
      QCOMPARE(x.message, y.message);
      QCOMPARE(x.joints.size(), y.joints.size());
      for (size_t i = 0; i < x.joints.size(); ++i) QVERIFY(x.joints[i] == y.joints[i]);
    }
    QCOMPARE(a->transferTimeS, b->transferTimeS);
  }

  void badInputs() {
    const CellDescription cell;
    JobContext job;
    ScanPlan broken = *mirror_;
    broken.tour.order.push_back(static_cast<int>(broken.patches.size()) + 3);
    auto r1 = checkReachability(broken, cell, ReachabilityParams{}, job);
    QVERIFY(!r1);
    QCOMPARE(r1.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(r1.error().message.find("patch") != std::string::npos);

    ReachabilityParams params;
    params.sampleStepM = 0;
    auto r2 = checkReachability(*mirror_, cell, params, job);
    QVERIFY(!r2);
    QVERIFY(r2.error().message.find("sampleStepM") != std::string::npos);
    params = ReachabilityParams{};
    params.volumes.wristRadiusM = -1;
    QVERIFY(!checkReachability(*mirror_, cell, params, job));
    params = ReachabilityParams{};
    params.home[2] = std::nan("");
    QVERIFY(!checkReachability(*mirror_, cell, params, job));

    CellDescription badCell;
    badCell.tableNormal_base = Eigen::Vector3d::Zero();
    auto r3 = checkReachability(*mirror_, badCell, ReachabilityParams{}, job);
    QVERIFY(!r3);
    QCOMPARE(r3.error().code, ErrorCode::kInvalidArgument);

    ScanPlan slow = *mirror_;
    slow.params.patches.speedMps = 0;
    QVERIFY(!checkReachability(slow, cell, ReachabilityParams{}, job));

    // An empty plan is an empty report, not an error.
    ScanPlan empty;
    auto r4 = checkReachability(empty, cell, ReachabilityParams{}, job);
    QVERIFY(r4);
    QCOMPARE(r4->patches.size(), size_t(0));
    QCOMPARE(r4->reachableFraction(), 0.0);

    JobContext cancelled;
    cancelled.cancel();
    auto r5 = checkReachability(*mirror_, cell, ReachabilityParams{}, cancelled);
    QVERIFY(!r5);
    QCOMPARE(r5.error().code, ErrorCode::kCancelled);
  }
};

QTEST_GUILESS_MAIN(TestReachability)
#include "tst_reachability.moc"
