// Simulated line-scan camera: renders dark-field lines of a part mesh with known defects by ray casting.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "core/mesh/mesh.h"
#include "core/planning/optics.h"
#include "core/simulation/part_defects.h"
#include "devices/line_scan_camera.h"
#include "devices/strobe.h"

namespace specscan::devices {

/// The dark-field image model. Intensities are fractions of full scale (1 = 255 in Mono8, 4095 in Mono12) for
/// the reference exposure at 100 % light; they scale with strobe light fraction x exposure / reference
/// exposure.
struct DarkFieldParams {
  /// Angle (rad) of the line light's axis to the camera's optical axis, tilted towards camera +x (travel):
  /// the light shines along (-sin a, 0, cos a) in the camera frame. A clean surface facing the camera
  /// reflects it away (dark); only a surface tilted by about a/2 towards the light reflects it into the lens.
  double lightAngleRad = 30.0 * 3.14159265358979323846 / 180.0;
  double blackLevel = 0.01;        ///< offset with no light at all (strobe off)
  double noiseSigma = 0.004;       ///< Gaussian read noise, std dev
  double surfaceScatter = 0.02;    ///< diffuse scatter of the clean polished surface (x n.l)
  double specularGain = 1.0;       ///< peak of the specular lobe (reaches the lens only on tilted surfaces)
  double specularLobeRad = 0.035;  ///< width (std dev) of the specular lobe around the mirror direction
  double scratchGain =
      0.8;                ///< x n.l x orientation (0.3..1, highest across the light plane) x depth (0.6..1)
  double dentGain = 0.5;  ///< x n.l x (0.35 + 0.65 slope/max slope) of the dent's profile
  double dustGain = 0.9;  ///< x (0.5 + 0.5 n.l): a particle scatters towards the lens from any surface
  double referenceExposureS = 100.0e-6;
  bool vignetting = true;  ///< cos^4 falloff of the light signal along the line
};

/// Construction-time settings of the simulator.
struct SimLineCameraParams {
  core::CameraOptics optics;  ///< lens model: focal length, pixel pitch; optics.pixels = sensor width
  LineCameraLimits limits;    ///< sensorWidthPx must equal optics.pixels
  DarkFieldParams darkField;
  uint64_t seed = 1;         ///< noise and packet loss; same seed -> identical frames
  int threads = 2;           ///< render threads per frame (>= 1)
  size_t queueCapacity = 8;  ///< frames the acquisition queue holds before it drops new ones
  bool groundTruth = true;   ///< fill LineFrame::truthDefectId (and truthPoints, see below)
  /// With groundTruth: also fill the dense point plane LineFrame::truthPoints (12 bytes a pixel, three times
  /// the defect-id plane). false leaves truthPoints empty and the defect ids as they are: enough to score
  /// detections, and much less memory traffic per frame.
  bool truthPoints = true;
  /// Transport faults, per line (one line = one GigE packet here): the probability that a line's packet is
  /// lost, and the probability that a lost packet is recovered by a resend. Unrecovered lines are delivered
  /// as zeros.
  double packetLossProbability = 0.0;
  double resendSuccessProbability = 0.5;
  /// Streaming pace: 0 renders frames as fast as possible (simulated time runs ahead of the wall clock); f >
  /// 0 delivers each frame no earlier than its end time / f of wall time after start().
  double realTimeFactor = 0.0;
  /// Pixels between rays actually cast: pixels between two casts that hit the same triangle are intersected
  /// analytically with that triangle's plane (exact unless geometry pokes into the thin wedge between them).
  int blockPx = 16;
};

/// A LineScanCamera whose lines are rendered from a mesh. Pixel k of the sensor (ROI offset + x) looks along
/// the camera-frame direction (0, (k + 0.5 - n/2) p, f) (pinhole; f focal length, p pixel pitch, n sensor
/// pixels): +z is the view, the line runs along +y, travel along +x. Line j of a frame is exposed at t_j =
/// startTime + j / lineRate (free run) or at the trigger source's time (line start), with the camera pose
/// T_part_camera(t_j + exposure / 2); so a line rate that does not match the travel speed stretches or
/// squeezes the image as on a real camera. Rendering cost scales with lines x pixels (Embree BVH, built
/// once). Thread-safe; the pose and trigger callbacks are only ever called from one thread at a time (the
/// caller of renderFrame() or the acquisition thread), never concurrently.
class SimLineCamera : public LineScanCamera {
 public:
  /// Camera pose over time: the camera (optical) frame in the part frame; t in s.
  using PoseFn = std::function<Eigen::Isometry3d(double timeS)>;
  /// Line-start trigger times (s) for the kLineStart mode: time of the `line`-th line since start().
  using LineTriggerFn = std::function<double(uint64_t line)>;

  /// Builds the ray caster once. kEmpty for an empty mesh, kInvalidArgument for bad optics/params or invalid
  /// defects, kInternal when Embree fails. `strobe` may be null (no light: images hold only black level +
  /// noise).
  static core::Result<std::unique_ptr<SimLineCamera>> create(std::string name, core::Mesh part,
                                                             core::PartDefects defects,
                                                             SimLineCameraParams params,
                                                             std::shared_ptr<const Strobe> strobe);
  ~SimLineCamera() override;
  SimLineCamera(const SimLineCamera&) = delete;
  SimLineCamera& operator=(const SimLineCamera&) = delete;

  // Device
  std::string name() const override { return name_; }
  std::string driver() const override { return "sim"; }
  bool isSimulated() const override { return true; }
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  // LineScanCamera
  LineCameraLimits limits() const override { return params_.limits; }
  core::Result<void> configure(const LineCameraConfig& config) override;
  LineCameraConfig config() const override;
  core::Result<void> start() override;
  void stop() override;
  bool isAcquiring() const override { return running_.load(); }
  core::Result<LineFrame> popFrame(double timeoutS) override;
  LineCameraStats stats() const override;

  /// Sets the pose source (required before rendering). Not while acquiring (ignored then, returns false).
  bool setPoseSource(PoseFn T_part_camera);
  /// Sets the line trigger source used in kLineStart mode. Not while acquiring (returns false).
  bool setLineTriggerSource(LineTriggerFn lineTime);
  /// Camera-clock time of the first line after start() (free run). Default 0.
  void setAcquisitionStartTime(double timeS);
  /// Next connect() calls fail (kDeviceError) until cleared.
  void setConnectFailure(bool fail);
  /// Changes the transport fault injection (see SimLineCameraParams); applies to frames rendered afterwards.
  void setPacketLoss(double lossProbability, double resendSuccessProbability);

  /// Renders one frame synchronously with the current config, free-run timing from `startTime` and `lines`
  /// lines (<= 0: config's linesPerFrame). `frameId` keys the noise, so the same call gives the same frame.
  /// Does not touch the acquisition queue or statistics. kInvalidArgument without a pose source or for too
  /// many lines; kCancelled never (frames are short). Blocks for the render time (parallel over lines).
  core::Result<LineFrame> renderFrame(double startTime, int lines = 0, uint64_t frameId = 0) const;
  /// Same, with explicit line times (s, one per line).
  core::Result<LineFrame> renderFrameAt(const std::vector<double>& lineTimes, uint64_t frameId = 0) const;

  /// Hands a frame's buffers (data and truth planes) back for reuse by later renders, so that long runs do
  /// not allocate and first-touch new frames each time (up to kFramePoolSize frames are kept, more are
  /// freed). Optional: frames not given back cost only speed. The frame's contents do not affect later
  /// frames. Thread-safe.
  void recycleFrame(LineFrame&& frame) const;
  static constexpr size_t kFramePoolSize = 4;  ///< recycled frames kept at most (per camera)

  const core::PartDefects& defects() const { return defects_; }
  const SimLineCameraParams& params() const { return params_; }

  struct Impl;  ///< render data (ray caster, triangle tables); public only so the .cpp's helpers can name it

 private:
  SimLineCamera(std::string name, core::PartDefects defects, SimLineCameraParams params,
                std::shared_ptr<const Strobe> strobe, std::unique_ptr<Impl> impl);
  void acquisitionLoop();
  core::Result<LineFrame> renderWith(const LineCameraConfig& cfg, const std::vector<double>& lineTimes,
                                     const PoseFn& pose, uint64_t frameId, double lossP, double resendP,
                                     uint64_t* resent) const;
  /// A frame whose buffers hold n pixels (contents unspecified), from the pool when it has one.
  LineFrame takeFrame(size_t n, bool truth, bool points) const;

  std::string name_;
  core::PartDefects defects_;
  SimLineCameraParams params_;
  std::shared_ptr<const Strobe> strobe_;
  std::unique_ptr<Impl> impl_;

  mutable std::mutex mutex_;  ///< config, callbacks, state flags, fault settings
  LineCameraConfig config_;
  PoseFn pose_;
  LineTriggerFn lineTrigger_;
  double startTime_ = 0.0;
  bool connected_ = false;
  bool failConnect_ = false;
  double lossP_ = 0.0, resendP_ = 0.5;

  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::thread thread_;

  mutable std::mutex queueMutex_;
  std::condition_variable queueCv_;
  std::deque<LineFrame> queue_;
  LineCameraStats stats_;  ///< guarded by queueMutex_

  mutable std::mutex poolMutex_;
  mutable std::vector<LineFrame> pool_;  ///< recycled frames (buffers only), guarded by poolMutex_
};

}  // namespace specscan::devices
