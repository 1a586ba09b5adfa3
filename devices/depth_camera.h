// The RGB-D camera above the table (Orbbec Astra S, later through OpenNI2; SimDepthCamera in the simulated
// cell): intrinsics, depth frames, and back-projection of a frame to points in the camera frame.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/common/result.h"
#include "devices/device.h"

namespace specscan::devices {

/// Pinhole intrinsics of the depth image and the sensor's working range.
/// Pixel convention (OpenCV/OpenNI): pixel (u, v) has its centre at integer coordinates u = column, v = row,
/// (0, 0) is the top-left pixel. A camera-frame point (x, y, z) projects to u = fx x / z + cx, v = fy y / z +
/// cy. Camera frame: +z forward along the optical axis, +x right in the image, +y down in the image (metres).
struct DepthIntrinsics {
  int width = 640;         ///< pixels
  int height = 480;        ///< pixels
  double fx = 570.3422;    ///< focal length in pixels along u
  double fy = 570.3422;    ///< focal length in pixels along v
  double cx = 319.5;       ///< principal point, pixels
  double cy = 239.5;       ///< principal point, pixels
  double minDepthM = 0.4;  ///< nearest depth (z, metres) the sensor reports
  double maxDepthM = 2.0;  ///< farthest depth (z, metres) the sensor reports
};

/// Astra S defaults: 640 x 480, f = 570.3422 px (the OpenNI/PrimeSense 640 x 480 value that Astra drivers
/// also publish; gives ~58.6 x 45.6 deg FoV against the nominal 60 x 49.5 deg), principal point at the image
/// centre, range 0.4 - 2.0 m. Unverified against an Orbbec datasheet (docs/devices.md section 3); calibrate
/// the real unit.
DepthIntrinsics astraSIntrinsics();

/// kInvalidArgument (message names the field) for width/height <= 0, fx/fy <= 0 or not finite, cx/cy not
/// finite, minDepthM <= 0, or minDepthM >= maxDepthM.
core::Result<void> validateIntrinsics(const DepthIntrinsics& intrinsics);

/// Value of a pixel without a depth return, as OpenNI's 0 mm. Readers also treat NaN and negative values as
/// "no depth" (isValidDepth), but producers in SpecScan always write 0.
inline constexpr float kNoDepth = 0.0f;

/// True when `depthM` is a usable return (finite and > 0).
inline bool isValidDepth(float depthM) {
  return std::isfinite(depthM) && depthM > 0.0f;
}

/// One depth image. depthM is row-major (index v * width + u), holding the z coordinate (not the ray length)
/// of the point in the camera frame in metres, kNoDepth (0) where the sensor returned nothing.
struct DepthFrame {
  double time = 0.0;  ///< seconds: capture time on the device's clock (the sim: frame index / frame rate)
  int width = 0;
  int height = 0;
  std::vector<float> depthM;

  /// Depth at column u, row v (asserts in range).
  float at(int u, int v) const { return depthM[static_cast<size_t>(v) * width + u]; }
  /// True when pixel (u, v) has a return.
  bool hasDepth(int u, int v) const { return isValidDepth(at(u, v)); }
  /// Number of pixels with a return.
  size_t validCount() const;
};

/// Camera-frame point of pixel (u, v) at depth z (metres); no checks.
Eigen::Vector3d backProject(double u, double v, double depthM, const DepthIntrinsics& intrinsics);

/// Projects a camera-frame point to pixel coordinates (u, v). Returns false (and leaves uv untouched) for
/// z <= 0; does not check that the pixel is inside the image.
bool projectToPixel(const Eigen::Vector3d& p_camera, const DepthIntrinsics& intrinsics, Eigen::Vector2d& uv);

/// Back-projects a frame to points in the camera frame (metres; +z forward, x right, y down).
/// keepOrganised = false: only pixels with a return, in row-major order.
/// keepOrganised = true: exactly width * height points, row-major, NaN (all three coordinates) for pixels
/// without a return, so index v * width + u still addresses pixel (u, v).
/// Asserts that the frame's size matches the intrinsics. Thread-safe (pure function).
std::vector<Eigen::Vector3d> depthToPoints(const DepthFrame& frame, const DepthIntrinsics& intrinsics,
                                           bool keepOrganised);

/// depthToPoints(frame, intrinsics, true): the organised cloud with NaN for missing pixels.
std::vector<Eigen::Vector3d> depthToOrganisedPoints(const DepthFrame& frame,
                                                    const DepthIntrinsics& intrinsics);

/// A depth camera (real through OpenNI2, or simulated). Implementations are thread-safe: any method may be
/// called from any thread; capture() calls are serialised internally.
class DepthCamera : public Device {
 public:
  /// Intrinsics of the frames capture() returns; valid after construction (drivers: after connect()).
  virtual DepthIntrinsics intrinsics() const = 0;

  /// Waits up to timeoutS seconds for the next depth frame. kDeviceError when not connected or on a device
  /// fault, kTimeout when no frame arrived in time, kInvalidArgument for timeoutS <= 0.
  virtual core::Result<DepthFrame> capture(double timeoutS) = 0;
};

}  // namespace specscan::devices
