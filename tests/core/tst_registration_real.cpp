// Table plane and hole finding on real depth data: mOSD tabletop scenes (Kinect, table labels 1-9) and
// ClearGrasp real scenes (RealSense D435, transparent objects that leave no-return holes, object masks).
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QtTest>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/registration/depth_io.h"
#include "core/registration/part_localiser.h"

using namespace specscan;

namespace {

const QString kData = QString(SPECSCAN_SHARED_DATA_DIR) + "/depth";

double yamlNumber(const QString& text, const QString& key) {
  const QRegularExpression re("^\\s*" + key + ":\\s*([-0-9.eE+]+)", QRegularExpression::MultilineOption);
  const auto m = re.match(text);
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

}  // namespace

class TestRegistrationReal : public QObject {
  Q_OBJECT

 private slots:
  // >= 95 % of the table-labelled points lie within 1 cm of the fitted plane.
  void mosdTablePlaneMatchesLabels() {
    const QDir dir(kData + "/pcl_mosd/test");
    const QStringList files = dir.entryList({"*.pcd"}, QDir::Files, QDir::Name);
    if (files.isEmpty()) QSKIP("mOSD data not present under SPECSCAN_SHARED_DATA_DIR/depth/pcl_mosd/test");
    for (const QString& f : files) {
      const std::string path = dir.filePath(f).toStdString();
      auto cloud = core::loadPointCloud(path);
      QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
      QVERIFY(cloud->organised());
      core::LocaliseParams params;
      params.planeThresholdM = 0.01;
      auto plane = core::fitTablePlane(*cloud, params);
      QVERIFY2(plane.ok(), plane.ok() ? "" : plane.error().toString().c_str());
      pcl::PointCloud<pcl::PointXYZL> labelled;
      QCOMPARE(pcl::io::loadPCDFile(path, labelled), 0);
      size_t table = 0, near = 0;
      for (const auto& p : labelled.points) {
        if (p.label < 1 || p.label > 9 || !std::isfinite(p.z)) continue;
        ++table;
        if (std::abs(plane->signedDistance(Eigen::Vector3d(p.x, p.y, p.z))) <= 0.01) ++near;
      }
      QVERIFY(table > 1000);
      const double fraction = double(near) / double(table);
      qInfo("%s: %.2f %% of %zu table points within 1 cm (plane rms %.2f mm)", qPrintable(f), 100 * fraction,
            table, plane->rmsM * 1000);
      QVERIFY2(fraction >= 0.95, qPrintable(f));
    }
  }

  // The no-return holes that overlap a transparent object's mask agree with it: IoU of the hole region and
  // the mask, and the share of the mask covered.
  void cleargraspHolesMatchMasks() {
    const QDir dir(kData + "/cleargrasp_real/real-val/d435");
    QFile yaml(dir.filePath("camera_intrinsics.yaml"));
    if (!dir.exists() || !yaml.open(QIODevice::ReadOnly))
      QSKIP("ClearGrasp real data not present under SPECSCAN_SHARED_DATA_DIR/depth/cleargrasp_real");
    const QString y = QString::fromUtf8(yaml.readAll());
    core::DepthIntrinsics K;
    K.fx = yamlNumber(y, "fx");
    K.fy = yamlNumber(y, "fy");
    K.cx = yamlNumber(y, "cx");
    K.cy = yamlNumber(y, "cy");
    K.width = int(yamlNumber(y, "xres"));
    K.height = int(yamlNumber(y, "yres"));
    const QStringList depths = dir.entryList({"*-transparent-depth-img.exr"}, QDir::Files, QDir::Name);
    QVERIFY(!depths.isEmpty());
    double sumIou = 0;
    int n = 0;
    double minIou = 1;
    for (const QString& d : depths) {
      const QString stem = d.left(d.indexOf('-'));
      auto cloud = core::loadDepthImageAsCloud(dir.filePath(d).toStdString(), K);
      QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
      core::LocaliseParams params;
      params.planeThresholdM = 0.01;
      auto plane = core::fitTablePlane(*cloud, params);
      QVERIFY2(plane.ok(), plane.ok() ? "" : plane.error().toString().c_str());
      cv::Mat mask = cv::imread(dir.filePath(stem + "-mask.png").toStdString(), cv::IMREAD_GRAYSCALE);
      QVERIFY(!mask.empty());
      if (mask.cols != K.width || mask.rows != K.height)
        cv::resize(mask, mask, cv::Size(K.width, K.height), 0, 0, cv::INTER_NEAREST);
      cv::Mat obj = mask > 0;
      // Hole = no return, or a return far off the table plane's side (refracted depth behind the table).
      cv::Mat hole(K.height, K.width, CV_8U);
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const auto& p = cloud->points[size_t(v) * K.width + u];
          hole.at<uint8_t>(v, u) =
              (!p.allFinite() || plane->signedDistance(p.cast<double>()) < -0.01) ? 255 : 0;
        }
      cv::Mat labels;
      const int nl = cv::connectedComponents(hole, labels, 8, CV_32S);
      std::vector<int> overlap(size_t(nl), 0);
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u)
          if (obj.at<uint8_t>(v, u) && labels.at<int>(v, u) > 0) ++overlap[size_t(labels.at<int>(v, u))];
      cv::Mat found = cv::Mat::zeros(K.height, K.width, CV_8U);
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const int l = labels.at<int>(v, u);
          if (l > 0 && overlap[size_t(l)] > 200) found.at<uint8_t>(v, u) = 255;
        }
      const double inter = cv::countNonZero(found & obj), uni = cv::countNonZero(found | obj);
      const double iou = uni > 0 ? inter / uni : 0;
      qInfo("%s: hole/mask IoU %.3f, mask covered %.3f", qPrintable(stem), iou,
            inter / std::max(1.0, double(cv::countNonZero(obj))));
      sumIou += iou;
      minIou = std::min(minIou, iou);
      ++n;
    }
    qInfo("mean IoU %.3f, min %.3f over %d scenes", sumIou / n, minIou, n);
    // Measured: mean 0.22, min 0.13 (D435 returns refracted depth over much of a transparent object, so only
    // part of each mask is a hole); the bounds guard against regressions of the hole finding.
    QVERIFY(sumIou / n >= 0.18);
    QVERIFY(minIou >= 0.10);
  }
};

QTEST_GUILESS_MAIN(TestRegistrationReal)
#include "tst_registration_real.moc"
