// The device factory (devices/linescan/device_factory.h): a cell file per driver builds that driver's device,
// which then connects to its protocol fake on 127.0.0.1 (UR: FakeUrController + FakeDashboard; Gardasoft TCP:
// FakeGardasoft; Gardasoft RS-232: FakeGardasoft behind a pseudo terminal), to recorded depth data in
// SPECSCAN_SHARED_DATA_DIR (skipped when absent) or to OpenNI2's Dummy device (skipped when not installed);
// bad option values give errors that name the cell file's field.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "core/cell/cell_description.h"
#include "devices/depth/file_depth_camera.h"
#include "devices/depth/openni2_depth_camera.h"
#include "devices/linescan/device_factory.h"
#include "devices/strobe/gardasoft_strobe.h"
#include "devices/ur/ur_robot.h"
#include "tests/devices/fake_dashboard.h"
#include "tests/devices/fake_gardasoft.h"
#include "tests/devices/fake_ur_controller.h"

using namespace specscan;
using namespace specscan::devices;
using core::CellDeviceRole;
using core::ErrorCode;

namespace {

const QString kDepthData = QStringLiteral(SPECSCAN_SHARED_DATA_DIR "/depth");

std::string text(const core::Result<void>& r) {
  return r ? std::string() : r.error().toString();
}

template <typename T>
std::string errorText(const core::Result<T>& r) {
  return r ? std::string("(no error)") : r.error().toString();
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

bool dummyDriverInstalled() {
  for (const char* dir : {"/usr/lib/x86_64-linux-gnu/OpenNI2/Drivers", "/usr/lib/OpenNI2/Drivers"})
    if (QFileInfo::exists(QString(dir) + "/libDummyDevice.so")) return true;
  return false;
}

/// The controller end of a serial line: an openpty() pair whose master is relayed to FakeGardasoft over TCP.
class PtyToFake {
 public:
  explicit PtyToFake(int port) {
    char name[128] = {0};
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) return;
    path_ = name;
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
    sock_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    if (::connect(sock_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) return;
    thread_ = std::thread([this] {
      char buf[512];
      while (!stop_) {
        pollfd p[2] = {{master_, POLLIN, 0}, {sock_, POLLIN, 0}};
        if (::poll(p, 2, 10) <= 0) continue;
        if (p[0].revents & POLLIN) {
          const ssize_t n = ::read(master_, buf, sizeof(buf));
          if (n > 0) (void)::send(sock_, buf, static_cast<size_t>(n), MSG_NOSIGNAL);
        }
        if (p[1].revents & POLLIN) {
          const ssize_t n = ::recv(sock_, buf, sizeof(buf), 0);
          if (n <= 0) return;
          (void)::write(master_, buf, static_cast<size_t>(n));
        }
        if ((p[0].revents & POLLHUP) && !(p[0].revents & POLLIN))
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  ~PtyToFake() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    for (int fd : {master_, slave_, sock_})
      if (fd >= 0) ::close(fd);
  }
  bool ok() const { return thread_.joinable(); }
  const std::string& path() const { return path_; }

 private:
  int master_ = -1, slave_ = -1, sock_ = -1;
  std::string path_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

core::CellDescription cellWith(CellDeviceRole role, core::CellDeviceConfig d) {
  core::CellDescription cell;
  cell.simulated = false;
  cell.devices[role] = std::move(d);
  return cell;
}

core::CellDeviceConfig entry(const std::string& driver, const std::string& address = {}) {
  core::CellDeviceConfig d;
  d.driver = driver;
  d.address = address;
  return d;
}

}  // namespace

class TstDeviceFactory : public QObject {
  Q_OBJECT
 private slots:
  void everyDriverIsBuiltIn() {
    for (CellDeviceRole role : {CellDeviceRole::kRobot, CellDeviceRole::kLineCamera, CellDeviceRole::kStrobe,
                                CellDeviceRole::kDepthCamera}) {
      for (const std::string& d : core::cellDeviceDrivers(role))
        QVERIFY2(isDriverAvailable(role, d), (std::string(core::cellDeviceRoleKey(role)) + " " + d).c_str());
      QVERIFY(!isDriverAvailable(role, "gige"));
    }
    auto set = buildCellDevices(core::CellDescription{});  // the simulated cell still builds
    QVERIFY2(set, errorText(set).c_str());
    QVERIFY(set->robot->isSimulated());
    QCOMPARE(set->device(CellDeviceRole::kStrobe), std::shared_ptr<Device>(set->strobe));
  }

  void urRobotConnects() {
    tests::FakeUrController fake;
    QVERIFY2(fake.start(), fake.lastError().c_str());
    tests::FakeDashboard dashboard;
    QVERIFY2(dashboard.start(), dashboard.lastError().c_str());
    core::CellDeviceConfig d = entry("ur", "127.0.0.1");
    d.ports = {
        {"rtde", fake.rtdePort()}, {"secondary", fake.secondaryPort()}, {"dashboard", dashboard.port()}};
    d.timeouts = {{"connect", 1.0}, {"reply", 1.0}, {"script_start", 2.0}};
    d.options = {{"max_reconnect_attempts", "2"}};
    core::CellDescription cell = cellWith(CellDeviceRole::kRobot, d);
    QVERIFY(core::validateCellDescription(cell));
    auto robot = makeRobot(cell);
    QVERIFY2(robot, errorText(robot).c_str());
    QVERIFY(dynamic_cast<ur::UrRobot*>(robot->get()) != nullptr);
    QCOMPARE((*robot)->driver(), std::string("rtde"));
    QCOMPARE((*robot)->name(), std::string("UR3 arm"));
    QCOMPARE((*robot)->model(), core::UrModel::kUr3);
    QVERIFY(!(*robot)->isSimulated());
    auto ok = (*robot)->connect();
    QVERIFY2(ok, text(ok).c_str());
    QCOMPARE((*robot)->status().state, ConnectionState::kConnected);
    QCOMPARE(fake.scriptsReceived(), 1);
    QVERIFY((*robot)->latestState().ok());
    (*robot)->disconnect();
    QCOMPARE((*robot)->status().state, ConnectionState::kDisconnected);

    // The model comes from the cell's robot; the name follows it.
    cell.robotModel = core::UrModel::kUr3e;
    auto e = makeRobot(cell);
    QVERIFY(e);
    QCOMPARE((*e)->model(), core::UrModel::kUr3e);
    QCOMPARE((*e)->name(), std::string("UR3e arm"));

    // Nothing listening: a clear connect error, not a crash.
    core::CellDeviceConfig nobody = entry("ur", "127.0.0.1");
    nobody.ports = {{"rtde", 1}, {"secondary", 1}, {"dashboard", 1}};
    nobody.timeouts = {{"connect", 0.5}};
    nobody.options = {{"max_reconnect_attempts", "1"}};
    auto lonely = makeRobot(cellWith(CellDeviceRole::kRobot, nobody));
    QVERIFY(lonely);
    auto failed = (*lonely)->connect();
    QVERIFY(!failed.ok());
    QVERIFY(!failed.error().message.empty());
  }

  void gardasoftTcpConnects() {
    tests::FakeGardasoft fake;
    core::CellDeviceConfig d = entry("gardasoft-tcp", "127.0.0.1");
    d.ports = {{"command", fake.port()}};
    d.options = {{"channel", "1"}, {"events", "true"}};
    auto strobe = makeStrobe(cellWith(CellDeviceRole::kStrobe, d));
    QVERIFY2(strobe, errorText(strobe).c_str());
    QVERIFY(dynamic_cast<GardasoftStrobe*>(strobe->get()) != nullptr);
    auto ok = (*strobe)->connect();
    QVERIFY2(ok, text(ok).c_str());
    (*strobe)->disconnect();
  }

  void gardasoftSerialConnects() {
    tests::FakeGardasoft fake;
    PtyToFake pty(fake.port());
    QVERIFY(pty.ok());
    core::CellDeviceConfig d = entry("gardasoft-serial", pty.path());
    d.name = "RT460 line light";
    d.timeouts = {{"reply", 0.5}};
    d.options = {{"channel", "2"}};
    core::CellDescription cell = cellWith(CellDeviceRole::kStrobe, d);
    QVERIFY(core::validateCellDescription(cell));
    auto strobe = makeStrobe(cell);
    QVERIFY2(strobe, errorText(strobe).c_str());
    auto* g = dynamic_cast<GardasoftStrobe*>(strobe->get());
    QVERIFY(g != nullptr);
    QCOMPARE(g->name(), std::string("RT460 line light"));
    auto ok = g->connect();
    QVERIFY2(ok, text(ok).c_str());
    QCOMPARE(g->version().model, std::string("RT420-20"));
    QCOMPARE(fake.received().back(), std::string("RS2,0"));  // channel 2 from the options
    g->disconnect();

    // A port that is not there: the path in the error.
    auto absent =
        makeStrobe(cellWith(CellDeviceRole::kStrobe, entry("gardasoft-serial", "/dev/ttyUSB-none-7")));
    QVERIFY(absent);
    auto r = (*absent)->connect();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kNotFound);
    QVERIFY2(contains(r.error().toString(), "/dev/ttyUSB-none-7"), r.error().toString().c_str());
  }

  void depthFileCloud() {
    const QString pcd = kDepthData + "/pcl_test/test/table_scene_mug_stereo_textured.pcd";
    if (!QFileInfo::exists(pcd)) QSKIP("PCL's table_scene_mug_stereo_textured.pcd is not in the shared data");
    core::CellDeviceConfig d = entry("file", pcd.toStdString());
    d.options = {{"loop", "true"}};
    core::CellDescription cell = cellWith(CellDeviceRole::kDepthCamera, d);
    QVERIFY(core::validateCellDescription(cell));
    auto cam = makeDepthCamera(cell, {});
    QVERIFY2(cam, errorText(cam).c_str());
    QVERIFY(dynamic_cast<FileDepthCamera*>(cam->get()) != nullptr);
    QCOMPARE((*cam)->driver(), std::string("file"));
    auto ok = (*cam)->connect();
    QVERIFY2(ok, text(ok).c_str());
    for (int i = 0; i < 2; ++i) {  // looping: the single file again
      auto frame = (*cam)->capture(2.0);
      QVERIFY2(frame, errorText(frame).c_str());
      QCOMPARE(frame->width, 640);
      QCOMPARE(frame->height, 480);
      QCOMPARE(frame->depthM.size(), size_t(640 * 480));
    }
    // The organised cloud carries its own intrinsics (fitted), not the cell's defaults.
    QVERIFY(std::abs((*cam)->intrinsics().fx - cell.depthIntrinsics.fx) > 1e-6);
  }

  void depthFileFolder() {
    const QString dir = kDepthData + "/cleargrasp_real/real-val/d435";
    if (!QFileInfo::exists(dir + "/camera_intrinsics.yaml")) QSKIP("the ClearGrasp recording is not present");
    core::CellDeviceConfig d = entry("file", dir.toStdString());
    d.options = {{"pattern", "*-opaque-depth-img.exr"}};
    auto cam = makeDepthCamera(cellWith(CellDeviceRole::kDepthCamera, d), {});
    QVERIFY2(cam, errorText(cam).c_str());
    auto ok = (*cam)->connect();
    QVERIFY2(ok, text(ok).c_str());
    auto* file = dynamic_cast<FileDepthCamera*>(cam->get());
    QVERIFY(file != nullptr);
    QVERIFY(!file->files().empty());
    for (const std::string& f : file->files()) QVERIFY(contains(f, "-opaque-depth-img.exr"));
    auto frame = (*cam)->capture(2.0);
    QVERIFY2(frame, errorText(frame).c_str());
    QCOMPARE(frame->width, (*cam)->intrinsics().width);  // from the folder's camera_intrinsics.yaml

    // Forcing the cell's intrinsics (640 x 480) on these frames is refused at capture with the sizes.
    d.options["intrinsics"] = "cell";
    auto forced = makeDepthCamera(cellWith(CellDeviceRole::kDepthCamera, d), {});
    QVERIFY(forced);
    QVERIFY((*forced)->connect());
    QCOMPARE((*forced)->intrinsics().width, 640);
    auto mismatch = (*forced)->capture(2.0);
    QVERIFY(!mismatch);
    QCOMPARE(mismatch.error().code, ErrorCode::kInvalidArgument);
  }

  void openni2Dummy() {
    core::CellDeviceConfig d = entry("openni2", "Dummy");
    auto cam = makeDepthCamera(cellWith(CellDeviceRole::kDepthCamera, d), {});
    QVERIFY2(cam, errorText(cam).c_str());
    QVERIFY(dynamic_cast<OpenNI2DepthCamera*>(cam->get()) != nullptr);
    QCOMPARE((*cam)->driver(), std::string("openni2"));
    if (!dummyDriverInstalled()) QSKIP("OpenNI2's Dummy driver is not installed");
    auto ok = (*cam)->connect();
    QVERIFY2(ok, text(ok).c_str());
    auto frame = (*cam)->capture(2.0);
    QVERIFY2(frame, errorText(frame).c_str());
    QCOMPARE(frame->width, 320);
    (*cam)->disconnect();
  }

  void badValuesNameTheField() {
    struct Case {
      CellDeviceRole role;
      core::CellDeviceConfig d;
      std::string field;
    };
    auto with = [](core::CellDeviceConfig d, std::map<std::string, std::string> options) {
      d.options = std::move(options);
      return d;
    };
    const std::vector<Case> cases = {
        {CellDeviceRole::kStrobe, with(entry("gardasoft-serial", "/dev/ttyS0"), {{"channel", "9"}}),
         "devices.strobe.options.channel '9'"},
        {CellDeviceRole::kStrobe, with(entry("gardasoft-tcp", "10.0.0.5"), {{"pulse_delay_s", "fast"}}),
         "devices.strobe.options.pulse_delay_s 'fast'"},
        {CellDeviceRole::kStrobe, with(entry("gardasoft-serial", "/dev/ttyS0"), {{"events", "perhaps"}}),
         "devices.strobe.options.events 'perhaps' must be true or false"},
        {CellDeviceRole::kStrobe, entry("gardasoft-serial"), "devices.strobe.address must be given"},
        {CellDeviceRole::kRobot, entry("ur"), "devices.robot.address must be given"},
        {CellDeviceRole::kRobot, with(entry("ur", "10.0.0.2"), {{"power_on", "2"}}),
         "devices.robot.options.power_on '2'"},
        {CellDeviceRole::kRobot, with(entry("ur", "10.0.0.2"), {{"max_reconnect_attempts", "-1"}}),
         "devices.robot.options.max_reconnect_attempts '-1'"},
        {CellDeviceRole::kRobot,
         with(entry("ur", "10.0.0.2"), {{"reconnect_initial_delay_s", "2"}, {"reconnect_max_delay_s", "1"}}),
         "devices.robot.options.reconnect_max_delay_s must not be below"},
        {CellDeviceRole::kDepthCamera, with(entry("openni2"), {{"width", "-640"}}),
         "devices.depth_camera.options.width '-640'"},
        {CellDeviceRole::kDepthCamera, with(entry("openni2"), {{"max_depth_m", "far"}}),
         "devices.depth_camera.options.max_depth_m 'far'"},
        {CellDeviceRole::kDepthCamera, with(entry("file", "/tmp/rec"), {{"unit", "inches"}}),
         "devices.depth_camera.options.unit 'inches' unknown (auto, mm, m)"},
        {CellDeviceRole::kDepthCamera, with(entry("file", "/tmp/rec"), {{"intrinsics", "guess"}}),
         "devices.depth_camera.options.intrinsics 'guess' unknown"},
        {CellDeviceRole::kDepthCamera, with(entry("file", "/tmp/rec"), {{"loop", "sometimes"}}),
         "devices.depth_camera.options.loop 'sometimes'"},
        {CellDeviceRole::kDepthCamera, with(entry("file", "/tmp/rec"), {{"frame_rate_hz", "0"}}),
         "devices.depth_camera.options.frame_rate_hz '0'"},
        {CellDeviceRole::kDepthCamera,
         with(entry("file", "/tmp/rec"), {{"intrinsics_file", "/nonexistent/camera_intrinsics.yaml"}}),
         "devices.depth_camera.options.intrinsics_file '/nonexistent/camera_intrinsics.yaml' does not exist"},
        {CellDeviceRole::kDepthCamera, entry("file"), "devices.depth_camera.address must be given"},
    };
    for (const Case& c : cases) {
      const core::CellDescription cell = cellWith(c.role, c.d);
      std::string message;
      switch (c.role) {
        case CellDeviceRole::kRobot:
          message = errorText(makeRobot(cell));
          break;
        case CellDeviceRole::kStrobe:
          message = errorText(makeStrobe(cell));
          break;
        case CellDeviceRole::kDepthCamera:
          message = errorText(makeDepthCamera(cell, {}));
          break;
        case CellDeviceRole::kLineCamera:
          message = errorText(makeLineCamera(cell, {}, nullptr));
          break;
      }
      QVERIFY2(contains(message, c.field), (c.field + " -> " + message).c_str());
    }
    // Out-of-range ports and timeouts in a cell built in code (validation skipped) are refused too.
    core::CellDeviceConfig badPort = entry("ur", "10.0.0.2");
    badPort.ports = {{"rtde", 70000}};
    auto p = makeRobot(cellWith(CellDeviceRole::kRobot, badPort));
    QVERIFY(!p);
    QVERIFY2(contains(p.error().message, "devices.robot.ports.rtde"), p.error().message.c_str());
    core::CellDeviceConfig badTimeout = entry("gardasoft-serial", "/dev/ttyS0");
    badTimeout.timeouts = {{"reply", -1.0}};
    auto t = makeStrobe(cellWith(CellDeviceRole::kStrobe, badTimeout));
    QVERIFY(!t);
    QVERIFY2(contains(t.error().message, "devices.strobe.timeouts.reply"), t.error().message.c_str());
    // buildCellDevices() names the role.
    auto set = buildCellDevices(
        cellWith(CellDeviceRole::kStrobe, with(entry("gardasoft-tcp", "h"), {{"channel", "0"}})));
    QVERIFY(!set);
    QVERIFY2(contains(set.error().toString(), "building devices.strobe"), set.error().toString().c_str());
  }
};

QTEST_GUILESS_MAIN(TstDeviceFactory)
#include "tst_device_factory.moc"
