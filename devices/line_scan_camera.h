// The line-scan camera interface (Basler raL2048-48gm in the paper's cell), shared by real drivers and
// SimLineCamera.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "devices/device.h"

namespace specscan::devices {

/// Pixel formats. Frame data are always stored as uint16_t per pixel; Mono8 values are 0..255, Mono12
/// 0..4095.
enum class LinePixelFormat { kMono8, kMono12 };
/// "mono8" / "mono12".
const char* linePixelFormatName(LinePixelFormat format);
/// Largest pixel value of a format (255 or 4095).
int linePixelFormatMax(LinePixelFormat format);

/// How lines are started. Free run: the camera's own line clock at `lineRateHz`. Line start: every line is
/// triggered externally (an encoder or the robot's motion), the line rate then follows the trigger.
enum class LineTriggerMode { kFreeRun, kLineStart };

/// What the camera accepts; validateLineCameraConfig() checks a config against it.
/// Defaults: Basler raL2048-48gm on GigE.
struct LineCameraLimits {
  int sensorWidthPx = 2048;  ///< pixels on the sensor line
  int widthIncrementPx = 8;  ///< width and offset must be multiples of this
  int minWidthPx = 64;
  int maxLinesPerFrame = 16384;  ///< frame Height
  double maxLineRateHz = 48000.0;
  double minExposureS = 2.0e-6;
  double maxExposureS = 10.0e-3;
  double linkBytesPerS = 118.0e6;  ///< usable GigE payload bandwidth: width * bytes/px * line rate must fit
};

/// Acquisition settings (GenICam Width / OffsetX / Height / PixelFormat / ExposureTime / AcquisitionLineRate
/// / TriggerMode). Units: px, s, Hz.
struct LineCameraConfig {
  int widthPx = 2048;
  int offsetXPx = 0;
  int linesPerFrame = 1024;
  LinePixelFormat pixelFormat = LinePixelFormat::kMono8;
  double exposureS = 100.0e-6;
  double lineRateHz = 7279.0;  ///< free run; with kLineStart the maximum the triggers may reach
  LineTriggerMode triggerMode = LineTriggerMode::kFreeRun;
};

/// kInvalidArgument naming the field and the limit it breaks: width/offset not a multiple of the increment or
/// outside the sensor, zero or too many lines, line rate <= 0 or above the maximum, exposure outside its
/// range or longer than a line period in free run, bandwidth above the link (Mono12 travels as 2 bytes/px).
core::Result<void> validateLineCameraConfig(const LineCameraConfig& config, const LineCameraLimits& limits);

/// One frame of `lines` x `width` pixels, row-major (line by line), as delivered by the camera.
struct LineFrame {
  uint64_t id = 0;          ///< frame counter since start(), from 0
  double startTime = 0.0;   ///< s, the camera's clock (the simulator: the time given to the pose source)
  double lineRateHz = 0.0;  ///< effective line rate of this frame
  int width = 0;
  int offsetX = 0;  ///< ROI offset on the sensor
  int lines = 0;
  LinePixelFormat pixelFormat = LinePixelFormat::kMono8;
  std::vector<uint16_t> data;  ///< width * lines values; missing lines are 0
  int missingLines = 0;        ///< lines lost in transport (not recovered by resends)
  bool incomplete = false;     ///< true when missingLines > 0
  bool simulated = false;

  /// Optional ground truth (simulators only; empty otherwise), width * lines entries, same layout as data:
  std::vector<int32_t> truthDefectId;  ///< index of the defect a pixel sees, -1 for none
  std::vector<float> truthPoints;  ///< 3 floats per pixel: the point it sees, part frame (m); NaN on a miss

  bool hasTruth() const { return !truthDefectId.empty(); }
  uint16_t at(int line, int x) const { return data[static_cast<size_t>(line) * width + x]; }
};

/// Counters since the last start() (thread-safe snapshot).
struct LineCameraStats {
  uint64_t frames = 0;            ///< frames delivered into the queue
  uint64_t lines = 0;             ///< lines acquired
  uint64_t incompleteFrames = 0;  ///< frames with missing lines
  uint64_t droppedFrames = 0;     ///< frames lost because the queue was full
  uint64_t missingPackets = 0;    ///< packets lost and not recovered
  uint64_t resentPackets = 0;     ///< packets lost and recovered by a resend
};

/// A line-scan camera. All methods are thread-safe. Frames are produced on the camera's own thread into a
/// bounded queue; when the queue is full, new frames are dropped and counted (the consumer must keep up).
class LineScanCamera : public Device {
 public:
  virtual LineCameraLimits limits() const = 0;
  /// Validates and applies. kInvalidArgument (see validateLineCameraConfig), kDeviceError while acquiring.
  virtual core::Result<void> configure(const LineCameraConfig& config) = 0;
  virtual LineCameraConfig config() const = 0;
  /// Starts acquisition and resets the statistics. kDeviceError when not connected or already acquiring or
  /// when the trigger source is missing.
  virtual core::Result<void> start() = 0;
  /// Stops acquisition; never fails; frames already queued stay poppable. Blocks until the acquisition thread
  /// ended.
  virtual void stop() = 0;
  virtual bool isAcquiring() const = 0;
  /// Takes the oldest frame, waiting up to `timeoutS`. kTimeout when none arrived.
  virtual core::Result<LineFrame> popFrame(double timeoutS) = 0;
  virtual LineCameraStats stats() const = 0;
};

}  // namespace specscan::devices
