// The line camera's mount on the flange refined from artefact points: exact, noisy, degenerate inputs, cell.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <random>

#include "core/calibration/line_camera_mount.h"
#include "core/cell/cell_description.h"

using namespace specscan::core;

namespace {

// Artefact points on a gauge block with steps (base frame) seen along the camera line (y_camera = 0) from
// flange poses above it; the camera locates each in its frame.
std::vector<LineCameraObservation> observations(const Eigen::Isometry3d& T_flange_camera, double noiseM,
                                                unsigned seed, bool collinear = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0, 1);
  std::vector<LineCameraObservation> obs;
  for (int pose = 0; pose < 6; ++pose) {
    Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
    T_base_flange.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                              Eigen::AngleAxisd(collinear ? 0.0 : 0.3 * u(rng), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(collinear ? 0.0 : 0.2 * u(rng), Eigen::Vector3d::UnitY()))
                                 .toRotationMatrix();
    T_base_flange.translation() = Eigen::Vector3d(0.02 * u(rng), -0.30 + 0.02 * u(rng), 0.25);
    for (int k = 0; k < 5; ++k) {
      // A point on the camera's line of sight plane at the working distance +- a step height.
      const Eigen::Vector3d q_true(0.02 * (k - 2), 0, 0.15 + 0.02 * (k % 2) + 0.01 * u(rng));
      LineCameraObservation o;
      o.T_base_flange = T_base_flange;
      o.point_base = T_base_flange * T_flange_camera * q_true;
      o.point_camera = q_true + noiseM * Eigen::Vector3d(n(rng), n(rng), n(rng));
      if (collinear)
        o.point_camera.z() = 0.15, o.point_base = T_base_flange * T_flange_camera * o.point_camera;
      obs.push_back(o);
    }
  }
  return obs;
}

Eigen::Isometry3d trueMount() {
  Eigen::Isometry3d T = CellDescription::defaultFlangeCamera();
  T.translation() += Eigen::Vector3d(0.0012, -0.0008, 0.0021);
  T.linear() = T.linear() * Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  return T;
}

}  // namespace

class TestLineCameraMount : public QObject {
  Q_OBJECT

 private slots:
  void exact() {
    const auto truth = trueMount();
    auto r = refineLineCameraMount(observations(truth, 0, 1), CellDescription::defaultFlangeCamera());
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QVERIFY((r->T_flange_camera.translation() - truth.translation()).norm() < 1e-9);
    QVERIFY(Eigen::AngleAxisd(r->T_flange_camera.linear().transpose() * truth.linear()).angle() < 1e-9);
    QVERIFY(r->rmsM < 1e-9);
    QCOMPARE(r->residualsM.size(), size_t(30));
    QVERIFY(std::abs(r->changeFromNominalM - 0.0025) < 0.0001);
    QVERIFY(r->warnings.empty());
  }

  void noisy() {
    const auto truth = trueMount();
    auto r = refineLineCameraMount(observations(truth, 50e-6, 2), CellDescription::defaultFlangeCamera());
    QVERIFY(r.ok());
    const double dp = (r->T_flange_camera.translation() - truth.translation()).norm();
    const double dr = Eigen::AngleAxisd(r->T_flange_camera.linear().transpose() * truth.linear()).angle();
    qInfo("50 um point noise, 30 points: mount error %.1f um, %.4f deg, rms %.1f um", dp * 1e6,
          dr * 180 / M_PI, r->rmsM * 1e6);
    QVERIFY(dp < 100e-6);
    QVERIFY(dr < 0.1 * M_PI / 180);
    QVERIFY(r->rmsM > 30e-6 && r->rmsM < 150e-6);
  }

  void farFromCadWarns() {
    Eigen::Isometry3d truth = trueMount();
    truth.translation().z() += 0.01;
    auto r = refineLineCameraMount(observations(truth, 0, 3), CellDescription::defaultFlangeCamera());
    QVERIFY(r.ok());
    QCOMPARE(r->warnings.size(), size_t(1));
    QVERIFY(r->warnings[0].find("holder") != std::string::npos);
  }

  void degenerate() {
    const auto truth = trueMount();
    auto few = observations(truth, 0, 4);
    few.resize(2);
    auto r = refineLineCameraMount(few, truth);
    QVERIFY(!r.ok());
    QVERIFY(r.error().message.find("too few observations: 2") != std::string::npos);
    // One flange pose, points along one line: the rotation about the line is free.
    auto line = observations(truth, 0, 5, true);
    line.resize(5);
    auto c = refineLineCameraMount(line, truth);
    QVERIFY(!c.ok());
    QVERIFY2(c.error().message.find("collinear") != std::string::npos, c.error().message.c_str());
    auto nan = observations(truth, 0, 6);
    nan[3].point_camera.x() = std::nan("");
    auto n = refineLineCameraMount(nan, truth);
    QVERIFY(!n.ok());
    QVERIFY(n.error().message.find("observation 3 is not finite") != std::string::npos);
  }

  void cellRoundTrip() {
    const auto truth = trueMount();
    const auto obs = observations(truth, 0, 7);
    auto r = refineLineCameraMount(obs, CellDescription::defaultFlangeCamera());
    QVERIFY(r.ok());
    CellDescription cell;
    applyLineCameraMountToCell(*r, obs.size(), "2026-12-13T04:00:00Z", cell);
    QTemporaryDir dir;
    const std::string path = dir.filePath("cell.json").toStdString();
    QVERIFY(saveCellDescription(cell, path).ok());
    auto back = loadCellDescription(path);
    QVERIFY(back.ok());
    QVERIFY((back->T_flange_camera.matrix() - r->T_flange_camera.matrix()).cwiseAbs().maxCoeff() < 1e-12);
    QCOMPARE(back->calibration.residuals.at("line_camera_mount_observations"), 30.0);
    QCOMPARE(back->calibration.date, std::string("2026-12-13T04:00:00Z"));
  }
};

QTEST_GUILESS_MAIN(TestLineCameraMount)
#include "tst_line_camera_mount.moc"
