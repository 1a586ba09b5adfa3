// Part localisation (paper section IV.A) on frames of the simulated depth camera and on crafted clouds.
#include <QtTest>

#include <cmath>
#include <random>

#include "core/cell/cell_description.h"
#include "core/mesh/mesh_loader.h"
#include "core/registration/part_localiser.h"
#include "devices/sim/sim_depth_camera.h"

using namespace specscan;

namespace {

constexpr double kPi = 3.14159265358979323846;

const core::Mesh& demo(const std::string& name) {
  static std::map<std::string, core::Mesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto m = core::loadMesh("demo:" + name);
    it = cache.emplace(name, m ? m->mesh : core::Mesh{}).first;
  }
  return it->second;
}

// The default cell: camera 0.9 m above the part looking down, table z = 0 centred under it.
struct Scene {
  core::CellDescription cell;
  devices::SimDepthCameraConfig config;
  core::DepthIntrinsics K;
  core::LocaliseParams params;
  Eigen::Isometry3d T_depth_nominal;
};

Scene makeScene(const core::Mesh& part, bool clutter) {
  Scene s;
  s.config.T_world_camera = s.cell.T_base_depth;
  s.config.T_world_table = Eigen::Isometry3d::Identity();
  s.config.T_world_table.translation() = Eigen::Vector3d(0, -0.30, 0);
  s.config.tableSizeXM = 2.0;
  s.config.tableSizeYM = 1.6;
  s.config.partMesh = part;
  s.config.T_world_part = s.cell.T_base_part;
  if (clutter) {
    for (int i = 0; i < 3; ++i) {
      devices::SimClutterObject o;
      o.shape = i % 2 ? devices::SimClutterObject::Shape::kCylinder : devices::SimClutterObject::Shape::kBox;
      o.sizeM = Eigen::Vector3d(0.06, 0.05, 0.04 + 0.02 * i);
      o.T_world_object.translation() = Eigen::Vector3d(-0.35 + 0.35 * i, -0.30 + (i == 1 ? 0.25 : -0.2), 0);
      s.config.clutter.push_back(o);
    }
  }
  const auto& ki = s.config.intrinsics;
  s.K.fx = ki.fx;
  s.K.fy = ki.fy;
  s.K.cx = ki.cx;
  s.K.cy = ki.cy;
  s.K.width = ki.width;
  s.K.height = ki.height;
  s.T_depth_nominal = s.cell.T_base_depth.inverse() * s.cell.T_base_part;
  s.params.expectTable = true;
  s.params.expectedNormal = Eigen::Vector3d(0, 0, -1);
  s.params.expectedD = 0.9;
  s.params.T_base_depth = s.cell.T_base_depth;
  s.params.projectorCentre = s.config.t_camera_projector;
  return s;
}

Eigen::Isometry3d offsetPose(const Eigen::Isometry3d& T, double dx, double dy, double yaw) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
  out.translation() += Eigen::Vector3d(dx, dy, 0);
  return out;
}

core::DepthCloud render(const Scene& s, const Eigen::Isometry3d& T_world_part, uint64_t frame) {
  devices::SimDepthCameraConfig c = s.config;
  c.T_world_part = T_world_part;
  auto cam = devices::SimDepthCamera::create(c);
  if (!cam) return {};
  const auto cap = (*cam)->render(frame);
  auto cloud = core::depthImageToCloud(cap.frame.depthM, cap.frame.width, cap.frame.height, s.K);
  return cloud ? *cloud : core::DepthCloud{};
}

// A closed, outward-oriented box [-a/2, a/2] x [-b/2, b/2] x [0, c] (metres).
core::Mesh makeBar(double a, double b, double c) {
  core::Mesh m;
  m.name = "bar";
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * b, i & 4 ? c : 0.0);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  m.computeNormals();
  return m;
}

// Two boxes standing over the ends of a bar of length `length` along the part's x at the nominal pose.
void coverBarEnds(Scene& s, double length) {
  for (double side : {-1.0, 1.0}) {
    devices::SimClutterObject o;
    o.sizeM = Eigen::Vector3d(0.03, 0.07, 0.03);
    o.T_world_object.translation() =
        s.cell.T_base_part.translation() + Eigen::Vector3d(side * (0.5 * length + 0.003), 0, 0);
    s.config.clutter.push_back(o);
  }
}

void errors(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& tMm, double& rDeg) {
  tMm = (a.translation() - b.translation()).norm() * 1000;
  rDeg = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / kPi;
}

}  // namespace

class TestRegistration : public QObject {
  Q_OBJECT

 private slots:
  void simulatedPlacementsRecoverPose_data() {
    QTest::addColumn<QString>("part");
    QTest::newRow("mirror") << "mirror";
    QTest::newRow("mouse") << "mouse";
  }
  void simulatedPlacementsRecoverPose() {
    QFETCH(QString, part);
    const core::Mesh& mesh = demo(part.toStdString());
    QVERIFY(!mesh.empty());
    const Scene s = makeScene(mesh, true);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> off(-0.03, 0.03), yaw(-15 * kPi / 180, 15 * kPi / 180);
    double sumT = 0, sumR = 0;
    const int n = 6;
    for (int i = 0; i < n; ++i) {
      const Eigen::Isometry3d T_true = offsetPose(s.cell.T_base_part, off(rng), off(rng), yaw(rng));
      const core::DepthCloud cloud = render(s, T_true, static_cast<uint64_t>(i));
      QCOMPARE(cloud.width, 640);
      core::JobContext job;
      auto loc = core::localisePart(cloud, s.K, mesh, s.T_depth_nominal, s.params, job);
      QVERIFY2(loc.ok(), loc.ok() ? "" : loc.error().toString().c_str());
      QVERIFY2(loc->verdict == core::LocaliseVerdict::kOk, loc->message.c_str());
      QVERIFY(core::requireLocalised(*loc).ok());
      double t = 0, r = 0;
      errors(loc->T_base_part, T_true, t, r);
      QVERIFY2(t < 2.0, qPrintable(QString("placement %1: %2 mm").arg(i).arg(t)));
      QVERIFY2(r < 1.0, qPrintable(QString("placement %1: %2 deg").arg(i).arg(r)));
      sumT += t;
      sumR += r;
      QVERIFY(loc->rmsM < 0.002);
      QVERIFY(loc->fitness > 0.9);
      QVERIFY2(loc->translationObservability > 0.1,
               qPrintable(QString("observability %1").arg(loc->translationObservability)));
    }
    qInfo("%s: mean %.3f mm, %.3f deg", qPrintable(part), sumT / n, sumR / n);
    QVERIFY(sumT / n <= 1.0);
    QVERIFY(sumR / n <= 0.5);
  }

  void planeInCloudFrame() {
    const Scene s = makeScene(demo("mirror"), false);
    const core::DepthCloud cloud = render(s, s.cell.T_base_part, 0);
    auto plane = core::fitTablePlane(cloud, s.params);
    QVERIFY(plane.ok());
    QVERIFY(std::abs(plane->normal.dot(Eigen::Vector3d(0, 0, -1)) - 1) < 1e-4);
    QVERIFY(std::abs(plane->d - 0.9) < 0.002);
  }

  void deterministicForSeed() {
    const Scene s = makeScene(demo("mouse"), true);
    const Eigen::Isometry3d T_true = offsetPose(s.cell.T_base_part, 0.012, -0.02, 0.1);
    const core::DepthCloud cloud = render(s, T_true, 3);
    core::JobContext job;
    auto a = core::localisePart(cloud, s.K, demo("mouse"), s.T_depth_nominal, s.params, job);
    auto b = core::localisePart(cloud, s.K, demo("mouse"), s.T_depth_nominal, s.params, job);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a->T_depth_part.matrix() == b->T_depth_part.matrix());
    QCOMPARE(a->rmsM, b->rmsM);
  }

  void bottleYawIsAmbiguous() {
    const core::Mesh& mesh = demo("bottle");
    const Scene s = makeScene(mesh, false);
    const Eigen::Isometry3d T_true = offsetPose(s.cell.T_base_part, 0.015, 0.01, 0.2);
    core::JobContext job;
    auto loc = core::localisePart(render(s, T_true, 1), s.K, mesh, s.T_depth_nominal, s.params, job);
    QVERIFY(loc.ok());
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kAmbiguous, loc->message.c_str());
    QCOMPARE(loc->unobservable, std::string("yaw"));
    QVERIFY(loc->message.find("yaw") != std::string::npos);
    QVERIFY(!core::requireLocalised(*loc).ok());
    double t = 0, r = 0;
    errors(loc->T_base_part, T_true, t, r);
    QVERIFY2(t < 1.5, qPrintable(QString("%1 mm").arg(t)));
  }

  // A straight strip whose ends are not seen against the table (boxes stand over them, or the bar is longer
  // than the view): the position along it is not observable.
  void slidingStripIsAmbiguous_data() {
    QTest::addColumn<double>("length");
    QTest::addColumn<bool>("covered");
    QTest::newRow("ends under boxes") << 0.20 << true;
    QTest::newRow("longer than the view") << 1.10 << false;
  }
  void slidingStripIsAmbiguous() {
    QFETCH(double, length);
    QFETCH(bool, covered);
    const core::Mesh bar = makeBar(length, 0.03, 0.02);
    Scene s = makeScene(bar, false);
    if (covered) coverBarEnds(s, length);
    const Eigen::Isometry3d T_true = offsetPose(s.cell.T_base_part, 0.004, 0.006, 0.0);
    core::JobContext job;
    auto loc = core::localisePart(render(s, T_true, 2), s.K, bar, s.T_depth_nominal, s.params, job);
    QVERIFY(loc.ok());
    qInfo("%s: %s (observability %.4f)", QTest::currentDataTag(), loc->message.c_str(),
          loc->translationObservability);
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kAmbiguous, loc->message.c_str());
    QCOMPARE(loc->unobservable, std::string("translation"));
    QVERIFY(loc->message.find("slides along itself") != std::string::npos);
    QVERIFY(!core::requireLocalised(*loc).ok());
    // The free direction is the bar's axis: world x, i.e. depth x (the camera looks down, x kept).
    const Eigen::Vector3d axis_depth = s.cell.T_base_depth.linear().transpose() * Eigen::Vector3d::UnitX();
    QVERIFY2(std::abs(loc->freeDirection_depth.dot(axis_depth)) > 0.99,
             qPrintable(QString("free direction %1 %2 %3")
                            .arg(loc->freeDirection_depth.x())
                            .arg(loc->freeDirection_depth.y())
                            .arg(loc->freeDirection_depth.z())));
    QVERIFY(loc->translationObservability < s.params.minTranslationObservability);
    // Across the bar the position is found; along it it stays nominal.
    const Eigen::Vector3d d = loc->T_base_part.translation() - T_true.translation();
    QVERIFY2(std::abs(d.y()) < 0.001, qPrintable(QString("across %1 mm").arg(d.y() * 1000)));
    QVERIFY2(std::abs(d.x() + 0.004) < 0.001, qPrintable(QString("along %1 mm").arg(d.x() * 1000)));
  }

  // The same bar with its ends in view: both directions observable, localised.
  void stripWithVisibleEndsIsOk() {
    const core::Mesh bar = makeBar(0.20, 0.03, 0.02);
    const Scene s = makeScene(bar, false);
    const Eigen::Isometry3d T_true = offsetPose(s.cell.T_base_part, 0.004, 0.006, 0.05);
    core::JobContext job;
    auto loc = core::localisePart(render(s, T_true, 2), s.K, bar, s.T_depth_nominal, s.params, job);
    QVERIFY(loc.ok());
    qInfo("bar: %s (observability %.4f)", loc->message.c_str(), loc->translationObservability);
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kOk, loc->message.c_str());
    QVERIFY(loc->unobservable.empty());
    QVERIFY(loc->freeDirection_depth.isZero());
    QVERIFY(loc->translationObservability > 0.05);
    double t = 0, r = 0;
    errors(loc->T_base_part, T_true, t, r);
    QVERIFY2(t < 1.0, qPrintable(QString("%1 mm").arg(t)));
  }

  void noPlaneInRandomPoints() {
    core::DepthCloud cloud;
    cloud.width = 640;
    cloud.height = 480;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f), z(0.5f, 1.5f);
    for (int i = 0; i < 640 * 480; ++i) cloud.points.emplace_back(u(rng), u(rng), z(rng));
    const Scene s = makeScene(demo("mirror"), false);
    core::JobContext job;
    auto loc = core::localisePart(cloud, s.K, demo("mirror"), s.T_depth_nominal, s.params, job);
    QVERIFY(loc.ok());
    QCOMPARE(loc->verdict, core::LocaliseVerdict::kNoPlane);
    QVERIFY(!loc->message.empty());
    QCOMPARE(core::requireLocalised(*loc).error().code, core::ErrorCode::kNotFound);
  }

  void noHoleOnEmptyTable() {
    Scene s = makeScene(demo("mirror"), true);
    s.config.partMesh = core::Mesh{};
    core::JobContext job;
    auto loc = core::localisePart(render(s, s.cell.T_base_part, 0), s.K, demo("mirror"), s.T_depth_nominal,
                                  s.params, job);
    QVERIFY(loc.ok());
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kNoHole, loc->message.c_str());
    QVERIFY(!loc->holeFound);
  }

  void footprintMismatchForWrongPart() {
    const Scene s = makeScene(demo("mouse"), false);  // the mouse is on the table
    core::JobContext job;
    auto loc = core::localisePart(render(s, s.cell.T_base_part, 0), s.K, demo("mirror"), s.T_depth_nominal,
                                  s.params, job);
    QVERIFY(loc.ok());
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kFootprintMismatch, loc->message.c_str());
    QVERIFY(loc->holeFound);
    QCOMPARE(core::requireLocalised(*loc).error().code, core::ErrorCode::kCorruptData);
  }

  void notConvergedWithOneIteration() {
    Scene s = makeScene(demo("mirror"), false);
    s.params.maxIcpIterations = 1;
    s.params.maxOuterIterations = 1;
    core::JobContext job;
    auto loc = core::localisePart(render(s, offsetPose(s.cell.T_base_part, 0.02, 0.02, 0.2), 0), s.K,
                                  demo("mirror"), s.T_depth_nominal, s.params, job);
    QVERIFY(loc.ok());
    QVERIFY2(loc->verdict == core::LocaliseVerdict::kNotConverged, loc->message.c_str());
  }

  void badInputsAreErrors() {
    const Scene s = makeScene(demo("mirror"), false);
    core::JobContext job;
    core::DepthCloud unorganised;
    unorganised.width = 10;
    unorganised.height = 1;
    unorganised.points.assign(10, Eigen::Vector3f(0, 0, 1));
    auto a = core::localisePart(unorganised, s.K, demo("mirror"), s.T_depth_nominal, s.params, job);
    QVERIFY(!a.ok());
    QCOMPARE(a.error().code, core::ErrorCode::kInvalidArgument);
    const core::DepthCloud cloud = render(s, s.cell.T_base_part, 0);
    auto b = core::localisePart(cloud, s.K, core::Mesh{}, s.T_depth_nominal, s.params, job);
    QVERIFY(!b.ok());
    QCOMPARE(b.error().code, core::ErrorCode::kInvalidArgument);
    core::DepthIntrinsics badK = s.K;
    badK.fx = 0;
    auto c = core::localisePart(cloud, badK, demo("mirror"), s.T_depth_nominal, s.params, job);
    QVERIFY(!c.ok());
    core::DepthCloud empty;
    QCOMPARE(core::fitTablePlane(empty, s.params).error().code, core::ErrorCode::kEmpty);
    QCOMPARE(core::findTableHoles(unorganised, core::TablePlane{}).error().code,
             core::ErrorCode::kInvalidArgument);
    auto holes = core::findTableHoles(cloud, *core::fitTablePlane(cloud, s.params));
    QVERIFY(holes.ok());
    QCOMPARE(holes->size(), cloud.points.size());
    core::JobContext cancelled;
    cancelled.cancel();
    auto d = core::localisePart(cloud, s.K, demo("mirror"), s.T_depth_nominal, s.params, cancelled);
    QVERIFY(!d.ok());
    QCOMPARE(d.error().code, core::ErrorCode::kCancelled);
  }

  void verdictNames() {
    QCOMPARE(std::string(core::localiseVerdictName(core::LocaliseVerdict::kOk)), std::string("ok"));
    QCOMPARE(std::string(core::localiseVerdictName(core::LocaliseVerdict::kFootprintMismatch)),
             std::string("footprint_mismatch"));
  }
};

QTEST_GUILESS_MAIN(TestRegistration)
#include "tst_registration.moc"
