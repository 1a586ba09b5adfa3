// Simulated Astra-like depth camera: ray-casts a table, the specular part and diffuse clutter, and returns
// the depth image a structured-light sensor would: a hole where the glossy part is, dropouts at grazing
// incidence, out of range and in the projector's shadow, and noise growing with z^2.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "devices/depth_camera.h"

namespace specscan::devices {

/// A diffuse object on the table that returns depth. Object frame: z up, base centred at the origin on z = 0.
struct SimClutterObject {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kBox;
  Eigen::Vector3d sizeM{0.05, 0.05, 0.05};  ///< box: x, y, z edge lengths; cylinder: diameter = x, height = z
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// Everything the simulator needs; the cell file maps onto it. Metres, radians, seconds.
struct SimDepthCameraConfig {
  std::string name = "depth camera";
  DepthIntrinsics intrinsics = astraSIntrinsics();
  /// Camera frame as in depth_camera.h (+z optical axis, x right, y down) in the world.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();

  /// Table surface = the z = 0 plane of the table frame, normal +z, a rectangle of the given size centred on
  /// the table origin; a size <= 0 makes that direction unbounded.
  Eigen::Isometry3d T_world_table = Eigen::Isometry3d::Identity();
  double tableSizeXM = 1.2;
  double tableSizeYM = 0.8;

  /// Part mesh in the part frame (may be empty: no part). Every pixel whose first hit is the part returns no
  /// depth (specular: the projected pattern is reflected away).
  core::Mesh partMesh;
  Eigen::Isometry3d T_world_part = Eigen::Isometry3d::Identity();

  std::vector<SimClutterObject> clutter;

  /// Pixels whose ray meets the surface at more than this angle from the normal return no depth.
  double maxIncidenceRad = 78.0 * 3.14159265358979323846 / 180.0;
  /// Depth noise sigma = noiseK * z^2 (noiseK in 1/m): 0.0015 gives 1.5 mm at 1 m, 1.2 mm at 0.9 m.
  double noiseK = 0.0015;
  /// When > 0, depth is quantised in inverse depth (disparity) with this depth step at 1 m; the step at depth
  /// z is about quantStepAt1mM * z^2, as a structured-light sensor's sub-pixel disparity steps. 0 = off.
  double quantStepAt1mM = 0.0;
  /// IR projector position in the camera frame; a point the projector cannot see (occluded on the way to it)
  /// returns no depth (the shadow band beside objects). Astra-like ~75 mm baseline along x (unverified).
  /// Set projectorShadows = false to disable.
  bool projectorShadows = true;
  Eigen::Vector3d t_camera_projector{0.075, 0.0, 0.0};

  uint64_t seed = 1;
  double frameRateHz = 30.0;
  int threads = 2;  ///< render threads (rows are split between them); result does not depend on it
};

/// What each pixel's ray first hits.
enum class SimDepthSurface : uint8_t { kNothing, kTable, kPart, kClutter };
/// Why a pixel has no depth (kKept when it has).
enum class SimDepthDrop : uint8_t { kKept, kNoSurface, kSpecular, kGrazing, kOutOfRange, kShadow };

/// Ground truth of one rendered frame, row-major like DepthFrame::depthM.
struct SimDepthGroundTruth {
  std::vector<SimDepthSurface> surface;  ///< first hit per pixel
  std::vector<SimDepthDrop> drop;        ///< why the pixel is empty
  std::vector<float> trueDepthM;         ///< noise-free z of the first hit, 0 where nothing is hit
  std::vector<float> incidenceRad;       ///< angle between ray and surface normal, 0 where nothing is hit
  Eigen::Isometry3d T_world_part = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();

  /// 1 where the part is the first hit (its visible silhouette), 0 elsewhere.
  std::vector<uint8_t> partMask() const;
};

struct SimDepthCapture {
  DepthFrame frame;
  SimDepthGroundTruth truth;
  double renderSeconds = 0.0;  ///< wall time of the render
};

/// kInvalidArgument with the field named for a bad config: invalid intrinsics, non-rigid poses, noiseK < 0,
/// quantStepAt1mM < 0, maxIncidenceRad outside (0, pi/2], frameRateHz <= 0, threads < 1, clutter sizes <= 0.
core::Result<void> validateSimDepthCameraConfig(const SimDepthCameraConfig& config);

/// The simulated depth camera. Thread-safe: all methods may be called from any thread; captures are
/// serialised. capture() renders synchronously (tens of ms for 640 x 480 on 2 cores, not paced to the frame
/// rate) and does not enforce the timeout beyond requiring it to be > 0. Frame k (counted from 0 since
/// construction) has time k / frameRateHz and noise seeded by (seed, k): the same config and seed give the
/// same frame sequence.
class SimDepthCamera : public DepthCamera {
 public:
  /// Validates the config and builds the ray casters. kInvalidArgument for a bad config; kInternal when the
  /// acceleration structure cannot be built.
  static core::Result<std::unique_ptr<SimDepthCamera>> create(SimDepthCameraConfig config);
  ~SimDepthCamera() override;

  std::string name() const override;
  std::string driver() const override { return "sim"; }
  bool isSimulated() const override { return true; }
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  DepthIntrinsics intrinsics() const override;
  core::Result<DepthFrame> capture(double timeoutS) override;

  /// capture() plus the ground truth of the same frame (advances the frame counter like capture()).
  core::Result<SimDepthCapture> captureWithTruth(double timeoutS);

  /// Renders frame `frameIndex` without touching the frame counter or needing connect(); deterministic.
  SimDepthCapture render(uint64_t frameIndex) const;

  /// Moves the part (cheap: the part's ray caster works in the part frame). Used by registration benchmarks.
  void setPartPose(const Eigen::Isometry3d& T_world_part);
  /// The ground-truth part pose the registration should recover.
  Eigen::Isometry3d groundTruthT_world_part() const;
  Eigen::Isometry3d T_world_camera() const;

 private:
  struct Impl;
  explicit SimDepthCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace specscan::devices
