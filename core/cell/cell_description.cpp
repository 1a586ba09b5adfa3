#include "core/cell/cell_description.h"

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/planning/plan_export.h"

namespace specscan::core {

namespace {

using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;
const char* const kFormat = "specscan-cell";

Error fieldError(ErrorCode code, const std::string& path, const std::string& what) {
  return Error(code, "cell file: " + path + " " + what);
}

bool isRigid(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return T.matrix().allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         R.determinant() > 0;
}

bool isIsoDate(const std::string& s) {
  // YYYY-MM-DD, optionally followed by 'T' or ' ' and a time.
  if (s.size() < 10) return false;
  for (int i : {0, 1, 2, 3, 5, 6, 8, 9}) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  if (s[4] != '-' || s[7] != '-') return false;
  const int month = std::stoi(s.substr(5, 2));
  const int day = std::stoi(s.substr(8, 2));
  if (month < 1 || month > 12 || day < 1 || day > 31) return false;
  return s.size() == 10 || s[10] == 'T' || s[10] == ' ';
}

json vec3Json(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json poseJson(const Eigen::Isometry3d& T) {
  const Eigen::Matrix<double, 6, 1> p = toUrPose(T);
  return json{{"position", json::array({p[0], p[1], p[2]})},
              {"rotation_vector", json::array({p[3], p[4], p[5]})}};
}

// Reads a JSON document field by field; the first problem is kept, later reads become no-ops.
class Reader {
 public:
  explicit Reader(std::vector<std::string>* warnings) : warnings_(warnings) {}

  bool failed() const { return error_.has_value(); }
  const Error& error() const { return *error_; }
  void fail(Error e) {
    if (!error_) error_ = std::move(e);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // Reports keys of `object` not in `allowed` as warnings.
  void checkKeys(const json& object, const std::string& path, std::initializer_list<const char*> allowed) {
    if (!object.is_object()) return;
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool known = false;
      for (const char* k : allowed) known = known || it.key() == k;
      if (!known && warnings_)
        warnings_->push_back("cell file: unknown key " + join(path, it.key()) + " ignored");
    }
  }

  const json* member(const json& object, const std::string& path, const char* key, bool required = true) {
    if (failed()) return nullptr;
    auto it = object.find(key);
    if (it == object.end()) {
      if (required) fail(fieldError(ErrorCode::kCorruptData, join(path, key), "is missing"));
      return nullptr;
    }
    return &*it;
  }

  const json* object(const json& parent, const std::string& path, const char* key, bool required = true) {
    const json* j = member(parent, path, key, required);
    if (j && !j->is_object()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must be an object"));
      return nullptr;
    }
    return j;
  }

  double number(const json& parent, const std::string& path, const char* key) {
    const json* j = member(parent, path, key);
    if (!j) return 0;
    if (!j->is_number()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must be a number"));
      return 0;
    }
    const double v = j->get<double>();
    if (!std::isfinite(v)) fail(fieldError(ErrorCode::kInvalidArgument, join(path, key), "must be finite"));
    return v;
  }

  int integer(const json& parent, const std::string& path, const char* key) {
    const json* j = member(parent, path, key);
    if (!j) return 0;
    if (!j->is_number_integer()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must be an integer"));
      return 0;
    }
    const auto v = j->get<long long>();
    if (v < -1000000000LL || v > 1000000000LL) {
      fail(fieldError(ErrorCode::kInvalidArgument, join(path, key), "is out of range"));
      return 0;
    }
    return static_cast<int>(v);
  }

  bool boolean(const json& parent, const std::string& path, const char* key) {
    const json* j = member(parent, path, key);
    if (!j) return false;
    if (!j->is_boolean()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must be true or false"));
      return false;
    }
    return j->get<bool>();
  }

  std::string string(const json& parent, const std::string& path, const char* key, bool required = true) {
    const json* j = member(parent, path, key, required);
    if (!j) return {};
    if (!j->is_string()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must be a string"));
      return {};
    }
    return j->get<std::string>();
  }

  Eigen::Vector3d vec3(const json& parent, const std::string& path, const char* key) {
    const json* j = member(parent, path, key);
    if (!j) return Eigen::Vector3d::Zero();
    if (!j->is_array() || j->size() != 3 || !(*j)[0].is_number() || !(*j)[1].is_number() ||
        !(*j)[2].is_number()) {
      fail(fieldError(ErrorCode::kCorruptData, join(path, key), "must have 3 numbers"));
      return Eigen::Vector3d::Zero();
    }
    const Eigen::Vector3d v((*j)[0].get<double>(), (*j)[1].get<double>(), (*j)[2].get<double>());
    if (!v.allFinite()) fail(fieldError(ErrorCode::kInvalidArgument, join(path, key), "must be finite"));
    return v;
  }

  Eigen::Isometry3d pose(const json& parent, const std::string& path, const char* key) {
    const json* j = object(parent, path, key);
    if (!j) return Eigen::Isometry3d::Identity();
    const std::string p = join(path, key);
    checkKeys(*j, p, {"position", "rotation_vector"});
    Eigen::Matrix<double, 6, 1> v;
    v.head<3>() = vec3(*j, p, "position");
    v.tail<3>() = vec3(*j, p, "rotation_vector");
    if (failed()) return Eigen::Isometry3d::Identity();
    return fromUrPose(v);
  }

 private:
  std::vector<std::string>* warnings_;
  std::optional<Error> error_;
};

constexpr CellDeviceRole kRoles[] = {CellDeviceRole::kRobot, CellDeviceRole::kLineCamera,
                                     CellDeviceRole::kStrobe, CellDeviceRole::kDepthCamera};

// Drivers whose address is required.
bool driverNeedsAddress(const std::string& driver) {
  return driver == "ur" || driver == "gardasoft-tcp" || driver == "gardasoft-serial" || driver == "file";
}

std::string joinList(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// An option's file value as text (see CellDeviceConfig::options).
std::string optionText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();  // numbers: nlohmann writes the shortest round-trip form
}

json optionJson(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  const json n = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!n.is_discarded() && n.is_number() && n.dump() == text) return n;
  return text;
}

json deviceJson(const CellDeviceConfig& d) {
  json j = {{"driver", d.driver}};
  if (!d.name.empty()) j["name"] = d.name;
  if (!d.address.empty()) j["address"] = d.address;
  if (!d.ports.empty()) {
    json p = json::object();
    for (const auto& [k, v] : d.ports) p[k] = v;
    j["ports"] = p;
  }
  if (!d.timeouts.empty()) {
    json t = json::object();
    for (const auto& [k, v] : d.timeouts) t[k] = v;
    j["timeouts"] = t;
  }
  if (!d.options.empty()) {
    json o = json::object();
    for (const auto& [k, v] : d.options) o[k] = optionJson(v);
    j["options"] = o;
  }
  return j;
}

void readDevice(Reader& r, const json& parent, const std::string& section, CellDeviceRole role,
                CellDeviceConfig& out) {
  const char* key = cellDeviceRoleKey(role);
  const json* d = r.object(parent, section, key, /*required=*/false);
  if (!d) return;
  const std::string p = section + "." + key;
  r.checkKeys(*d, p, {"driver", "name", "address", "ports", "timeouts", "options"});
  out.driver = r.string(*d, p, "driver");
  if (r.member(*d, p, "name", false)) out.name = r.string(*d, p, "name");
  if (r.member(*d, p, "address", false)) out.address = r.string(*d, p, "address");
  if (const json* ports = r.object(*d, p, "ports", false)) {
    for (auto it = ports->begin(); it != ports->end() && !r.failed(); ++it) {
      out.ports[it.key()] = r.integer(*ports, p + ".ports", it.key().c_str());
    }
  }
  if (const json* t = r.object(*d, p, "timeouts", false)) {
    for (auto it = t->begin(); it != t->end() && !r.failed(); ++it) {
      out.timeouts[it.key()] = r.number(*t, p + ".timeouts", it.key().c_str());
    }
  }
  if (const json* o = r.object(*d, p, "options", false)) {
    for (auto it = o->begin(); it != o->end() && !r.failed(); ++it) {
      if (!(it->is_string() || it->is_number() || it->is_boolean())) {
        r.fail(fieldError(ErrorCode::kCorruptData, p + ".options." + it.key(),
                          "must be a string, number or true/false"));
      } else {
        out.options[it.key()] = optionText(*it);
      }
    }
  }
}

Result<void> validateDevice(const CellDeviceConfig& d, CellDeviceRole role) {
  const std::string p = std::string("devices.") + cellDeviceRoleKey(role);
  const std::vector<std::string> drivers = cellDeviceDrivers(role);
  if (std::find(drivers.begin(), drivers.end(), d.driver) == drivers.end()) {
    return fieldError(ErrorCode::kInvalidArgument, p + ".driver",
                      "'" + d.driver + "' unknown (" + joinList(drivers) + ")");
  }
  if (driverNeedsAddress(d.driver) && d.address.empty()) {
    const char* what = d.driver == "gardasoft-serial" ? "a serial port path (e.g. /dev/ttyUSB0)"
                       : d.driver == "file"           ? "the path of the recorded depth data"
                                                      : "a host name or IP address";
    return fieldError(ErrorCode::kInvalidArgument, p + ".address",
                      std::string("must be given for driver '") + d.driver + "': " + what);
  }
  for (const auto& [k, v] : d.ports) {
    if (k.empty()) return fieldError(ErrorCode::kInvalidArgument, p + ".ports", "names must not be empty");
    if (v < 1 || v > 65535)
      return fieldError(ErrorCode::kInvalidArgument, p + ".ports." + k, "must be in 1..65535");
  }
  for (const auto& [k, v] : d.timeouts) {
    if (k.empty()) return fieldError(ErrorCode::kInvalidArgument, p + ".timeouts", "names must not be empty");
    if (!(std::isfinite(v) && v > 0 && v <= 3600))
      return fieldError(ErrorCode::kInvalidArgument, p + ".timeouts." + k, "must be in (0, 3600] s");
  }
  for (const auto& [k, v] : d.options) {
    if (k.empty()) return fieldError(ErrorCode::kInvalidArgument, p + ".options", "names must not be empty");
  }
  return {};
}

}  // namespace

const char* cellDeviceRoleKey(CellDeviceRole role) {
  switch (role) {
    case CellDeviceRole::kRobot:
      return "robot";
    case CellDeviceRole::kLineCamera:
      return "line_camera";
    case CellDeviceRole::kStrobe:
      return "strobe";
    case CellDeviceRole::kDepthCamera:
      return "depth_camera";
  }
  return "?";
}

std::vector<std::string> cellDeviceDrivers(CellDeviceRole role) {
  switch (role) {
    case CellDeviceRole::kRobot:
      return {"ur", "sim"};
    case CellDeviceRole::kLineCamera:
      return {"aravis", "sim"};
    case CellDeviceRole::kStrobe:
      return {"gardasoft-tcp", "gardasoft-serial", "sim"};
    case CellDeviceRole::kDepthCamera:
      return {"openni2", "file", "sim"};
  }
  return {"sim"};
}

std::string CellDeviceConfig::option(const std::string& key, const std::string& fallback) const {
  auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

int CellDeviceConfig::port(const std::string& key, int fallback) const {
  auto it = ports.find(key);
  return it == ports.end() ? fallback : it->second;
}

double CellDeviceConfig::timeout(const std::string& key, double fallback) const {
  auto it = timeouts.find(key);
  return it == timeouts.end() ? fallback : it->second;
}

CellDeviceConfig& CellDevices::operator[](CellDeviceRole role) {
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
  return robot;
}

const CellDeviceConfig& CellDevices::operator[](CellDeviceRole role) const {
  return const_cast<CellDevices&>(*this)[role];
}

bool CellDevices::isDefault() const {
  for (CellDeviceRole role : kRoles) {
    const CellDeviceConfig& d = (*this)[role];
    if (d.driver != "sim" || !d.name.empty() || !d.address.empty() || !d.ports.empty() ||
        !d.timeouts.empty() || !d.options.empty()) {
      return false;
    }
  }
  return true;
}

Eigen::Isometry3d CellDescription::defaultFlangeCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 0.10);
  return T;
}

Eigen::Isometry3d CellDescription::defaultBaseDepth() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, -0.30, 0.90);
  return T;
}

Eigen::Isometry3d CellDescription::defaultBasePart() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, -0.30, 0);
  return T;
}

Result<void> validateCellDescription(const CellDescription& cell) {
  auto bad = [](const std::string& field, const std::string& what) {
    return fieldError(ErrorCode::kInvalidArgument, field, what);
  };
  if (cell.robotModel != UrModel::kUr3 && cell.robotModel != UrModel::kUr3e) {
    return bad("robot.model", "must be \"UR3\" or \"UR3e\"");
  }
  if (!isRigid(cell.T_world_base)) return bad("robot.T_world_base", "must be a finite rigid transform");
  if (!cell.tablePoint_base.allFinite()) return bad("table.point", "must be finite");
  if (!cell.tableNormal_base.allFinite() || std::abs(cell.tableNormal_base.norm() - 1) > 1e-6) {
    return bad("table.normal", "must be a unit vector");
  }
  if (!isRigid(cell.T_flange_camera))
    return bad("line_camera.T_flange_camera", "must be a finite rigid transform");
  if (!std::isfinite(cell.lightAngleRad) || cell.lightAngleRad < 0 || cell.lightAngleRad >= kPi / 2) {
    return bad("line_camera.light_angle_rad", "must be in [0, pi/2) rad");
  }
  if (!isRigid(cell.T_base_depth))
    return bad("depth_camera.T_base_depth", "must be a finite rigid transform");
  const DepthIntrinsics& k = cell.depthIntrinsics;
  if (!(std::isfinite(k.fx) && k.fx > 0)) return bad("depth_camera.intrinsics.fx", "must be positive");
  if (!(std::isfinite(k.fy) && k.fy > 0)) return bad("depth_camera.intrinsics.fy", "must be positive");
  if (k.width <= 0) return bad("depth_camera.intrinsics.width", "must be positive");
  if (k.height <= 0) return bad("depth_camera.intrinsics.height", "must be positive");
  if (!(std::isfinite(k.cx) && k.cx >= 0 && k.cx <= k.width)) {
    return bad("depth_camera.intrinsics.cx", "must be within [0, width]");
  }
  if (!(std::isfinite(k.cy) && k.cy >= 0 && k.cy <= k.height)) {
    return bad("depth_camera.intrinsics.cy", "must be within [0, height]");
  }
  if (!isRigid(cell.T_base_part)) return bad("part.T_base_part", "must be a finite rigid transform");
  if (!cell.calibration.date.empty() && !isIsoDate(cell.calibration.date)) {
    return bad("calibration.date", "must be an ISO 8601 date (YYYY-MM-DD) or empty");
  }
  for (const auto& [name, value] : cell.calibration.residuals) {
    if (name.empty()) return bad("calibration.residuals", "names must not be empty");
    if (!(std::isfinite(value) && value >= 0)) {
      return bad("calibration.residuals." + name, "must be a non-negative number");
    }
  }
  for (CellDeviceRole role : kRoles) {
    if (auto ok = validateDevice(cell.devices[role], role); !ok) return ok;
  }
  return {};
}

std::string toJson(const CellDescription& cell) {
  json residuals = json::object();
  for (const auto& [name, value] : cell.calibration.residuals) residuals[name] = value;
  const DepthIntrinsics& k = cell.depthIntrinsics;
  json j = {
      {"format", kFormat},
      {"version", kCellFormatVersion},
      {"simulated", cell.simulated},
      {"robot", {{"model", urModelName(cell.robotModel)}, {"T_world_base", poseJson(cell.T_world_base)}}},
      {"table", {{"point", vec3Json(cell.tablePoint_base)}, {"normal", vec3Json(cell.tableNormal_base)}}},
      {"line_camera",
       {{"T_flange_camera", poseJson(cell.T_flange_camera)}, {"light_angle_rad", cell.lightAngleRad}}},
      {"depth_camera",
       {{"T_base_depth", poseJson(cell.T_base_depth)},
        {"intrinsics",
         {{"fx", k.fx},
          {"fy", k.fy},
          {"cx", k.cx},
          {"cy", k.cy},
          {"width", k.width},
          {"height", k.height}}}}},
      {"part", {{"T_base_part", poseJson(cell.T_base_part)}}},
      {"calibration", {{"date", cell.calibration.date}, {"residuals", residuals}}},
  };
  if (!cell.devices.isDefault()) {
    json devices = json::object();
    for (CellDeviceRole role : kRoles) devices[cellDeviceRoleKey(role)] = deviceJson(cell.devices[role]);
    j["devices"] = devices;
  }
  return j.dump(2) + "\n";
}

Result<CellDescription> cellFromJson(const std::string& text, std::vector<std::string>* warnings) {
  const json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return makeError(ErrorCode::kCorruptData, "cell file: not valid JSON");
  if (!root.is_object())
    return makeError(ErrorCode::kCorruptData, "cell file: the top level must be a JSON object");
  Reader r(warnings);
  const std::string format = r.string(root, "", "format");
  if (r.failed()) return r.error();
  if (format != kFormat) {
    return fieldError(ErrorCode::kCorruptData, "format",
                      "must be \"" + std::string(kFormat) + "\", not \"" + format + "\"");
  }
  const int version = r.integer(root, "", "version");
  if (r.failed()) return r.error();
  if (version > kCellFormatVersion) {
    return makeError(ErrorCode::kUnsupportedFormat, "cell file: version " + std::to_string(version) +
                                                        " is newer than this SpecScan reads (" +
                                                        std::to_string(kCellFormatVersion) +
                                                        "); update SpecScan");
  }
  if (version < 1) return fieldError(ErrorCode::kInvalidArgument, "version", "must be 1");
  r.checkKeys(root, "",
              {"format", "version", "simulated", "robot", "table", "line_camera", "depth_camera", "part",
               "calibration", "devices"});

  CellDescription cell;
  cell.simulated = r.boolean(root, "", "simulated");

  if (const json* robot = r.object(root, "", "robot")) {
    r.checkKeys(*robot, "robot", {"model", "T_world_base"});
    const std::string model = r.string(*robot, "robot", "model");
    if (!r.failed()) {
      if (model == urModelName(UrModel::kUr3))
        cell.robotModel = UrModel::kUr3;
      else if (model == urModelName(UrModel::kUr3e))
        cell.robotModel = UrModel::kUr3e;
      else
        r.fail(fieldError(ErrorCode::kInvalidArgument, "robot.model",
                          "must be \"UR3\" or \"UR3e\", not \"" + model + "\""));
    }
    cell.T_world_base = r.pose(*robot, "robot", "T_world_base");
  }
  if (const json* table = r.object(root, "", "table")) {
    r.checkKeys(*table, "table", {"point", "normal"});
    cell.tablePoint_base = r.vec3(*table, "table", "point");
    const Eigen::Vector3d n = r.vec3(*table, "table", "normal");
    if (!r.failed()) {
      if (n.norm() < 1e-9)
        r.fail(fieldError(ErrorCode::kInvalidArgument, "table.normal", "must not be zero"));
      else
        cell.tableNormal_base = n.normalized();
    }
  }
  if (const json* cam = r.object(root, "", "line_camera")) {
    r.checkKeys(*cam, "line_camera", {"T_flange_camera", "light_angle_rad"});
    cell.T_flange_camera = r.pose(*cam, "line_camera", "T_flange_camera");
    cell.lightAngleRad = r.number(*cam, "line_camera", "light_angle_rad");
  }
  if (const json* depth = r.object(root, "", "depth_camera")) {
    r.checkKeys(*depth, "depth_camera", {"T_base_depth", "intrinsics"});
    cell.T_base_depth = r.pose(*depth, "depth_camera", "T_base_depth");
    if (const json* k = r.object(*depth, "depth_camera", "intrinsics")) {
      const std::string p = "depth_camera.intrinsics";
      r.checkKeys(*k, p, {"fx", "fy", "cx", "cy", "width", "height"});
      cell.depthIntrinsics.fx = r.number(*k, p, "fx");
      cell.depthIntrinsics.fy = r.number(*k, p, "fy");
      cell.depthIntrinsics.cx = r.number(*k, p, "cx");
      cell.depthIntrinsics.cy = r.number(*k, p, "cy");
      cell.depthIntrinsics.width = r.integer(*k, p, "width");
      cell.depthIntrinsics.height = r.integer(*k, p, "height");
    }
  }
  if (const json* part = r.object(root, "", "part")) {
    r.checkKeys(*part, "part", {"T_base_part"});
    cell.T_base_part = r.pose(*part, "part", "T_base_part");
  }
  if (const json* cal = r.object(root, "", "calibration", /*required=*/false)) {
    r.checkKeys(*cal, "calibration", {"date", "residuals"});
    cell.calibration.date = r.string(*cal, "calibration", "date");
    if (const json* res = r.object(*cal, "calibration", "residuals", /*required=*/false)) {
      for (auto it = res->begin(); it != res->end() && !r.failed(); ++it) {
        if (!it->is_number()) {
          r.fail(
              fieldError(ErrorCode::kCorruptData, "calibration.residuals." + it.key(), "must be a number"));
        } else {
          cell.calibration.residuals[it.key()] = it->get<double>();
        }
      }
    }
  }
  if (const json* devices = r.object(root, "", "devices", /*required=*/false)) {
    r.checkKeys(*devices, "devices", {"robot", "line_camera", "strobe", "depth_camera"});
    for (CellDeviceRole role : kRoles) readDevice(r, *devices, "devices", role, cell.devices[role]);
  }
  if (r.failed()) return r.error();
  if (auto ok = validateCellDescription(cell); !ok) return ok.error();
  return cell;
}

Result<CellDescription> loadCellDescription(const std::string& path, std::vector<std::string>* warnings) {
  const std::string context = "loading cell file " + path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return Error(ErrorCode::kNotFound, "cell file not found: " + path).withContext(context);
  }
  if (!S_ISREG(st.st_mode)) {
    return Error(ErrorCode::kUnreadable, "cell file is not a regular file: " + path).withContext(context);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(ErrorCode::kUnreadable, "cannot open cell file: " + path).withContext(context);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return Error(ErrorCode::kUnreadable, "cannot read cell file: " + path).withContext(context);
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    return Error(ErrorCode::kEmpty, "cell file is empty: " + path).withContext(context);
  }
  return cellFromJson(text, warnings).withContext(context);
}

Result<void> saveCellDescription(const CellDescription& cell, const std::string& path) {
  const std::string context = "saving cell file " + path;
  if (auto ok = validateCellDescription(cell); !ok) return std::move(ok).withContext(context);
  return writeFileAtomically(path, toJson(cell)).withContext(context);
}

}  // namespace specscan::core
