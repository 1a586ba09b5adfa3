#include "devices/run/sim_cell.h"

#include <regex>

namespace specscan::devices {

core::Result<SimFault> parseSimFault(const std::string& text) {
  static const std::regex re("(protective-stop|camera-loss|robot-disconnect|packet-loss)@patch([0-9]+)");
  SimFault f;
  if (text == "depth-missing") {
    f.kind = SimFault::Kind::kDepthMissing;
    return f;
  }
  std::smatch m;
  if (!std::regex_match(text, m, re))
    return core::makeError(
        core::ErrorCode::kInvalidArgument,
        "--inject " + text +
            ": expected protective-stop@patchN, camera-loss@patchN, robot-disconnect@patchN, "
            "packet-loss@patchN or depth-missing");
  const std::string kind = m[1];
  f.kind = kind == "protective-stop"    ? SimFault::Kind::kProtectiveStop
           : kind == "camera-loss"      ? SimFault::Kind::kCameraLoss
           : kind == "robot-disconnect" ? SimFault::Kind::kRobotDisconnect
                                        : SimFault::Kind::kPacketLoss;
  f.tourIndex = std::stoi(m[2]);
  return f;
}

SimDepthCameraConfig simDepthScene(const core::CellDescription& cell, const core::Mesh& part,
                                   const Eigen::Isometry3d& T_base_part, uint64_t seed) {
  SimDepthCameraConfig dc;
  dc.intrinsics.width = cell.depthIntrinsics.width;
  dc.intrinsics.height = cell.depthIntrinsics.height;
  dc.intrinsics.fx = cell.depthIntrinsics.fx;
  dc.intrinsics.fy = cell.depthIntrinsics.fy;
  dc.intrinsics.cx = cell.depthIntrinsics.cx;
  dc.intrinsics.cy = cell.depthIntrinsics.cy;
  dc.T_world_camera = cell.T_world_base * cell.T_base_depth;
  const Eigen::Vector3d n = (cell.T_world_base.linear() * cell.tableNormal_base).normalized();
  const Eigen::Vector3d p = cell.T_world_base * cell.tablePoint_base;
  const Eigen::Vector3d c = dc.T_world_camera.translation();
  Eigen::Isometry3d T_world_table = Eigen::Isometry3d::Identity();
  T_world_table.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  T_world_table.translation() = c - n.dot(c - p) * n;
  dc.T_world_table = T_world_table;
  dc.tableSizeXM = 2.0;
  dc.tableSizeYM = 1.6;
  dc.partMesh = part;
  dc.T_world_part = cell.T_world_base * T_base_part;
  dc.seed = seed;
  return dc;
}

core::Result<std::unique_ptr<SimCell>> SimCell::create(const core::CellDescription& cell,
                                                       const core::Mesh& part,
                                                       const core::PartDefects& defects,
                                                       const core::CameraOptics& optics,
                                                       SimCellOptions options) {
  auto sim = std::unique_ptr<SimCell>(new SimCell());
  sim->options_ = options;
  sim->fired_.assign(options.faults.size(), false);
  sim->T_base_partActual_ = options.T_base_partActual ? *options.T_base_partActual : cell.T_base_part;
  SimRobotOptions ro;
  ro.model = cell.robotModel;
  ro.timeScale = options.robotTimeScale;
  ro.fastForwardWaits = options.robotFastForward;
  ro.T_flange_tool = cell.T_flange_camera;
  sim->robot = std::make_shared<SimRobot>(ro);
  sim->strobe = std::make_shared<SimStrobe>();
  SimLineCameraParams cp;
  cp.optics = optics;
  cp.limits.sensorWidthPx = optics.pixels;
  cp.limits.maxLineRateHz = optics.maxLineRateHz;
  cp.darkField.lightAngleRad = cell.lightAngleRad;
  cp.seed = options.seed;
  cp.threads = std::max(1, options.renderThreads);
  cp.groundTruth = false;
  cp.truthPoints = false;
  cp.queueCapacity = 2;
  auto cam = SimLineCamera::create("line camera", part, defects, cp, sim->strobe);
  if (!cam) return core::Error(cam.error()).withContext("building the simulated line camera");
  sim->camera = std::shared_ptr<SimLineCamera>(std::move(*cam));
  bool depthMissing = false;
  for (const SimFault& f : options.faults) depthMissing |= f.kind == SimFault::Kind::kDepthMissing;
  if (!depthMissing) {
    auto depth = SimDepthCamera::create(simDepthScene(cell, part, sim->T_base_partActual_, options.seed));
    if (!depth) return core::Error(depth.error()).withContext("building the simulated depth camera");
    sim->depth = std::shared_ptr<SimDepthCamera>(std::move(*depth));
  }
  return sim;
}

ScanRunDevices SimCell::devices() const {
  return {robot, camera, strobe, depth};
}

void SimCell::attach(ScanRunConfig& config) {
  config.beforePass = [this](const PassSetup& s) {
    camera->setAcquisitionStartTime(0.0);
    // The commanded start in the actual part's frame (identity when the run scans with the true pose).
    const Eigen::Isometry3d start = T_base_partActual_.inverse() * s.T_base_part * s.T_part_cameraStart;
    const double v = s.speedMps, exposure = s.camera.exposureS;
    // Line j at t_j = j / rate is sampled at mid-exposure: shift by half an exposure so line j's pose is the
    // constant-speed pass pose the exact mapping uses.
    camera->setPoseSource([start, v, exposure](double t) {
      Eigen::Isometry3d T = start;
      T.translation() += start.linear().col(0) * (v * (t - 0.5 * exposure));
      return T;
    });
    double loss = 0.0;
    for (const SimFault& f : options_.faults)
      if (f.kind == SimFault::Kind::kPacketLoss && f.tourIndex == s.tourIndex) loss = f.packetLoss;
    camera->setPacketLoss(loss, 0.0);
  };
  config.passStarted = [this](const PassSetup& s) {
    for (size_t i = 0; i < options_.faults.size(); ++i) {
      const SimFault& f = options_.faults[i];
      if (fired_[i] || f.tourIndex != s.tourIndex) continue;
      const double now = robot->simulatedTimeS();
      switch (f.kind) {
        case SimFault::Kind::kProtectiveStop:
          robot->injectProtectiveStop(now + 0.2, "injected protective stop (test)");
          break;
        case SimFault::Kind::kCameraLoss:
          camera->disconnect();
          break;
        case SimFault::Kind::kRobotDisconnect:
          robot->injectDisconnect(now + 0.2);
          break;
        default:
          continue;
      }
      fired_[i] = true;
    }
  };
}

}  // namespace specscan::devices
