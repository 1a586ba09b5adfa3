// GigE Vision line-scan camera driver on Aravis 0.8 (Basler raL2048-48gm in the paper's cell; any GenICam
// line-scan camera with Width / OffsetX / Height / PixelFormat / exposure and line-rate features).
// Aravis and GLib appear only in the .cpp.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "devices/line_scan_camera.h"

namespace specscan::devices {

/// One GigE Vision (or other Aravis-reachable) camera found by discovery.
struct GigeCameraInfo {
  std::string id;        ///< Aravis device id, e.g. "Basler-21234567" or "Aravis-Fake-GV01"
  std::string vendor;    ///< "Basler"
  std::string model;     ///< "raL2048-48gm"
  std::string serial;    ///< serial number as the camera reports it
  std::string address;   ///< IP address (GigE) or bus address
  std::string protocol;  ///< "GigEVision", "USB3Vision", ...
};

/// Runs Aravis discovery (arv_update_device_list: GVCP broadcast on every interface, ~1 s) and lists what
/// answered. Never fails; an empty list when nothing answered. Thread-safe (serialised internally).
std::vector<GigeCameraInfo> discoverGigeCameras();

/// Unpacks GenICam Mono12Packed (two pixels in three bytes: B0 = P0[11:4], B1 = P1[3:0] << 4 | P0[3:0],
/// B2 = P1[11:4]) into 16-bit values 0..4095. `pixels` values are written; `packed` must hold
/// ceil(pixels * 1.5) bytes (an odd last pixel uses two bytes). Returns false (nothing written) when it is
/// too short.
bool unpackMono12Packed(const uint8_t* packed, size_t packedBytes, uint16_t* out, size_t pixels);
/// Copies Mono12 / Mono16 (16-bit little-endian container) into 16-bit values, masking to `bits` (12 or
/// 16). Returns false when `bytes` < 2 * pixels.
bool unpackMono16Le(const uint8_t* data, size_t bytes, uint16_t* out, size_t pixels, int bits);

/// Driver settings (from the cell file's devices.line_camera). Units: s.
struct AravisCameraOptions {
  std::string name = "line camera";
  /// Which camera: an Aravis device id, a serial number, an IP address or a "vendor-serial"/model name;
  /// empty = the first camera discovery finds. Matched against discovery first, then given to
  /// arv_camera_new() as is (which also accepts an IP address outside the discovery's reach).
  std::string address;
  double connectTimeoutS = 3.0;  ///< discovery + open
  /// Frame delivery timeout used to detect a silent camera while acquiring: after this long without a
  /// buffer the driver checks the link (a register read) and reports a fault when it fails.
  double frameTimeoutS = 2.0;
  size_t queueCapacity = 8;  ///< frames the acquisition queue holds before it drops new ones
  int bufferCount = 16;      ///< Aravis stream buffers in the pool (>= 2)
  /// TriggerSource for LineTriggerMode::kLineStart ("Line1", "ShaftEncoderModuleOut", "Software", ...).
  std::string lineTriggerSource = "Line1";
  /// GigE packet size in bytes; 0 = negotiate (arv_camera_gv_auto_packet_size).
  int packetSizeBytes = 0;
};

/// The GenICam features this camera offers, read at connect() (what the driver adapts to).
struct AravisFeatureMap {
  std::string lineRateFeature;  ///< "AcquisitionLineRate" (SFNC), "AcquisitionLineRateAbs" (Basler) or empty
  std::string lineRateEnableFeature;  ///< "AcquisitionLineRateEnable" when present
  std::string exposureFeature;        ///< "ExposureTime" or "ExposureTimeAbs" (µs) or empty
  bool lineStartTrigger = false;      ///< TriggerSelector has LineStart
  bool hasOffsetX = false;
  std::vector<std::string> pixelFormats;    ///< PixelFormat entries the camera lists
  std::vector<std::string> triggerSources;  ///< TriggerSource entries
};

/// A LineScanCamera on Aravis. connect() discovers and opens the camera, reads its features (see
/// AravisFeatureMap) and limits from the feature ranges and increments; configure() writes Width, OffsetX,
/// Height (= lines per frame), PixelFormat (Mono8; Mono12 as Mono12Packed when available, else Mono12 or
/// Mono16), exposure, then the line rate (after Height: some cameras couple the two) and the trigger
/// (TriggerSelector = LineStart, TriggerMode, TriggerSource). start() creates the stream with a pool of
/// `bufferCount` buffers; a thread pops filled buffers, converts them to 16-bit LineFrames (incomplete
/// frames are delivered with `incomplete` set and their lost lines zeroed) into a bounded queue and gives
/// the buffers back. A lost camera (Aravis "control-lost", or a failed register access) sets state kFault
/// with the reason; the next connect() or start() reconnects from scratch.
///
/// Statistics: frames / lines / incomplete / dropped are counted by the driver; missing and resent packets
/// come from the GigE stream's counters (n_missing_packets, n_resent_packets). A lost line is a line whose
/// bytes all stayed zero in a frame Aravis marked incomplete (buffers are cleared before reuse), so a truly
/// black line in an incomplete frame counts as lost too.
///
/// Thread-safety: all methods may be called from any thread; control calls are serialised on one mutex;
/// status(), stats() and popFrame() never wait for the camera.
class AravisLineCamera : public LineScanCamera {
 public:
  explicit AravisLineCamera(AravisCameraOptions options);
  ~AravisLineCamera() override;
  AravisLineCamera(const AravisLineCamera&) = delete;
  AravisLineCamera& operator=(const AravisLineCamera&) = delete;

  // Device
  std::string name() const override { return options_.name; }
  std::string driver() const override { return "aravis"; }
  bool isSimulated() const override { return false; }
  /// kNotFound when no camera matches `address` (the message lists what discovery found), kDeviceError when
  /// it cannot be opened or lacks Width/Height/PixelFormat, kTimeout past connectTimeoutS.
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  // LineScanCamera
  /// The camera's limits after connect(); LineCameraLimits defaults before.
  LineCameraLimits limits() const override;
  /// Validates against limits() and, when connected, writes the features (kDeviceError naming the feature
  /// the camera refused). Not while acquiring (kDeviceError). Stored and applied at connect() otherwise.
  core::Result<void> configure(const LineCameraConfig& config) override;
  LineCameraConfig config() const override;
  core::Result<void> start() override;
  void stop() override;
  /// False from the moment the camera is lost (the fault that popFrame reports), though the acquisition
  /// thread may still be winding down until stop().
  bool isAcquiring() const override { return running_.load() && !controlLost_.load(); }
  core::Result<LineFrame> popFrame(double timeoutS) override;
  LineCameraStats stats() const override;

  /// What connect() found (empty before).
  AravisFeatureMap features() const;
  /// Discovery entry of the open camera (empty before connect()).
  GigeCameraInfo cameraInfo() const;
  const AravisCameraOptions& options() const { return options_; }

  struct Impl;  ///< Aravis objects; public only so that the .cpp's C callbacks can name it

 private:
  core::Result<void> connectLocked();
  void closeLocked();
  core::Result<void> applyLocked(const LineCameraConfig& config);
  void acquisitionLoop(const LineCameraConfig& cfg, double lineRateHz);
  void setFault(const std::string& reason, const std::string& nextStep);
  void deliver(LineFrame&& frame);

  AravisCameraOptions options_;
  std::unique_ptr<Impl> impl_;

  mutable std::mutex mutex_;  ///< camera access, config, limits, features
  LineCameraConfig config_;
  bool configured_ = false;  ///< configure() succeeded once: connect() applies config_
  LineCameraLimits limits_;
  AravisFeatureMap features_;
  GigeCameraInfo info_;

  mutable std::mutex statusMutex_;
  DeviceStatus status_;

  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> controlLost_{false};
  std::thread thread_;

  mutable std::mutex queueMutex_;
  std::condition_variable queueCv_;
  std::deque<LineFrame> queue_;
  LineCameraStats stats_;  ///< guarded by queueMutex_ (packet counters refreshed by the stream thread)
};

}  // namespace specscan::devices
