// Table plane and hole finding on real depth data: mOSD tabletop scenes (Kinect, table labels 1-9) and
// ClearGrasp real scenes (RealSense D435, transparent objects that leave no-return holes, object masks).
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QtTest>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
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

  // The holes the D435 leaves where ClearGrasp's transparent objects stand, against two references:
  //  * the object mask (as before: IoU with the hole components that overlap it);
  //  * the truth of where the sensor really leaves a hole: inside the mask, and the transparent-scene depth
  //    is missing, or differs from the opaque (painted) scene's depth by more than 1 cm, or lies behind the
  //    table plane by more than 1 cm. Refracted returns through the object are what the IoU with the mask
  //    misses.
  // Boundary agreement: distance from each found-hole boundary pixel to the truth boundary (px, and mm on
  // the table at that pixel's opaque depth), and from each mask-edge pixel that is a hole edge (a truth
  // pixel on the mask boundary) to the found boundary.
  void cleargraspHolesMatchTruth() {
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
    struct Sum {
      double maskIou = 0, truthIou = 0, minMaskIou = 1, minTruthIou = 1;
      std::vector<double> toTruthPx, toTruthMm, maskEdgePx, maskEdgeMm;
    };
    // [0]: no return or behind the plane (the earlier finder); [1]: findTableHoles() (also filled where a
    // hole ring encloses returns, and only inside the table's outline); [2]: [1] within the localiser's
    // search window, here the mask grown by 25 px (about 15 mm at these scenes' 0.5-0.6 m).
    constexpr int kVariants = 3;
    const char* names[kVariants] = {"no-return", "findTableHoles", "in window"};
    Sum sums[kVariants];
    int n = 0;
    for (const QString& d : depths) {
      const QString stem = d.left(d.indexOf('-'));
      auto cloud = core::loadDepthImageAsCloud(dir.filePath(d).toStdString(), K);
      QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().toString().c_str());
      auto opaque =
          core::loadDepthImageAsCloud(dir.filePath(stem + "-opaque-depth-img.exr").toStdString(), K);
      QVERIFY2(opaque.ok(), opaque.ok() ? "" : opaque.error().toString().c_str());
      core::LocaliseParams params;
      params.planeThresholdM = 0.01;
      auto plane = core::fitTablePlane(*cloud, params);
      QVERIFY2(plane.ok(), plane.ok() ? "" : plane.error().toString().c_str());
      cv::Mat mask = cv::imread(dir.filePath(stem + "-mask.png").toStdString(), cv::IMREAD_GRAYSCALE);
      QVERIFY(!mask.empty());
      if (mask.cols != K.width || mask.rows != K.height)
        cv::resize(mask, mask, cv::Size(K.width, K.height), 0, 0, cv::INTER_NEAREST);
      const cv::Mat obj = mask > 0;
      cv::Mat truth = cv::Mat::zeros(K.height, K.width, CV_8U);
      cv::Mat mmPerPx(K.height, K.width, CV_64F);
      cv::Mat tableMask = cv::Mat::zeros(K.height, K.width, CV_8U);
      int kinds[4] = {0, 0, 0, 0};
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const size_t i = size_t(v) * K.width + u;
          const auto& t = cloud->points[i];
          const auto& o = opaque->points[i];
          const double z = o.allFinite() ? o.z() : (t.allFinite() ? t.z() : plane->d);
          mmPerPx.at<double>(v, u) = 1000.0 * z / K.fx;
          if (t.allFinite() && std::abs(plane->signedDistance(t.cast<double>())) <= 0.01)
            tableMask.at<uint8_t>(v, u) = 255;
          if (!obj.at<uint8_t>(v, u)) continue;
          const bool hole = !t.allFinite() || (o.allFinite() && std::abs(t.z() - o.z()) > 0.01) ||
                            plane->signedDistance(t.cast<double>()) < -0.01;
          truth.at<uint8_t>(v, u) = hole ? 255 : 0;
          if (hole) {
            const double sd = t.allFinite() ? plane->signedDistance(t.cast<double>()) : 0;
            ++kinds[!t.allFinite() ? 0 : sd < -0.01 ? 1 : sd > 0.01 ? 2 : 3];
          }
        }
      qInfo(
          "%s: truth pixels: %d no return, %d behind the plane, %d above it by > 1 cm, %d within 1 cm of it",
          qPrintable(stem), kinds[0], kinds[1], kinds[2], kinds[3]);
      // Boundary pixels of a mask: inside pixels with an outside 4-neighbour.
      auto boundary = [](const cv::Mat& m) {
        cv::Mat eroded;
        cv::erode(m, eroded, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)), cv::Point(-1, -1), 1,
                  cv::BORDER_REPLICATE);
        return m & ~eroded;
      };
      const cv::Mat truthEdge = boundary(truth), maskEdge = boundary(obj);
      const cv::Mat maskHoleEdge = maskEdge & truth;
      cv::Mat window;
      cv::dilate(obj, window, cv::getStructuringElement(cv::MORPH_ELLIPSE, {51, 51}));
      for (int variant = 0; variant < kVariants; ++variant) {
        core::HoleMaskParams hp;
        hp.fillEnclosed = variant > 0;
        hp.insideTableOnly = variant > 0;
        auto holes = core::findTableHoles(*cloud, *plane, hp);
        QVERIFY(holes.ok());
        cv::Mat hole(K.height, K.width, CV_8U);
        for (int v = 0; v < K.height; ++v)
          for (int u = 0; u < K.width; ++u)
            hole.at<uint8_t>(v, u) = (*holes)[size_t(v) * K.width + u] ? 255 : 0;
        // The hole components that overlap the object (as localisePart() picks the one at the part).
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
        if (variant == 2) found &= window;
        auto iou = [](const cv::Mat& a, const cv::Mat& b) {
          const double uni = cv::countNonZero(a | b);
          return uni > 0 ? cv::countNonZero(a & b) / uni : 0.0;
        };
        Sum& s = sums[variant];
        const double mi = iou(found, obj), ti = iou(found, truth);
        s.maskIou += mi;
        s.truthIou += ti;
        s.minMaskIou = std::min(s.minMaskIou, mi);
        s.minTruthIou = std::min(s.minTruthIou, ti);
        // The found hole's edge as the localiser uses it: hole pixels next to a table pixel.
        cv::Mat nearTable;
        cv::dilate(tableMask, nearTable, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
        const cv::Mat foundEdge = boundary(found) & nearTable;
        cv::Mat toTruth, toFound;
        cv::distanceTransform(~truthEdge, toTruth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        cv::distanceTransform(~foundEdge, toFound, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        for (int v = 0; v < K.height; ++v)
          for (int u = 0; u < K.width; ++u) {
            if (foundEdge.at<uint8_t>(v, u)) {
              s.toTruthPx.push_back(toTruth.at<float>(v, u));
              s.toTruthMm.push_back(toTruth.at<float>(v, u) * mmPerPx.at<double>(v, u));
            }
            if (maskHoleEdge.at<uint8_t>(v, u)) {
              s.maskEdgePx.push_back(toFound.at<float>(v, u));
              s.maskEdgeMm.push_back(toFound.at<float>(v, u) * mmPerPx.at<double>(v, u));
            }
          }
        qInfo(
            "%s %s: IoU with mask %.3f, with truth %.3f (truth = %.0f %% of the mask; found %d px, truth %d "
            "px, found inside the truth %d px)",
            qPrintable(stem), names[variant], mi, ti, 100.0 * cv::countNonZero(truth) / cv::countNonZero(obj),
            cv::countNonZero(found), cv::countNonZero(truth), cv::countNonZero(found & truth));
        if (qEnvironmentVariableIsSet("SPECSCAN_DUMP_HOLES")) {
          cv::Mat vis;
          cv::merge(std::vector<cv::Mat>{found, truth, obj}, vis);
          cv::imwrite(QString("%1/%2-%3.png").arg(SPECSCAN_TEST_OUTPUT_DIR, stem).arg(variant).toStdString(),
                      vis);
        }
      }
      ++n;
    }
    auto meanP95 = [](std::vector<double> v, double& mean, double& p95) {
      mean = p95 = 0;
      if (v.empty()) return;
      double sum = 0;
      for (double x : v) sum += x;
      mean = sum / v.size();
      std::sort(v.begin(), v.end());
      p95 = v[std::min(v.size() - 1, size_t(0.95 * v.size()))];
    };
    double m[4][kVariants][2];
    for (int variant = 0; variant < kVariants; ++variant) {
      Sum& s = sums[variant];
      meanP95(s.toTruthPx, m[0][variant][0], m[0][variant][1]);
      meanP95(s.toTruthMm, m[1][variant][0], m[1][variant][1]);
      meanP95(s.maskEdgePx, m[2][variant][0], m[2][variant][1]);
      meanP95(s.maskEdgeMm, m[3][variant][0], m[3][variant][1]);
      qInfo(
          "%s over %d scenes: IoU mask mean %.3f min %.3f; truth mean %.3f min %.3f; found edge -> truth "
          "edge mean %.2f px / %.2f mm, p95 %.2f px / %.2f mm; mask hole edge -> found edge mean %.2f px / "
          "%.2f mm, p95 %.2f px / %.2f mm",
          names[variant], n, s.maskIou / n, s.minMaskIou, s.truthIou / n, s.minTruthIou, m[0][variant][0],
          m[1][variant][0], m[0][variant][1], m[1][variant][1], m[2][variant][0], m[3][variant][0],
          m[2][variant][1], m[3][variant][1]);
    }
    // Bounds from the figures measured (docs/registration.md), with margin; the mask bounds are the earlier
    // ones (mean 0.18, min 0.10), not loosened.
    // Measured (4 scenes): no-return only: mask IoU mean 0.219 / min 0.128, truth 0.245 / 0.130;
    // findTableHoles: mask 0.337 / 0.199, truth 0.343 / 0.200; in the search window: mask 0.474 / 0.208,
    // truth 0.485 / 0.276, found edge -> truth edge mean 8.1 mm, p95 21.7 mm; mask hole edge -> found edge
    // mean 11.0 mm, p95 36.1 mm.
    for (int variant = 0; variant < kVariants; ++variant) {
      QVERIFY2(sums[variant].maskIou / n >= 0.18, names[variant]);
      QVERIFY2(sums[variant].minMaskIou >= 0.10, names[variant]);
    }
    QVERIFY(sums[1].maskIou / n >= 0.30);
    QVERIFY(sums[1].truthIou / n >= 0.30);
    QVERIFY(sums[1].minTruthIou >= 0.17);
    QVERIFY(sums[2].truthIou / n >= 0.43);
    QVERIFY(sums[2].minTruthIou >= 0.24);
    QVERIFY(m[1][2][0] <= 10.0);  // found edge -> truth edge, mean mm
    QVERIFY(m[1][2][1] <= 27.0);  // p95 mm
    QVERIFY(m[3][2][0] <= 14.0);  // mask hole edge -> found edge, mean mm
  }
};

QTEST_GUILESS_MAIN(TestRegistrationReal)
#include "tst_registration_real.moc"
