// The Gardasoft RS-232 transport (devices/strobe/gardasoft_serial_transport.h) under GardasoftStrobe, against
// a pseudo terminal made with openpty(): the transport opens the slave by its path as it would /dev/ttyUSB0;
// a bridge thread relays the master side to the protocol fake (tests/devices/fake_gardasoft) over 127.0.0.1,
// so the fake's command handling, error replies and scripted misbehaviour serve the serial link unchanged.
// Closing the master is the cable pulled / USB adapter unplugged.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>
#include <QTemporaryDir>
#include <QTemporaryFile>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "devices/strobe/gardasoft_protocol.h"
#include "devices/strobe/gardasoft_serial_transport.h"
#include "devices/strobe/gardasoft_strobe.h"
#include "tests/devices/fake_gardasoft.h"

using namespace specscan;
using namespace specscan::devices;
namespace gs = specscan::devices::gardasoft;
using specscan::tests::FakeGardasoft;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string text(const core::Result<void>& r) {
  return r ? std::string() : r.error().toString();
}

/// A pseudo-terminal pair whose master end is relayed, byte for byte, to a TCP connection to the fake
/// controller. The test keeps one descriptor of the slave open, so the slave's path stays valid while the
/// transport opens and closes it.
class PtyBridge {
 public:
  explicit PtyBridge(int fakePort) {
    char name[128] = {0};
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) return;
    path_ = name;
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    sock_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(fakePort));
    if (::connect(sock_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) return;
    ok_ = true;
    thread_ = std::thread([this] { relay(); });
  }
  ~PtyBridge() {
    unplug();
    if (slave_ >= 0) ::close(slave_);
  }
  bool ok() const { return ok_; }
  const std::string& path() const { return path_; }
  int slaveFd() const { return slave_; }
  /// Pulls the cable: stops relaying and closes the master; the slave hangs up.
  void unplug() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (master_ >= 0) ::close(master_);
    master_ = -1;
    if (sock_ >= 0) ::close(sock_);
    sock_ = -1;
  }

 private:
  void relay() {
    char buf[512];
    while (!stop_) {
      pollfd p[2] = {{master_, POLLIN, 0}, {sock_, POLLIN, 0}};
      if (::poll(p, 2, 10) <= 0) continue;
      if (p[0].revents & POLLIN) {
        const ssize_t n = ::read(master_, buf, sizeof(buf));
        if (n > 0) (void)::send(sock_, buf, static_cast<size_t>(n), MSG_NOSIGNAL);
      }
      if (p[1].revents & (POLLIN | POLLHUP)) {
        const ssize_t n = ::recv(sock_, buf, sizeof(buf), 0);
        if (n <= 0) {  // the fake closed its end: the controller went away mid-session
          ::close(master_);
          master_ = -1;
          return;
        }
        (void)::write(master_, buf, static_cast<size_t>(n));
      }
      // The transport closed the slave (only the test's descriptor is left): nothing to relay, no spin.
      if ((p[0].revents & POLLHUP) && !(p[0].revents & POLLIN))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  int master_ = -1;
  int slave_ = -1;
  int sock_ = -1;
  bool ok_ = false;
  std::string path_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

GardasoftOptions serialOptions(const std::string& path) {
  GardasoftOptions o;
  o.host = path;
  o.replyTimeoutS = 0.3;
  o.connectTimeoutS = 1.0;
  return o;
}

std::unique_ptr<GardasoftStrobe> strobeOn(const std::string& path, GardasoftOptions o) {
  return std::make_unique<GardasoftStrobe>(std::move(o), makeGardasoftSerialTransport(path));
}

}  // namespace

class TstGardasoftSerial : public QObject {
  Q_OBJECT
 private slots:
  void lineSettings() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    termios before{};
    QCOMPARE(::tcgetattr(pty.slaveFd(), &before), 0);
    auto transport = makeGardasoftSerialTransport(pty.path());
    QVERIFY(!transport->isOpen());
    QVERIFY(QString::fromStdString(transport->describe()).contains(QString::fromStdString(pty.path())));
    QVERIFY(QString::fromStdString(transport->describe()).contains("115200 8N1"));
    auto notOpen = transport->transact("VR", 0.2);
    QVERIFY(!notOpen);
    QCOMPARE(notOpen.error().code, core::ErrorCode::kDeviceError);

    auto ok = transport->open(1.0);
    QVERIFY2(ok, text(ok).c_str());
    QVERIFY(transport->isOpen());
    termios t{};
    QCOMPARE(::tcgetattr(pty.slaveFd(), &t), 0);
    QCOMPARE(::cfgetospeed(&t), speed_t(B115200));
    QCOMPARE(::cfgetispeed(&t), speed_t(B115200));
    QCOMPARE(t.c_cflag & CSIZE, tcflag_t(CS8));
    QCOMPARE(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), tcflag_t(0));
    QCOMPARE(t.c_iflag & (IXON | IXOFF), tcflag_t(0));
    QCOMPARE(t.c_lflag & (ICANON | ECHO), tcflag_t(0));

    auto vr = transport->transact("VR", 1.0);
    QVERIFY2(vr, vr ? "" : vr.error().toString().c_str());
    QCOMPARE(*vr, std::string("VR\n\rRT420-20 (HW02) V031\n\r>"));
    QCOMPARE(fake.received().back(), std::string("VR"));

    transport->close();
    QVERIFY(!transport->isOpen());
    QCOMPARE(::tcgetattr(pty.slaveFd(), &t), 0);
    QCOMPARE(::cfgetospeed(&t), ::cfgetospeed(&before));  // the line settings found at open() are back
  }

  void connectAndConfigure() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    auto ok = strobe->connect();
    QVERIFY2(ok, text(ok).c_str());
    QCOMPARE(strobe->status().state, ConnectionState::kConnected);
    QCOMPARE(strobe->version().model, std::string("RT420-20"));
    StrobeConfig cfg;
    cfg.mode = StrobeMode::kPulse;
    cfg.pulseWidthS = 50e-6;
    cfg.brightnessPercent = 80.0;
    cfg.triggerSource = StrobeTriggerSource::kSoftware;
    QVERIFY(strobe->configure(cfg).ok());
    auto on = strobe->setEnabled(true);
    QVERIFY2(on, text(on).c_str());
    QVERIFY(strobe->health().lit);
    const auto rx = fake.received();
    QVERIFY(std::find(rx.begin(), rx.end(), std::string("RT1,0.05,0.02,80")) != rx.end());
    QVERIFY(strobe->trigger(0.0).ok());
    QCOMPARE(fake.triggers(), 1);
    auto st = strobe->pollStatus();
    QVERIFY2(st, st ? "" : st.error().toString().c_str());
    QVERIFY(strobe->setEnabled(false).ok());
    QCOMPARE(fake.received().back(), std::string("RS1,0"));
    strobe->disconnect();
    QCOMPARE(strobe->status().state, ConnectionState::kDisconnected);
    QVERIFY(strobe->connect().ok());  // reopening the same port works
  }

  void err5IsWarning() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    GardasoftOptions o = serialOptions(pty.path());
    o.pulseDelayS = 0.0;  // the fake clamps it to 0.02 ms with Err 5
    auto strobe = strobeOn(pty.path(), o);
    QVERIFY(strobe->connect().ok());
    StrobeConfig cfg;
    cfg.mode = StrobeMode::kPulse;
    QVERIFY(strobe->configure(cfg).ok());
    auto r = strobe->setEnabled(true);
    QVERIFY2(r, text(r).c_str());
    QCOMPARE(strobe->status().state, ConnectionState::kConnected);
    QCOMPARE(strobe->health().warnings.size(), std::size_t(1));
    QVERIFY(QString::fromStdString(strobe->health().warnings[0]).contains("value clamped"));
    QVERIFY(strobe->health().errors.empty());
  }

  void everyErrorReply() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    for (int code : {1, 2, 3, 4, 5, 8, 9, 12, 19, 20, 21, 22, 23, 27, 40, 41, 44, 45, 46, 47, 99}) {
      auto c = strobe->connect();
      QVERIFY2(c, text(c).c_str());
      fake.script("RS1,", FakeGardasoft::Action::kErr, code);
      auto r = strobe->setEnabled(true);
      const gs::ErrorInfo info = gs::errorInfo(code);
      const QByteArray tag = QByteArray("Err ") + QByteArray::number(code);
      switch (info.severity) {
        case gs::ErrorSeverity::kWarning:
          QVERIFY2(r.ok(), tag);
          QCOMPARE(strobe->status().state, ConnectionState::kConnected);
          QVERIFY2(!strobe->health().warnings.empty(), tag);
          break;
        case gs::ErrorSeverity::kRejected:
          QVERIFY2(!r.ok(), tag);
          QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
          QVERIFY2(QString::fromStdString(r.error().toString()).contains("serial"), tag);
          QCOMPARE(strobe->status().state, ConnectionState::kConnected);
          break;
        case gs::ErrorSeverity::kError:
        case gs::ErrorSeverity::kFatal:
          QVERIFY2(!r.ok(), tag);
          QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
          QCOMPARE(strobe->status().state, ConnectionState::kFault);
          QCOMPARE(strobe->status().reason, info.meaning);
          QVERIFY2(!strobe->health().errors.empty(), tag);
          break;
      }
    }
  }

  void eventsBetweenCommands() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    QVERIFY(strobe->connect().ok());
    fake.sendEvent(1, 131);  // arrives on the line while no command is in flight
    QTest::qWait(100);
    QVERIFY(!strobe->pollStatus().ok());
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
    QVERIFY(QString::fromStdString(strobe->status().reason).contains("over-current"));
    QCOMPARE(strobe->takeEvents().size(), std::size_t(1));
  }

  void silenceTimesOut() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    QVERIFY(strobe->connect().ok());
    fake.script("ST", FakeGardasoft::Action::kSilent);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = strobe->pollStatus();
    const double dt = secondsSince(t0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kTimeout);
    QVERIFY2(dt >= 0.25 && dt < 0.3 + 0.4, QByteArray::number(dt));
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
    QVERIFY(QString::fromStdString(strobe->status().reason).contains("stopped answering"));
    auto again = strobe->connect();  // the controller answers again: a fresh open works
    QVERIFY2(again, text(again).c_str());
    QVERIFY(strobe->pollStatus().ok());
  }

  void unpluggedMidSession() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    QVERIFY(strobe->connect().ok());
    pty.unplug();
    const auto t0 = std::chrono::steady_clock::now();
    auto r = strobe->setEnabled(true);
    QVERIFY(secondsSince(t0) < 0.25);  // a hang-up is seen at once, not after the reply timeout
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QVERIFY2(QString::fromStdString(r.error().message).contains("lost"), r.error().toString().c_str());
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
    QVERIFY(!strobe->status().nextStep.empty());
    auto again = strobe->connect();  // the adapter is still gone
    QVERIFY(!again.ok());
    QVERIFY2(QString::fromStdString(again.error().toString()).contains(QString::fromStdString(pty.path())),
             again.error().toString().c_str());
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
  }

  void controllerGoneMidReply() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    QVERIFY(strobe->connect().ok());
    fake.script("RS1,", FakeGardasoft::Action::kDisconnectMidReply);  // half an echo, then the line drops
    auto r = strobe->setEnabled(true);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
  }

  void garbageAndOverlong() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto strobe = strobeOn(pty.path(), serialOptions(pty.path()));
    QVERIFY(strobe->connect().ok());
    fake.script("ST", FakeGardasoft::Action::kRaw, 0, std::string(3000, 'x'));
    auto r = strobe->pollStatus();
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kCorruptData);
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
    QTest::qWait(50);
    auto again = strobe->connect();  // the open flushes what is left on the line
    QVERIFY2(again, text(again).c_str());
    QVERIFY(strobe->pollStatus().ok());
  }

  void missingPort() {
    const std::string path = "/dev/ttyUSB-specscan-absent-42";
    auto transport = makeGardasoftSerialTransport(path);
    auto r = transport->open(1.0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kNotFound);
    QVERIFY(QString::fromStdString(r.error().message).contains(QString::fromStdString(path)));
    QVERIFY(QString::fromStdString(r.error().message).contains("does not exist"));
    auto strobe = strobeOn(path, serialOptions(path));
    auto c = strobe->connect();
    QVERIFY(!c.ok());
    QCOMPARE(c.error().code, core::ErrorCode::kNotFound);
    QCOMPARE(strobe->status().state, ConnectionState::kFault);
    QVERIFY(!strobe->status().reason.empty());
    auto empty = makeGardasoftSerialTransport("")->open(1.0);
    QVERIFY(!empty.ok());
    QCOMPARE(empty.error().code, core::ErrorCode::kInvalidArgument);
  }

  void notATerminal() {
    QTemporaryFile file;
    QVERIFY(file.open());
    file.write("VR\r");
    file.flush();
    auto r = makeGardasoftSerialTransport(file.fileName().toStdString())->open(1.0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QVERIFY2(
        QString::fromStdString(r.error().message).contains("is not a serial port (it is a regular file)"),
        r.error().toString().c_str());
    QTemporaryDir dir;
    auto d = makeGardasoftSerialTransport(dir.path().toStdString())->open(1.0);
    QVERIFY(!d.ok());
    QVERIFY(QString::fromStdString(d.error().message).contains("folder"));
    auto null = makeGardasoftSerialTransport("/dev/null")->open(1.0);  // a character device, not a tty
    QVERIFY(!null.ok());
    QCOMPARE(null.error().code, core::ErrorCode::kDeviceError);
    QVERIFY2(QString::fromStdString(null.error().message).contains("not a terminal"),
             null.error().toString().c_str());
  }

  void permissionDenied() {
    // Needs a user that may not open the port: run as root, drop to "nobody" in a child process.
    if (::geteuid() != 0) QSKIP("needs root to switch to an unprivileged user");
    int master = -1, slave = -1;
    char name[128] = {0};
    QCOMPARE(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    QCOMPARE(::chmod(name, 0600), 0);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
      auto r = makeGardasoftSerialTransport(name)->open(1.0);
      const bool clear = !r.ok() && r.error().code == core::ErrorCode::kDeviceError &&
                         r.error().message.find("permission denied") != std::string::npos &&
                         r.error().message.find("dialout") != std::string::npos;
      ::_exit(clear ? 0 : 1);
    }
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    ::close(slave);
    ::close(master);
    QVERIFY(WIFEXITED(status));
    if (WEXITSTATUS(status) == 3) QSKIP("cannot switch to user nobody here");
    QCOMPARE(WEXITSTATUS(status), 0);
  }

  void busyPort() {
    FakeGardasoft fake;
    PtyBridge pty(fake.port());
    QVERIFY(pty.ok());
    auto first = makeGardasoftSerialTransport(pty.path());
    QVERIFY(first->open(1.0).ok());
    auto second = makeGardasoftSerialTransport(pty.path());
    auto r = second->open(1.0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
    QVERIFY2(QString::fromStdString(r.error().message).contains("busy"), r.error().toString().c_str());
    first->close();
    auto now = second->open(1.0);  // free again once the first one closed
    QVERIFY2(now, text(now).c_str());
    auto vr = second->transact("VR", 1.0);
    QVERIFY(vr.ok());
  }
};

QTEST_GUILESS_MAIN(TstGardasoftSerial)
#include "tst_gardasoft_serial.moc"
