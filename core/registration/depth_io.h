// Loading depth data from files into an organised point cloud in the depth camera's frame: point clouds
// (PCD, PLY) and depth images (16-bit PNG / TIFF in millimetres, 32-bit float EXR / TIFF in metres) with
// pinhole intrinsics. Used by part localisation (part_localiser.h) and by the file-replaying depth camera.
//
// Camera frame (as devices/depth_camera.h): +z along the optical axis, +x right in the image, +y down,
// metres. Pixel (u, v): u = column, v = row, centre at integer coordinates; a point projects to
// u = fx x / z + cx, v = fy y / z + cy.
//
// Thread-safety: all functions are reentrant (no shared state), except that the first EXR load sets the
// process environment variable OPENCV_IO_ENABLE_OPENEXR=1 (once, guarded).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"

namespace specscan::core {

/// An organised (image-shaped) point cloud in the depth camera frame, metres.
/// points.size() == width * height, row-major: index v * width + u is pixel (u, v). A pixel without a return
/// holds NaN in all three coordinates. An unorganised cloud (e.g. a PLY without image structure) has
/// height == 1 and width == points.size().
struct DepthCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;

  bool organised() const { return height > 1; }
  size_t size() const { return points.size(); }
  /// True when point i has a return (all coordinates finite).
  bool valid(size_t i) const { return points[i].allFinite(); }
  /// Number of points with a return.
  size_t validCount() const;
};

/// How a depth image's pixel values map to metres.
enum class DepthUnit {
  kAuto,         ///< 16-bit integer images: millimetres; float images: metres
  kMillimetres,  ///< value / 1000
  kMetres,       ///< value as is
};

/// Back-projects a depth image given as z values in metres (row-major, width * height, <= 0 / NaN / inf =
/// no return) to an organised cloud. kInvalidArgument when the sizes disagree or the intrinsics are not
/// usable (fx, fy <= 0 or non-finite); the intrinsics' width/height are ignored (the image's count).
Result<DepthCloud> depthImageToCloud(const std::vector<float>& depthM, int width, int height,
                                     const DepthIntrinsics& intrinsics);

/// Reads a depth image file and returns z in metres (row-major, 0 = no return). Formats by content (OpenCV
/// imread, IMREAD_ANYDEPTH): 16-bit PNG/TIFF (unit kAuto -> mm), 32-bit float EXR/TIFF (kAuto -> metres);
/// multi-channel images use their first channel. Errors: kNotFound (no such file), kUnreadable (a
/// directory / no permission), kCorruptData (OpenCV cannot decode it), kUnsupportedFormat (8-bit image:
/// not a depth image), kEmpty (0 x 0). Messages name the path.
Result<std::vector<float>> loadDepthImage(const std::string& path, int& width, int& height,
                                          DepthUnit unit = DepthUnit::kAuto);

/// loadDepthImage + depthImageToCloud. The image size must match intrinsics.width/height when those are > 0
/// (kInvalidArgument naming both sizes otherwise).
Result<DepthCloud> loadDepthImageAsCloud(const std::string& path, const DepthIntrinsics& intrinsics,
                                         DepthUnit unit = DepthUnit::kAuto);

/// Reads a .pcd or .ply point cloud (PCL io) in metres. Organised PCD files keep width x height; NaN points
/// stay NaN. Errors: kNotFound, kUnreadable, kUnsupportedFormat (extension not .pcd/.ply), kCorruptData
/// (PCL cannot parse it), kEmpty (no points). Messages name the path.
Result<DepthCloud> loadPointCloud(const std::string& path);

/// Writes the cloud's valid points as a binary-free ASCII PLY (x y z, metres); used by benchmarks to hand
/// clouds to other tools. kIoError when the file cannot be written.
Result<void> savePointsPly(const std::vector<Eigen::Vector3d>& points, const std::string& path);

/// Parses "fx,fy,cx,cy" (pixels). kInvalidArgument naming the text when it is not four finite numbers with
/// fx, fy > 0. width/height of the result are set from the arguments.
Result<DepthIntrinsics> parseIntrinsics(const std::string& text, int width = 640, int height = 480);

}  // namespace specscan::core
