// specscan-cli devices as a user runs it, with Aravis' loopback camera (arv-fake-gv-camera-0.8) running, and
// with every real driver of a cell file probed against its fake (UR controller + Dashboard on 127.0.0.1, a
// Gardasoft behind a pseudo terminal, a recorded point cloud).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <memory>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "cli_runner.h"
#include "core/cell/cell_description.h"
#include "tests/devices/fake_dashboard.h"
#include "tests/devices/fake_gardasoft.h"
#include "tests/devices/fake_ur_controller.h"

using specscan::tests::FakeDashboard;
using specscan::tests::FakeGardasoft;
using specscan::tests::FakeUrController;
using specscan::tests::runCli;

namespace {

const char* const kSerial = "SPEC02";

QString fakeExecutable() {
  return QStandardPaths::findExecutable("arv-fake-gv-camera-0.8");
}

/// A serial line for the CLI to open: an openpty() pair whose master is relayed to FakeGardasoft over TCP.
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
  std::string path() const { return path_; }

 private:
  int master_ = -1, slave_ = -1, sock_ = -1;
  std::string path_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

QJsonObject deviceEntry(const QJsonObject& o, const QString& role) {
  for (const QJsonValue& v : o["devices"].toArray())
    if (v.toObject()["role"].toString() == role) return v.toObject();
  return {};
}

}  // namespace

class TestCliDevices : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<QProcess> fake_;

  QString writeCell(const QString& fileName, const specscan::core::CellDevices& devices) {
    specscan::core::CellDescription cell;
    cell.simulated = false;
    cell.devices = devices;
    const QString path = dir_.filePath(fileName);
    auto ok = specscan::core::saveCellDescription(cell, path.toStdString());
    return ok ? path : QString();
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    if (fakeExecutable().isEmpty()) return;
    fake_ = std::make_unique<QProcess>();
    fake_->start(fakeExecutable(), {"-i", "127.0.0.1", "-s", kSerial, "-g",
                                    SPECSCAN_TEST_SOURCE_DIR "/devices/data/fake-linescan.xml"});
    QVERIFY(fake_->waitForStarted(5000));
    QTest::qWait(500);
  }
  void cleanupTestCase() {
    if (fake_) {
      fake_->kill();
      fake_->waitForFinished(5000);
    }
  }
  void listsCamerasAndPorts() {
    const auto r = runCli({"devices"}, 60000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("GigE Vision cameras:"));
    QVERIFY(r.out.contains("Serial ports:"));
    if (!fake_) QSKIP("arv-fake-gv-camera-0.8 not installed (package aravis-tools)");
    const auto j = runCli({"devices", "--json"}, 60000);
    QVERIFY2(j.exitCode == 0, j.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(j.out).object();
    QVERIFY(o["serial_ports"].isArray());
    bool seen = false;
    for (const QJsonValue& v : o["gige_cameras"].toArray()) {
      const QJsonObject c = v.toObject();
      if (c["serial"].toString() != kSerial) continue;
      seen = true;
      QCOMPARE(c["vendor"].toString(), QString("Aravis"));
      QCOMPARE(c["address"].toString(), QString("127.0.0.1"));
      QVERIFY(!c["id"].toString().isEmpty());
      QVERIFY(!c["model"].toString().isEmpty());
    }
    QVERIFY2(seen, j.out.constData());
  }
  void probeConfiguredCell() {
    if (!fake_) QSKIP("arv-fake-gv-camera-0.8 not installed (package aravis-tools)");
    specscan::core::CellDevices d;
    d.lineCamera.driver = "aravis";
    d.lineCamera.address = kSerial;
    d.lineCamera.timeouts["connect"] = 5.0;
    const QString cell = writeCell("real-camera.json", d);
    QVERIFY(!cell.isEmpty());
    const auto r = runCli({"devices", "--cell", cell, "--probe", "--json", "--no-discovery"}, 60000);
    QVERIFY2(r.exitCode == 0, (r.out + r.err).constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["probe_failures"].toInt(), 0);
    const QJsonObject cam = deviceEntry(o, "line_camera");
    QCOMPARE(cam["driver"].toString(), QString("aravis"));
    QCOMPARE(cam["address"].toString(), QString(kSerial));
    QVERIFY2(cam["probe"].toObject()["ok"].toBool(), r.out.constData());
    for (const char* role : {"robot", "strobe", "depth_camera"}) {
      const QJsonObject e = deviceEntry(o, role);
      QCOMPARE(e["driver"].toString(), QString("sim"));
      QVERIFY2(e["probe"].toObject()["ok"].toBool(), role);
    }
    // Text form says ok per device.
    const auto t = runCli({"devices", "--cell", cell, "--probe", "--no-discovery"}, 60000);
    QCOMPARE(t.exitCode, 0);
    QVERIFY(t.out.contains("line_camera"));
    QVERIFY(t.out.contains("ok ("));
  }
  void probeFailuresNamed() {
    specscan::core::CellDevices d;
    d.lineCamera.driver = "aravis";
    d.lineCamera.address = "NoSuchCamera-42";
    d.robot.driver = "ur";
    d.robot.address = "192.0.2.1";  // TEST-NET-1: never answers
    d.robot.timeouts["connect"] = 0.5;
    d.robot.options["max_reconnect_attempts"] = "1";
    const QString cell = writeCell("missing.json", d);
    QVERIFY(!cell.isEmpty());
    const auto r = runCli({"devices", "--cell", cell, "--probe", "--json", "--no-discovery"}, 60000);
    QCOMPARE(r.exitCode, 1);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["probe_failures"].toInt(), 2);
    const QJsonObject cam = deviceEntry(o, "line_camera")["probe"].toObject();
    QVERIFY(!cam["ok"].toBool());
    QVERIFY2(cam["error"].toString().contains("NoSuchCamera-42"), r.out.constData());
    const QJsonObject robot = deviceEntry(o, "robot");
    QVERIFY(robot["available"].toBool());
    const QString robotError = robot["probe"].toObject()["error"].toString();
    QVERIFY2(!robotError.isEmpty() && !robotError.contains("not available"), r.out.constData());
    QVERIFY(deviceEntry(o, "strobe")["probe"].toObject()["ok"].toBool());
  }
  void probeEveryRealDriver() {
    FakeUrController ur;
    QVERIFY2(ur.start(), ur.lastError().c_str());
    FakeDashboard dashboard;
    QVERIFY2(dashboard.start(), dashboard.lastError().c_str());
    FakeGardasoft strobe;
    PtyToFake serial(strobe.port());
    QVERIFY(serial.ok());
    specscan::core::CellDevices d;
    d.robot.driver = "ur";
    d.robot.address = "127.0.0.1";
    d.robot.ports = {
        {"rtde", ur.rtdePort()}, {"secondary", ur.secondaryPort()}, {"dashboard", dashboard.port()}};
    d.robot.timeouts = {{"connect", 1.0}};
    d.strobe.driver = "gardasoft-serial";
    d.strobe.address = serial.path();
    d.strobe.timeouts = {{"reply", 0.5}};
    const QString pcd = SPECSCAN_SHARED_DATA_DIR "/depth/pcl_test/test/table_scene_mug_stereo_textured.pcd";
    const bool havePcd = QFileInfo::exists(pcd);
    if (havePcd) {
      d.depthCamera.driver = "file";
      d.depthCamera.address = pcd.toStdString();
    }
    const QString cell = writeCell("real-drivers.json", d);
    QVERIFY(!cell.isEmpty());
    const auto r = runCli({"devices", "--cell", cell, "--probe", "--json", "--no-discovery"}, 60000);
    QVERIFY2(r.exitCode == 0, (r.out + r.err).constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["probe_failures"].toInt(), 0);
    for (const char* role : {"robot", "strobe", "depth_camera"}) {
      const QJsonObject e = deviceEntry(o, role);
      QVERIFY2(e["available"].toBool(), role);
      QVERIFY2(e["probe"].toObject()["ok"].toBool(), r.out.constData());
    }
    QCOMPARE(deviceEntry(o, "strobe")["driver"].toString(), QString("gardasoft-serial"));
    QVERIFY(ur.scriptsReceived() >= 1);
    QVERIFY(!strobe.received().empty());
    if (havePcd)
      QCOMPARE(deviceEntry(o, "depth_camera")["probe"].toObject()["detail"].toString(),
               QString("frame 640 x 480"));

    // A serial port that is not there and a recording that is not there: each failure names its path.
    d = {};
    d.strobe.driver = "gardasoft-serial";
    d.strobe.address = "/dev/ttyUSB-specscan-absent";
    d.depthCamera.driver = "file";
    d.depthCamera.address = dir_.filePath("no-recording").toStdString();
    const QString bad = writeCell("absent-drivers.json", d);
    const auto f = runCli({"devices", "--cell", bad, "--probe", "--no-discovery"}, 60000);
    QCOMPARE(f.exitCode, 1);
    QVERIFY2(f.out.contains("/dev/ttyUSB-specscan-absent") && f.out.contains("does not exist"),
             f.out.constData());
    QVERIFY2(f.out.contains("no-recording"), f.out.constData());
  }
  void badArguments() {
    auto r = runCli({"devices", "--probe"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.startsWith("specscan-cli: error: "));
    r = runCli({"devices", "--cell", dir_.filePath("absent.json")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("not found"));
    QFile f(dir_.filePath("bad-driver.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(
                                                   specscan::core::toJson(specscan::core::CellDescription{})))
                           .object();
    root["devices"] = QJsonObject{{"line_camera", QJsonObject{{"driver", "gige"}}}};
    f.write(QJsonDocument(root).toJson());
    f.close();
    r = runCli({"devices", "--cell", f.fileName(), "--no-discovery"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("devices.line_camera.driver 'gige' unknown (aravis, sim)"), r.err.constData());
    r = runCli({"devices", "extra"});
    QCOMPARE(r.exitCode, 2);
  }
};

QTEST_GUILESS_MAIN(TestCliDevices)
#include "tst_cli_devices.moc"
