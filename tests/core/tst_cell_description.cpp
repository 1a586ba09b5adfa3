// Cell description file: defaults, JSON round trip, validation messages, versioning, file errors.
#include <QtTest>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/kinematics/ur_kinematics.h"

using namespace specscan::core;
using json = nlohmann::json;

Q_DECLARE_METATYPE(std::string)

namespace {

std::string outPath(const std::string& name) {
  return std::string(SPECSCAN_TEST_OUTPUT_DIR) + "/" + name;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12;
}

CellDescription calibratedCell() {
  CellDescription c;
  c.robotModel = UrModel::kUr3e;
  c.simulated = false;
  c.T_world_base.translation() = Eigen::Vector3d(0.5, 0.25, 0.02);
  c.T_world_base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.T_flange_camera.linear() =
      Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  c.lightAngleRad = 0.4;
  c.depthIntrinsics = {575.5, 574.25, 321.0, 238.5, 640, 480};
  c.calibration.date = "2026-12-01T10:30:00Z";
  c.calibration.residuals = {{"hand_eye_rms_m", 0.00042}, {"depth_extrinsics_rms_m", 0.0021}};
  return c;
}

void compareCells(const CellDescription& a, const CellDescription& b) {
  QCOMPARE(a.robotModel, b.robotModel);
  QCOMPARE(a.simulated, b.simulated);
  QVERIFY(samePose(a.T_world_base, b.T_world_base));
  QVERIFY((a.tablePoint_base - b.tablePoint_base).norm() < 1e-15);
  QVERIFY((a.tableNormal_base - b.tableNormal_base).norm() < 1e-15);
  QVERIFY(samePose(a.T_flange_camera, b.T_flange_camera));
  QCOMPARE(a.lightAngleRad, b.lightAngleRad);
  QVERIFY(samePose(a.T_base_depth, b.T_base_depth));
  QCOMPARE(a.depthIntrinsics.fx, b.depthIntrinsics.fx);
  QCOMPARE(a.depthIntrinsics.fy, b.depthIntrinsics.fy);
  QCOMPARE(a.depthIntrinsics.cx, b.depthIntrinsics.cx);
  QCOMPARE(a.depthIntrinsics.cy, b.depthIntrinsics.cy);
  QCOMPARE(a.depthIntrinsics.width, b.depthIntrinsics.width);
  QCOMPARE(a.depthIntrinsics.height, b.depthIntrinsics.height);
  QVERIFY(samePose(a.T_base_part, b.T_base_part));
  QCOMPARE(a.calibration.date, b.calibration.date);
  QVERIFY(a.calibration.residuals == b.calibration.residuals);
  for (CellDeviceRole role : {CellDeviceRole::kRobot, CellDeviceRole::kLineCamera, CellDeviceRole::kStrobe,
                              CellDeviceRole::kDepthCamera}) {
    const CellDeviceConfig& da = a.devices[role];
    const CellDeviceConfig& db = b.devices[role];
    QCOMPARE(da.driver, db.driver);
    QCOMPARE(da.name, db.name);
    QCOMPARE(da.address, db.address);
    QVERIFY(da.ports == db.ports);
    QVERIFY(da.timeouts == db.timeouts);
    QVERIFY(da.options == db.options);
  }
}

// A real cell: UR robot, Aravis camera, Gardasoft strobe over TCP, simulated depth camera.
CellDescription devicesCell() {
  CellDescription c = calibratedCell();
  c.devices.robot.driver = "ur";
  c.devices.robot.address = "192.168.1.10";
  c.devices.robot.ports = {{"rtde", 30004}, {"dashboard", 29999}};
  c.devices.robot.timeouts = {{"connect", 2.0}, {"reply", 0.5}};
  c.devices.lineCamera.driver = "aravis";
  c.devices.lineCamera.name = "raL2048";
  c.devices.lineCamera.address = "21234567";
  c.devices.lineCamera.options = {{"line_trigger_source", "Line1"}, {"buffer_count", "32"}};
  c.devices.strobe.driver = "gardasoft-tcp";
  c.devices.strobe.address = "192.168.1.20";
  c.devices.strobe.options = {{"channel", "2"}, {"pulse_delay_s", "2.5e-05"}, {"events", "true"}};
  return c;
}

}  // namespace

class TestCellDescription : public QObject {
  Q_OBJECT

 private slots:
  void defaultsRoundTrip() {
    const CellDescription d;
    QVERIFY(validateCellDescription(d).ok());
    const std::string text = toJson(d);
    const json j = json::parse(text);
    QCOMPARE(j.at("format").get<std::string>(), std::string("specscan-cell"));
    QCOMPARE(j.at("version").get<int>(), 1);
    QVERIFY(j.at("part").at("T_base_part").contains("rotation_vector"));
    std::vector<std::string> warnings;
    const auto back = cellFromJson(text, &warnings);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
    QVERIFY(warnings.empty());
    compareCells(d, *back);
    QCOMPARE(toJson(*back), text);  // stable

    const CellDescription c = calibratedCell();
    const auto back2 = cellFromJson(toJson(c));
    QVERIFY(back2.ok());
    compareCells(c, *back2);
  }

  void devicesRoundTrip() {
    const CellDescription c = devicesCell();
    QVERIFY(validateCellDescription(c).ok());
    const std::string text = toJson(c);
    const json j = json::parse(text);
    QCOMPARE(j.at("version").get<int>(), kCellFormatVersion);
    QCOMPARE(j.at("devices").at("line_camera").at("driver").get<std::string>(), std::string("aravis"));
    QCOMPARE(j.at("devices").at("robot").at("ports").at("rtde").get<int>(), 30004);
    // Option values keep their JSON types.
    QVERIFY(j.at("devices").at("strobe").at("options").at("channel").is_number_integer());
    QVERIFY(j.at("devices").at("strobe").at("options").at("events").is_boolean());
    QVERIFY(j.at("devices").at("line_camera").at("options").at("line_trigger_source").is_string());
    std::vector<std::string> warnings;
    const auto back = cellFromJson(text, &warnings);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
    QVERIFY(warnings.empty());
    compareCells(c, *back);
    QCOMPARE(json::parse(toJson(*back)).at("devices").dump(), j.at("devices").dump());  // stable
    QCOMPARE(back->devices.strobe.option("channel"), std::string("2"));
    QCOMPARE(back->devices.robot.port("rtde", 0), 30004);
    QCOMPARE(back->devices.robot.port("absent", 7), 7);
    QCOMPARE(back->devices.robot.timeout("reply", 9.0), 0.5);
    QVERIFY(!back->devices.robot.isSimulated());
    QVERIFY(back->devices.depthCamera.isSimulated());
    const std::string path = outPath("cell_devices.json");
    QVERIFY(saveCellDescription(c, path).ok());
    const auto loaded = loadCellDescription(path);
    QVERIFY(loaded.ok());
    compareCells(c, *loaded);
    std::remove(path.c_str());
  }

  void devicesAbsentIsSimulated() {
    // A simulated cell writes no devices section (files stay as before) ...
    const std::string text = toJson(calibratedCell());
    QVERIFY(!json::parse(text).contains("devices"));
    // ... and a version 1 file without one loads as the simulated cell.
    json j = json::parse(text);
    j["version"] = 1;
    const auto r = cellFromJson(j.dump());
    QVERIFY(r.ok());
    QVERIFY(r->devices.isDefault());
    for (CellDeviceRole role : {CellDeviceRole::kRobot, CellDeviceRole::kLineCamera, CellDeviceRole::kStrobe,
                                CellDeviceRole::kDepthCamera})
      QCOMPARE(r->devices[role].driver, std::string("sim"));
    // A partial section: the roles not named stay simulated.
    j["devices"] = {{"line_camera", {{"driver", "aravis"}}}};
    const auto partial = cellFromJson(j.dump());
    QVERIFY2(partial.ok(), partial.ok() ? "" : partial.error().toString().c_str());
    QCOMPARE(partial->devices.lineCamera.driver, std::string("aravis"));
    QVERIFY(partial->devices.lineCamera.address.empty());
    QCOMPARE(partial->devices.robot.driver, std::string("sim"));
    QCOMPARE(cellDeviceDrivers(CellDeviceRole::kStrobe).back(), std::string("sim"));
    QCOMPARE(std::string(cellDeviceRoleKey(CellDeviceRole::kDepthCamera)), std::string("depth_camera"));
  }

  void badDeviceNamed_data() {
    QTest::addColumn<std::string>("pointer");
    QTest::addColumn<std::string>("value");  // JSON text; empty = remove the key
    QTest::addColumn<QString>("field");
    QTest::addColumn<int>("code");
    const int inv = static_cast<int>(ErrorCode::kInvalidArgument);
    const int corrupt = static_cast<int>(ErrorCode::kCorruptData);
    auto row = [](const char* name, const char* ptr, const char* val, const char* field, int code) {
      QTest::newRow(name) << std::string(ptr) << std::string(val) << QString(field) << code;
    };
    row("camera driver unknown", "/devices/line_camera/driver", "\"gige\"",
        "devices.line_camera.driver 'gige' unknown (aravis, sim)", inv);
    row("robot driver unknown", "/devices/robot/driver", "\"rtde\"",
        "devices.robot.driver 'rtde' unknown (ur, sim)", inv);
    row("strobe driver of another role", "/devices/strobe/driver", "\"aravis\"",
        "devices.strobe.driver 'aravis' unknown (gardasoft-tcp, gardasoft-serial, sim)", inv);
    row("depth driver unknown", "/devices/depth_camera/driver", "\"kinect\"",
        "devices.depth_camera.driver 'kinect' unknown (openni2, file, sim)", inv);
    row("driver missing", "/devices/robot/driver", "", "devices.robot.driver is missing", corrupt);
    row("driver number", "/devices/robot/driver", "3", "devices.robot.driver must be a string", corrupt);
    row("ur address missing", "/devices/robot/address", "", "devices.robot.address must be given", inv);
    row("gardasoft address empty", "/devices/strobe/address", "\"\"", "devices.strobe.address must be given",
        inv);
    row("port zero", "/devices/robot/ports/rtde", "0", "devices.robot.ports.rtde must be in 1..65535", inv);
    row("port too big", "/devices/robot/ports/dashboard", "70000", "devices.robot.ports.dashboard", inv);
    row("port string", "/devices/robot/ports/rtde", "\"30004\"",
        "devices.robot.ports.rtde must be an integer", corrupt);
    row("timeout negative", "/devices/robot/timeouts/connect", "-1", "devices.robot.timeouts.connect", inv);
    row("timeout string", "/devices/robot/timeouts/reply", "\"1s\"",
        "devices.robot.timeouts.reply must be a number", corrupt);
    row("option array", "/devices/line_camera/options/buffer_count", "[32]",
        "devices.line_camera.options.buffer_count must be a string, number or true/false", corrupt);
    row("options not object", "/devices/line_camera/options", "[]",
        "devices.line_camera.options must be an object", corrupt);
    row("device not object", "/devices/strobe", "\"sim\"", "devices.strobe must be an object", corrupt);
    row("section not object", "/devices", "[]", "devices must be an object", corrupt);
  }
  void badDeviceNamed() {
    QFETCH(std::string, pointer);
    QFETCH(std::string, value);
    QFETCH(QString, field);
    QFETCH(int, code);
    json j = json::parse(toJson(devicesCell()));
    const json::json_pointer ptr(pointer);
    if (value.empty()) {
      j[ptr.parent_pointer()].erase(ptr.back());
    } else {
      j[ptr] = json::parse(value);
    }
    const auto r = cellFromJson(j.dump());
    QVERIFY(!r.ok());
    const QString message = QString::fromStdString(r.error().message);
    qInfo("%s", qPrintable(message));
    QVERIFY2(message.startsWith("cell file: "), qPrintable(message));
    QVERIFY2(message.contains(field), qPrintable(message));
    QCOMPARE(static_cast<int>(r.error().code), code);
  }
  void validateNamesDevice() {
    CellDescription c = devicesCell();
    c.devices.strobe.driver = "gardasoft-serial";
    c.devices.strobe.address.clear();
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message).contains("serial port path"));
    c = devicesCell();
    c.devices.lineCamera.timeouts["frame"] = std::nan("");
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message)
                .contains("devices.line_camera.timeouts.frame"));
    c = devicesCell();
    c.devices.depthCamera.driver = "file";
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message)
                .contains("devices.depth_camera.address"));
    QVERIFY(!saveCellDescription(c, outPath("cell_bad_devices.json")).ok());
    c = devicesCell();
    c.devices.robot.options[""] = "x";
    QVERIFY(!validateCellDescription(c).ok());
  }
  void unknownDeviceKeyWarns() {
    json j = json::parse(toJson(devicesCell()));
    j["devices"]["conveyor"] = {{"driver", "sim"}};
    j["devices"]["robot"]["colour"] = "blue";
    std::vector<std::string> warnings;
    const auto r = cellFromJson(j.dump(), &warnings);
    QVERIFY(r.ok());
    QCOMPARE(warnings.size(), std::size_t(2));
    QCOMPARE(warnings[0], std::string("cell file: unknown key devices.conveyor ignored"));
    QCOMPARE(warnings[1], std::string("cell file: unknown key devices.robot.colour ignored"));
  }

  void saveAndLoadFile() {
    const std::string path = outPath("cell_roundtrip.json");
    const CellDescription c = calibratedCell();
    QVERIFY(saveCellDescription(c, path).ok());
    const auto back = loadCellDescription(path);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
    compareCells(c, *back);
    // An invalid cell is refused and the existing file is left as it was.
    CellDescription bad = c;
    bad.depthIntrinsics.fx = 0;
    const auto refused = saveCellDescription(bad, path);
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(loadCellDescription(path).ok());
    std::remove(path.c_str());
  }

  void defaultsArePlausible() {
    const CellDescription d;
    // Part on the table, about 0.30 m in front of the base.
    const Eigen::Vector3d part = d.T_base_part.translation();
    QVERIFY(std::abs((part - d.tablePoint_base).dot(d.tableNormal_base)) < 1e-12);
    QVERIFY(std::abs(part.head<2>().norm() - 0.30) < 1e-12);
    QVERIFY(d.T_base_part.linear().col(2).dot(d.tableNormal_base) > 0.999);
    // Depth camera 0.8..1.0 m above the table, looking down, seeing the part near the image centre.
    const double height = (d.T_base_depth.translation() - d.tablePoint_base).dot(d.tableNormal_base);
    QVERIFY(height >= 0.8 && height <= 1.0);
    QVERIFY(d.T_base_depth.linear().col(2).dot(d.tableNormal_base) < -0.999);
    const Eigen::Vector3d inDepth = d.T_base_depth.inverse() * part;
    const double u = d.depthIntrinsics.fx * inDepth.x() / inDepth.z() + d.depthIntrinsics.cx;
    const double v = d.depthIntrinsics.fy * inDepth.y() / inDepth.z() + d.depthIntrinsics.cy;
    QVERIFY(u > 0 && u < d.depthIntrinsics.width && v > 0 && v < d.depthIntrinsics.height);
    QCOMPARE(d.depthIntrinsics.width, 640);
    QCOMPARE(d.depthIntrinsics.height, 480);
    // Camera mount about 0.10 m along the flange z, looking along it.
    QVERIFY(std::abs(d.T_flange_camera.translation().z() - 0.10) < 1e-12);
    QVERIFY(d.T_flange_camera.linear().col(2).dot(Eigen::Vector3d::UnitZ()) > 0.999);
    // The line camera 0.15 m above the part centre, looking straight down, is reachable and not singular.
    UrKinematics kin(d.robotModel, d.T_flange_camera);
    Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
    T_base_camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    T_base_camera.translation() = part + Eigen::Vector3d(0, 0, 0.15);
    const JointVector ready = (JointVector() << 1.94, -1.4, 1.6, -1.77, -1.57, 0).finished();
    const auto ik = kin.nearestInverseTool(T_base_camera, ready);
    QVERIFY2(ik.ok(), ik.ok() ? "" : ik.error().toString().c_str());
    QVERIFY(!ik->nearSingular.any());
    QVERIFY(d.lightAngleRad > 0 && d.lightAngleRad < M_PI / 2);
    QVERIFY(d.simulated);
    QVERIFY(d.calibration.date.empty());
  }

  void badFieldNamed_data() {
    QTest::addColumn<std::string>("pointer");
    QTest::addColumn<std::string>("value");  // JSON text; empty = remove the key
    QTest::addColumn<QString>("field");
    QTest::addColumn<int>("code");
    const int inv = static_cast<int>(ErrorCode::kInvalidArgument);
    const int corrupt = static_cast<int>(ErrorCode::kCorruptData);
    auto row = [](const char* name, const char* ptr, const char* val, const char* field, int code) {
      QTest::newRow(name) << std::string(ptr) << std::string(val) << QString(field) << code;
    };
    row("fx negative", "/depth_camera/intrinsics/fx", "-1", "depth_camera.intrinsics.fx must be positive",
        inv);
    row("fy zero", "/depth_camera/intrinsics/fy", "0", "depth_camera.intrinsics.fy must be positive", inv);
    row("cx outside", "/depth_camera/intrinsics/cx", "700", "depth_camera.intrinsics.cx", inv);
    row("cy outside", "/depth_camera/intrinsics/cy", "-3", "depth_camera.intrinsics.cy", inv);
    row("width zero", "/depth_camera/intrinsics/width", "0", "depth_camera.intrinsics.width must be positive",
        inv);
    row("width string", "/depth_camera/intrinsics/width", "\"640\"",
        "depth_camera.intrinsics.width must be an integer", corrupt);
    row("height float", "/depth_camera/intrinsics/height", "480.5", "depth_camera.intrinsics.height",
        corrupt);
    row("fx missing", "/depth_camera/intrinsics/fx", "", "depth_camera.intrinsics.fx is missing", corrupt);
    row("intrinsics array", "/depth_camera/intrinsics", "[1]", "depth_camera.intrinsics must be an object",
        corrupt);
    row("model", "/robot/model", "\"UR5\"", "robot.model", inv);
    row("T_world_base", "/robot/T_world_base/position", "[0, 0]",
        "robot.T_world_base.position must have 3 numbers", corrupt);
    row("table normal zero", "/table/normal", "[0, 0, 0]", "table.normal must not be zero", inv);
    row("table point", "/table/point", "[1, 2, \"z\"]", "table.point must have 3 numbers", corrupt);
    row("light angle", "/line_camera/light_angle_rad", "2.0", "line_camera.light_angle_rad", inv);
    row("light angle string", "/line_camera/light_angle_rad", "\"30deg\"",
        "line_camera.light_angle_rad must be a number", corrupt);
    row("mount position", "/line_camera/T_flange_camera/position", "\"x\"",
        "line_camera.T_flange_camera.position", corrupt);
    row("depth rotation", "/depth_camera/T_base_depth/rotation_vector", "[0, 0, null]",
        "depth_camera.T_base_depth.rotation_vector", corrupt);
    row("part missing", "/part/T_base_part", "", "part.T_base_part is missing", corrupt);
    row("part section missing", "/part", "", "part is missing", corrupt);
    row("simulated", "/simulated", "\"yes\"", "simulated must be true or false", corrupt);
    row("date", "/calibration/date", "\"yesterday\"", "calibration.date", inv);
    row("residual negative", "/calibration/residuals/hand_eye_rms_m", "-1",
        "calibration.residuals.hand_eye_rms_m", inv);
    row("residual string", "/calibration/residuals/hand_eye_rms_m", "\"small\"",
        "calibration.residuals.hand_eye_rms_m", corrupt);
    row("format", "/format", "\"other-cell\"", "format must be \"specscan-cell\"", corrupt);
    row("version missing", "/version", "", "version is missing", corrupt);
    row("version zero", "/version", "0", "version must be 1", inv);
  }
  void badFieldNamed() {
    QFETCH(std::string, pointer);
    QFETCH(std::string, value);
    QFETCH(QString, field);
    QFETCH(int, code);
    json j = json::parse(toJson(calibratedCell()));
    const json::json_pointer ptr(pointer);
    if (value.empty()) {
      j[ptr.parent_pointer()].erase(ptr.back());
    } else {
      j[ptr] = json::parse(value);
    }
    const auto r = cellFromJson(j.dump());
    QVERIFY(!r.ok());
    const QString message = QString::fromStdString(r.error().message);
    qInfo("%s", qPrintable(message));
    QVERIFY2(message.startsWith("cell file: "), qPrintable(message));
    QVERIFY2(message.contains(field), qPrintable(message));
    QCOMPARE(static_cast<int>(r.error().code), code);
  }

  void validateNamesField() {
    CellDescription c;
    c.tableNormal_base = Eigen::Vector3d(0, 0, 2);
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message).contains("table.normal"));
    c = CellDescription();
    c.T_base_part.linear() *= 1.5;
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message).contains("part.T_base_part"));
    c = CellDescription();
    c.depthIntrinsics.height = -1;
    QVERIFY(QString::fromStdString(validateCellDescription(c).error().message)
                .contains("depth_camera.intrinsics.height"));
  }

  void unknownKeyWarns() {
    json j = json::parse(toJson(CellDescription()));
    j["robot"]["colour"] = "blue";
    j["extra_section"] = json::object();
    j["part"]["T_base_part"]["scale"] = 1.0;
    std::vector<std::string> warnings;
    const auto r = cellFromJson(j.dump(), &warnings);
    QVERIFY(r.ok());
    QCOMPARE(warnings.size(), std::size_t(3));
    QString all;
    for (const auto& w : warnings) all += QString::fromStdString(w) + "\n";
    qInfo("%s", qPrintable(all));
    QVERIFY(all.contains("unknown key robot.colour"));
    QVERIFY(all.contains("unknown key extra_section"));
    QVERIFY(all.contains("unknown key part.T_base_part.scale"));
    QVERIFY(cellFromJson(j.dump()).ok());  // warnings are optional to collect
  }

  void calibrationOptional() {
    json j = json::parse(toJson(calibratedCell()));
    j.erase("calibration");
    const auto r = cellFromJson(j.dump());
    QVERIFY(r.ok());
    QVERIFY(r->calibration.date.empty());
    QVERIFY(r->calibration.residuals.empty());
  }

  void newerVersionRefused() {
    json j = json::parse(toJson(CellDescription()));
    j["version"] = 2;
    const auto r = cellFromJson(j.dump());
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kUnsupportedFormat);
    qInfo("%s", r.error().message.c_str());
    QVERIFY(QString::fromStdString(r.error().message).contains("version 2 is newer"));
  }

  void garbageAndFiles() {
    for (const char* text : {"", "{not json", "[1, 2, 3]", "42", "{\"format\": 3}"}) {
      const auto r = cellFromJson(text);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kCorruptData);
    }
    const std::string garbage = outPath("cell_garbage.json");
    writeText(garbage, "\x01\x02 this is not a cell");
    auto r = loadCellDescription(garbage);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCorruptData);
    QVERIFY(QString::fromStdString(r.error().toString()).contains("cell_garbage.json"));
    const std::string empty = outPath("cell_empty.json");
    writeText(empty, "");
    r = loadCellDescription(empty);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kEmpty);
    r = loadCellDescription(outPath("no_such_cell.json"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kNotFound);
    r = loadCellDescription(std::string(SPECSCAN_TEST_OUTPUT_DIR));
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kUnreadable);
    std::remove(garbage.c_str());
    std::remove(empty.c_str());
  }
};

QTEST_GUILESS_MAIN(TestCellDescription)
#include "tst_cell_description.moc"
