// The file-backed depth camera: PCD clouds (organised and not), ClearGrasp EXR depth images with their
// intrinsics file, PCL's grabber TIFF sequence, folders in name order, looping, and bad files.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "devices/depth/file_depth_camera.h"

using namespace specscan;
using namespace specscan::devices;

namespace {

const QString kData = QStringLiteral(SPECSCAN_SHARED_DATA_DIR "/depth");

std::unique_ptr<FileDepthCamera> make(const FileDepthCameraConfig& config) {
  auto cam = FileDepthCamera::create(config);
  if (!cam) qFatal("create failed: %s", cam.error().toString().c_str());
  return std::move(*cam);
}

void writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(bytes);
}

}  // namespace

class TestFileDepthCamera : public QObject {
  Q_OBJECT
 private slots:
  void organisedPcdWithFittedIntrinsics() {
    const QString file = kData + "/pcl_test/test/table_scene_mug_stereo_textured.pcd";
    if (!QFileInfo::exists(file)) QSKIP("shared depth data not present");
    FileDepthCameraConfig config;
    config.path = file.toStdString();
    auto cam = make(config);
    QCOMPARE(cam->driver(), std::string("file"));
    auto ok = cam->connect();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    QCOMPARE(cam->status().state, ConnectionState::kConnected);
    const DepthIntrinsics k = cam->intrinsics();
    QCOMPARE(k.width, 640);
    QCOMPARE(k.height, 480);
    QVERIFY(k.fx > 100 && k.fy > 100);
    auto frame = cam->capture(1.0);
    QVERIFY2(frame, frame ? "" : frame.error().toString().c_str());
    QCOMPARE(frame->width, 640);
    QVERIFY(frame->validCount() > 100000);
    // The fitted pinhole reproduces the cloud: back-projecting a valid pixel lands within a pixel of it.
    const auto points = depthToOrganisedPoints(*frame, k);
    size_t checked = 0;
    for (int v = 0; v < 480; v += 37)
      for (int u = 0; u < 640; u += 41) {
        if (!frame->hasDepth(u, v)) continue;
        Eigen::Vector2d uv;
        QVERIFY(projectToPixel(points[static_cast<size_t>(v) * 640 + u], k, uv));
        QVERIFY(std::abs(uv.x() - u) < 1e-3 && std::abs(uv.y() - v) < 1e-3);
        ++checked;
      }
    QVERIFY(checked > 20);
    // One file, no loop: the recording ends with a clear error.
    auto end = cam->capture(1.0);
    QVERIFY(!end);
    QCOMPARE(end.error().code, core::ErrorCode::kDeviceError);
    QVERIFY(end.error().message.find("ended") != std::string::npos);
  }

  void unorganisedPcdNeedsIntrinsics() {
    const QString file = kData + "/pcl_test/test/milk.pcd";
    if (!QFileInfo::exists(file)) QSKIP("shared depth data not present");
    FileDepthCameraConfig config;
    config.path = file.toStdString();
    auto cam = make(config);
    auto refused = cam->connect();
    QVERIFY(!refused);
    QVERIFY(refused.error().message.find("unorganised") != std::string::npos);
    QCOMPARE(cam->status().state, ConnectionState::kFault);

    // With intrinsics it is projected into a z-buffer image (points behind the camera are dropped).
    DepthIntrinsics k = astraSIntrinsics();
    k.minDepthM = 0.01;
    config.intrinsics = k;
    auto cam2 = make(config);
    QVERIFY(cam2->connect());
    auto frame = cam2->capture(1.0);
    QVERIFY2(frame, frame ? "" : frame.error().toString().c_str());
    QCOMPARE(frame->width, 640);
    QCOMPARE(frame->height, 480);
    for (float z : frame->depthM) QVERIFY(z == kNoDepth || z > 0);
  }

  void clearGraspExrFolderWithYaml() {
    const QString dir = kData + "/cleargrasp_real/real-val/d435";
    if (!QFileInfo::exists(dir + "/camera_intrinsics.yaml")) QSKIP("shared depth data not present");
    FileDepthCameraConfig config;
    config.path = dir.toStdString();
    config.namePattern = "*-opaque-depth-img.exr";
    config.loop = true;
    config.frameRateHz = 10;
    auto cam = make(config);
    auto ok = cam->connect();
    QVERIFY2(ok, ok ? "" : ok.error().toString().c_str());
    const auto files = cam->files();
    QVERIFY(files.size() >= 2);
    QVERIFY(std::is_sorted(files.begin(), files.end()));
    for (const auto& f : files) QVERIFY(f.find("-opaque-depth-img.exr") != std::string::npos);
    const DepthIntrinsics k = cam->intrinsics();
    QCOMPARE(k.width, 1280);
    QCOMPARE(k.height, 720);
    QCOMPARE(k.fx, 921.0);
    QCOMPARE(k.cy, 359.0);
    double lastTime = -1;
    for (size_t i = 0; i < files.size() + 1; ++i) {  // one past the end: looping starts again
      auto frame = cam->capture(1.0);
      QVERIFY2(frame, frame ? "" : frame.error().toString().c_str());
      QCOMPARE(frame->width, 1280);
      QVERIFY(frame->validCount() > 1280 * 720 / 4);
      QVERIFY(frame->time > lastTime);
      lastTime = frame->time;
      size_t plausible = 0;
      for (float z : frame->depthM) plausible += (z > 0.1f && z < 3.0f) ? 1 : 0;  // metres, a table scene
      QVERIFY(plausible > frame->validCount() / 2);
    }
    QCOMPARE(lastTime, static_cast<double>(files.size()) / 10.0);
    QCOMPARE(cam->nextIndex(), size_t(1));
  }

  void grabberTiffSequence() {
    const QString dir = kData + "/pcl_test/test/grabber_sequences/tiff";
    if (!QFileInfo::exists(dir)) QSKIP("shared depth data not present");
    FileDepthCameraConfig config;
    config.path = dir.toStdString();
    config.namePattern = "*_depth.tiff";
    auto noIntrinsics = make(config);
    auto refused = noIntrinsics->connect();
    QVERIFY(!refused);
    QVERIFY(refused.error().message.find("intrinsics") != std::string::npos);
    config.intrinsics = astraSIntrinsics();  // the PrimeSense 640 x 480 value
    auto cam = make(config);
    QVERIFY(cam->connect());
    QCOMPARE(cam->files().size(), size_t(1));
    auto frame = cam->capture(1.0);
    QVERIFY2(frame, frame ? "" : frame.error().toString().c_str());
    QCOMPARE(frame->width, 640);
    QVERIFY(frame->validCount() > 10000);
    for (float z : frame->depthM) QVERIFY(z == kNoDepth || (z > 0.2f && z < 10.0f));  // 16-bit mm -> m

    // The RGB image beside it is not a depth image.
    config.namePattern = "*_rgb.tiff";
    auto rgb = make(config);
    QVERIFY(rgb->connect());
    auto bad = rgb->capture(1.0);
    QVERIFY(!bad);
    QVERIFY(bad.error().message.find("rgb") != std::string::npos);
  }

  void badInputs() {
    FileDepthCameraConfig config;
    QVERIFY(!FileDepthCamera::create(config));  // no path
    config.path = "/nonexistent/frames";
    config.frameRateHz = 0;
    QVERIFY(!FileDepthCamera::create(config));
    config.frameRateHz = 30;
    DepthIntrinsics k;
    k.fx = -1;
    config.intrinsics = k;
    auto badK = FileDepthCamera::create(config);
    QVERIFY(!badK);
    QCOMPARE(badK.error().code, core::ErrorCode::kInvalidArgument);
    config.intrinsics.reset();

    auto missing = make(config);
    auto r = missing->connect();
    QVERIFY(!r);
    QCOMPARE(r.error().code, core::ErrorCode::kNotFound);
    QVERIFY(r.error().message.find("/nonexistent/frames") != std::string::npos);
    auto notConnected = missing->capture(1.0);
    QVERIFY(!notConnected);
    QCOMPARE(notConnected.error().code, core::ErrorCode::kDeviceError);

    QTemporaryDir tmp;
    config.path = tmp.path().toStdString();
    auto empty = make(config)->connect();
    QVERIFY(!empty);
    QCOMPARE(empty.error().code, core::ErrorCode::kEmpty);

    writeFile(tmp.filePath("notes.txt"), "hello");
    config.path = tmp.filePath("notes.txt").toStdString();
    auto txt = make(config)->connect();
    QVERIFY(!txt);
    QCOMPARE(txt.error().code, core::ErrorCode::kUnsupportedFormat);

    // A truncated PCD and a garbage PNG: clear errors naming the file, no crash; the sequence goes on.
    QDir(tmp.path()).mkdir("seq");
    writeFile(tmp.filePath("seq/a.pcd"), "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n");
    writeFile(tmp.filePath("seq/b.png"), QByteArray("\x89PNG\r\n\x1a\n garbage", 18));
    config.path = tmp.filePath("seq").toStdString();
    config.intrinsics = astraSIntrinsics();
    auto seq = make(config);
    QVERIFY(seq->connect());
    QCOMPARE(seq->files().size(), size_t(2));
    auto a = seq->capture(1.0);
    QVERIFY(!a);
    QVERIFY(a.error().message.find("a.pcd") != std::string::npos);
    auto b = seq->capture(1.0);
    QVERIFY(!b);
    QVERIFY(b.error().message.find("b.png") != std::string::npos);
    QVERIFY(!seq->capture(0.0));  // bad timeout

    // A bad intrinsics file.
    writeFile(tmp.filePath("k.yaml"), "xres: 640\nyres: 480\nfx: abc\n");
    auto badYaml = loadIntrinsicsFile(tmp.filePath("k.yaml").toStdString());
    QVERIFY(!badYaml);
    QCOMPARE(badYaml.error().code, core::ErrorCode::kCorruptData);
    QVERIFY(badYaml.error().message.find("fx") != std::string::npos);
    writeFile(tmp.filePath("k2.yaml"), "xres: 640\nfx: 500\nfy: 500\ncx: 320\ncy: 240\n");
    auto noHeight = loadIntrinsicsFile(tmp.filePath("k2.yaml").toStdString());
    QVERIFY(!noHeight);
    QVERIFY(noHeight.error().message.find("yres") != std::string::npos);
    QCOMPARE(loadIntrinsicsFile(tmp.filePath("none.yaml").toStdString()).error().code,
             core::ErrorCode::kNotFound);
  }
};

QTEST_GUILESS_MAIN(TestFileDepthCamera)
#include "tst_file_depth_camera.moc"
