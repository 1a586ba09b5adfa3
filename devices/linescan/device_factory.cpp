#include "devices/linescan/device_factory.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/mesh/demo_parts.h"
#include "devices/depth/file_depth_camera.h"
#include "devices/depth/openni2_depth_camera.h"
#include "devices/linescan/aravis_line_camera.h"
#include "devices/sim/sim_depth_camera.h"
#include "devices/sim/sim_line_camera.h"
#include "devices/sim/sim_robot.h"
#include "devices/sim/sim_strobe.h"
#include "devices/strobe/gardasoft_serial_transport.h"
#include "devices/strobe/gardasoft_strobe.h"
#include "devices/ur/ur_robot.h"

namespace specscan::devices {

namespace {

using core::CellDeviceConfig;
using core::CellDeviceRole;
using core::Error;
using core::ErrorCode;

std::string field(CellDeviceRole role, const std::string& rest) {
  return std::string("devices.") + core::cellDeviceRoleKey(role) + "." + rest;
}

Error notAvailable(CellDeviceRole role, const std::string& driver) {
  // Every driver of core::cellDeviceDrivers() is built in today; this stays for a driver a cell file
  // names that a future build leaves out.
  return Error(
      ErrorCode::kUnsupportedFormat, "cell file: " + field(role, "driver") + " '" + driver +
                                         "' is not available in this build (available: " +
                                         [&] {
                                           std::string s;
                                           for (const std::string& d : core::cellDeviceDrivers(role))
                                             if (isDriverAvailable(role, d)) s += (s.empty() ? "" : ", ") + d;
                                           return s;
                                         }() +
                                         ")");
}

// Integer option in [lo, hi]; `fallback` when absent.
core::Result<int> intOption(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                            int fallback, int lo, int hi) {
  auto it = d.options.find(key);
  if (it == d.options.end()) return fallback;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (errno != 0 || end == it->second.c_str() || *end != '\0' || v < lo || v > hi) {
    return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "options." + key) + " '" +
                                                  it->second + "' must be an integer in " +
                                                  std::to_string(lo) + ".." + std::to_string(hi));
  }
  return static_cast<int>(v);
}

core::Result<double> numberOption(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                                  double fallback, double lo, double hi) {
  auto it = d.options.find(key);
  if (it == d.options.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "options." + key) + " '" +
                                                  it->second + "' must be a number in [" +
                                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

// Boolean option: true/false (the file's booleans), also 1/0, yes/no, on/off; `fallback` when absent.
core::Result<bool> boolOption(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                              bool fallback) {
  auto it = d.options.find(key);
  if (it == d.options.end()) return fallback;
  std::string v = it->second;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  return Error(ErrorCode::kInvalidArgument,
               "cell file: " + field(role, "options." + key) + " '" + it->second + "' must be true or false");
}

// Text option from a fixed set; `fallback` when absent.
core::Result<std::string> choiceOption(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                                       const std::string& fallback, const std::vector<std::string>& allowed) {
  auto it = d.options.find(key);
  if (it == d.options.end()) return fallback;
  if (std::find(allowed.begin(), allowed.end(), it->second) != allowed.end()) return it->second;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "options." + key) + " '" +
                                                it->second + "' unknown (" + list + ")");
}

// A port / timeout of the entry, or `fallback`. validateCellDescription() has checked the ranges already;
// this guards a cell that was built in code without validation.
core::Result<int> portOf(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                         int fallback) {
  const int v = d.port(key, fallback);
  if (v < 1 || v > 65535)
    return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "ports." + key) + " " +
                                                  std::to_string(v) + " must be in 1..65535");
  return v;
}

core::Result<double> timeoutOf(const CellDeviceConfig& d, CellDeviceRole role, const std::string& key,
                               double fallback) {
  const double v = d.timeout(key, fallback);
  if (!std::isfinite(v) || v <= 0 || v > 3600)
    return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "timeouts." + key) + " " +
                                                  std::to_string(v) + " must be in (0, 3600] s");
  return v;
}

Error needsAddress(CellDeviceRole role, const std::string& driver, const std::string& what) {
  return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "address") +
                                                " must be given for driver '" + driver + "': " + what);
}

bool isFolder(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool fileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

bool isPointCloudFile(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  auto endsWith = [&](const char* ext) {
    const std::string e(ext);
    return lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
  };
  return endsWith(".pcd") || endsWith(".ply");
}

std::string nameOr(const CellDeviceConfig& d, const char* fallback) {
  return d.name.empty() ? fallback : d.name;
}

Eigen::Isometry3d tableFrame(const core::CellDescription& cell) {
  // Table frame in the world: origin on the table point, z along the table normal.
  const Eigen::Vector3d n = cell.T_world_base.linear() * cell.tableNormal_base;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  T.translation() = cell.T_world_base * cell.tablePoint_base;
  return T;
}

}  // namespace

std::shared_ptr<Device> CellDeviceSet::device(CellDeviceRole role) const {
  switch (role) {
    case CellDeviceRole::kRobot:
      return robot;
    case CellDeviceRole::kLineCamera:
      return lineCamera;
    case CellDeviceRole::kStrobe:
      return strobe;
    case CellDeviceRole::kDepthCamera:
      return depthCamera;
  }
  return nullptr;
}

bool isDriverAvailable(CellDeviceRole role, const std::string& driver) {
  if (driver == "sim") return true;
  switch (role) {
    case CellDeviceRole::kLineCamera:
      return driver == "aravis";
    case CellDeviceRole::kStrobe:
      return driver == "gardasoft-tcp" || driver == "gardasoft-serial";
    case CellDeviceRole::kRobot:
      return driver == "ur";
    case CellDeviceRole::kDepthCamera:
      return driver == "openni2" || driver == "file";
  }
  return false;
}

core::Result<std::shared_ptr<Robot>> makeRobot(const core::CellDescription& cell) {
  const CellDeviceConfig& d = cell.devices.robot;
  if (d.driver == "sim") {
    SimRobotOptions o;
    o.model = cell.robotModel;
    o.name = nameOr(d, cell.robotModel == core::UrModel::kUr3e ? "UR3e arm" : "UR3 arm");
    return std::shared_ptr<Robot>(std::make_shared<SimRobot>(o));
  }
  if (d.driver == "ur") {
    const CellDeviceRole role = CellDeviceRole::kRobot;
    if (d.address.empty()) return needsAddress(role, d.driver, "the controller's host name or IP address");
    ur::UrRobotOptions o;
    o.model = cell.robotModel;
    o.name = nameOr(d, cell.robotModel == core::UrModel::kUr3e ? "UR3e arm" : "UR3 arm");
    o.host = d.address;
    auto rtde = portOf(d, role, "rtde", o.rtdePort);
    if (!rtde) return rtde.error();
    o.rtdePort = *rtde;
    auto secondary = portOf(d, role, "secondary", o.secondaryPort);
    if (!secondary) return secondary.error();
    o.secondaryPort = *secondary;
    auto useDashboard = boolOption(d, role, "dashboard", true);
    if (!useDashboard) return useDashboard.error();
    auto dashboard = portOf(d, role, "dashboard", o.dashboardPort);
    if (!dashboard) return dashboard.error();
    o.dashboardPort = *useDashboard ? *dashboard : 0;
    auto powerOn = boolOption(d, role, "power_on", o.powerOnAtConnect);
    if (!powerOn) return powerOn.error();
    o.powerOnAtConnect = *powerOn && o.dashboardPort > 0;
    struct {
      const char* key;
      double* value;
    } timeouts[] = {{"connect", &o.connectTimeoutS},
                    {"reply", &o.replyTimeoutS},
                    {"frame", &o.dataTimeoutS},
                    {"power_on", &o.powerOnTimeoutS},
                    {"script_start", &o.scriptStartTimeoutS}};
    for (const auto& t : timeouts) {
      auto v = timeoutOf(d, role, t.key, *t.value);
      if (!v) return v.error();
      *t.value = *v;
    }
    auto attempts = intOption(d, role, "max_reconnect_attempts", o.maxReconnectAttempts, 0, 1000000);
    if (!attempts) return attempts.error();
    o.maxReconnectAttempts = *attempts;
    auto first = numberOption(d, role, "reconnect_initial_delay_s", o.reconnectInitialDelayS, 0.001, 60);
    if (!first) return first.error();
    o.reconnectInitialDelayS = *first;
    auto maxDelay = numberOption(d, role, "reconnect_max_delay_s", o.reconnectMaxDelayS, 0.001, 600);
    if (!maxDelay) return maxDelay.error();
    if (*maxDelay < o.reconnectInitialDelayS)
      return Error(ErrorCode::kInvalidArgument, "cell file: " + field(role, "options.reconnect_max_delay_s") +
                                                    " must not be below " +
                                                    field(role, "options.reconnect_initial_delay_s"));
    o.reconnectMaxDelayS = *maxDelay;
    // 0 = the controller's maximum (125 Hz CB3, 500 Hz e-Series); the controller refuses faster rates.
    auto hz = numberOption(d, role, "frequency_hz", o.frequencyHz, 0.0, 500.0);
    if (!hz) return hz.error();
    o.frequencyHz = *hz;
    return std::shared_ptr<Robot>(std::make_shared<ur::UrRobot>(o));
  }
  return notAvailable(CellDeviceRole::kRobot, d.driver);
}

core::Result<std::shared_ptr<LineScanCamera>> makeLineCamera(const core::CellDescription& cell,
                                                             const SimScene& scene,
                                                             std::shared_ptr<const Strobe> strobe) {
  const CellDeviceRole role = CellDeviceRole::kLineCamera;
  const CellDeviceConfig& d = cell.devices.lineCamera;
  if (d.driver == "aravis") {
    AravisCameraOptions o;
    o.name = nameOr(d, "line camera");
    o.address = d.address;
    o.connectTimeoutS = d.timeout("connect", o.connectTimeoutS);
    o.frameTimeoutS = d.timeout("frame", o.frameTimeoutS);
    o.lineTriggerSource = d.option("line_trigger_source", o.lineTriggerSource);
    auto buffers = intOption(d, role, "buffer_count", o.bufferCount, 2, 1024);
    if (!buffers) return buffers.error();
    o.bufferCount = *buffers;
    auto queue = intOption(d, role, "queue_capacity", static_cast<int>(o.queueCapacity), 1, 4096);
    if (!queue) return queue.error();
    o.queueCapacity = static_cast<size_t>(*queue);
    auto packet = intOption(d, role, "packet_size", o.packetSizeBytes, 0, 16384);
    if (!packet) return packet.error();
    o.packetSizeBytes = *packet;
    return std::shared_ptr<LineScanCamera>(std::make_shared<AravisLineCamera>(o));
  }
  if (d.driver == "sim") {
    SimLineCameraParams p;
    p.darkField.lightAngleRad = cell.lightAngleRad;
    auto seed = intOption(d, role, "seed", 1, 0, 2147483647);
    if (!seed) return seed.error();
    p.seed = static_cast<uint64_t>(*seed);
    core::Mesh part = scene.part.empty() ? core::makeMirrorHousing() : scene.part;
    auto cam = SimLineCamera::create(nameOr(d, "line camera"), std::move(part), scene.defects, p, strobe);
    if (!cam) return cam.error();
    return std::shared_ptr<LineScanCamera>(std::move(cam).value());
  }
  return notAvailable(role, d.driver);
}

core::Result<std::shared_ptr<Strobe>> makeStrobe(const core::CellDescription& cell) {
  const CellDeviceRole role = CellDeviceRole::kStrobe;
  const CellDeviceConfig& d = cell.devices.strobe;
  if (d.driver == "sim") return std::shared_ptr<Strobe>(std::make_shared<SimStrobe>(nameOr(d, "line light")));
  if (d.driver == "gardasoft-tcp" || d.driver == "gardasoft-serial") {
    const bool serial = d.driver == "gardasoft-serial";
    if (d.address.empty())
      return needsAddress(
          role, d.driver,
          serial ? "the serial port path, e.g. /dev/ttyUSB0" : "the controller's host name or IP");
    GardasoftOptions o;
    o.name = nameOr(d, "line light");
    o.host = d.address;  // for the serial transport: the port path (shown in messages)
    if (!serial) {
      auto port = portOf(d, role, "command", o.port);
      if (!port) return port.error();
      o.port = *port;
    }
    auto connectTimeout = timeoutOf(d, role, "connect", o.connectTimeoutS);
    if (!connectTimeout) return connectTimeout.error();
    o.connectTimeoutS = *connectTimeout;
    auto replyTimeout = timeoutOf(d, role, "reply", o.replyTimeoutS);
    if (!replyTimeout) return replyTimeout.error();
    o.replyTimeoutS = *replyTimeout;
    auto events = boolOption(d, role, "events", o.enableEvents);
    if (!events) return events.error();
    o.enableEvents = *events;
    auto channel = intOption(d, role, "channel", o.channel, 1, 8);
    if (!channel) return channel.error();
    o.channel = *channel;
    auto cam = intOption(d, role, "camera_trigger_input", o.cameraTriggerInput, 1, 8);
    if (!cam) return cam.error();
    o.cameraTriggerInput = *cam;
    auto ext = intOption(d, role, "external_trigger_input", o.externalTriggerInput, 1, 8);
    if (!ext) return ext.error();
    o.externalTriggerInput = *ext;
    auto delay = numberOption(d, role, "pulse_delay_s", o.pulseDelayS, 20e-6, 0.999);
    if (!delay) return delay.error();
    o.pulseDelayS = *delay;
    if (serial)
      return std::shared_ptr<Strobe>(
          std::make_shared<GardasoftStrobe>(o, makeGardasoftSerialTransport(d.address)));
    return std::shared_ptr<Strobe>(std::make_shared<GardasoftStrobe>(o));
  }
  return notAvailable(role, d.driver);
}

core::Result<std::shared_ptr<DepthCamera>> makeDepthCamera(const core::CellDescription& cell,
                                                           const SimScene& scene) {
  const CellDeviceConfig& d = cell.devices.depthCamera;
  if (d.driver == "sim") {
    SimDepthCameraConfig c;
    c.name = nameOr(d, "depth camera");
    const core::DepthIntrinsics& k = cell.depthIntrinsics;
    c.intrinsics.width = k.width;
    c.intrinsics.height = k.height;
    c.intrinsics.fx = k.fx;
    c.intrinsics.fy = k.fy;
    c.intrinsics.cx = k.cx;
    c.intrinsics.cy = k.cy;
    c.T_world_camera = cell.T_world_base * cell.T_base_depth;
    c.T_world_table = tableFrame(cell);
    c.partMesh = scene.part;
    c.T_world_part = cell.T_world_base * cell.T_base_part;
    auto cam = SimDepthCamera::create(std::move(c));
    if (!cam) return cam.error();
    return std::shared_ptr<DepthCamera>(std::move(cam).value());
  }
  const CellDeviceRole role = CellDeviceRole::kDepthCamera;
  if (d.driver == "openni2") {
    OpenNI2DepthCameraConfig c;
    c.name = nameOr(d, "depth camera");
    c.uri = d.address;
    auto width = intOption(d, role, "width", c.width, 0, 16384);
    if (!width) return width.error();
    c.width = *width;
    auto height = intOption(d, role, "height", c.height, 0, 16384);
    if (!height) return height.error();
    c.height = *height;
    auto fps = intOption(d, role, "fps", c.fps, 0, 1000);
    if (!fps) return fps.error();
    c.fps = *fps;
    auto minDepth = numberOption(d, role, "min_depth_m", c.minDepthM, 0, 100);
    if (!minDepth) return minDepth.error();
    c.minDepthM = *minDepth;
    auto maxDepth = numberOption(d, role, "max_depth_m", c.maxDepthM, 0, 100);
    if (!maxDepth) return maxDepth.error();
    c.maxDepthM = *maxDepth;
    auto cam = OpenNI2DepthCamera::create(std::move(c));
    if (!cam) return core::Error(cam.error()).withContext("cell file: " + field(role, "options"));
    return std::shared_ptr<DepthCamera>(std::move(cam).value());
  }
  if (d.driver == "file") {
    if (d.address.empty())
      return needsAddress(role, d.driver, "the path of a recorded depth file or a folder of frames");
    FileDepthCameraConfig c;
    c.name = nameOr(d, "depth camera (file)");
    c.path = d.address;
    c.namePattern = d.option("pattern");
    c.intrinsicsFile = d.option("intrinsics_file");
    if (!c.intrinsicsFile.empty() && !fileExists(c.intrinsicsFile))
      return Error(ErrorCode::kNotFound, "cell file: " + field(role, "options.intrinsics_file") + " '" +
                                             c.intrinsicsFile + "' does not exist");
    auto loop = boolOption(d, role, "loop", c.loop);
    if (!loop) return loop.error();
    c.loop = *loop;
    auto rate = numberOption(d, role, "frame_rate_hz", c.frameRateHz, 0.001, 10000);
    if (!rate) return rate.error();
    c.frameRateHz = *rate;
    auto unit = choiceOption(d, role, "unit", "auto", {"auto", "mm", "m"});
    if (!unit) return unit.error();
    c.unit = *unit == "mm"  ? DepthFileUnit::kMillimetres
             : *unit == "m" ? DepthFileUnit::kMetres
                            : DepthFileUnit::kAuto;
    auto source = choiceOption(d, role, "intrinsics", "auto", {"auto", "cell", "file"});
    if (!source) return source.error();
    // "auto": the recording's own intrinsics when it has them (an intrinsics file, a folder's
    // camera_intrinsics.yaml, point clouds, whose organised grid gives them), else the cell's.
    bool fromFiles = *source == "file";
    if (*source == "auto") {
      if (!c.intrinsicsFile.empty() || (isFolder(c.path) && fileExists(c.path + "/camera_intrinsics.yaml"))) {
        fromFiles = true;
      } else if (auto files = listDepthFrameFiles(c); files && !files->empty()) {
        fromFiles = isPointCloudFile(files->front());
      }
    }
    if (!fromFiles) {
      const core::DepthIntrinsics& k = cell.depthIntrinsics;
      DepthIntrinsics in;
      in.width = k.width;
      in.height = k.height;
      in.fx = k.fx;
      in.fy = k.fy;
      in.cx = k.cx;
      in.cy = k.cy;
      auto minDepth = numberOption(d, role, "min_depth_m", 0.1, 0, 100);
      if (!minDepth) return minDepth.error();
      auto maxDepth = numberOption(d, role, "max_depth_m", 10.0, 0, 100);
      if (!maxDepth) return maxDepth.error();
      in.minDepthM = *minDepth;
      in.maxDepthM = *maxDepth;
      c.intrinsics = in;
    }
    auto cam = FileDepthCamera::create(std::move(c));
    if (!cam) return core::Error(cam.error()).withContext("cell file: " + field(role, "address"));
    return std::shared_ptr<DepthCamera>(std::move(cam).value());
  }
  return notAvailable(role, d.driver);
}

core::Result<CellDeviceSet> buildCellDevices(const core::CellDescription& cell, const SimScene& scene) {
  if (auto ok = core::validateCellDescription(cell); !ok) return ok.error();
  CellDeviceSet set;
  auto strobe = makeStrobe(cell);
  if (!strobe) return core::Error(strobe.error()).withContext("building devices.strobe");
  set.strobe = *strobe;
  auto robot = makeRobot(cell);
  if (!robot) return core::Error(robot.error()).withContext("building devices.robot");
  set.robot = *robot;
  auto line = makeLineCamera(cell, scene, set.strobe);
  if (!line) return core::Error(line.error()).withContext("building devices.line_camera");
  set.lineCamera = *line;
  auto depth = makeDepthCamera(cell, scene);
  if (!depth) return core::Error(depth.error()).withContext("building devices.depth_camera");
  set.depthCamera = *depth;
  return set;
}

}  // namespace specscan::devices
