// The real depth camera (Orbbec Astra S, PrimeSense / Kinect-class sensors) through OpenNI2: opens a device
// by URI or the first one found, streams depth, reports the intrinsics from the stream's field of view and
// resolution, and returns frames as DepthFrame (OpenNI's millimetres converted to metres).
//
// OpenNI2 is a process-wide library: it is initialised on the first connect() of any OpenNI2DepthCamera and
// left initialised until the process ends. openni::OpenNI::shutdown() is never called, because Debian 12's
// OpenNI2 2.2 crashes in it after its Dummy driver was used (a driver thread outlives the shutdown); the
// devices and streams themselves are stopped and closed by disconnect().
//
// Intrinsics: fx = (width / 2) / tan(hfov / 2), fy = (height / 2) / tan(vfov / 2), principal point at the
// image centre ((width - 1) / 2, (height - 1) / 2), range from the stream's min / max pixel values. A driver
// that reports no field of view (OpenNI's Dummy device) gets the Astra S focal length scaled to its
// resolution. Calibrate the real unit (core/calibration) for anything better.
//
// Thread-safety: every method may be called from any thread; capture() calls are serialised by a mutex;
// status() reflects an unplug reported by OpenNI's device-disconnected event at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "devices/depth_camera.h"

namespace specscan::devices {

struct OpenNI2DepthCameraConfig {
  std::string name = "depth camera";
  /// OpenNI2 device URI (as `specscan-cli devices` or OpenNI's enumeration lists it, e.g.
  /// "2bc5/0401@1/5"); empty = the first device found. "Dummy" opens OpenNI's built-in test device.
  std::string uri;
  /// Preferred depth mode; 0 = the device's default mode. The mode with this resolution and fps and a
  /// 1 mm / 100 um pixel format is chosen when the device lists one (kInvalidArgument otherwise).
  int width = 0;
  int height = 0;
  int fps = 0;
  /// Frames' depth range kept (metres); pixels outside become "no depth".
  double minDepthM = 0.0;
  double maxDepthM = 0.0;  ///< 0 = no upper cut
};

/// URIs of the OpenNI2 devices connected now (initialises OpenNI2). kDeviceError when OpenNI2 cannot be
/// initialised (its reason in the message).
core::Result<std::vector<std::string>> listOpenNI2Devices();

class OpenNI2DepthCamera : public DepthCamera {
 public:
  /// kInvalidArgument for negative sizes / fps or a bad depth range. Nothing is opened yet.
  static core::Result<std::unique_ptr<OpenNI2DepthCamera>> create(OpenNI2DepthCameraConfig config);
  ~OpenNI2DepthCamera() override;  ///< disconnect()

  std::string name() const override;
  std::string driver() const override { return "openni2"; }
  bool isSimulated() const override { return false; }
  /// Initialises OpenNI2, opens the device, creates and starts the depth stream. kNotFound when no device is
  /// connected (or none has the URI), kDeviceError with OpenNI's reason otherwise (driver missing, in use,
  /// USB permissions), kInvalidArgument when the requested mode is not offered (the offered modes listed).
  core::Result<void> connect() override;
  /// Stops the stream and closes the device; idempotent.
  void disconnect() override;
  DeviceStatus status() const override;

  /// Valid after connect(); before it, the Astra S defaults.
  DepthIntrinsics intrinsics() const override;
  /// The next frame. kDeviceError when not connected or the device was unplugged / stopped answering (state
  /// kFault), kTimeout when no frame arrived within timeoutS, kInvalidArgument for timeoutS <= 0.
  /// DepthFrame::time is the device's timestamp in seconds.
  core::Result<DepthFrame> capture(double timeoutS) override;

  /// URI of the open device ("" when not connected).
  std::string uri() const;

 private:
  struct Impl;
  explicit OpenNI2DepthCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace specscan::devices
