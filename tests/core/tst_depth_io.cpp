// Loading depth images and point clouds into organised depth-frame clouds, and their errors.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "core/registration/depth_io.h"

using namespace specscan;

namespace {

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

core::DepthIntrinsics intrinsics(int w, int h) {
  core::DepthIntrinsics k;
  k.fx = 500;
  k.fy = 500;
  k.cx = (w - 1) / 2.0;
  k.cy = (h - 1) / 2.0;
  k.width = w;
  k.height = h;
  return k;
}

}  // namespace

class TestDepthIo : public QObject {
  Q_OBJECT

 private slots:
  void png16MillimetresToCloud() {
    QTemporaryDir dir;
    QImage img(8, 6, QImage::Format_Grayscale16);
    img.fill(0);
    for (int v = 0; v < 6; ++v) {
      auto* row = reinterpret_cast<quint16*>(img.scanLine(v));
      for (int u = 0; u < 8; ++u) row[u] = (u == 2 && v == 3) ? 0 : 900;
    }
    const QString path = dir.filePath("depth.png");
    QVERIFY(img.save(path));
    auto cloud = core::loadDepthImageAsCloud(path.toStdString(), intrinsics(8, 6));
    QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
    QCOMPARE(cloud->width, 8);
    QCOMPARE(cloud->height, 6);
    QCOMPARE(cloud->validCount(), size_t(47));
    QVERIFY(!cloud->valid(3 * 8 + 2));
    const Eigen::Vector3f p = cloud->points[0];
    QVERIFY(std::abs(p.z() - 0.9f) < 1e-6f);
    QVERIFY(std::abs(p.x() - (0 - 3.5f) / 500.0f * 0.9f) < 1e-6f);
    QVERIFY(std::abs(p.y() - (0 - 2.5f) / 500.0f * 0.9f) < 1e-6f);
    // Size mismatch with the intrinsics.
    auto bad = core::loadDepthImageAsCloud(path.toStdString(), intrinsics(640, 480));
    QVERIFY(!bad.ok());
    QCOMPARE(bad.error().code, core::ErrorCode::kInvalidArgument);
  }

  void exrMetres() {
    const QString path = QString(SPECSCAN_SHARED_DATA_DIR) +
                         "/depth/cleargrasp_real/real-val/d435/000000080-transparent-depth-img.exr";
    if (!QFile::exists(path)) QSKIP("ClearGrasp data not present under SPECSCAN_SHARED_DATA_DIR");
    auto cloud = core::loadDepthImageAsCloud(path.toStdString(), intrinsics(1280, 720));
    QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
    QCOMPARE(cloud->width, 1280);
    QVERIFY(cloud->validCount() > 100000);
    double zmax = 0;
    for (const auto& p : cloud->points)
      if (p.allFinite()) zmax = std::max(zmax, double(p.z()));
    QVERIFY(zmax > 0.2 && zmax < 5.0);  // metres
  }

  void organisedPcdKeepsShapeAndNaN() {
    QTemporaryDir dir;
    const QString path = dir.filePath("c.pcd");
    writeText(
        path,
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 2\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n0 0 1\n0.1 0 1\nnan nan nan\n0 0.1 1\n0.1 0.1 1\n"
        "0.2 0.1 1\n");
    auto cloud = core::loadPointCloud(path.toStdString());
    QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
    QCOMPARE(cloud->width, 3);
    QCOMPARE(cloud->height, 2);
    QVERIFY(cloud->organised());
    QCOMPARE(cloud->validCount(), size_t(5));
    QVERIFY(!cloud->valid(2));
  }

  void plyRoundTrip() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("p.ply").toStdString();
    QVERIFY(core::savePointsPly({{0, 0, 1}, {0.5, 0.25, 1.5}}, path).ok());
    auto cloud = core::loadPointCloud(path);
    QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
    QCOMPARE(cloud->size(), size_t(2));
    QCOMPARE(cloud->height, 1);
    QVERIFY(std::abs(cloud->points[1].y() - 0.25f) < 1e-6f);
  }

  void badFilesGiveClearErrors() {
    QTemporaryDir dir;
    auto missing = core::loadPointCloud(dir.filePath("none.pcd").toStdString());
    QCOMPARE(missing.error().code, core::ErrorCode::kNotFound);
    QVERIFY(missing.error().message.find("none.pcd") != std::string::npos);
    QCOMPARE(
        core::loadDepthImageAsCloud(dir.filePath("none.png").toStdString(), intrinsics(8, 6)).error().code,
        core::ErrorCode::kNotFound);
    QCOMPARE(core::loadPointCloud(dir.path().toStdString()).error().code, core::ErrorCode::kUnreadable);

    writeText(dir.filePath("garbage.pcd"), "this is not a point cloud\n\x01\x02\x03");
    QCOMPARE(core::loadPointCloud(dir.filePath("garbage.pcd").toStdString()).error().code,
             core::ErrorCode::kCorruptData);
    writeText(dir.filePath("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 5\nend_header\n1 2\n");
    QVERIFY(!core::loadPointCloud(dir.filePath("garbage.ply").toStdString()).ok());
    writeText(dir.filePath("cloud.xyz"), "0 0 1\n");
    QCOMPARE(core::loadPointCloud(dir.filePath("cloud.xyz").toStdString()).error().code,
             core::ErrorCode::kUnsupportedFormat);
    writeText(dir.filePath("empty.pcd"), "");
    QCOMPARE(core::loadPointCloud(dir.filePath("empty.pcd").toStdString()).error().code,
             core::ErrorCode::kEmpty);

    writeText(dir.filePath("garbage.png"), "\x89PNG\r\n\x1a\n truncated");
    QCOMPARE(
        core::loadDepthImageAsCloud(dir.filePath("garbage.png").toStdString(), intrinsics(8, 6)).error().code,
        core::ErrorCode::kCorruptData);
    writeText(dir.filePath("garbage.exr"), "not an exr");
    QCOMPARE(
        core::loadDepthImageAsCloud(dir.filePath("garbage.exr").toStdString(), intrinsics(8, 6)).error().code,
        core::ErrorCode::kCorruptData);
    QImage grey(4, 4, QImage::Format_Grayscale8);
    grey.fill(10);
    QVERIFY(grey.save(dir.filePath("grey.png")));
    QCOMPARE(
        core::loadDepthImageAsCloud(dir.filePath("grey.png").toStdString(), intrinsics(4, 4)).error().code,
        core::ErrorCode::kUnsupportedFormat);
  }

  void intrinsicsAndConversion() {
    auto k = core::parseIntrinsics("570,571,319.5,239.5");
    QVERIFY(k.ok());
    QCOMPARE(k->fy, 571.0);
    QVERIFY(!core::parseIntrinsics("570,571,319.5").ok());
    QVERIFY(!core::parseIntrinsics("570,abc,1,2").ok());
    QVERIFY(!core::parseIntrinsics("-1,1,1,2").ok());
    QCOMPARE(core::depthImageToCloud({1.0f, 2.0f}, 3, 1, intrinsics(3, 1)).error().code,
             core::ErrorCode::kInvalidArgument);
    core::DepthIntrinsics bad = intrinsics(2, 1);
    bad.fx = 0;
    QVERIFY(!core::depthImageToCloud({1.0f, 2.0f}, 2, 1, bad).ok());
    auto c = core::depthImageToCloud({1.0f, std::nanf(""), -1.0f}, 3, 1, intrinsics(3, 1));
    QVERIFY(c.ok());
    QCOMPARE(c->validCount(), size_t(1));
  }
};

QTEST_GUILESS_MAIN(TestDepthIo)
#include "tst_depth_io.moc"
