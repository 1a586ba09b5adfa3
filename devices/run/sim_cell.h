// The simulated cell wired for a scan run: SimRobot, SimLineCamera, SimStrobe and SimDepthCamera built from a
// cell description, a part mesh and its defects, plus the hooks that keep the simulated camera on the pass
// the robot is executing, and test-only fault injection per patch.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/optics.h"
#include "core/simulation/part_defects.h"
#include "devices/run/scan_run.h"
#include "devices/sim/sim_depth_camera.h"
#include "devices/sim/sim_line_camera.h"
#include "devices/sim/sim_robot.h"
#include "devices/sim/sim_strobe.h"

namespace specscan::devices {

/// A fault to inject when the pass at `tourIndex` starts (first attempt only, so a rescan succeeds, except
/// kPacketLoss which stays on that patch and kDepthMissing which applies before the run).
struct SimFault {
  enum class Kind { kProtectiveStop, kCameraLoss, kRobotDisconnect, kPacketLoss, kDepthMissing };
  Kind kind = Kind::kProtectiveStop;
  int tourIndex = 0;
  double packetLoss = 0.2;  ///< kPacketLoss: probability a line's packet is lost (no resend succeeds)
};
/// Parses "protective-stop@patch3", "camera-loss@patch2", "robot-disconnect@patch1", "packet-loss@patch0",
/// "depth-missing". kInvalidArgument naming the accepted forms otherwise.
core::Result<SimFault> parseSimFault(const std::string& text);

/// The simulated depth camera's scene for a cell: the cell's depth camera and intrinsics, the cell's table
/// plane as a 2.0 m x 1.6 m top centred under the depth camera (it fills the view), and `part` lying at
/// T_base_part. The one definition of the simulated depth scene (scan run, window and command line).
SimDepthCameraConfig simDepthScene(const core::CellDescription& cell, const core::Mesh& part,
                                   const Eigen::Isometry3d& T_base_part, uint64_t seed);

struct SimCellOptions {
  /// Simulated seconds per wall second of the robot. Its controller ticks at 125 Hz simulated, i.e. a wall
  /// tick every 8 ms / robotTimeScale, all the time (also while idle): at 50 that is 160 us, and a patch's
  /// moves (about 1 s simulated) take ~20 ms of wall time. Faster scales cost more CPU in timed waits than
  /// they save (measured: 400 spends ~3x the system time of 50 and slows the camera's rendering).
  double robotTimeScale = 50;
  /// SimRobotOptions::fastForwardWaits: the moves the run waits for (approach, run-up, the end of a pass)
  /// take no wall time beyond their ticks' computation; the pass itself runs paced at robotTimeScale while
  /// the camera renders it, so faults scheduled mid-pass still hit a moving robot. False: every tick paced.
  bool robotFastForward = true;
  uint64_t seed = 1;  ///< camera noise and packet loss
  int renderThreads = 2;
  std::vector<SimFault> faults;
  /// Where the part really lies (base frame); unset = at the cell's nominal T_base_part. The depth camera
  /// sees it there and the line camera images it there, wherever the run believes it is: a localisation
  /// error shows up as misplaced images, as on a real cell.
  std::optional<Eigen::Isometry3d> T_base_partActual;
};

/// The simulated cell. Devices are shared with the ScanRun; the hooks hold a pointer to this object, so it
/// must outlive the run.
class SimCell {
 public:
  /// kInvalidArgument / kEmpty from the camera or depth simulators.
  static core::Result<std::unique_ptr<SimCell>> create(const core::CellDescription& cell,
                                                       const core::Mesh& part,
                                                       const core::PartDefects& defects,
                                                       const core::CameraOptics& optics,
                                                       SimCellOptions options);

  /// Where the part really is (options' T_base_partActual or the cell's nominal pose).
  const Eigen::Isometry3d& actualPartPose() const { return T_base_partActual_; }
  /// The devices (depth is null with a kDepthMissing fault).
  ScanRunDevices devices() const;
  /// Sets config.beforePass / passStarted: the camera renders the commanded pass at constant speed (the
  /// robot's simulated clock runs faster than the camera's) relative to the actual part: the pass is
  /// commanded at PassSetup::T_base_part x T_part_camera, so in the actual part's frame the camera is at
  /// T_base_partActual^-1 x T_base_part x T_part_camera. Faults fire on their patch.
  void attach(ScanRunConfig& config);

  std::shared_ptr<SimRobot> robot;
  std::shared_ptr<SimLineCamera> camera;
  std::shared_ptr<SimStrobe> strobe;
  std::shared_ptr<SimDepthCamera> depth;

 private:
  SimCell() = default;
  SimCellOptions options_;
  std::vector<bool> fired_;
  Eigen::Isometry3d T_base_partActual_ = Eigen::Isometry3d::Identity();
};

}  // namespace specscan::devices
