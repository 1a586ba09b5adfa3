#include "devices/depth/file_depth_camera.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/registration/depth_io.h"

namespace specscan::devices {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isCloudExtension(const std::string& ext) {
  return ext == ".pcd" || ext == ".ply";
}
bool isImageExtension(const std::string& ext) {
  return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".exr";
}
bool isSupported(const std::string& ext) {
  return isCloudExtension(ext) || isImageExtension(ext);
}

core::Error cameraError(core::ErrorCode code, const std::string& message) {
  return core::Error(code, "file depth camera: " + message);
}

core::DepthUnit toCoreUnit(DepthFileUnit unit) {
  switch (unit) {
    case DepthFileUnit::kMillimetres:
      return core::DepthUnit::kMillimetres;
    case DepthFileUnit::kMetres:
      return core::DepthUnit::kMetres;
    case DepthFileUnit::kAuto:
      break;
  }
  return core::DepthUnit::kAuto;
}

// Least-squares pinhole fit of an organised cloud: u = fx x / z + cx and v = fy y / z + cy per valid pixel.
core::Result<DepthIntrinsics> fitIntrinsics(const core::DepthCloud& cloud, const std::string& path) {
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  double zMin = INFINITY, zMax = 0;
  size_t n = 0;
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u) {
      const Eigen::Vector3f& p =
          cloud.points[static_cast<size_t>(v) * static_cast<size_t>(cloud.width) + static_cast<size_t>(u)];
      if (!p.allFinite() || p.z() <= 0) continue;
      const double a = p.x() / p.z(), b = p.y() / p.z();
      sa += a, saa += a * a, sau += a * u, su += u;
      sb += b, sbb += b * b, sbv += b * v, sv += v;
      zMin = std::min(zMin, static_cast<double>(p.z()));
      zMax = std::max(zMax, static_cast<double>(p.z()));
      ++n;
    }
  const double dn = static_cast<double>(n);
  const double da = dn * saa - sa * sa, db = dn * sbb - sb * sb;
  if (n < 10 || !(da > 1e-12 * dn * dn) || !(db > 1e-12 * dn * dn))
    return cameraError(core::ErrorCode::kInvalidArgument,
                       "cannot derive intrinsics from " + path + " (" + std::to_string(n) +
                           " valid points); give the intrinsics or an intrinsics file");
  DepthIntrinsics k;
  k.width = cloud.width;
  k.height = cloud.height;
  k.fx = (dn * sau - sa * su) / da;
  k.cx = (su - k.fx * sa) / dn;
  k.fy = (dn * sbv - sb * sv) / db;
  k.cy = (sv - k.fy * sb) / dn;
  k.minDepthM = std::max(1e-3, zMin);
  k.maxDepthM = std::max(k.minDepthM * 1.001, zMax);
  if (!(k.fx > 0) || !(k.fy > 0))
    return cameraError(core::ErrorCode::kInvalidArgument,
                       "the points of " + path + " do not fit a pinhole camera looking along +z");
  return k;
}

}  // namespace

core::Result<DepthIntrinsics> loadIntrinsicsFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return cameraError(core::ErrorCode::kNotFound, "intrinsics file " + path + " does not exist");
  std::ifstream in(path);
  if (!fs::is_regular_file(path, ec) || !in)
    return cameraError(core::ErrorCode::kUnreadable, "cannot read the intrinsics file " + path);
  std::map<std::string, std::string> values;
  std::string line;
  while (std::getline(in, line)) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    auto trim = [](std::string s) {
      const char* ws = " \t\r'\"";
      s.erase(0, s.find_first_not_of(ws));
      s.erase(s.find_last_not_of(ws) + 1);
      return s;
    };
    values[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 1));
  }
  auto number = [&](std::initializer_list<const char*> keys, double& out,
                    bool required) -> core::Result<void> {
    for (const char* key : keys) {
      auto it = values.find(key);
      if (it == values.end()) continue;
      std::istringstream s(it->second);
      s.imbue(std::locale::classic());
      double v = 0;
      if (!(s >> v) || !std::isfinite(v))
        return cameraError(core::ErrorCode::kCorruptData,
                           path + ": " + key + " must be a number, not '" + it->second + "'");
      out = v;
      return {};
    }
    if (!required) return {};
    return cameraError(core::ErrorCode::kCorruptData, path + ": missing key " + *keys.begin());
  };
  DepthIntrinsics k;
  double w = 0, h = 0;
  k.minDepthM = 0.1;
  k.maxDepthM = 10.0;
  for (auto r :
       {number({"xres", "width"}, w, true), number({"yres", "height"}, h, true), number({"fx"}, k.fx, true),
        number({"fy"}, k.fy, true), number({"cx"}, k.cx, true), number({"cy"}, k.cy, true),
        number({"min_depth"}, k.minDepthM, false), number({"max_depth"}, k.maxDepthM, false)})
    if (!r) return r.error();
  if (w < 1 || h < 1 || w > 100000 || h > 100000 || w != std::floor(w) || h != std::floor(h))
    return cameraError(core::ErrorCode::kCorruptData,
                       path + ": the image size must be whole positive numbers");
  k.width = static_cast<int>(w);
  k.height = static_cast<int>(h);
  if (auto ok = validateIntrinsics(k); !ok) return ok.error().withContext("reading " + path);
  return k;
}

core::Result<std::vector<std::string>> listDepthFrameFiles(const FileDepthCameraConfig& config) {
  if (config.path.empty()) return cameraError(core::ErrorCode::kInvalidArgument, "no path given");
  std::error_code ec;
  const fs::path p(config.path);
  if (!fs::exists(p, ec)) return cameraError(core::ErrorCode::kNotFound, config.path + " does not exist");
  if (fs::is_regular_file(p, ec)) {
    const std::string ext = lower(p.extension().string());
    if (!isSupported(ext))
      return cameraError(core::ErrorCode::kUnsupportedFormat,
                         config.path + ": '" + ext +
                             "' is not a depth frame format (use .pcd, .ply, .png, .tif, "
                             ".tiff or .exr)");
    return std::vector<std::string>{config.path};
  }
  if (!fs::is_directory(p, ec))
    return cameraError(core::ErrorCode::kUnreadable, config.path + " is neither a file nor a folder");
  std::vector<std::string> files;
  fs::directory_iterator it(p, ec), end;
  if (ec)
    return cameraError(core::ErrorCode::kUnreadable, "cannot list " + config.path + ": " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    if (!isSupported(lower(it->path().extension().string()))) continue;
    if (!config.namePattern.empty() && fnmatch(config.namePattern.c_str(), name.c_str(), 0) != 0) continue;
    files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    return cameraError(
        core::ErrorCode::kEmpty,
        "no depth frame files" +
            (config.namePattern.empty() ? std::string() : " matching '" + config.namePattern + "'") + " in " +
            config.path);
  return files;
}

struct FileDepthCamera::Impl {
  FileDepthCameraConfig config;
  mutable std::mutex mutex;
  DeviceStatus status{ConnectionState::kDisconnected, "not connected", "connect the file depth camera"};
  std::vector<std::string> files;
  DepthIntrinsics intrinsics = astraSIntrinsics();
  bool connected = false;
  size_t next = 0;
  uint64_t frameCount = 0;

  // Loads file i as a depth frame (z in metres) against the settled intrinsics.
  core::Result<DepthFrame> load(const std::string& path) const {
    const std::string ext = lower(fs::path(path).extension().string());
    DepthFrame frame;
    if (isImageExtension(ext)) {
      int w = 0, h = 0;
      auto depth = core::loadDepthImage(path, w, h, toCoreUnit(config.unit));
      if (!depth) return depth.error().withContext("file depth camera");
      frame.width = w;
      frame.height = h;
      frame.depthM = std::move(*depth);
      for (float& z : frame.depthM)
        if (!isValidDepth(z)) z = kNoDepth;
    } else {
      auto cloud = core::loadPointCloud(path);
      if (!cloud) return cloud.error().withContext("file depth camera");
      if (cloud->organised()) {
        frame.width = cloud->width;
        frame.height = cloud->height;
        frame.depthM.resize(cloud->points.size());
        for (size_t i = 0; i < cloud->points.size(); ++i) {
          const float z = cloud->points[i].z();
          frame.depthM[i] = cloud->valid(i) && z > 0 ? z : kNoDepth;
        }
      } else {
        // Z-buffer projection through the intrinsics: the nearest point wins each pixel.
        frame.width = intrinsics.width;
        frame.height = intrinsics.height;
        frame.depthM.assign(static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height), kNoDepth);
        for (const Eigen::Vector3f& p : cloud->points) {
          if (!p.allFinite() || p.z() <= 0) continue;
          const double u = std::round(intrinsics.fx * p.x() / p.z() + intrinsics.cx);
          const double v = std::round(intrinsics.fy * p.y() / p.z() + intrinsics.cy);
          if (u < 0 || v < 0 || u >= frame.width || v >= frame.height) continue;
          float& z =
              frame
                  .depthM[static_cast<size_t>(v) * static_cast<size_t>(frame.width) + static_cast<size_t>(u)];
          if (z == kNoDepth || p.z() < z) z = p.z();
        }
      }
    }
    if (frame.width != intrinsics.width || frame.height != intrinsics.height)
      return cameraError(core::ErrorCode::kInvalidArgument,
                         path + " is " + std::to_string(frame.width) + " x " + std::to_string(frame.height) +
                             " pixels, but the intrinsics are for " + std::to_string(intrinsics.width) +
                             " x " + std::to_string(intrinsics.height));
    return frame;
  }
};

FileDepthCamera::FileDepthCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FileDepthCamera::~FileDepthCamera() = default;

core::Result<std::unique_ptr<FileDepthCamera>> FileDepthCamera::create(FileDepthCameraConfig config) {
  if (config.path.empty())
    return cameraError(core::ErrorCode::kInvalidArgument,
                       "path: give a depth frame file or a folder of them");
  if (!(config.frameRateHz > 0) || !std::isfinite(config.frameRateHz))
    return cameraError(core::ErrorCode::kInvalidArgument, "frameRateHz must be positive");
  if (config.intrinsics)
    if (auto ok = validateIntrinsics(*config.intrinsics); !ok)
      return ok.error().withContext("file depth camera");
  auto impl = std::make_unique<Impl>();
  if (config.intrinsics) impl->intrinsics = *config.intrinsics;
  impl->config = std::move(config);
  return std::unique_ptr<FileDepthCamera>(new FileDepthCamera(std::move(impl)));
}

std::string FileDepthCamera::name() const {
  return impl_->config.name;
}

core::Result<void> FileDepthCamera::connect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& d = *impl_;
  d.connected = false;
  auto fail = [&](const core::Error& e) -> core::Result<void> {
    d.status = DeviceStatus{ConnectionState::kFault, e.message, "check the recording's path and files"};
    return e;
  };
  auto files = listDepthFrameFiles(d.config);
  if (!files) return fail(files.error());
  const std::string first = files->front();
  const bool firstIsCloud = isCloudExtension(lower(fs::path(first).extension().string()));

  if (d.config.intrinsics) {
    d.intrinsics = *d.config.intrinsics;
  } else {
    std::string yaml = d.config.intrinsicsFile;
    std::error_code ec;
    if (yaml.empty() && fs::is_directory(d.config.path, ec) &&
        fs::exists(fs::path(d.config.path) / "camera_intrinsics.yaml", ec))
      yaml = (fs::path(d.config.path) / "camera_intrinsics.yaml").string();
    if (!yaml.empty()) {
      auto k = loadIntrinsicsFile(yaml);
      if (!k) return fail(k.error());
      d.intrinsics = *k;
    } else if (firstIsCloud) {
      auto cloud = core::loadPointCloud(first);
      if (!cloud) return fail(cloud.error().withContext("file depth camera"));
      if (!cloud->organised())
        return fail(cameraError(core::ErrorCode::kInvalidArgument,
                                first + " is an unorganised cloud: give the intrinsics to project it"));
      auto k = fitIntrinsics(*cloud, first);
      if (!k) return fail(k.error());
      d.intrinsics = *k;
    } else {
      return fail(cameraError(core::ErrorCode::kInvalidArgument,
                              "depth images need intrinsics: give them, an intrinsics file, or put a "
                              "camera_intrinsics.yaml beside the frames in " +
                                  d.config.path));
    }
  }
  d.files = std::move(*files);
  d.next = 0;
  d.frameCount = 0;
  d.connected = true;
  d.status = DeviceStatus{ConnectionState::kConnected, "", ""};
  return {};
}

void FileDepthCamera::disconnect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->connected = false;
  impl_->status =
      DeviceStatus{ConnectionState::kDisconnected, "disconnected", "connect the file depth camera"};
}

DeviceStatus FileDepthCamera::status() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->status;
}

DepthIntrinsics FileDepthCamera::intrinsics() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->intrinsics;
}

core::Result<DepthFrame> FileDepthCamera::capture(double timeoutS) {
  if (!(timeoutS > 0))
    return cameraError(core::ErrorCode::kInvalidArgument, "capture timeout must be positive");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& d = *impl_;
  if (!d.connected) return cameraError(core::ErrorCode::kDeviceError, d.config.name + " is not connected");
  if (d.next >= d.files.size()) {
    if (!d.config.loop)
      return cameraError(core::ErrorCode::kDeviceError,
                         "the recording has ended: all " + std::to_string(d.files.size()) + " frames of " +
                             d.config.path + " were played (turn looping on to repeat them)");
    d.next = 0;
  }
  const std::string path = d.files[d.next++];
  if (d.config.loop && d.next == d.files.size()) d.next = 0;
  auto frame = d.load(path);
  if (!frame) return frame.error();
  frame->time = static_cast<double>(d.frameCount++) / d.config.frameRateHz;
  return frame;
}

std::vector<std::string> FileDepthCamera::files() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->files;
}

size_t FileDepthCamera::nextIndex() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->next;
}

}  // namespace specscan::devices
