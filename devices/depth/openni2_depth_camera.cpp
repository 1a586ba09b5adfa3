#include "devices/depth/openni2_depth_camera.h"

#include <OpenNI.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace specscan::devices {
namespace {

core::Error oniError(core::ErrorCode code, const std::string& what) {
  const std::string extended = openni::OpenNI::getExtendedError();
  std::string message = "OpenNI2 depth camera: " + what;
  if (!extended.empty()) {
    std::string e = extended;
    while (!e.empty() && (e.back() == '\n' || e.back() == '\t' || e.back() == ' ')) e.pop_back();
    while (!e.empty() && (e.front() == '\t' || e.front() == ' ')) e.erase(0, 1);
    if (!e.empty()) message += " (OpenNI2: " + e + ")";
  }
  return core::Error(code, message);
}

// Process-wide OpenNI2 initialisation, once; never shut down (see the header).
core::Result<void> initialiseOpenNI() {
  static std::once_flag once;
  static openni::Status status = openni::STATUS_ERROR;
  static std::string reason;
  std::call_once(once, [] {
    status = openni::OpenNI::initialize();
    if (status != openni::STATUS_OK) reason = openni::OpenNI::getExtendedError();
  });
  if (status != openni::STATUS_OK)
    return core::Error(core::ErrorCode::kDeviceError, "OpenNI2 could not be initialised: " + reason +
                                                          " (is libopenni2-0 installed with its drivers?)");
  return {};
}

double depthScaleM(openni::PixelFormat format) {
  switch (format) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM:
      return 1e-3;
    case openni::PIXEL_FORMAT_DEPTH_100_UM:
      return 1e-4;
    default:
      return 0.0;
  }
}

}  // namespace

core::Result<std::vector<std::string>> listOpenNI2Devices() {
  if (auto ok = initialiseOpenNI(); !ok) return ok.error();
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<std::string> uris;
  for (int i = 0; i < list.getSize(); ++i) uris.emplace_back(list[i].getUri());
  return uris;
}

struct OpenNI2DepthCamera::Impl : public openni::OpenNI::DeviceDisconnectedListener {
  OpenNI2DepthCameraConfig config;
  mutable std::mutex mutex;
  DeviceStatus status{ConnectionState::kDisconnected, "not connected", "connect the depth camera"};
  DepthIntrinsics intrinsics = astraSIntrinsics();
  // Fresh objects per connection: OpenNI2's Dummy driver crashes when a Device / VideoStream object is
  // reopened after close.
  std::unique_ptr<openni::Device> device;
  std::unique_ptr<openni::VideoStream> stream;
  bool connected = false;
  bool listening = false;
  double scaleM = 1e-3;
  std::string uri;
  std::atomic<bool> unplugged{false};

  void onDeviceDisconnected(const openni::DeviceInfo* info) override {
    // Called on an OpenNI thread: only flag it; capture() and status() read the flag.
    if (info && uri == info->getUri()) unplugged = true;
  }

  void closeLocked() {
    if (stream && stream->isValid()) {
      stream->stop();
      // OpenNI2's Dummy driver does not join its frame thread in stop(): destroying the stream at once lets
      // that thread touch freed memory (a crash in about 1 process of 3, measured). Two frame periods let it
      // leave its loop. Real drivers stop synchronously and need no wait.
      if (uri == "Dummy") std::this_thread::sleep_for(std::chrono::milliseconds(100));
      stream->destroy();
    }
    stream.reset();
    if (device && device->isValid()) device->close();
    device.reset();
    if (listening) {
      openni::OpenNI::removeDeviceDisconnectedListener(this);
      listening = false;
    }
    connected = false;
    uri.clear();
  }
};

OpenNI2DepthCamera::OpenNI2DepthCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

OpenNI2DepthCamera::~OpenNI2DepthCamera() {
  disconnect();
}

core::Result<std::unique_ptr<OpenNI2DepthCamera>> OpenNI2DepthCamera::create(
    OpenNI2DepthCameraConfig config) {
  auto bad = [](const std::string& m) {
    return core::Error(core::ErrorCode::kInvalidArgument, "OpenNI2 depth camera: " + m);
  };
  if (config.width < 0 || config.height < 0 || config.fps < 0)
    return bad("width, height and fps must be >= 0 (0 = the device's default)");
  if ((config.width == 0) != (config.height == 0)) return bad("give both width and height, or neither");
  if (!(config.minDepthM >= 0) || !(config.maxDepthM >= 0) || !std::isfinite(config.minDepthM) ||
      !std::isfinite(config.maxDepthM) || (config.maxDepthM > 0 && config.maxDepthM <= config.minDepthM))
    return bad("the depth range must satisfy 0 <= minDepthM < maxDepthM (maxDepthM 0 = no upper cut)");
  auto impl = std::make_unique<Impl>();
  impl->config = std::move(config);
  return std::unique_ptr<OpenNI2DepthCamera>(new OpenNI2DepthCamera(std::move(impl)));
}

std::string OpenNI2DepthCamera::name() const {
  return impl_->config.name;
}

core::Result<void> OpenNI2DepthCamera::connect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& d = *impl_;
  d.closeLocked();
  d.unplugged = false;
  auto fail = [&](core::Error e, const std::string& nextStep) -> core::Result<void> {
    d.closeLocked();
    d.status = DeviceStatus{ConnectionState::kFault, e.message, nextStep};
    return e;
  };
  if (auto ok = initialiseOpenNI(); !ok) return fail(ok.error(), "install libopenni2-0 and its drivers");
  d.device = std::make_unique<openni::Device>();
  d.stream = std::make_unique<openni::VideoStream>();

  const std::string wanted = d.config.uri;
  if (wanted.empty()) {
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    if (list.getSize() == 0)
      return fail(core::Error(core::ErrorCode::kNotFound,
                              "OpenNI2 depth camera: no depth camera is connected (none found by OpenNI2)"),
                  "plug the depth camera in (USB 2/3 port with enough power) and check its udev permissions");
  }
  if (d.device->open(wanted.empty() ? openni::ANY_DEVICE : wanted.c_str()) != openni::STATUS_OK) {
    const core::ErrorCode code = wanted.empty() ? core::ErrorCode::kDeviceError : core::ErrorCode::kNotFound;
    return fail(oniError(code, wanted.empty() ? "cannot open the depth camera"
                                              : "cannot open the depth camera '" + wanted + "'"),
                "check the device URI, that no other program uses the camera, and the USB permissions");
  }
  d.uri = d.device->getDeviceInfo().getUri();
  if (!d.device->hasSensor(openni::SENSOR_DEPTH))
    return fail(core::Error(core::ErrorCode::kDeviceError,
                            "OpenNI2 depth camera: device '" + d.uri + "' has no depth sensor"),
                "choose the depth camera's URI");
  if (d.stream->create(*d.device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
    return fail(oniError(core::ErrorCode::kDeviceError, "cannot create the depth stream of '" + d.uri + "'"),
                "reconnect the depth camera");

  if (d.config.width > 0 || d.config.fps > 0) {
    const openni::SensorInfo& info = d.stream->getSensorInfo();
    const auto& modes = info.getSupportedVideoModes();
    int chosen = -1;
    std::string offered;
    for (int i = 0; i < modes.getSize(); ++i) {
      const openni::VideoMode& m = modes[i];
      if (depthScaleM(m.getPixelFormat()) <= 0) continue;
      offered += (offered.empty() ? "" : ", ") + std::to_string(m.getResolutionX()) + "x" +
                 std::to_string(m.getResolutionY()) + "@" + std::to_string(m.getFps());
      const bool sizeOk = d.config.width == 0 ||
                          (m.getResolutionX() == d.config.width && m.getResolutionY() == d.config.height);
      const bool fpsOk = d.config.fps == 0 || m.getFps() == d.config.fps;
      if (sizeOk && fpsOk && chosen < 0) chosen = i;
    }
    if (chosen < 0)
      return fail(core::Error(core::ErrorCode::kInvalidArgument,
                              "OpenNI2 depth camera: '" + d.uri + "' offers no depth mode " +
                                  std::to_string(d.config.width) + "x" + std::to_string(d.config.height) +
                                  "@" + std::to_string(d.config.fps) + " (offered: " + offered + ")"),
                  "choose one of the offered depth modes");
    const openni::VideoMode current = d.stream->getVideoMode();
    const bool same = current.getResolutionX() == modes[chosen].getResolutionX() &&
                      current.getResolutionY() == modes[chosen].getResolutionY() &&
                      current.getFps() == modes[chosen].getFps() &&
                      current.getPixelFormat() == modes[chosen].getPixelFormat();
    // Drivers that cannot switch modes (the Dummy device) answer NOT_IMPLEMENTED even for the current one.
    if (!same && d.stream->setVideoMode(modes[chosen]) != openni::STATUS_OK)
      return fail(oniError(core::ErrorCode::kDeviceError, "cannot set the depth mode"),
                  "reconnect the camera");
  }
  const openni::VideoMode mode = d.stream->getVideoMode();
  d.scaleM = depthScaleM(mode.getPixelFormat());
  if (d.scaleM <= 0)
    return fail(core::Error(core::ErrorCode::kDeviceError,
                            "OpenNI2 depth camera: the depth stream's pixel format " +
                                std::to_string(static_cast<int>(mode.getPixelFormat())) +
                                " is not a 1 mm or 100 um depth format"),
                "choose a depth mode with the width/height/fps options");

  DepthIntrinsics k;
  k.width = mode.getResolutionX();
  k.height = mode.getResolutionY();
  const double hfov = d.stream->getHorizontalFieldOfView(), vfov = d.stream->getVerticalFieldOfView();
  const DepthIntrinsics astra = astraSIntrinsics();
  if (hfov > 0.01 && hfov < 3.1 && vfov > 0.01 && vfov < 3.1) {
    k.fx = 0.5 * k.width / std::tan(0.5 * hfov);
    k.fy = 0.5 * k.height / std::tan(0.5 * vfov);
  } else {
    k.fx = astra.fx * k.width / astra.width;
    k.fy = astra.fy * k.height / astra.height;
  }
  k.cx = 0.5 * (k.width - 1);
  k.cy = 0.5 * (k.height - 1);
  const int minPx = d.stream->getMinPixelValue(), maxPx = d.stream->getMaxPixelValue();
  k.minDepthM = minPx > 0 ? minPx * d.scaleM : astra.minDepthM;
  k.maxDepthM = maxPx > minPx && maxPx * d.scaleM > k.minDepthM ? maxPx * d.scaleM : astra.maxDepthM;
  if (d.config.minDepthM > 0) k.minDepthM = d.config.minDepthM;
  if (d.config.maxDepthM > 0) k.maxDepthM = d.config.maxDepthM;
  if (k.maxDepthM <= k.minDepthM) k.maxDepthM = k.minDepthM * 10;
  if (auto ok = validateIntrinsics(k); !ok)
    return fail(ok.error().withContext("OpenNI2 depth camera '" + d.uri + "'"), "reconnect the camera");

  if (d.stream->start() != openni::STATUS_OK)
    return fail(oniError(core::ErrorCode::kDeviceError, "cannot start the depth stream of '" + d.uri + "'"),
                "reconnect the depth camera; another program may be using it");
  if (openni::OpenNI::addDeviceDisconnectedListener(&d) == openni::STATUS_OK) d.listening = true;
  d.intrinsics = k;
  d.connected = true;
  d.status = DeviceStatus{ConnectionState::kConnected, "", ""};
  return {};
}

void OpenNI2DepthCamera::disconnect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->closeLocked();
  impl_->status = DeviceStatus{ConnectionState::kDisconnected, "disconnected", "connect the depth camera"};
}

DeviceStatus OpenNI2DepthCamera::status() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->connected && impl_->unplugged)
    return DeviceStatus{ConnectionState::kFault, "the depth camera was unplugged",
                        "plug it back in and reconnect"};
  return impl_->status;
}

DepthIntrinsics OpenNI2DepthCamera::intrinsics() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->intrinsics;
}

std::string OpenNI2DepthCamera::uri() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->connected ? impl_->uri : std::string();
}

core::Result<DepthFrame> OpenNI2DepthCamera::capture(double timeoutS) {
  if (!(timeoutS > 0) || !std::isfinite(timeoutS))
    return core::Error(core::ErrorCode::kInvalidArgument,
                       "OpenNI2 depth camera: capture timeout must be positive");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& d = *impl_;
  if (!d.connected)
    return core::Error(core::ErrorCode::kDeviceError,
                       "OpenNI2 depth camera: " + d.config.name + " is not connected");
  auto fault = [&](core::Error e) -> core::Result<DepthFrame> {
    d.status =
        DeviceStatus{ConnectionState::kFault, e.message, "check the USB cable and reconnect the camera"};
    return e;
  };
  if (d.unplugged)
    return fault(
        core::Error(core::ErrorCode::kDeviceError,
                    "OpenNI2 depth camera: '" + d.uri + "' was unplugged; plug it back in and reconnect"));
  openni::VideoStream* streams[] = {d.stream.get()};
  int ready = -1;
  const int timeoutMs = static_cast<int>(std::min(std::ceil(timeoutS * 1000.0), 3.6e6));
  const openni::Status w = openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeoutMs);
  if (w == openni::STATUS_TIME_OUT)
    return core::Error(core::ErrorCode::kTimeout, "OpenNI2 depth camera: no depth frame from '" + d.uri +
                                                      "' within " + std::to_string(timeoutMs) + " ms");
  if (w != openni::STATUS_OK)
    return fault(oniError(core::ErrorCode::kDeviceError, "the depth stream of '" + d.uri + "' stopped"));
  openni::VideoFrameRef ref;
  if (d.stream->readFrame(&ref) != openni::STATUS_OK || !ref.isValid())
    return fault(oniError(core::ErrorCode::kDeviceError, "cannot read a depth frame from '" + d.uri + "'"));
  const int w0 = ref.getWidth(), h0 = ref.getHeight();
  if (w0 != d.intrinsics.width || h0 != d.intrinsics.height || ref.getStrideInBytes() < w0 * 2)
    return core::Error(core::ErrorCode::kDeviceError,
                       "OpenNI2 depth camera: frame of " + std::to_string(w0) + " x " + std::to_string(h0) +
                           " pixels does not match the stream's " + std::to_string(d.intrinsics.width) +
                           " x " + std::to_string(d.intrinsics.height));
  DepthFrame frame;
  frame.width = w0;
  frame.height = h0;
  frame.time = static_cast<double>(ref.getTimestamp()) * 1e-6;  // OpenNI timestamps are microseconds
  frame.depthM.resize(static_cast<size_t>(w0) * static_cast<size_t>(h0));
  const auto* bytes = static_cast<const uint8_t*>(ref.getData());
  const double lo = d.config.minDepthM, hi = d.config.maxDepthM;
  for (int v = 0; v < h0; ++v) {
    const auto* row =
        reinterpret_cast<const uint16_t*>(bytes + static_cast<size_t>(v) * ref.getStrideInBytes());
    for (int u = 0; u < w0; ++u) {
      const double z = row[u] * d.scaleM;  // 0 = no return
      const bool keep = row[u] != 0 && z >= lo && (hi <= 0 || z <= hi);
      frame.depthM[static_cast<size_t>(v) * static_cast<size_t>(w0) + static_cast<size_t>(u)] =
          keep ? static_cast<float>(z) : kNoDepth;
    }
  }
  return frame;
}

}  // namespace specscan::devices
