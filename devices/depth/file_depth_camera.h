// A depth camera that replays recorded frames from files: point clouds (PCD, PLY) and depth images (16-bit
// PNG / TIFF in millimetres, 32-bit float EXR / TIFF in metres), one file or a folder of frames played in
// name order, optionally looping. Used to run localisation and the cell's depth pipeline on recordings
// without the sensor, and in tests.
//
// Frames: every frame is a DepthFrame of z values in the camera's optical frame (+z forward, +x right, +y
// down, metres), as devices/depth_camera.h. A depth image is returned as is (converted to metres). An
// organised cloud (width x height > 1 row) becomes the image of its z values, pixel for pixel; an unorganised
// cloud is projected through the intrinsics into a z-buffer (nearest point per pixel).
//
// Intrinsics, in this order: the config's `intrinsics`; else `intrinsicsFile` or, for a folder, a
// `camera_intrinsics.yaml` in it (keys xres/width, yres/height, fx, fy, cx, cy, one "key: value" a line, as
// ClearGrasp's files); else, for an organised cloud, a least-squares fit of u = fx x / z + cx, v = fy y / z +
// cy over the first frame's points (exact for clouds a pinhole sensor produced). Depth images and
// unorganised clouds without any of these are refused at connect().
//
// Thread-safety: every method may be called from any thread; captures are serialised by a mutex.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "devices/depth_camera.h"

namespace specscan::devices {

/// How a depth image's integer values map to metres.
enum class DepthFileUnit {
  kAuto,         ///< 16-bit integer images: millimetres; float images: metres
  kMillimetres,  ///< value / 1000
  kMetres,       ///< value as is
};

struct FileDepthCameraConfig {
  std::string name = "depth camera (file)";
  /// A single frame file, or a folder whose frame files are played in name order (byte-wise comparison).
  std::string path;
  /// Folder mode: only names matching this shell pattern (fnmatch: "*-depth-img.exr", "*_depth.tiff"); empty
  /// = every file with a supported extension (.pcd, .ply, .png, .tif, .tiff, .exr, any case).
  std::string namePattern;
  std::optional<DepthIntrinsics> intrinsics;  ///< see the file comment for the fallbacks
  std::string intrinsicsFile;                 ///< "key: value" YAML (see above); empty = look in the folder
  DepthFileUnit unit = DepthFileUnit::kAuto;
  bool loop = false;          ///< after the last frame start again from the first
  double frameRateHz = 30.0;  ///< frame k gets time k / frameRateHz (s); > 0
};

/// Parses a "key: value" intrinsics file (xres / width, yres / height, fx, fy, cx, cy; '#' starts a comment).
/// kNotFound / kUnreadable for the file, kCorruptData naming the missing or malformed key. Depth range 0.1 -
/// 10 m unless the file has min_depth / max_depth (metres).
core::Result<DepthIntrinsics> loadIntrinsicsFile(const std::string& path);

/// The files a config plays, in order. kNotFound when path does not exist, kEmpty when a folder holds no
/// matching frame file, kUnsupportedFormat for a single file with an unsupported extension, kInvalidArgument
/// for an empty path.
core::Result<std::vector<std::string>> listDepthFrameFiles(const FileDepthCameraConfig& config);

class FileDepthCamera : public DepthCamera {
 public:
  /// Checks the config (kInvalidArgument naming the field: empty path, frame rate <= 0, invalid intrinsics);
  /// the files are looked at by connect().
  static core::Result<std::unique_ptr<FileDepthCamera>> create(FileDepthCameraConfig config);
  ~FileDepthCamera() override;

  std::string name() const override;
  std::string driver() const override { return "file"; }
  bool isSimulated() const override { return true; }  // recorded data, not a live sensor
  /// Lists the frames and settles the intrinsics (reading the first frame when they come from a cloud).
  /// Errors of listDepthFrameFiles / loadIntrinsicsFile / the first frame's loader, and kInvalidArgument when
  /// no intrinsics can be found for depth images or unorganised clouds. Restarts at the first frame.
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  /// Valid after connect(); before it, the config's intrinsics or the Astra S defaults.
  DepthIntrinsics intrinsics() const override;
  /// The next frame (reads the file now). kDeviceError when not connected or when the sequence has ended
  /// (loop off); the loader's error (kCorruptData, kUnsupportedFormat, ... with the path) for a bad file,
  /// which is skipped: the next capture goes on with the next file; kInvalidArgument for a frame whose size
  /// differs from the intrinsics, or timeoutS <= 0.
  core::Result<DepthFrame> capture(double timeoutS) override;

  /// Frame files in play order (after connect()).
  std::vector<std::string> files() const;
  /// Index of the file the next capture() reads.
  size_t nextIndex() const;

 private:
  struct Impl;
  explicit FileDepthCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace specscan::devices
