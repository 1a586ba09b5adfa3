// AravisLineCamera against Aravis' loopback GigE Vision camera (arv-fake-gv-camera-0.8) with a GenICam
// description that adds a line rate and a LineStart trigger (tests/devices/data/fake-linescan.xml), and the
// pixel unpacking on crafted buffers.
#include <QProcess>
#include <QStandardPaths>
#include <QtTest>

#include <chrono>
#include <memory>
#include <thread>

#include "devices/linescan/aravis_line_camera.h"

using namespace specscan;
using namespace specscan::devices;

namespace {

const char* const kSerial = "SPEC01";
const char* const kXml = SPECSCAN_TEST_SOURCE_DIR "/devices/data/fake-linescan.xml";

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// arv-fake-gv-camera-0.8 on 127.0.0.1 as a child process.
class FakeCamera {
 public:
  static QString executable() { return QStandardPaths::findExecutable("arv-fake-gv-camera-0.8"); }

  bool start(const QStringList& extra = {}) {
    process_ = std::make_unique<QProcess>();
    // Its own log (GLib criticals about the frames it drops on purpose with -r) is not ours to show.
    process_->setStandardOutputFile(QProcess::nullDevice());
    process_->setStandardErrorFile(QProcess::nullDevice());
    process_->start(executable(), QStringList{"-i", "127.0.0.1", "-s", kSerial, "-g", kXml} + extra);
    if (!process_->waitForStarted(5000)) return false;
    // Ready once discovery sees it (bounded).
    const auto t0 = std::chrono::steady_clock::now();
    while (secondsSince(t0) < 8.0) {
      for (const GigeCameraInfo& c : discoverGigeCameras()) {
        if (c.serial == kSerial) return true;
      }
      if (process_->state() != QProcess::Running) return false;
    }
    return false;
  }
  void kill() {
    if (!process_) return;
    process_->kill();
    process_->waitForFinished(5000);
    process_.reset();
  }
  ~FakeCamera() { kill(); }

 private:
  std::unique_ptr<QProcess> process_;
};

AravisCameraOptions options() {
  AravisCameraOptions o;
  o.address = kSerial;
  o.frameTimeoutS = 1.0;
  o.lineTriggerSource = "Line0";
  return o;
}

LineCameraConfig lineConfig() {
  LineCameraConfig c;
  c.widthPx = 1024;
  c.offsetXPx = 256;
  c.linesPerFrame = 64;
  c.pixelFormat = LinePixelFormat::kMono8;
  c.exposureS = 20e-6;
  c.lineRateHz = 16000;  // 250 frames/s on the fake
  return c;
}

}  // namespace

class TestAravisLineCamera : public QObject {
  Q_OBJECT

  bool haveFake() const { return !FakeCamera::executable().isEmpty(); }

 private slots:
  void unpackMono12Packed() {
    // P0 = 0xABC, P1 = 0x123, P2 = 0xFFF (odd count: last pixel in 2 bytes).
    const uint8_t packed[] = {0xAB, 0x3C, 0x12, 0xFF, 0x0F};
    uint16_t out[3] = {0, 0, 0};
    QVERIFY(devices::unpackMono12Packed(packed, sizeof(packed), out, 3));
    QCOMPARE(out[0], uint16_t(0xABC));
    QCOMPARE(out[1], uint16_t(0x123));
    QCOMPARE(out[2], uint16_t(0xFFF));
    // Too short: refused, nothing written.
    uint16_t guard[4] = {7, 7, 7, 7};
    QVERIFY(!devices::unpackMono12Packed(packed, 4, guard, 4));
    QCOMPARE(guard[0], uint16_t(7));
    QVERIFY(devices::unpackMono12Packed(packed, 0, guard, 0));
  }
  void unpackMono16() {
    const uint8_t le[] = {0x34, 0xF2, 0xFF, 0xFF};
    uint16_t out[2];
    QVERIFY(unpackMono16Le(le, 4, out, 2, 12));
    QCOMPARE(out[0], uint16_t(0x234));
    QCOMPARE(out[1], uint16_t(0xFFF));
    QVERIFY(unpackMono16Le(le, 4, out, 2, 16));
    QCOMPARE(out[0], uint16_t(0xF234));
    QVERIFY(!unpackMono16Le(le, 3, out, 2, 12));
  }
  void notFound() {
    AravisCameraOptions o;
    o.address = "NoSuchCamera-999";
    AravisLineCamera cam(o);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = cam.connect();
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kNotFound);
    QVERIFY2(r.error().message.find("NoSuchCamera-999") != std::string::npos, r.error().message.c_str());
    QVERIFY(secondsSince(t0) < 15.0);
    QVERIFY(cam.status().state != ConnectionState::kConnected);
    QVERIFY(!cam.start());  // not connected: an error, no crash
    QCOMPARE(cam.popFrame(0.05).error().code, core::ErrorCode::kTimeout);
  }
  void discoverOpenAcquire() {
    if (!haveFake()) QSKIP("arv-fake-gv-camera-0.8 not installed (package aravis-tools)");
    FakeCamera fake;
    QVERIFY(fake.start());
    bool seen = false;
    for (const GigeCameraInfo& c : discoverGigeCameras()) {
      if (c.serial != kSerial) continue;
      seen = true;
      QCOMPARE(QString::fromStdString(c.vendor), QString("Aravis"));
      QCOMPARE(QString::fromStdString(c.address), QString("127.0.0.1"));
      QVERIFY(!c.id.empty());
    }
    QVERIFY(seen);

    // Open by IP address, then by serial.
    {
      AravisCameraOptions o = options();
      o.address = "127.0.0.1";
      AravisLineCamera byIp(o);
      auto ok = byIp.connect();
      QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
      QCOMPARE(QString::fromStdString(byIp.cameraInfo().serial), QString(kSerial));
      byIp.disconnect();
      QCOMPARE(byIp.status().state, ConnectionState::kDisconnected);
    }
    AravisLineCamera cam(options());
    auto ok = cam.connect();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QCOMPARE(cam.status().state, ConnectionState::kConnected);
    const AravisFeatureMap fm = cam.features();
    QCOMPARE(QString::fromStdString(fm.lineRateFeature), QString("AcquisitionLineRate"));
    QCOMPARE(QString::fromStdString(fm.exposureFeature), QString("ExposureTimeAbs"));
    QVERIFY(fm.lineStartTrigger);
    const LineCameraLimits lim = cam.limits();
    QCOMPARE(lim.sensorWidthPx, 2048);
    QCOMPARE(lim.maxLinesPerFrame, 2048);
    QCOMPARE(lim.widthIncrementPx, 1);
    QCOMPARE(lim.minExposureS, 10e-6);

    // Bad settings: clear errors, camera stays usable.
    LineCameraConfig bad = lineConfig();
    bad.widthPx = 4096;
    auto r = cam.configure(bad);
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kInvalidArgument);
    bad = lineConfig();
    bad.lineRateHz = 1e6;  // above 1000 frames/s x 64 lines
    r = cam.configure(bad);
    QVERIFY(!r);
    QVERIFY2(r.error().message.find("line rate") != std::string::npos, r.error().message.c_str());

    const LineCameraConfig cfg = lineConfig();
    ok = cam.configure(cfg);
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    ok = cam.start();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QVERIFY(cam.isAcquiring());
    QVERIFY(!cam.configure(cfg));  // not while acquiring
    QVERIFY(!cam.start());         // already acquiring
    const int n = 20;
    uint64_t lastId = 0;
    for (int i = 0; i < n; ++i) {
      auto f = cam.popFrame(3.0);
      QVERIFY2(f, f ? "" : f.error().toString().c_str());
      QCOMPARE(f->width, cfg.widthPx);
      QCOMPARE(f->lines, cfg.linesPerFrame);
      QCOMPARE(f->offsetX, cfg.offsetXPx);
      QCOMPARE(f->pixelFormat, LinePixelFormat::kMono8);
      QCOMPARE(f->data.size(), size_t(cfg.widthPx) * cfg.linesPerFrame);
      QVERIFY(!f->simulated);
      QVERIFY(std::abs(f->lineRateHz - cfg.lineRateHz) < 1.0);
      if (i > 0) QVERIFY(f->id > lastId);
      lastId = f->id;
    }
    cam.stop();
    QVERIFY(!cam.isAcquiring());
    const LineCameraStats s = cam.stats();
    QVERIFY(s.frames >= uint64_t(n));
    QCOMPARE(s.lines, s.frames * uint64_t(cfg.linesPerFrame));

    // Content: the fake's brightness is 1 + log10(exposure / 10 ms), so image at 10 ms (100 lines/s). Its
    // diagonal ramp depends on x + y only.
    LineCameraConfig slow = cfg;
    slow.linesPerFrame = 16;
    slow.lineRateHz = 100;
    slow.exposureS = 9.9e-3;
    ok = cam.configure(slow);
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QVERIFY(cam.start());
    int checked = 0;
    for (int i = 0; i < 6 && checked < 2; ++i) {
      auto f = cam.popFrame(3.0);
      QVERIFY2(f, f ? "" : f.error().toString().c_str());
      QCOMPARE(f->lines, slow.linesPerFrame);
      if (f->incomplete) continue;
      int differing = 0;
      for (int y = 0; y + 1 < f->lines; ++y)
        for (int x = 0; x + 1 < f->width; ++x) {
          if (f->at(y + 1, x) != f->at(y, x + 1)) QFAIL("pixel values do not follow the fake's ramp");
          differing += f->at(y, x) != f->at(y, x + 1);
        }
      QVERIFY(differing > f->lines * f->width / 2);
      ++checked;
    }
    QVERIFY(checked > 0);
    cam.stop();

    // Mono12 maps to the fake's Mono16, delivered as 0..4095.
    LineCameraConfig c12 = cfg;
    c12.pixelFormat = LinePixelFormat::kMono12;
    ok = cam.configure(c12);
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QVERIFY(cam.start());
    auto f = cam.popFrame(3.0);
    QVERIFY2(f, f ? "" : f.error().toString().c_str());
    QCOMPARE(f->pixelFormat, LinePixelFormat::kMono12);
    for (uint16_t v : f->data) QVERIFY(v <= 4095);
    cam.stop();

    // LineStart trigger: a source the camera lacks is refused; its own source is accepted.
    LineCameraConfig trig = cfg;
    trig.triggerMode = LineTriggerMode::kLineStart;
    ok = cam.configure(trig);
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    AravisCameraOptions wrongSource = options();
    wrongSource.lineTriggerSource = "ShaftEncoderModuleOut";
    cam.disconnect();
    AravisLineCamera cam2(wrongSource);
    QVERIFY(cam2.connect());
    r = cam2.configure(trig);
    QVERIFY(!r);
    QVERIFY2(r.error().message.find("ShaftEncoderModuleOut") != std::string::npos, r.error().message.c_str());
  }
  void packetLoss() {
    if (!haveFake()) QSKIP("arv-fake-gv-camera-0.8 not installed (package aravis-tools)");
    FakeCamera fake;
    QVERIFY(fake.start({"-r", "50"}));  // 5 % of the stream packets lost
    AravisLineCamera cam(options());
    QVERIFY(cam.connect());
    LineCameraConfig cfg = lineConfig();
    cfg.widthPx = 2048;
    cfg.offsetXPx = 0;
    QVERIFY(cam.configure(cfg));
    QVERIFY(cam.start());
    int got = 0, incomplete = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (secondsSince(t0) < 3.0) {
      auto f = cam.popFrame(0.5);
      if (!f) continue;
      ++got;
      QCOMPARE(f->data.size(), size_t(cfg.widthPx) * cfg.linesPerFrame);
      if (f->incomplete) {
        ++incomplete;
        QVERIFY(f->missingLines >= 0 && f->missingLines <= f->lines);
      } else {
        QCOMPARE(f->missingLines, 0);
      }
    }
    cam.stop();
    const LineCameraStats s = cam.stats();
    qInfo(
        "packet loss 5 %%: %d frames popped, %d incomplete; stats frames %llu incomplete %llu missing %llu "
        "resent %llu dropped %llu",
        got, incomplete, static_cast<unsigned long long>(s.frames),
        static_cast<unsigned long long>(s.incompleteFrames),
        static_cast<unsigned long long>(s.missingPackets), static_cast<unsigned long long>(s.resentPackets),
        static_cast<unsigned long long>(s.droppedFrames));
    QVERIFY(got > 0);
    QVERIFY(s.missingPackets + s.resentPackets > 0);
    QVERIFY(s.incompleteFrames <= s.frames);
  }
  void cameraLostAndReconnect() {
    if (!haveFake()) QSKIP("arv-fake-gv-camera-0.8 not installed (package aravis-tools)");
    FakeCamera fake;
    QVERIFY(fake.start());
    AravisLineCamera cam(options());
    QVERIFY(cam.connect());
    QVERIFY(cam.configure(lineConfig()));
    QVERIFY(cam.start());
    QVERIFY(cam.popFrame(3.0));
    fake.kill();
    // Drain; then a clear device error (not a silent timeout) within a bounded time.
    const auto t0 = std::chrono::steady_clock::now();
    core::Result<LineFrame> f = core::Error(core::ErrorCode::kTimeout, "");
    while (secondsSince(t0) < 20.0) {
      f = cam.popFrame(0.5);
      if (!f && f.error().code == core::ErrorCode::kDeviceError) break;
    }
    QVERIFY(!f);
    QCOMPARE(f.error().code, core::ErrorCode::kDeviceError);
    qInfo("camera lost detected after %.1f s: %s", secondsSince(t0), f.error().message.c_str());
    const DeviceStatus st = cam.status();
    QCOMPARE(st.state, ConnectionState::kFault);
    QVERIFY(!st.reason.empty());
    QVERIFY(!st.nextStep.empty());
    QVERIFY(!cam.isAcquiring());
    cam.stop();  // harmless after a fault
    // Restart the camera: start() reconnects and streams again.
    QVERIFY(fake.start());
    auto ok = cam.start();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QCOMPARE(cam.status().state, ConnectionState::kConnected);
    QVERIFY(cam.isAcquiring());
    auto again = cam.popFrame(3.0);
    QVERIFY2(again, again ? "" : again.error().toString().c_str());
    QCOMPARE(again->lines, lineConfig().linesPerFrame);
    cam.stop();
    cam.disconnect();
  }
};

QTEST_GUILESS_MAIN(TestAravisLineCamera)
#include "tst_aravis_line_camera.moc"
