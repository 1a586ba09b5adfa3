#include "core/registration/depth_io.h"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace specscan::core {

namespace {

Result<void> checkReadableFile(const std::string& path) {
  struct stat st {};
  if (path.empty()) return Error(ErrorCode::kInvalidArgument, "no file name given");
  if (::stat(path.c_str(), &st) != 0) return Error(ErrorCode::kNotFound, "file does not exist: " + path);
  if (!S_ISREG(st.st_mode)) return Error(ErrorCode::kUnreadable, "not a regular file: " + path);
  std::ifstream probe(path, std::ios::binary);
  if (!probe) return Error(ErrorCode::kUnreadable, "cannot open for reading (permissions?): " + path);
  if (st.st_size == 0) return Error(ErrorCode::kEmpty, "file is empty: " + path);
  return {};
}

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// PCL's readers trust the header; check its shape first so a garbage file is an error, not a crash.
Result<void> checkCloudHeader(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::string head(8192, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  auto bad = [&](const std::string& why) {
    return Error(ErrorCode::kCorruptData, "not a valid ." + ext + " point cloud (" + why + "): " + path);
  };
  if (ext == "ply") {
    if (head.rfind("ply", 0) != 0) return bad("no 'ply' magic");
    const size_t end = head.find("end_header");
    if (end == std::string::npos) return bad("no end_header");
    const std::string header = head.substr(0, end);
    if (header.find("element vertex") == std::string::npos) return bad("no vertex element");
    for (const char* axis : {" x", " y", " z"}) {
      bool found = false;
      for (size_t pos = header.find("property"); pos != std::string::npos;
           pos = header.find("property", pos + 1)) {
        const size_t eol = header.find('\n', pos);
        const std::string line = header.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
        if (line.size() >= 2 && line.compare(line.size() - 2, 2, axis) == 0) found = true;
      }
      if (!found) return bad(std::string("no vertex property") + axis);
    }
    return {};
  }
  // PCD: the header keys in order, each on its own line, before DATA.
  std::istringstream lines(head);
  std::string line;
  bool fields = false, width = false, height = false, points = false, data = false;
  for (int n = 0; n < 40 && std::getline(lines, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const std::string key = line.substr(0, line.find(' '));
    if (key == "VERSION" || key == "SIZE" || key == "TYPE" || key == "COUNT" || key == "VIEWPOINT") continue;
    if (key == "FIELDS")
      fields = true;
    else if (key == "WIDTH")
      width = true;
    else if (key == "HEIGHT")
      height = true;
    else if (key == "POINTS")
      points = true;
    else if (key == "DATA") {
      data = true;
      break;
    } else {
      return bad("unexpected header line '" + line.substr(0, 40) + "'");
    }
  }
  if (!fields || !width || !height || !points || !data) return bad("incomplete header");
  return {};
}

void enableOpenExr() {
  static std::once_flag once;
  std::call_once(once, [] { ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0); });
}

}  // namespace

size_t DepthCloud::validCount() const {
  return static_cast<size_t>(
      std::count_if(points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.allFinite(); }));
}

Result<DepthCloud> depthImageToCloud(const std::vector<float>& depthM, int width, int height,
                                     const DepthIntrinsics& intrinsics) {
  if (width <= 0 || height <= 0)
    return Error(ErrorCode::kInvalidArgument, "depth image size must be positive, got " +
                                                  std::to_string(width) + " x " + std::to_string(height));
  if (depthM.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    return Error(ErrorCode::kInvalidArgument, "depth image holds " + std::to_string(depthM.size()) +
                                                  " values, expected " + std::to_string(width) + " x " +
                                                  std::to_string(height));
  if (!(intrinsics.fx > 0) || !(intrinsics.fy > 0) || !std::isfinite(intrinsics.fx) ||
      !std::isfinite(intrinsics.fy) || !std::isfinite(intrinsics.cx) || !std::isfinite(intrinsics.cy))
    return Error(ErrorCode::kInvalidArgument,
                 "depth intrinsics: fx and fy must be positive and cx, cy finite");
  DepthCloud cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.points.resize(depthM.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = static_cast<size_t>(v) * width + u;
      const float z = depthM[i];
      if (!std::isfinite(z) || z <= 0.0f) {
        cloud.points[i] = Eigen::Vector3f(nan, nan, nan);
        continue;
      }
      cloud.points[i] = Eigen::Vector3f(static_cast<float>((u - intrinsics.cx) / intrinsics.fx) * z,
                                        static_cast<float>((v - intrinsics.cy) / intrinsics.fy) * z, z);
    }
  }
  return cloud;
}

Result<std::vector<float>> loadDepthImage(const std::string& path, int& width, int& height, DepthUnit unit) {
  if (auto ok = checkReadableFile(path); !ok) return ok.error();
  const std::string ext = lowerExtension(path);
  if (ext == "exr") enableOpenExr();
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kCorruptData, "cannot decode depth image " + path + ": " + e.what());
  }
  if (image.empty())
    return Error(ErrorCode::kCorruptData,
                 "cannot decode depth image (not a PNG / TIFF / EXR OpenCV can read, or truncated): " + path);
  if (image.channels() > 1) {
    std::vector<cv::Mat> channels;
    cv::split(image, channels);
    image = channels[0];
  }
  const int depth = image.depth();
  if (depth == CV_8U || depth == CV_8S)
    return Error(ErrorCode::kUnsupportedFormat,
                 "8-bit image is not a depth image (expected 16-bit mm or float metres): " + path);
  double scale = 1.0;
  const bool integer = depth == CV_16U || depth == CV_16S || depth == CV_32S;
  if (unit == DepthUnit::kMillimetres || (unit == DepthUnit::kAuto && integer)) scale = 0.001;
  cv::Mat metres;
  image.convertTo(metres, CV_32F, scale);
  width = metres.cols;
  height = metres.rows;
  if (width == 0 || height == 0) return Error(ErrorCode::kEmpty, "depth image has no pixels: " + path);
  std::vector<float> out(static_cast<size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    const float* row = metres.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      const float z = row[u];
      out[static_cast<size_t>(v) * width + u] = (std::isfinite(z) && z > 0.0f) ? z : 0.0f;
    }
  }
  return out;
}

Result<DepthCloud> loadDepthImageAsCloud(const std::string& path, const DepthIntrinsics& intrinsics,
                                         DepthUnit unit) {
  int w = 0;
  int h = 0;
  auto depth = loadDepthImage(path, w, h, unit);
  if (!depth) return depth.error();
  if (intrinsics.width > 0 && intrinsics.height > 0 && (intrinsics.width != w || intrinsics.height != h))
    return Error(ErrorCode::kInvalidArgument, "depth image " + path + " is " + std::to_string(w) + " x " +
                                                  std::to_string(h) + " but the intrinsics are for " +
                                                  std::to_string(intrinsics.width) + " x " +
                                                  std::to_string(intrinsics.height));
  return std::move(depthImageToCloud(*depth, w, h, intrinsics)).withContext("loading " + path);
}

Result<DepthCloud> loadPointCloud(const std::string& path) {
  if (auto ok = checkReadableFile(path); !ok) return ok.error();
  const std::string ext = lowerExtension(path);
  if (ext != "pcd" && ext != "ply")
    return Error(ErrorCode::kUnsupportedFormat,
                 "point cloud must be .pcd or .ply, got '" + ext + "': " + path);
  if (auto header = checkCloudHeader(path, ext); !header) return header.error();
  pcl::PointCloud<pcl::PointXYZ> pc;
  int rc = -1;
  try {
    if (ext == "pcd") {
      pcl::PCDReader reader;
      rc = reader.read(path, pc);
    } else {
      pcl::PLYReader reader;
      rc = reader.read(path, pc);
    }
  } catch (const std::exception& e) {
    return Error(ErrorCode::kCorruptData, "cannot parse point cloud " + path + ": " + e.what());
  }
  if (rc < 0)
    return Error(ErrorCode::kCorruptData, "cannot parse point cloud (malformed or truncated): " + path);
  if (pc.empty()) return Error(ErrorCode::kEmpty, "point cloud has no points: " + path);
  DepthCloud cloud;
  const bool organised = pc.height > 1 && static_cast<size_t>(pc.width) * pc.height == pc.size();
  cloud.width = organised ? static_cast<int>(pc.width) : static_cast<int>(pc.size());
  cloud.height = organised ? static_cast<int>(pc.height) : 1;
  cloud.points.reserve(pc.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& p : pc.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && !(p.x == 0 && p.y == 0 && p.z == 0))
      cloud.points.emplace_back(p.x, p.y, p.z);
    else
      cloud.points.emplace_back(nan, nan, nan);
  }
  return cloud;
}

Result<void> savePointsPly(const std::vector<Eigen::Vector3d>& points, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error(ErrorCode::kIoError, "cannot write " + path);
  out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  out.precision(9);
  for (const auto& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out.close();
  if (!out) return Error(ErrorCode::kIoError, "writing failed (disk full?): " + path);
  return {};
}

Result<DepthIntrinsics> parseIntrinsics(const std::string& text, int width, int height) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      return Error(ErrorCode::kInvalidArgument,
                   "intrinsics '" + text + "': '" + item + "' is not a number (expected fx,fy,cx,cy)");
    values.push_back(v);
  }
  if (values.size() != 4)
    return Error(ErrorCode::kInvalidArgument, "intrinsics '" + text + "' must be four numbers fx,fy,cx,cy");
  if (values[0] <= 0 || values[1] <= 0)
    return Error(ErrorCode::kInvalidArgument, "intrinsics '" + text + "': fx and fy must be positive");
  DepthIntrinsics k;
  k.fx = values[0];
  k.fy = values[1];
  k.cx = values[2];
  k.cy = values[3];
  k.width = width;
  k.height = height;
  return k;
}

}  // namespace specscan::core
