#include "app/gui/sim_cell.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>

#include "core/mesh/mesh_loader.h"
#include "core/simulation/part_defects.h"
#include "devices/linescan/device_factory.h"
#include "devices/run/sim_cell.h"
#include "devices/sim/sim_depth_camera.h"
#include "devices/sim/sim_line_camera.h"
#include "devices/sim/sim_robot.h"
#include "devices/sim/sim_strobe.h"

namespace specscan::app {

namespace {
core::Error withStage(core::Error error, const std::string& stage) {
  error.withContext(stage);
  return error;
}

constexpr double kPi = 3.14159265358979323846;

/// The simulated robot runs this many simulated seconds per wall second: a pass that takes seconds on the
/// real arm takes a fraction of a second, so a demonstration scan of 20 passes stays short.
constexpr double kRobotTimeScale = 50.0;
}  // namespace

core::Result<ui::CellDevices> createSimulatedCell(const core::CellDescription& cell,
                                                  const std::string& partSource) {
  core::Result<core::LoadedMesh> part = core::loadMesh(partSource);
  if (!part) return withStage(part.error(), "loading the simulated cell's part");

  ui::CellDevices out;
  devices::SimRobotOptions robot;
  robot.model = cell.robotModel;
  robot.name = std::string(core::urModelName(cell.robotModel)) + " arm";
  robot.T_flange_tool = cell.T_flange_camera;
  robot.timeScale = kRobotTimeScale;
  auto simRobot = std::make_shared<devices::SimRobot>(robot);
  out.robot = simRobot;

  auto strobe = std::make_shared<devices::SimStrobe>();
  out.strobe = strobe;

  devices::SimLineCameraParams cp;
  cp.limits.sensorWidthPx = cp.optics.pixels;
  cp.groundTruth = false;
  cp.truthPoints = false;
  auto camera = devices::SimLineCamera::create("line camera", part->mesh, core::PartDefects{}, cp, strobe);
  if (!camera) return withStage(camera.error(), "creating the simulated line camera");
  out.lineCamera = std::shared_ptr<devices::LineScanCamera>(std::move(camera).value());

  auto depth = devices::SimDepthCamera::create(devices::simDepthScene(cell, part->mesh, cell.T_base_part, 1));
  if (!depth) return withStage(depth.error(), "creating the simulated depth camera");
  auto simDepth = std::shared_ptr<devices::SimDepthCamera>(std::move(depth).value());
  out.depthCamera = simDepth;

  // Place part: a seeded random offset of the part on the table, seen by the depth camera.
  const Eigen::Isometry3d T_world_base = cell.T_world_base;
  const Eigen::Isometry3d T_base_partNominal = cell.T_base_part;
  const Eigen::Vector3d tableNormal = cell.tableNormal_base.normalized();
  out.simulation.placePart = [simDepth, T_world_base, T_base_partNominal,
                              tableNormal](uint64_t seed) -> core::Result<Eigen::Isometry3d> {
    std::mt19937_64 rng(seed * 2654435761u + 11);
    std::uniform_real_distribution<double> offset(-0.015, 0.015), yaw(-5.0 * kPi / 180.0, 5.0 * kPi / 180.0);
    const double dx = offset(rng), dy = offset(rng), dyaw = yaw(rng);
    Eigen::Isometry3d T = T_base_partNominal;
    T.linear() = Eigen::AngleAxisd(dyaw, tableNormal).toRotationMatrix() * T_base_partNominal.linear();
    // Offsets in the table plane (the base xy plane for a level table).
    Eigen::Vector3d shift(dx, dy, 0.0);
    shift -= tableNormal * tableNormal.dot(shift);
    T.translation() += shift;
    simDepth->setPartPose(T_world_base * T);
    return T;
  };

  // Scan: the cell's robot, strobe and depth camera, and a line camera rendering the part with defects.
  const core::CellDescription cellCopy = cell;
  out.simulation.scanCell = [simRobot, strobe, simDepth,
                             cellCopy](const ui::SimScanRequest& request) -> core::Result<ui::ScanCell> {
    if (!request.part || request.part->empty())
      return core::makeError(core::ErrorCode::kInvalidArgument, "the simulated scan needs a part mesh");
    if (request.randomDefects < 0)
      return core::makeError(
          core::ErrorCode::kInvalidArgument,
          "the number of random defects must not be negative, got " + std::to_string(request.randomDefects));
    core::DefectCounts counts;
    const int n = request.randomDefects;
    counts.scratches = (n + 2) / 3;
    counts.dents = (n + 1) / 3;
    counts.dust = n / 3;
    auto defects = core::generateRandomDefects(*request.part, counts, core::DefectSizeRanges{}, request.seed);
    if (!defects) return withStage(defects.error(), "placing random defects on the simulated part");
    devices::SimLineCameraParams params;
    params.optics = request.optics;
    params.limits.sensorWidthPx = request.optics.pixels;
    params.limits.maxLineRateHz = request.optics.maxLineRateHz;
    params.darkField.lightAngleRad = cellCopy.lightAngleRad;
    params.seed = request.seed;
    params.threads = 2;
    params.groundTruth = false;
    params.truthPoints = false;
    params.queueCapacity = 2;
    auto made = devices::SimLineCamera::create("line camera", *request.part, *defects, params, strobe);
    if (!made) return withStage(made.error(), "creating the simulated line camera for the scan");
    auto scanCamera = std::shared_ptr<devices::SimLineCamera>(std::move(made).value());
    ui::ScanCell scan;
    scan.devices = {simRobot, scanCamera, strobe, simDepth};
    scan.keepAlive = scanCamera;
    scan.attach = [camera = scanCamera](devices::ScanRunConfig& config) {
      // The camera renders the nominal pass at constant speed; line j is sampled at mid-exposure.
      config.beforePass = [camera](const devices::PassSetup& s) {
        camera->setAcquisitionStartTime(0.0);
        const Eigen::Isometry3d start = s.T_part_cameraStart;
        const double v = s.speedMps, exposure = s.camera.exposureS;
        camera->setPoseSource([start, v, exposure](double t) {
          Eigen::Isometry3d T = start;
          T.translation() += start.linear().col(0) * (v * (t - 0.5 * exposure));
          return T;
        });
      };
    };
    return scan;
  };
  return out;
}

core::Result<ui::CellDevices> createCell(const core::CellDescription& cell, const std::string& partSource) {
  const core::CellDevices& d = cell.devices;
  const bool allSimulated = d.robot.driver == "sim" && d.lineCamera.driver == "sim" &&
                            d.strobe.driver == "sim" && d.depthCamera.driver == "sim";
  if (allSimulated) return createSimulatedCell(cell, partSource);
  core::Result<core::LoadedMesh> part = core::loadMesh(partSource);
  if (!part) return withStage(part.error(), "loading the part the simulated devices of the cell see");
  devices::SimScene scene;
  scene.part = part->mesh;
  auto set = devices::buildCellDevices(cell, scene);
  if (!set) return withStage(set.error(), "building the devices of the cell file");
  ui::CellDevices out;
  out.robot = set->robot;
  out.lineCamera = set->lineCamera;
  out.strobe = set->strobe;
  out.depthCamera = set->depthCamera;
  return out;
}

}  // namespace specscan::app
