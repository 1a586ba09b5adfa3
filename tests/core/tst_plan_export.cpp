// Plan export: the JSON document, the CSV of passes, the URScript program and UR pose vectors.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <random>

#include "core/planning/plan_export.h"
#include "core/planning/tour_planner.h"

using namespace specscan::core;

namespace {

using Pose6 = Eigen::Matrix<double, 6, 1>;

Eigen::Isometry3d makePose(const Eigen::Vector3d& t, double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// A pass of the given length whose camera pose at the start is T (travel along its +x).
Patch makePatch(int region, const Eigen::Isometry3d& T_part_cameraStart, double length) {
  Patch p;
  p.region = region;
  p.points = {1, 2, 3};
  p.normal = -T_part_cameraStart.linear().col(2);
  p.maxAngleRad = 0.05 + 0.01 * region;
  p.T_part_patch = T_part_cameraStart;
  p.T_part_patch.translation() += 0.0157 * T_part_cameraStart.linear().col(2);
  p.lengthM = length;
  p.widthM = 0.012;
  p.depthM = 0.0011;
  p.T_part_cameraStart = T_part_cameraStart;
  p.T_part_cameraEnd = T_part_cameraStart;
  p.T_part_cameraEnd.translation() += length * T_part_cameraStart.linear().col(0);
  p.lineRateHz = 7352.941176470588;
  p.roiOffsetPx = 512 + region;
  p.roiWidthPx = 1024;
  p.lines = 1500 + region;
  return p;
}

// Two regions, three patches, a tour with one reversed pass; every stat distinct.
ScanPlan smallPlan() {
  ScanPlan plan;
  plan.partName = "bracket \"A\"\\ \xc3\xbc\n\tend";
  plan.params.segmentation.gammaRad = 0.3;
  plan.params.patches.betaRad = 0.15;
  plan.params.sampling.count = 12345;
  plan.params.sampling.seed = 42;
  plan.params.segmentation.strategy = SegmentationStrategy::kPaper;
  plan.params.exterior.mode = ExteriorMode::kLineEjection;
  plan.params.normals = NormalSource::kPcl;
  plan.params.patches.speedMps = 0.04;
  plan.params.patches.accelerationMps2 = 0.08;
  plan.params.patches.maxScanLengthM = 0.2;
  plan.params.transferSpeedMps = 0.2;
  plan.params.transferAccelerationMps2 = 0.4;
  plan.regions.meanNormals = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.6, 0, 0.8)};
  plan.regions.sizes = {700, 300};
  plan.regions.maxAngleRad = {0.2, 0.1};
  plan.regions.labels.assign(1000, 0);
  plan.patches.push_back(makePatch(0, makePose({0.01, 0.02, 0.13}, M_PI, {1, 0, 0}), 0.1));
  plan.patches.push_back(makePatch(0, makePose({0.01, 0.05, 0.13}, M_PI, {1, 0, 0}), 0.08));
  plan.patches.push_back(makePatch(1, makePose({0.12, -0.03, 0.09}, 2.4, {0.3, -0.8, 0.2}), 0.05));
  plan.tour.order = {2, 0, 1};
  plan.tour.reversed = {0, 1, 0};
  plan.tour.transferM = 0.3125;
  plan.tour.nearestNeighbourTransferM = 0.4375;
  plan.tour.scanM = 0.23;
  plan.tour.twoOptMoves = 2;
  plan.coverage.fraction = 0.987;
  plan.coverage.samples = 4000;
  plan.coverage.uncovered = {Eigen::Vector3d(0, 0, 0)};
  PlanStats& s = plan.stats;
  s.sampled = 12345;
  s.exterior = 1000;
  s.regions = 2;
  s.regionsBeforeSplit = 1;
  s.patches = 3;
  s.pathLengthM = 0.5425;
  s.nearestNeighbourPathLengthM = 0.6675;
  s.scanTimeS = 21.5;
  s.coverage = 0.987;
  s.samplingS = 0.011, s.exteriorS = 0.12, s.normalsS = 0.013, s.segmentationS = 0.14, s.patchesS = 0.015;
  s.tourS = 0.0016, s.coverageS = 0.17, s.totalS = 0.4706;
  return plan;
}

bool near(double a, double b, double tol = 1e-12) {
  return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

double rotationAngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolM, double tolRad) {
  return (a.translation() - b.translation()).norm() <= tolM &&
         rotationAngleBetween(a.linear(), b.linear()) <= tolRad;
}

QJsonObject parseJson(const std::string& text) {
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &err);
  if (err.error != QJsonParseError::NoError)
    qWarning("JSON: %s at %d", qPrintable(err.errorString()), err.offset);
  return doc.object();
}

Eigen::Isometry3d poseFromJson(const QJsonObject& o) {
  const QJsonArray p = o["position"].toArray(), r = o["rotation_vector"].toArray();
  Pose6 v;
  v << p[0].toDouble(), p[1].toDouble(), p[2].toDouble(), r[0].toDouble(), r[1].toDouble(), r[2].toDouble();
  return fromUrPose(v);
}

QString readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

}  // namespace

class TestPlanExport : public QObject {
  Q_OBJECT

 private slots:
  void urPoseRoundTrip() {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0), angle(0.0, M_PI);
    const double specials[] = {0.0,         1e-300,      1e-12,        1e-6, M_PI / 2,
                               M_PI - 1e-6, M_PI - 1e-9, M_PI - 1e-15, M_PI};
    double worstMatrix = 0, worstAngle = 0;
    for (int i = 0; i < 10000; ++i) {
      Eigen::Vector3d axis;
      do axis = Eigen::Vector3d(u(rng), u(rng), u(rng));
      while (axis.norm() < 1e-3 || axis.norm() > 1.0);
      axis.normalize();
      if (i % 10 == 0) axis = Eigen::Vector3d::Unit(i / 10 % 3);  // axis-aligned: the hard cases at pi
      const double a = i < 9 * 300 ? specials[i % 9] : angle(rng);
      const Eigen::Isometry3d T = makePose(Eigen::Vector3d(u(rng), u(rng), u(rng)), a, axis);
      const Pose6 p = toUrPose(T);
      QVERIFY(p.allFinite());
      QVERIFY(p.tail<3>().norm() <= M_PI + 1e-12);
      QCOMPARE(Eigen::Vector3d(p.head<3>()), T.translation());
      // Away from pi the vector is axis * angle itself; at pi either sign is the same rotation.
      if (a < M_PI - 1e-6) QVERIFY((p.tail<3>() - a * axis).norm() < 1e-9);
      const Eigen::Isometry3d back = fromUrPose(p);
      worstMatrix = std::max(worstMatrix, (back.matrix() - T.matrix()).cwiseAbs().maxCoeff());
      worstAngle = std::max(worstAngle, rotationAngleBetween(back.linear(), T.linear()));
    }
    qInfo("UR pose round trip over 10000 rotations: worst matrix element %.3g, worst angle %.3g rad",
          worstMatrix, worstAngle);
    QVERIFY(worstMatrix < 1e-12);
    QVERIFY(worstAngle < 1e-12);

    QCOMPARE(toUrPose(Eigen::Isometry3d::Identity()), Pose6::Zero().eval());
    QCOMPARE(fromUrPose(Pose6::Zero()).matrix(), Eigen::Matrix4d::Identity().eval());
    // A pendant may show a norm above pi: 1.5 pi about z is -0.5 pi about z.
    Pose6 big;
    big << 0.1, 0.2, 0.3, 0, 0, 1.5 * M_PI;
    const Pose6 canon = toUrPose(fromUrPose(big));
    QVERIFY((canon.tail<3>() - Eigen::Vector3d(0, 0, -0.5 * M_PI)).norm() < 1e-12);
  }

  void jsonRoundTrip() {
    const ScanPlan plan = smallPlan();
    const std::string text = planToJson(plan);
    QVERIFY(!text.empty() && text.back() == '\n');
    const QJsonObject o = parseJson(text);
    QVERIFY(!o.isEmpty());
    QCOMPARE(o["format"].toString(), QString("specscan-plan"));
    QCOMPARE(o["version"].toInt(), 1);
    QCOMPARE(o["units"].toString(), QString("m"));
    QCOMPARE(o["part"].toString().toStdString(), plan.partName);
    QVERIFY(o["generator"].toString().startsWith("SpecScan "));

    const QJsonObject params = o["params"].toObject();
    QVERIFY(near(params["gamma_deg"].toDouble(), 0.3 * 180 / M_PI));
    QVERIFY(near(params["beta_deg"].toDouble(), 0.15 * 180 / M_PI));
    QCOMPARE(params["samples"].toInt(), 12345);
    QCOMPARE(params["seed"].toInt(), 42);
    QCOMPARE(params["strategy"].toString(), QString("paper"));
    QCOMPARE(params["exterior_mode"].toString(), QString("line_ejection"));
    QCOMPARE(params["normals_source"].toString(), QString("pcl"));
    QCOMPARE(params["scan_direction"].toString(), QString("long_axis"));
    QVERIFY(near(params["speed_mps"].toDouble(), 0.04));
    QVERIFY(near(params["acceleration_mps2"].toDouble(), 0.08));
    QVERIFY(near(params["max_scan_length_m"].toDouble(), 0.2));
    QVERIFY(near(params["transfer_speed_mps"].toDouble(), 0.2));
    const QJsonObject optics = params["optics"].toObject();
    const CameraOptics& co = plan.params.patches.optics;
    QCOMPARE(optics["pixels"].toInt(), co.pixels);
    for (auto [key, value] :
         std::initializer_list<std::pair<const char*, double>>{{"pixel_size_m", co.pixelSizeM},
                                                               {"focal_length_m", co.focalLengthM},
                                                               {"f_number", co.fNumber},
                                                               {"working_distance_m", co.workingDistanceM},
                                                               {"max_line_rate_hz", co.maxLineRateHz},
                                                               {"field_of_view_m", co.fieldOfViewM()},
                                                               {"depth_of_view_m", co.depthOfViewM()}})
      QVERIFY2(near(optics[key].toDouble(), value), key);

    const QJsonObject stats = o["stats"].toObject();
    QCOMPARE(stats["N_M"].toInt(), 12345);
    QCOMPARE(stats["N_E"].toInt(), 1000);
    QCOMPARE(stats["N_R"].toInt(), 2);
    QCOMPARE(stats["N_R_before_split"].toInt(), 1);
    QCOMPARE(stats["patches"].toInt(), 3);
    const PlanStats& s = plan.stats;
    for (auto [key, value] : std::initializer_list<std::pair<const char*, double>>{
             {"coverage", s.coverage},
             {"path_length_m", s.pathLengthM},
             {"nn_path_length_m", s.nearestNeighbourPathLengthM},
             {"scan_time_s", s.scanTimeS},
             {"sampling_s", s.samplingS},
             {"exterior_s", s.exteriorS},
             {"normals_s", s.normalsS},
             {"segmentation_s", s.segmentationS},
             {"patches_s", s.patchesS},
             {"tour_s", s.tourS},
             {"coverage_s", s.coverageS},
             {"total_s", s.totalS}})
      QVERIFY2(stats[key].isDouble() && near(stats[key].toDouble(), value), key);
    QCOMPARE(o["coverage"].toObject()["uncovered_points"].toInt(), 1);

    const QJsonArray regions = o["regions"].toArray();
    QCOMPARE(regions.size(), 2);
    for (int r = 0; r < 2; ++r) {
      const QJsonObject reg = regions[r].toObject();
      QCOMPARE(reg["id"].toInt(), r);
      QCOMPARE(reg["size"].toInt(), plan.regions.sizes[r]);
      QVERIFY(near(reg["max_angle_deg"].toDouble(), plan.regions.maxAngleRad[r] * 180 / M_PI));
      const QJsonArray n = reg["normal"].toArray();
      QCOMPARE(n.size(), 3);
      for (int c = 0; c < 3; ++c) QVERIFY(near(n[c].toDouble(), plan.regions.meanNormals[r][c]));
    }

    const QJsonArray patches = o["patches"].toArray();
    QCOMPARE(patches.size(), 3);
    for (int i = 0; i < 3; ++i) {
      const Patch& p = plan.patches[i];
      const QJsonObject j = patches[i].toObject();
      QCOMPARE(j["id"].toInt(), i);
      QCOMPARE(j["region"].toInt(), p.region);
      QCOMPARE(j["point_count"].toInt(), 3);
      QVERIFY(near(j["length_m"].toDouble(), p.lengthM));
      QVERIFY(near(j["width_m"].toDouble(), p.widthM));
      QVERIFY(near(j["depth_m"].toDouble(), p.depthM));
      QVERIFY(near(j["line_rate_hz"].toDouble(), p.lineRateHz));
      QVERIFY(near(j["max_angle_deg"].toDouble(), p.maxAngleRad * 180 / M_PI));
      QCOMPARE(j["roi_offset_px"].toInt(), p.roiOffsetPx);
      QCOMPARE(j["roi_width_px"].toInt(), p.roiWidthPx);
      QCOMPARE(j["lines"].toInt(), p.lines);
      const QJsonArray m = j["T_part_patch"].toArray();
      QCOMPARE(m.size(), 16);
      for (int k = 0; k < 16; ++k) QCOMPARE(m[k].toDouble(), p.T_part_patch.matrix()(k / 4, k % 4));  // exact
      for (auto [key, T] : {std::pair<const char*, Eigen::Isometry3d>{"camera_start", p.T_part_cameraStart},
                            std::pair<const char*, Eigen::Isometry3d>{"camera_end", p.T_part_cameraEnd}}) {
        const QJsonObject cam = j[key].toObject();
        const QJsonArray cm = cam["matrix"].toArray();
        QCOMPARE(cm.size(), 16);
        for (int k = 0; k < 16; ++k) QCOMPARE(cm[k].toDouble(), T.matrix()(k / 4, k % 4));
        QVERIFY2(samePose(poseFromJson(cam), T, 1e-12, 1e-12), key);
      }
    }

    const QJsonObject tour = o["tour"].toObject();
    const QJsonArray order = tour["order"].toArray(), rev = tour["reversed"].toArray();
    QCOMPARE(order.size(), 3);
    QCOMPARE(rev.size(), 3);
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(order[k].toInt(), plan.tour.order[k]);
      QCOMPARE(rev[k].toInt(), int(plan.tour.reversed[k]));
    }
    QVERIFY(near(tour["transfer_m"].toDouble(), 0.3125));
    QVERIFY(near(tour["nn_transfer_m"].toDouble(), 0.4375));
    QVERIFY(near(tour["scan_m"].toDouble(), 0.23));
    QCOMPARE(tour["two_opt_moves"].toInt(), 2);
  }

  void jsonFullPrecision() {
    ScanPlan plan = smallPlan();
    plan.stats.scanTimeS = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
    plan.stats.pathLengthM = 1e-300;
    plan.stats.totalS = 6.02214076e23;
    const QJsonObject stats = parseJson(planToJson(plan))["stats"].toObject();
    QCOMPARE(stats["scan_time_s"].toDouble(), 0.1 + 0.2);
    QCOMPARE(stats["path_length_m"].toDouble(), 1e-300);
    QCOMPARE(stats["total_s"].toDouble(), 6.02214076e23);
  }

  void nonFiniteIsNull() {
    ScanPlan plan = smallPlan();
    plan.stats.coverage = std::nan("");
    plan.stats.scanTimeS = std::numeric_limits<double>::infinity();
    plan.patches[1].lineRateHz = -std::numeric_limits<double>::infinity();
    const std::string text = planToJson(plan);
    QVERIFY(text.find("nan") == std::string::npos);
    QVERIFY(text.find("inf") == std::string::npos);
    const QJsonObject o = parseJson(text);
    QVERIFY(!o.isEmpty());
    QVERIFY(o["stats"].toObject()["coverage"].isNull());
    QVERIFY(o["stats"].toObject()["scan_time_s"].isNull());
    QVERIFY(o["patches"].toArray()[1].toObject()["line_rate_hz"].isNull());
    QVERIFY(near(o["stats"].toObject()["total_s"].toDouble(), plan.stats.totalS));
  }

  void jsonEscapesAndEmptyPlan() {
    ScanPlan plan;
    plan.partName = "bad \xff utf8 \x01 ctl \"q\" \\ \xe6\x97\xa5";
    const QJsonObject o = parseJson(planToJson(plan));
    QVERIFY(!o.isEmpty());
    QCOMPARE(o["part"].toString(), QString::fromUtf8("bad \xef\xbf\xbd utf8 \x01 ctl \"q\" \\ \xe6\x97\xa5"));
    QCOMPARE(o["patches"].toArray().size(), 0);
    QCOMPARE(o["tour"].toObject()["order"].toArray().size(), 0);
  }

  void localeIndependent() {
    const std::string before = planToJson(smallPlan()) + planToCsv(smallPlan());
    if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8") && !std::setlocale(LC_NUMERIC, "de_DE"))
      QSKIP("no German locale installed");
    const std::string after = planToJson(smallPlan()) + planToCsv(smallPlan());
    std::setlocale(LC_NUMERIC, "C");
    QCOMPARE(after, before);
  }

  void csvRows() {
    const ScanPlan plan = smallPlan();
    const QStringList lines = QString::fromStdString(planToCsv(plan)).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 3);
    QCOMPARE(lines[0],
             QString("step,patch,region,reversed,start_x,start_y,start_z,start_rx,start_ry,start_rz,"
                     "end_x,end_y,end_z,end_rx,end_ry,end_rz,length_m,line_rate_hz,roi_offset_px,"
                     "roi_width_px,lines"));
    for (int k = 0; k < 3; ++k) {
      const QStringList f = lines[k + 1].split(',');
      QCOMPARE(f.size(), 21);
      const Patch& p = plan.patches[plan.tour.order[k]];
      QCOMPARE(f[0].toInt(), k);
      QCOMPARE(f[1].toInt(), plan.tour.order[k]);
      QCOMPARE(f[2].toInt(), p.region);
      QCOMPARE(f[3].toInt(), int(plan.tour.reversed[k]));
      Pose6 s, e;
      for (int c = 0; c < 6; ++c) s[c] = f[4 + c].toDouble(), e[c] = f[10 + c].toDouble();
      QVERIFY(samePose(fromUrPose(s), tourStartPose(plan.patches, plan.tour, k), 1e-12, 1e-12));
      QVERIFY(samePose(fromUrPose(e), tourEndPose(plan.patches, plan.tour, k), 1e-12, 1e-12));
      QCOMPARE(f[16].toDouble(), p.lengthM);
      QCOMPARE(f[17].toDouble(), p.lineRateHz);
      QCOMPARE(f[18].toInt(), p.roiOffsetPx);
      QCOMPARE(f[19].toInt(), p.roiWidthPx);
      QCOMPARE(f[20].toInt(), p.lines);
    }
    // The reversed pass (position 1, patch 0) starts where patch 0 ends.
    const QStringList f = lines[2].split(',');
    const Eigen::Vector3d end0 = plan.patches[0].T_part_cameraEnd.translation();
    QVERIFY(std::abs(f[4].toDouble() - end0.x()) < 1e-15 && std::abs(f[6].toDouble() - end0.z()) < 1e-15);
  }

  void urScriptProgram() {
    const ScanPlan plan = smallPlan();
    const Eigen::Isometry3d T_base_part = makePose({0.35, -0.12, 0.02}, 0.7, {0.1, 0.2, 1.0});
    const Eigen::Isometry3d T_flange_camera = makePose({0.0, 0.031, 0.085}, M_PI / 2, {1, 0, 0});
    UrScriptOptions opt;
    opt.approachClearanceM = 0.03;
    const std::string script = planToUrScript(plan, T_base_part, T_flange_camera, opt);
    QVERIFY(!script.empty());
    const QString s = QString::fromStdString(script);
    for (QChar c : s) QVERIFY(c.unicode() < 0x80);  // the controller wants ASCII
    QVERIFY(s.contains("\ndef specscan_scan():\n"));
    QVERIFY(s.endsWith("\nend\nspecscan_scan()\n"));
    QCOMPARE(s.count("set_tcp("), 1);
    QVERIFY(s.contains("\n# part: bracket \"A\"\\ ????end\n"));  // non-ASCII and control characters -> '?'

    const QRegularExpression poseRe(
        R"(p\[(-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+)\])");
    const QRegularExpression movelRe(R"(^  movel\((p\[[^\]]*\]), a=(\d+\.\d+), v=(\d+\.\d+)\)$)");
    auto parsePose = [&](const QString& text) {
      const auto m = poseRe.match(text);
      Pose6 v = Pose6::Constant(std::nan(""));
      if (m.hasMatch())
        for (int i = 0; i < 6; ++i) v[i] = m.captured(i + 1).toDouble();
      return fromUrPose(v);
    };

    struct Move {
      Eigen::Isometry3d T;
      double a, v;
    };
    std::vector<Move> moves;
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    for (const QString& line : s.split('\n')) {
      if (line.trimmed().startsWith("#") || line.trimmed().isEmpty()) continue;
      if (line.contains("set_tcp(")) tcp = parsePose(line);
      if (line.contains("movel(")) {
        const auto m = movelRe.match(line);
        QVERIFY2(m.hasMatch(), qPrintable(line));
        moves.push_back({parsePose(m.captured(1)), m.captured(2).toDouble(), m.captured(3).toDouble()});
      }
    }
    QVERIFY(samePose(tcp, T_flange_camera, 1e-6, 1e-6));
    QCOMPARE(moves.size(), size_t(4 * 3));

    const double v = 0.04, a = 0.08, runUp = v * v / (2 * a);  // 1 cm
    for (size_t k = 0; k < 3; ++k) {
      const Eigen::Isometry3d start = T_base_part * tourStartPose(plan.patches, plan.tour, k);
      const Eigen::Isometry3d end = T_base_part * tourEndPose(plan.patches, plan.tour, k);
      Eigen::Isometry3d runUpStart = start, runOutEnd = end, approach, retract;
      runUpStart.translation() -= runUp * start.linear().col(0);
      runOutEnd.translation() += runUp * end.linear().col(0);
      approach = runUpStart;
      approach.translation() -= 0.03 * start.linear().col(2);
      retract = runOutEnd;
      retract.translation() -= 0.03 * end.linear().col(2);
      const Move* m = &moves[4 * k];
      QVERIFY(samePose(m[0].T, approach, 1e-6, 1e-6));
      QVERIFY(samePose(m[1].T, runUpStart, 1e-6, 1e-6));
      QVERIFY(samePose(m[2].T, runOutEnd, 1e-6, 1e-6));
      QVERIFY(samePose(m[3].T, retract, 1e-6, 1e-6));
      QCOMPARE(m[0].v, 0.2);
      QCOMPARE(m[0].a, 0.4);
      QCOMPARE(m[1].v, 0.2);
      QCOMPARE(m[2].v, v);
      QCOMPARE(m[2].a, a);
      QCOMPARE(m[3].v, 0.2);
      // The scan move is one straight line through the pass: both pass ends lie on it.
      const Eigen::Vector3d dir = (m[2].T.translation() - m[1].T.translation()).normalized();
      for (const auto& T : {start, end}) {
        const Eigen::Vector3d d = T.translation() - m[1].T.translation();
        QVERIFY((d - d.dot(dir) * dir).norm() < 2e-6);
      }
      QVERIFY(dir.dot(start.linear().col(0)) > 1 - 1e-9);
      QVERIFY(std::abs((m[2].T.translation() - m[1].T.translation()).norm() -
                       (plan.patches[plan.tour.order[k]].lengthM + 2 * runUp)) < 2e-6);
    }

    // No clearance: one transfer and one scan move per pass.
    opt.approachClearanceM = 0.0;
    const QString s0 = QString::fromStdString(planToUrScript(plan, T_base_part, T_flange_camera, opt));
    QCOMPARE(s0.count(QRegularExpression(R"(^  movel\()", QRegularExpression::MultilineOption)), 2 * 3);
  }

  void urScriptRejectsBadInput() {
    const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
    ScanPlan empty = smallPlan();
    empty.tour = Tour{};
    QVERIFY(planToUrScript(empty, I, I).empty());
    auto r =
        writePlanUrScript(empty, I, I, QDir::tempPath().toStdString() + "/specscan-never-written.script");
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(!QFile::exists(QDir::tempPath() + "/specscan-never-written.script"));

    ScanPlan badIndex = smallPlan();
    badIndex.tour.order[1] = 7;
    QVERIFY(!validateForUrScript(badIndex, I, I).ok());
    QCOMPARE(QString::fromStdString(planToCsv(badIndex)).count('\n'), 1 + 2);  // the bad row is skipped
    QCOMPARE(writePlanCsv(badIndex, "/tmp/x.csv").error().code, ErrorCode::kInvalidArgument);

    ScanPlan slow = smallPlan();
    slow.params.patches.speedMps = 0.0;
    QVERIFY(!validateForUrScript(slow, I, I).ok());
    Eigen::Isometry3d scaled = I;
    scaled.linear() *= 1.01;
    QVERIFY(!validateForUrScript(smallPlan(), scaled, I).ok());
    QVERIFY(validateForUrScript(smallPlan(), I, I).ok());
  }

  void writesFiles() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const ScanPlan plan = smallPlan();
    const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
    const std::string json = dir.filePath("plan.json").toStdString();
    const std::string csv = dir.filePath("plan.csv").toStdString();
    const std::string script = dir.filePath("plan.script").toStdString();
    QVERIFY(writePlanJson(plan, json).ok());
    QVERIFY(writePlanCsv(plan, csv).ok());
    QVERIFY(writePlanUrScript(plan, I, I, script).ok());
    QCOMPARE(readAll(QString::fromStdString(json)).toStdString(), planToJson(plan));
    QCOMPARE(readAll(QString::fromStdString(csv)).toStdString(), planToCsv(plan));
    QCOMPARE(readAll(QString::fromStdString(script)).toStdString(), planToUrScript(plan, I, I));

    // Overwrite in place; no temporary files left behind.
    ScanPlan other = plan;
    other.partName = "second";
    QVERIFY(writePlanJson(other, json).ok());
    QCOMPARE(readAll(QString::fromStdString(json)).toStdString(), planToJson(other));
    const QStringList entries = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
    QCOMPARE(entries.size(), 3);

    // A relative path in the working directory.
    const QString old = QDir::currentPath();
    QVERIFY(QDir::setCurrent(dir.path()));
    const auto rel = writePlanCsv(plan, "relative.csv");
    QDir::setCurrent(old);
    QVERIFY(rel.ok());
    QVERIFY(QFile::exists(dir.filePath("relative.csv")));
  }

  void writeFailures() {
    const ScanPlan plan = smallPlan();
    const std::string missing = "/nonexistent-specscan-folder/sub/plan.json";
    auto r = writePlanJson(plan, missing);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kIoError);
    QVERIFY2(r.error().message.find("No such file or directory") != std::string::npos,
             r.error().message.c_str());
    QVERIFY(!r.error().context.empty());
    QVERIFY(!QFile::exists(QString::fromStdString(missing)));
    QVERIFY(!QDir("/nonexistent-specscan-folder").exists());

    QCOMPARE(writePlanJson(plan, "").error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(writePlanJson(plan, "/tmp/").error().code, ErrorCode::kInvalidArgument);

    // A path that is an existing folder: the rename fails and nothing is left next to it.
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir("taken"));
    auto r2 = writePlanJson(plan, dir.filePath("taken").toStdString());
    QVERIFY(!r2.ok());
    QCOMPARE(r2.error().code, ErrorCode::kIoError);
    QVERIFY(QFileInfo(dir.filePath("taken")).isDir());
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).size(), 1);
  }

  void realTourExports() {
    // A planned tour (with reversed passes) goes through every exporter and back.
    ScanPlan plan = smallPlan();
    plan.patches.clear();
    for (int i = 0; i < 40; ++i)
      plan.patches.push_back(makePatch(
          i % 3, makePose({0.02 * (i % 7), 0.03 * (i / 7), 0.1}, M_PI, {1, 0, 0}), 0.01 + 0.001 * i));
    auto tour = planTour(plan.patches);
    QVERIFY(tour.ok());
    plan.tour = *tour;
    QVERIFY(std::count(plan.tour.reversed.begin(), plan.tour.reversed.end(), 1) > 0);
    const QJsonObject o = parseJson(planToJson(plan));
    QCOMPARE(o["tour"].toObject()["order"].toArray().size(), 40);
    QCOMPARE(QString::fromStdString(planToCsv(plan)).count('\n'), 41);
    const std::string script =
        planToUrScript(plan, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
    QCOMPARE(QString::fromStdString(script).count("  movel("), 4 * 40);
  }
};

QTEST_GUILESS_MAIN(TestPlanExport)
#include "tst_plan_export.moc"
