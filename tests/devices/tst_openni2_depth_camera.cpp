// The OpenNI2 depth camera driver against OpenNI2's built-in Dummy device (Debian's libopenni2-0 ships
// Drivers/libDummyDevice.so: a 320 x 240, 30 fps, 1 mm depth stream), and its errors without a device.
#include <QFileInfo>
#include <QtTest>
#include <cmath>

#include "devices/depth/openni2_depth_camera.h"

using namespace specscan;
using namespace specscan::devices;

namespace {

bool dummyDriverInstalled() {
  for (const char* dir : {"/usr/lib/x86_64-linux-gnu/OpenNI2/Drivers", "/usr/lib/OpenNI2/Drivers"})
    if (QFileInfo::exists(QString(dir) + "/libDummyDevice.so")) return true;
  return false;
}

std::unique_ptr<OpenNI2DepthCamera> make(const OpenNI2DepthCameraConfig& config) {
  auto cam = OpenNI2DepthCamera::create(config);
  if (!cam) qFatal("create failed: %s", cam.error().toString().c_str());
  return std::move(*cam);
}

}  // namespace

class TestOpenNI2DepthCamera : public QObject {
  Q_OBJECT
 private slots:
  void dummyDeviceStreamsDepth() {
    if (!dummyDriverInstalled()) QSKIP("OpenNI2's Dummy driver is not installed");
    OpenNI2DepthCameraConfig config;
    config.uri = "Dummy";
    auto cam = make(config);
    QCOMPARE(cam->driver(), std::string("openni2"));
    QVERIFY(!cam->isSimulated());
    QCOMPARE(cam->status().state, ConnectionState::kDisconnected);
    auto ok = cam->connect();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QCOMPARE(cam->status().state, ConnectionState::kConnected);
    QCOMPARE(cam->uri(), std::string("Dummy"));
    const DepthIntrinsics k = cam->intrinsics();
    QCOMPARE(k.width, 320);
    QCOMPARE(k.height, 240);
    // The Dummy device reports no field of view: the Astra S focal length scaled to 320 x 240.
    QVERIFY(std::abs(k.fx - astraSIntrinsics().fx / 2) < 1e-9);
    QCOMPARE(k.cx, 159.5);
    QVERIFY(validateIntrinsics(k));
    double last = -1;
    for (int i = 0; i < 3; ++i) {
      auto frame = cam->capture(2.0);
      QVERIFY2(frame, frame ? "" : frame.error().toString().c_str());
      QCOMPARE(frame->width, 320);
      QCOMPARE(frame->height, 240);
      QCOMPARE(frame->depthM.size(), size_t(320 * 240));
      QVERIFY(frame->time > last);  // device timestamps in seconds, increasing
      last = frame->time;
      for (float z : frame->depthM) QVERIFY(z == kNoDepth || (z > 0 && z < 70.0f));  // uint16 mm -> m
    }
    QVERIFY(!cam->capture(0.0));
    cam->disconnect();
    QCOMPARE(cam->status().state, ConnectionState::kDisconnected);
    auto after = cam->capture(1.0);
    QVERIFY(!after);
    QCOMPARE(after.error().code, core::ErrorCode::kDeviceError);
    cam->disconnect();  // idempotent
    // Reconnecting works (OpenNI2 stays initialised).
    QVERIFY(cam->connect());
    QVERIFY(cam->capture(2.0));
  }

  void modeSelection() {
    if (!dummyDriverInstalled()) QSKIP("OpenNI2's Dummy driver is not installed");
    OpenNI2DepthCameraConfig config;
    config.uri = "Dummy";
    config.width = 320;
    config.height = 240;
    config.fps = 30;
    auto cam = make(config);
    auto ok = cam->connect();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    config.width = 1920;
    config.height = 1080;
    auto wrong = make(config);
    auto r = wrong->connect();
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kInvalidArgument);
    QVERIFY(r.error().message.find("320x240@30") != std::string::npos);  // the offered modes are listed
    QCOMPARE(wrong->status().state, ConnectionState::kFault);
  }

  void unknownUriFailsCleanly() {
    OpenNI2DepthCameraConfig config;
    config.uri = "2bc5/0401@99/99";
    auto cam = make(config);
    auto r = cam->connect();
    QVERIFY(!r);
    QVERIFY(r.error().code == core::ErrorCode::kNotFound || r.error().code == core::ErrorCode::kDeviceError);
    QVERIFY(r.error().message.find("2bc5/0401@99/99") != std::string::npos);
    QCOMPARE(cam->status().state, ConnectionState::kFault);
    QVERIFY(!cam->status().nextStep.empty());
    QVERIFY(!cam->capture(1.0));
  }

  void listsDevices() {
    auto list = listOpenNI2Devices();
    QVERIFY2(list, list ? "" : list.error().toString().c_str());
    // No real camera on a build machine; the Dummy device is opened by URI, not enumerated.
    qInfo("%zu OpenNI2 devices enumerated", list->size());
    if (!list->empty()) return;
    auto cam = make(OpenNI2DepthCameraConfig{});  // any device, and there is none
    auto r = cam->connect();
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kNotFound);
    QVERIFY(r.error().message.find("no depth camera") != std::string::npos);
  }

  void badConfig() {
    OpenNI2DepthCameraConfig config;
    config.width = -1;
    QVERIFY(!OpenNI2DepthCamera::create(config));
    config.width = 640;  // height missing
    QVERIFY(!OpenNI2DepthCamera::create(config));
    config = OpenNI2DepthCameraConfig{};
    config.minDepthM = 2;
    config.maxDepthM = 1;
    auto r = OpenNI2DepthCamera::create(config);
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kInvalidArgument);
  }
};

QTEST_GUILESS_MAIN(TestOpenNI2DepthCamera)
#include "tst_openni2_depth_camera.moc"
