// SimDepthCamera: the hole the specular part leaves, noise model, grazing and range dropouts, clutter depth,
// determinism, config errors, and the back-projection helpers of depth_camera.h.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/mesh/demo_parts.h"
#include "core/planning/surface_sampler.h"
#include "devices/depth_camera.h"
#include "devices/sim/sim_depth_camera.h"

using namespace specscan;
using namespace specscan::devices;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCameraHeightM = 0.9;

// Camera frame (+z optical axis, x right, y down) looking along `forward` with image-x along world `right`.
Eigen::Isometry3d lookFrom(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                           const Eigen::Vector3d& right) {
  Eigen::Matrix3d R;
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = (right - right.dot(z) * z).normalized();
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = eye;
  return T;
}

// The standard cell: camera 0.9 m above the table (world z = 0) looking straight down, mirror housing at the
// origin.
SimDepthCameraConfig downwardConfig(bool withPart = true) {
  SimDepthCameraConfig c;
  c.T_world_camera = lookFrom({0, 0, kCameraHeightM}, {0, 0, -1}, {1, 0, 0});
  c.tableSizeXM = 2.0;  // covers the whole view at 0.9 m
  c.tableSizeYM = 2.0;
  if (withPart) c.partMesh = core::makeMirrorHousing(64);
  c.seed = 42;
  return c;
}

std::unique_ptr<SimDepthCamera> makeCamera(const SimDepthCameraConfig& c) {
  auto cam = SimDepthCamera::create(c);
  if (!cam) qFatal("create failed: %s", cam.error().toString().c_str());
  return std::move(cam.value());
}

double sigmaAt(const SimDepthCameraConfig& c, double z) {
  return c.noiseK * z * z;
}

}  // namespace

class TestSimDepthCamera : public QObject {
  Q_OBJECT

 private slots:
  void tablePointsLieOnPlane();
  void holeCoversPart();
  void clutterReturnsDepth();
  void noiseMatchesModel();
  void grazingPixelsDropped();
  void outOfRangeDropped();
  void quantisationSteps();
  void deterministicForSeed();
  void partPoseMovesHole();
  void badConfigsGiveErrors();
  void captureNeedsConnection();
  void depthToPointsRoundTrip();
  void organisedCloudHasNaNs();
};

void TestSimDepthCamera::tablePointsLieOnPlane() {
  const auto cfg = downwardConfig();
  auto cam = makeCamera(cfg);
  QVERIFY(cam->connect().ok());
  auto cap = cam->captureWithTruth(1.0);
  QVERIFY(cap.ok());
  qInfo("render time per 640x480 frame (%d threads): %.1f ms", cfg.threads, cap->renderSeconds * 1e3);
  const auto points = depthToPoints(cap->frame, cam->intrinsics(), true);
  QCOMPARE(points.size(), size_t(640 * 480));
  const Eigen::Isometry3d T_wc = cam->T_world_camera();
  size_t tablePixels = 0, beyond4 = 0;
  double maxSigmas = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (cap->truth.surface[i] != SimDepthSurface::kTable || !std::isfinite(points[i].x())) continue;
    ++tablePixels;
    const double dist = std::abs((T_wc * points[i]).z());  // table plane is world z = 0
    const double s = dist / sigmaAt(cfg, cap->truth.trueDepthM[i]);
    maxSigmas = std::max(maxSigmas, s);
    beyond4 += s > 4.0 ? 1 : 0;
  }
  qInfo("table pixels with depth: %zu, beyond 4 sigma: %zu (Gaussian expects ~%.0f), max %.2f sigma",
        tablePixels, beyond4, tablePixels * 6.3e-5, maxSigmas);
  QVERIFY(tablePixels > 250000);
  // A Gaussian puts 6.3e-5 of its samples beyond 4 sigma; allow 3x that, and nothing beyond 6 sigma.
  QVERIFY(beyond4 <= static_cast<size_t>(3 * 6.3e-5 * tablePixels) + 3);
  QVERIFY(maxSigmas < 6.0);
}

void TestSimDepthCamera::holeCoversPart() {
  const auto cfg = downwardConfig();
  auto cam = makeCamera(cfg);
  const auto cap = cam->render(0);
  const auto mask = cap.truth.partMask();
  const int W = cap.frame.width;
  size_t partPixels = 0, partHoles = 0, tableOutside = 0, tableOutsideHoles = 0, holesFarFromPart = 0;
  for (int v = 0; v < cap.frame.height; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const bool hole = !cap.frame.hasDepth(u, v);
      if (mask[i]) {
        ++partPixels;
        partHoles += hole ? 1 : 0;
        continue;
      }
      ++tableOutside;
      if (!hole) continue;
      ++tableOutsideHoles;
      // Table dropouts outside the silhouette are the projector's shadow: a band a few pixels wide next to
      // the part.
      bool nearPart = false;
      for (int du = -12; du <= 12 && !nearPart; ++du) {
        const int uu = u + du;
        if (uu >= 0 && uu < W) nearPart = mask[static_cast<size_t>(v) * W + uu] != 0;
      }
      holesFarFromPart += nearPart ? 0 : 1;
    }
  }
  const double coverage = double(partHoles) / partPixels;
  const double tableLoss = double(tableOutsideHoles) / tableOutside;
  qInfo(
      "part: %zu visible pixels, hole covers %.2f%%; table outside silhouette: %zu of %zu pixels empty "
      "(%.3f%%, "
      "projector shadow), %zu of them farther than 12 px from the part",
      partPixels, 100 * coverage, tableOutsideHoles, tableOutside, 100 * tableLoss, holesFarFromPart);
  // 200 x 120 mm at ~0.82-0.9 m with f = 570 px: roughly 130 x 80 px.
  QVERIFY(partPixels > 7000 && partPixels < 14000);
  QVERIFY(coverage >= 0.95);
  QVERIFY(tableLoss < 0.01);
  QCOMPARE(holesFarFromPart, size_t(0));

  // Without projector shadows only the part is missing.
  auto noShadowCfg = cfg;
  noShadowCfg.projectorShadows = false;
  const auto cap2 = makeCamera(noShadowCfg)->render(0);
  size_t extra = 0;
  for (size_t i = 0; i < mask.size(); ++i) extra += (!mask[i] && !isValidDepth(cap2.frame.depthM[i])) ? 1 : 0;
  QCOMPARE(extra, size_t(0));
}

void TestSimDepthCamera::clutterReturnsDepth() {
  auto cfg = downwardConfig();
  SimClutterObject box;
  box.shape = SimClutterObject::Shape::kBox;
  box.sizeM = {0.06, 0.05, 0.10};
  box.T_world_object =
      Eigen::Translation3d(0.22, 0.12, 0.0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  SimClutterObject cyl;
  cyl.shape = SimClutterObject::Shape::kCylinder;
  cyl.sizeM = {0.07, 0.07, 0.15};
  cyl.T_world_object = Eigen::Isometry3d(Eigen::Translation3d(-0.25, -0.1, 0.0));
  cfg.clutter = {box, cyl};
  auto cam = makeCamera(cfg);
  const auto cap = cam->render(0);
  const auto points = depthToOrganisedPoints(cap.frame, cam->intrinsics());
  const Eigen::Isometry3d T_wc = cam->T_world_camera();
  std::vector<double> boxTop, cylTop;
  for (size_t i = 0; i < points.size(); ++i) {
    if (cap.truth.surface[i] != SimDepthSurface::kClutter || !std::isfinite(points[i].x())) continue;
    const Eigen::Vector3d p = T_wc * points[i];
    if (cap.truth.incidenceRad[i] > 0.5) continue;  // the tops face the camera; side walls are steep
    (p.x() > 0 ? boxTop : cylTop).push_back(p.z());
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  QVERIFY(boxTop.size() > 1200);  // 60 x 50 mm at 0.8 m: ~43 x 36 px = ~1530
  QVERIFY(cylTop.size() > 1800);  // 70 mm diameter at 0.75 m: ~2220 px
  size_t shadow = 0;
  for (auto d : cap.truth.drop) shadow += d == SimDepthDrop::kShadow ? 1 : 0;
  qInfo("projector shadow beside the part and the two clutter objects: %zu pixels", shadow);
  QVERIFY(shadow > 100);  // vertical walls 0.10-0.15 m tall throw bands of a few pixels
  const double boxH = median(boxTop), cylH = median(cylTop);
  qInfo(
      "box top: %zu pixels, median height %.4f m (true 0.100); cylinder top: %zu pixels, median %.4f m "
      "(0.150)",
      boxTop.size(), boxH, cylTop.size(), cylH);
  QVERIFY(std::abs(boxH - 0.10) < 3e-4);
  QVERIFY(std::abs(cylH - 0.15) < 3e-4);
  const double s = sigmaAt(cfg, kCameraHeightM - 0.10);
  for (double h : boxTop) QVERIFY(std::abs(h - 0.10) < 6 * s);
}

void TestSimDepthCamera::noiseMatchesModel() {
  const auto cfg = downwardConfig(false);
  const auto cap = makeCamera(cfg)->render(3);
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (size_t i = 0; i < cap.frame.depthM.size(); ++i) {
    if (!isValidDepth(cap.frame.depthM[i])) continue;
    const double e = cap.frame.depthM[i] - cap.truth.trueDepthM[i];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  QCOMPARE(n, size_t(640 * 480));
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  const double model = sigmaAt(cfg, kCameraHeightM);
  qInfo(
      "table at %.2f m: measured noise std %.4f mm, model %.4f mm (k = %.4f /m, %.2f mm at 1 m), mean %.4f "
      "mm",
      kCameraHeightM, stddev * 1e3, model * 1e3, cfg.noiseK, cfg.noiseK * 1e3, mean * 1e3);
  QVERIFY(std::abs(stddev / model - 1.0) < 0.02);
  QVERIFY(std::abs(mean) < 0.02 * model);
  // 1-3 mm at 1 m, as devices.md states for the Astra S.
  QVERIFY(cfg.noiseK * 1.0 >= 1e-3 && cfg.noiseK * 1.0 <= 3e-3);
}

void TestSimDepthCamera::grazingPixelsDropped() {
  // Camera 0.25 m above an unbounded table, axis 65 deg from the table normal: the top rows see it at > 78
  // deg.
  SimDepthCameraConfig cfg;
  const double tilt = 65.0 * kPi / 180.0;
  cfg.T_world_camera = lookFrom({0, 0, 0.25}, {0, std::sin(tilt), -std::cos(tilt)}, {1, 0, 0});
  cfg.tableSizeXM = 0.0;
  cfg.tableSizeYM = 0.0;
  cfg.projectorShadows = false;
  const auto cap = makeCamera(cfg)->render(0);
  size_t grazing = 0, kept = 0, wrong = 0;
  for (size_t i = 0; i < cap.frame.depthM.size(); ++i) {
    if (cap.truth.surface[i] != SimDepthSurface::kTable) continue;
    const double z = cap.truth.trueDepthM[i];
    if (z < cfg.intrinsics.minDepthM || z > cfg.intrinsics.maxDepthM) continue;
    const bool has = isValidDepth(cap.frame.depthM[i]);
    if (cap.truth.incidenceRad[i] > cfg.maxIncidenceRad) {
      ++grazing;
      wrong += has ? 1 : 0;
      QVERIFY(cap.truth.drop[i] == SimDepthDrop::kGrazing);
    } else {
      ++kept;
      wrong += has ? 0 : 1;
    }
  }
  qInfo(
      "tilted view: %zu in-range table pixels beyond %.0f deg incidence (all dropped), %zu below (all kept)",
      grazing, cfg.maxIncidenceRad * 180 / kPi, kept);
  QVERIFY(grazing > 5000);
  QVERIFY(kept > 100000);
  QCOMPARE(wrong, size_t(0));

  // The threshold is configurable: at 89 deg those pixels come back.
  auto wide = cfg;
  wide.maxIncidenceRad = 89.0 * kPi / 180.0;
  const auto cap2 = makeCamera(wide)->render(0);
  QVERIFY(cap2.frame.validCount() > cap.frame.validCount() + grazing / 2);
}

void TestSimDepthCamera::outOfRangeDropped() {
  auto cfg = downwardConfig(false);
  cfg.intrinsics.maxDepthM = 0.85;  // the table at 0.9 m is now too far
  const auto cap = makeCamera(cfg)->render(0);
  QCOMPARE(cap.frame.validCount(), size_t(0));
  QVERIFY(cap.truth.drop[240 * 640 + 320] == SimDepthDrop::kOutOfRange);
}

void TestSimDepthCamera::quantisationSteps() {
  auto cfg = downwardConfig(false);
  cfg.quantStepAt1mM = 0.003;
  const auto cap = makeCamera(cfg)->render(0);
  std::vector<float> levels;
  for (float d : cap.frame.depthM) {
    QVERIFY(isValidDepth(d));
    const double k = 1.0 / (d * cfg.quantStepAt1mM);  // integer disparity level
    QVERIFY(std::abs(k - std::round(k)) < 1e-3);
    levels.push_back(d);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  qInfo("quantised table at 0.9 m: %zu distinct depth levels, step %.2f mm", levels.size(),
        levels.size() > 1 ? (levels[1] - levels[0]) * 1e3 : 0.0);
  QVERIFY(levels.size() >= 3 && levels.size() <= 20);
}

void TestSimDepthCamera::deterministicForSeed() {
  auto cfg = downwardConfig();
  const auto a = makeCamera(cfg)->render(5);
  const auto b = makeCamera(cfg)->render(5);
  QVERIFY(a.frame.depthM == b.frame.depthM);
  auto single = cfg;
  single.threads = 1;
  QVERIFY(makeCamera(single)->render(5).frame.depthM == a.frame.depthM);  // independent of the thread split

  auto other = cfg;
  other.seed = 43;
  const auto c = makeCamera(other)->render(5);
  const auto d = makeCamera(cfg)->render(6);
  size_t valid = 0, diffSeed = 0, diffFrame = 0;
  for (size_t i = 0; i < a.frame.depthM.size(); ++i) {
    if (!isValidDepth(a.frame.depthM[i])) {
      QVERIFY(!isValidDepth(c.frame.depthM[i]));  // the noise never changes which pixels have depth
      continue;
    }
    ++valid;
    diffSeed += a.frame.depthM[i] != c.frame.depthM[i] ? 1 : 0;
    diffFrame += a.frame.depthM[i] != d.frame.depthM[i] ? 1 : 0;
  }
  QVERIFY(diffSeed > 0.99 * valid);
  QVERIFY(diffFrame > 0.99 * valid);

  // capture() advances frames: the first two captures are frames 0 and 1.
  auto cam = makeCamera(cfg);
  QVERIFY(cam->connect().ok());
  auto f0 = cam->capture(1.0);
  auto f1 = cam->capture(1.0);
  QVERIFY(f0.ok() && f1.ok());
  QCOMPARE(f0->time, 0.0);
  QCOMPARE(f1->time, 1.0 / cfg.frameRateHz);
  QVERIFY(f0->depthM == cam->render(0).frame.depthM);
  QVERIFY(f1->depthM == cam->render(1).frame.depthM);
}

void TestSimDepthCamera::partPoseMovesHole() {
  auto cam = makeCamera(downwardConfig());
  auto centroidU = [](const SimDepthCapture& cap) {
    double su = 0;
    size_t n = 0;
    for (size_t i = 0; i < cap.truth.surface.size(); ++i)
      if (cap.truth.surface[i] == SimDepthSurface::kPart) {
        su += double(i % cap.frame.width);
        ++n;
      }
    return su / n;
  };
  const double u0 = centroidU(cam->render(0));
  const Eigen::Isometry3d moved(Eigen::Translation3d(0.1, 0.0, 0.0));
  cam->setPartPose(moved);
  QVERIFY(cam->groundTruthT_world_part().isApprox(moved));
  const auto cap = cam->render(0);
  QVERIFY(cap.truth.T_world_part.isApprox(moved));
  // 0.1 m along world x = image x at ~0.85 m: ~65 px.
  const double du = centroidU(cap) - u0;
  qInfo("moving the part 0.1 m moves its hole by %.1f px", du);
  QVERIFY(du > 55 && du < 75);
}

void TestSimDepthCamera::badConfigsGiveErrors() {
  auto expectError = [](SimDepthCameraConfig c, const char* field) {
    auto r = SimDepthCamera::create(std::move(c));
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kInvalidArgument);
    QVERIFY2(r.error().toString().find(field) != std::string::npos, r.error().toString().c_str());
  };
  auto c = downwardConfig(false);
  c.intrinsics.fx = 0.0;
  expectError(c, "fx");
  c = downwardConfig(false);
  c.intrinsics.fy = -1.0;
  expectError(c, "fy");
  c = downwardConfig(false);
  c.intrinsics.width = 0;
  expectError(c, "size");
  c = downwardConfig(false);
  c.intrinsics.minDepthM = 2.0;
  c.intrinsics.maxDepthM = 2.0;
  expectError(c, "minDepthM");
  c = downwardConfig(false);
  c.noiseK = -0.001;
  expectError(c, "noiseK");
  c = downwardConfig(false);
  c.maxIncidenceRad = 2.0;
  expectError(c, "maxIncidenceRad");
  c = downwardConfig(false);
  c.T_world_camera.linear() *= 2.0;
  expectError(c, "T_world_camera");
  c = downwardConfig(false);
  c.clutter.push_back(
      SimClutterObject{SimClutterObject::Shape::kBox, {0.1, 0.0, 0.1}, Eigen::Isometry3d::Identity()});
  expectError(c, "clutter object 0");
  c = downwardConfig(false);
  c.threads = 0;
  expectError(c, "threads");
  QVERIFY(validateIntrinsics(astraSIntrinsics()).ok());
}

void TestSimDepthCamera::captureNeedsConnection() {
  auto cam = makeCamera(downwardConfig(false));
  QCOMPARE(cam->status().state, ConnectionState::kDisconnected);
  QVERIFY(cam->isSimulated());
  QCOMPARE(cam->driver(), std::string("sim"));
  auto r = cam->capture(1.0);
  QVERIFY(!r.ok());
  QCOMPARE(r.error().code, core::ErrorCode::kDeviceError);
  QVERIFY(cam->connect().ok());
  QCOMPARE(cam->status().state, ConnectionState::kConnected);
  auto bad = cam->capture(0.0);
  QVERIFY(!bad.ok());
  QCOMPARE(bad.error().code, core::ErrorCode::kInvalidArgument);
  QVERIFY(cam->capture(1.0).ok());
  cam->disconnect();
  QVERIFY(!cam->capture(1.0).ok());
}

void TestSimDepthCamera::depthToPointsRoundTrip() {
  const DepthIntrinsics in = astraSIntrinsics();
  core::Rng rng(7);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double z = 0.4 + 1.6 * rng.uniform();
    const Eigen::Vector3d p((rng.uniform() - 0.5) * z, (rng.uniform() - 0.5) * 0.75 * z, z);
    Eigen::Vector2d uv;
    QVERIFY(projectToPixel(p, in, uv));
    worst = std::max(worst, (backProject(uv.x(), uv.y(), p.z(), in) - p).norm());
  }
  QVERIFY(worst < 1e-9);
  Eigen::Vector2d uv;
  QVERIFY(!projectToPixel({0.1, 0.1, 0.0}, in, uv));

  // Through a frame: a point on pixel centre (u, v) at float depth comes back exactly (up to float depth).
  DepthIntrinsics small{4, 3, 500.0, 510.0, 1.5, 1.0, 0.4, 2.0};
  DepthFrame f;
  f.width = 4;
  f.height = 3;
  f.depthM.assign(12, 1.0f);
  const auto pts = depthToPoints(f, small, false);
  QCOMPARE(pts.size(), size_t(12));
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) {
      Eigen::Vector2d back;
      QVERIFY(projectToPixel(pts[v * 4 + u], small, back));
      QVERIFY((back - Eigen::Vector2d(u, v)).norm() < 1e-9);
    }
  // Convention: +x right, +y down.
  QVERIFY(pts[3].x() > 0 && pts[3].y() < 0);  // pixel (3, 0): right of centre, top row
  QVERIFY(pts[8].x() < 0 && pts[8].y() > 0);  // pixel (0, 2): left, bottom row
}

void TestSimDepthCamera::organisedCloudHasNaNs() {
  DepthIntrinsics small{3, 2, 500.0, 500.0, 1.0, 0.5, 0.4, 2.0};
  DepthFrame f;
  f.width = 3;
  f.height = 2;
  f.depthM = {1.0f, kNoDepth, 0.8f, std::nanf(""), 1.2f, -1.0f};
  QCOMPARE(f.validCount(), size_t(3));
  const auto org = depthToOrganisedPoints(f, small);
  QCOMPARE(org.size(), size_t(6));
  QVERIFY(std::isnan(org[1].x()) && std::isnan(org[1].y()) && std::isnan(org[1].z()));
  QVERIFY(std::isnan(org[3].z()) && std::isnan(org[5].z()));
  QCOMPARE(org[4].z(), 1.2f * 1.0);
  const auto flat = depthToPoints(f, small, false);
  QCOMPARE(flat.size(), size_t(3));
  QCOMPARE(flat[1].z(), double(0.8f));
}

QTEST_GUILESS_MAIN(TestSimDepthCamera)
#include "tst_sim_depth_camera.moc"
