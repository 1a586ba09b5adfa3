#include "app/cli/cli_localise.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <random>

#include "app/cli/cli_common.h"
#include "core/mesh/mesh_loader.h"
#include "core/registration/depth_io.h"
#include "devices/run/sim_cell.h"

namespace specscan::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

core::Result<std::vector<double>> numberList(const QString& text, int count, const std::string& option) {
  const QStringList parts = text.split(',');
  std::vector<double> out;
  for (const QString& p : parts) {
    bool ok = false;
    const double v = p.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) break;
    out.push_back(v);
  }
  if (static_cast<int>(out.size()) != count || parts.size() != count)
    return core::Error(core::ErrorCode::kInvalidArgument,
                       "--" + option + " must be " + std::to_string(count) +
                           " comma-separated numbers, got '" + text.toStdString() + "'");
  return out;
}

QJsonArray matrixJson(const Eigen::Isometry3d& T) {
  QJsonArray a;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.append(T.matrix()(r, c));
  return a;
}

std::string lowerSuffix(const QString& path) {
  return QFileInfo(path).suffix().toLower().toStdString();
}

}  // namespace

SimLocaliseScene makeSimScene(const core::CellDescription& cell, const core::Mesh& mesh, int clutterCount,
                              uint64_t seed) {
  SimLocaliseScene scene;
  scene.cell = cell;
  scene.config = devices::simDepthScene(cell, mesh, cell.T_base_part, seed);
  const Eigen::Isometry3d T_world_table = scene.config.T_world_table;
  scene.T_depth_partNominal = cell.T_base_depth.inverse() * cell.T_base_part;

  // Clutter: boxes and cylinders on the table, away from the part.
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  const double partRadius = 0.5 * Eigen::Vector2d(bounds.sizes().x(), bounds.sizes().y()).norm();
  std::mt19937_64 rng(seed * 7919 + 17);
  std::uniform_real_distribution<double> ux(-0.40, 0.40), uy(-0.30, 0.30), us(0.03, 0.08), uh(0.02, 0.10),
      ua(-kPi, kPi);
  const Eigen::Vector3d partCentre = scene.config.T_world_part.translation();
  for (int i = 0, tries = 0; i < clutterCount && tries < 200; ++tries) {
    const Eigen::Vector3d c = T_world_table * Eigen::Vector3d(ux(rng), uy(rng), 0);
    const double size = us(rng);
    const double dist = Eigen::Vector2d((c - partCentre).x(), (c - partCentre).y()).norm();
    if (dist < partRadius + 0.12 + size) continue;
    devices::SimClutterObject o;
    o.shape =
        (i % 2 == 0) ? devices::SimClutterObject::Shape::kBox : devices::SimClutterObject::Shape::kCylinder;
    o.sizeM = Eigen::Vector3d(size, size * 0.8, uh(rng));
    o.T_world_object = T_world_table;
    o.T_world_object.translation() = c;
    o.T_world_object.rotate(Eigen::AngleAxisd(ua(rng), Eigen::Vector3d::UnitZ()));
    scene.config.clutter.push_back(o);
    ++i;
  }
  return scene;
}

Eigen::Isometry3d offsetPartPose(const Eigen::Isometry3d& T_base_partNominal, double dx, double dy,
                                 double yaw) {
  Eigen::Isometry3d T = T_base_partNominal;
  T.linear() =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_base_partNominal.linear();
  T.translation() += Eigen::Vector3d(dx, dy, 0);
  return T;
}

core::LocaliseParams cellLocaliseParams(const core::CellDescription& cell) {
  core::LocaliseParams params;
  const Eigen::Isometry3d T_depth_base = cell.T_base_depth.inverse();
  const Eigen::Vector3d n = (T_depth_base.linear() * cell.tableNormal_base).normalized();
  const Eigen::Vector3d p = T_depth_base * cell.tablePoint_base;
  params.expectTable = true;
  params.expectedNormal = n;
  params.expectedD = -n.dot(p);
  params.T_base_depth = cell.T_base_depth;
  return params;
}

void poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& translationM,
               double& rotationRad) {
  translationM = (a.translation() - b.translation()).norm();
  rotationRad = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

int runLocalise(const QStringList& arguments) {
  const auto start = std::chrono::steady_clock::now();
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Finds the part on the table from one depth frame: table plane, the hole the specular part leaves, "
      "registration of the predicted hole boundary to the measured one. Exit 0 when the pose can be used, "
      "2 (reason on stderr) otherwise.");
  parser.addHelpOption();
  parser.addOption(
      {"cloud",
       "Depth data: organised .pcd / .ply point cloud (metres, depth camera frame) or depth image "
       "(.png / .tif 16-bit mm, .exr float metres; needs --intrinsics).",
       "FILE"});
  parser.addOption({"sim", "Render the frame with the simulated depth camera in the default cell."});
  parser.addOption({"part", "Part mesh or demo part (default demo:mirror).", "MESH"});
  parser.addOption({"cell", "Cell description file (default: the built-in nominal cell).", "FILE"});
  parser.addOption(
      {"nominal",
       "Nominal part position on the table in the base frame, x,y in mm and yaw in deg (default: "
       "the cell's T_base_part).",
       "X,Y,YAW"});
  parser.addOption(
      {"intrinsics", "Depth intrinsics fx,fy,cx,cy in pixels (default: the cell's).", "FX,FY,CX,CY"});
  parser.addOption(
      {"sim-offset", "--sim: true offset of the part from nominal, x,y in mm, yaw in deg.", "X,Y,YAW"});
  parser.addOption({"clutter", "--sim: number of clutter objects on the table (default 4).", "N"});
  parser.addOption({"seed", "Seed of the simulator's noise and of RANSAC (default 1).", "N"});
  parser.addOption({"json", "Print one JSON object."});
  addMeshLoadOptions(parser);
  if (!parser.parse(QStringList{"specscan-cli localise"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (parser.isSet("cloud") == parser.isSet("sim"))
    return reportUsageError("localise needs exactly one of --cloud FILE or --sim (see --help)");

  uint64_t seed = 1;
  if (parser.isSet("seed")) {
    bool ok = false;
    seed = parser.value("seed").toULongLong(&ok);
    if (!ok)
      return reportUsageError("--seed must be a non-negative integer, not '" + parser.value("seed") + "'");
  }
  int clutter = 4;
  if (parser.isSet("clutter")) {
    bool ok = false;
    clutter = parser.value("clutter").toInt(&ok);
    if (!ok || clutter < 0 || clutter > 50)
      return reportUsageError("--clutter must be an integer in [0, 50]");
  }

  core::CellDescription cell;
  if (parser.isSet("cell")) {
    auto c = core::loadCellDescription(parser.value("cell").toStdString());
    if (!c) return reportError(c.error());
    cell = *c;
  }
  if (parser.isSet("nominal")) {
    auto v = numberList(parser.value("nominal"), 3, "nominal");
    if (!v) return reportError(v.error());
    Eigen::Isometry3d T = cell.T_base_part;
    T.translation().x() = (*v)[0] / 1000.0;
    T.translation().y() = (*v)[1] / 1000.0;
    T.linear() = Eigen::AngleAxisd((*v)[2] * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    cell.T_base_part = T;
  }
  if (parser.isSet("intrinsics")) {
    auto k = core::parseIntrinsics(parser.value("intrinsics").toStdString(), cell.depthIntrinsics.width,
                                   cell.depthIntrinsics.height);
    if (!k) return reportError(k.error());
    cell.depthIntrinsics = *k;
  }
  auto meshOptions = meshLoadOptions(parser);
  if (!meshOptions) return reportError(meshOptions.error());
  const std::string partSource = parser.isSet("part") ? parser.value("part").toStdString() : "demo:mirror";
  auto loaded = core::loadMesh(partSource, *meshOptions);
  if (!loaded) return reportError(loaded.error());
  const core::Mesh& mesh = loaded->mesh;

  core::LocaliseParams params = cellLocaliseParams(cell);
  params.seed = seed;
  core::DepthCloud cloud;
  core::DepthIntrinsics K = cell.depthIntrinsics;
  const Eigen::Isometry3d T_depth_partNominal = cell.T_base_depth.inverse() * cell.T_base_part;
  bool haveTruth = false;
  Eigen::Isometry3d T_depth_partTrue = Eigen::Isometry3d::Identity();
  if (parser.isSet("sim")) {
    double dx = 0, dy = 0, yaw = 0;
    if (parser.isSet("sim-offset")) {
      auto v = numberList(parser.value("sim-offset"), 3, "sim-offset");
      if (!v) return reportError(v.error());
      dx = (*v)[0] / 1000.0;
      dy = (*v)[1] / 1000.0;
      yaw = (*v)[2] * kPi / 180.0;
    }
    SimLocaliseScene scene = makeSimScene(cell, mesh, clutter, seed);
    scene.config.intrinsics.fx = K.fx;
    scene.config.intrinsics.fy = K.fy;
    scene.config.intrinsics.cx = K.cx;
    scene.config.intrinsics.cy = K.cy;
    scene.config.intrinsics.width = K.width;
    scene.config.intrinsics.height = K.height;
    const Eigen::Isometry3d T_base_true = offsetPartPose(cell.T_base_part, dx, dy, yaw);
    scene.config.T_world_part = cell.T_world_base * T_base_true;
    params.projectorCentre = scene.config.t_camera_projector;
    auto camera = devices::SimDepthCamera::create(scene.config);
    if (!camera) return reportError(camera.error());
    const devices::SimDepthCapture cap = (*camera)->render(0);
    auto c = core::depthImageToCloud(cap.frame.depthM, cap.frame.width, cap.frame.height, K);
    if (!c) return reportError(c.error());
    cloud = std::move(*c);
    haveTruth = true;
    T_depth_partTrue = cell.T_base_depth.inverse() * T_base_true;
  } else {
    const QString path = parser.value("cloud");
    const std::string ext = lowerSuffix(path);
    core::Result<core::DepthCloud> c = (ext == "pcd" || ext == "ply")
                                           ? core::loadPointCloud(path.toStdString())
                                           : core::loadDepthImageAsCloud(path.toStdString(), K);
    if (!c) return reportError(c.error());
    cloud = std::move(*c);
    if (!cloud.organised())
      return reportError(core::Error(
          core::ErrorCode::kInvalidArgument,
          "localise needs an organised cloud (image-shaped); " + path.toStdString() + " is unorganised"));
    K.width = cloud.width;
    K.height = cloud.height;
    params.expectTable = parser.isSet("cell");
  }

  core::JobContext job;
  auto result = core::localisePart(cloud, K, mesh, T_depth_partNominal, params, job);
  if (!result) return reportError(result.error());
  const core::Localisation& loc = *result;
  double tErr = 0, rErr = 0;
  if (haveTruth) poseError(loc.T_depth_part, T_depth_partTrue, tErr, rErr);

  if (parser.isSet("json")) {
    QJsonObject o;
    o["verdict"] = core::localiseVerdictName(loc.verdict);
    o["message"] = QString::fromStdString(loc.message);
    o["plane_found"] = loc.planeFound;
    o["hole_found"] = loc.holeFound;
    o["plane"] = loc.planeFound ? QJsonValue(QJsonArray{loc.plane.normal.x(), loc.plane.normal.y(),
                                                        loc.plane.normal.z(), loc.plane.d})
                                : QJsonValue();
    o["pose"] = matrixJson(loc.T_depth_part);
    o["pose_base"] = matrixJson(loc.T_base_part);
    o["offset_mm"] = QJsonArray{loc.offsetM.x() * 1000, loc.offsetM.y() * 1000};
    o["yaw_offset_deg"] = loc.yawOffsetRad * 180 / kPi;
    o["rms_mm"] = std::isfinite(loc.rmsM) ? QJsonValue(loc.rmsM * 1000) : QJsonValue();
    o["fitness"] = loc.fitness;
    o["boundary_mean_mm"] = loc.boundaryMeanM * 1000;
    o["boundary_std_mm"] = loc.boundaryStdM * 1000;
    o["area_ratio"] = loc.areaRatio;
    o["boundary_points"] = static_cast<double>(loc.measuredBoundaryCount);
    o["unobservable"] = QString::fromStdString(loc.unobservable);
    o["free_direction"] =
        loc.freeDirection_depth.isZero()
            ? QJsonValue()
            : QJsonValue(QJsonArray{loc.freeDirection_depth.x(), loc.freeDirection_depth.y(),
                                    loc.freeDirection_depth.z()});
    o["translation_observability"] = loc.translationObservability;
    o["registration_seconds"] = loc.seconds;
    o["seconds"] = secondsSince(start);
    if (haveTruth) {
      o["translation_error_mm"] = tErr * 1000;
      o["rotation_error_deg"] = rErr * 180 / kPi;
    }
    printJsonLine(o);
  } else {
    std::printf("verdict: %s\n%s\n", core::localiseVerdictName(loc.verdict), loc.message.c_str());
    if (loc.planeFound)
      std::printf("table plane (depth frame): %.5f %.5f %.5f %.5f (%zu inliers, rms %.2f mm)\n",
                  loc.plane.normal.x(), loc.plane.normal.y(), loc.plane.normal.z(), loc.plane.d,
                  loc.plane.inlierCount, loc.plane.rmsM * 1000);
    std::printf("offset from nominal: %.2f mm, %.2f mm, yaw %.3f deg\n", loc.offsetM.x() * 1000,
                loc.offsetM.y() * 1000, loc.yawOffsetRad * 180 / kPi);
    std::printf("T_base_part position: %.5f %.5f %.5f m\n", loc.T_base_part.translation().x(),
                loc.T_base_part.translation().y(), loc.T_base_part.translation().z());
    std::printf(
        "boundary distance mean %.3f mm, std %.3f mm, rms %.3f mm, fitness %.3f, %zu points, %.1f ms\n",
        loc.boundaryMeanM * 1000, loc.boundaryStdM * 1000, loc.rmsM * 1000, loc.fitness,
        loc.measuredBoundaryCount, loc.seconds * 1000);
    if (haveTruth) std::printf("error vs truth: %.3f mm, %.3f deg\n", tErr * 1000, rErr * 180 / kPi);
  }
  if (loc.verdict != core::LocaliseVerdict::kOk) {
    std::fprintf(stderr, "specscan-cli: error: localise: %s: %s\n", core::localiseVerdictName(loc.verdict),
                 loc.message.c_str());
    return kExitError;
  }
  return kExitOk;
}

}  // namespace specscan::app
