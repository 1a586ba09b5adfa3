#include "devices/depth_camera.h"

#include <cassert>
#include <limits>
#include <string>

namespace specscan::devices {

DepthIntrinsics astraSIntrinsics() {
  return DepthIntrinsics{};
}

core::Result<void> validateIntrinsics(const DepthIntrinsics& in) {
  auto bad = [](const std::string& what) {
    return core::makeError(core::ErrorCode::kInvalidArgument, "depth camera intrinsics: " + what);
  };
  if (in.width <= 0 || in.height <= 0)
    return bad("image size must be positive (got " + std::to_string(in.width) + " x " +
               std::to_string(in.height) + ")");
  if (!(std::isfinite(in.fx) && in.fx > 0.0) || !(std::isfinite(in.fy) && in.fy > 0.0))
    return bad("focal lengths fx, fy must be finite and > 0 (got " + std::to_string(in.fx) + ", " +
               std::to_string(in.fy) + ")");
  if (!std::isfinite(in.cx) || !std::isfinite(in.cy)) return bad("principal point cx, cy must be finite");
  if (!(std::isfinite(in.minDepthM) && in.minDepthM > 0.0))
    return bad("minDepthM must be finite and > 0 (got " + std::to_string(in.minDepthM) + ")");
  if (!(std::isfinite(in.maxDepthM) && in.minDepthM < in.maxDepthM))
    return bad("minDepthM must be below maxDepthM (got " + std::to_string(in.minDepthM) +
               " >= " + std::to_string(in.maxDepthM) + ")");
  return {};
}

size_t DepthFrame::validCount() const {
  size_t n = 0;
  for (float d : depthM) n += isValidDepth(d) ? 1 : 0;
  return n;
}

Eigen::Vector3d backProject(double u, double v, double depthM, const DepthIntrinsics& in) {
  return {(u - in.cx) / in.fx * depthM, (v - in.cy) / in.fy * depthM, depthM};
}

bool projectToPixel(const Eigen::Vector3d& p, const DepthIntrinsics& in, Eigen::Vector2d& uv) {
  if (!(p.z() > 0.0)) return false;
  uv = {in.fx * p.x() / p.z() + in.cx, in.fy * p.y() / p.z() + in.cy};
  return true;
}

std::vector<Eigen::Vector3d> depthToPoints(const DepthFrame& frame, const DepthIntrinsics& in,
                                           bool keepOrganised) {
  assert(frame.width == in.width && frame.height == in.height);
  assert(frame.depthM.size() == static_cast<size_t>(frame.width) * frame.height);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3d> points;
  points.reserve(keepOrganised ? frame.depthM.size() : frame.validCount());
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const float d = frame.at(u, v);
      if (isValidDepth(d))
        points.push_back(backProject(u, v, d, in));
      else if (keepOrganised)
        points.emplace_back(nan, nan, nan);
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> depthToOrganisedPoints(const DepthFrame& frame, const DepthIntrinsics& in) {
  return depthToPoints(frame, in, true);
}

}  // namespace specscan::devices
