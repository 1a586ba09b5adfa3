// SimLineCamera + SimStrobe: a rendered dark-field pass over the mirror housing with known defects.
#include <QtTest>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include "core/geometry/ray_caster.h"
#include "core/mesh/demo_parts.h"
#include "devices/sim/sim_line_camera.h"
#include "devices/sim/sim_strobe.h"

using namespace specscan;
using namespace specscan::devices;

namespace {

constexpr double kSpeed = 0.05;      // m/s, the plan's default travel speed
constexpr double kStartS = -5.0e-3;  // travel coordinate of the first line (m)
constexpr double kPassM = 10.0e-3;   // length of the pass

// A pass over the top of the mirror: camera at the working distance looking along -n, travelling along +x.
struct Scene {
  core::Mesh mesh;
  core::CameraOptics optics;
  Eigen::Vector3d top, n, x, y;
  core::PartDefects defects;
  double lineRate = 0.0;
  int lines = 0;

  Eigen::Isometry3d pose(double t) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = -n;
    T.linear() = R;
    T.translation() = top + optics.workingDistanceM * n + (kStartS + kSpeed * t) * x;
    return T;
  }
};

Scene makeScene() {
  Scene s;
  s.mesh = core::makeMirrorHousing(96);
  s.mesh.computeNormals();
  auto caster = core::RayCaster::build(s.mesh);
  const Eigen::AlignedBox3d b = s.mesh.bounds();
  const core::RayHit h = caster->intersect(
      Eigen::Vector3d(b.center().x(), b.center().y(), b.max().z() + 0.05), -Eigen::Vector3d::UnitZ());
  s.top = h.point;
  s.n = s.mesh.faceNormals[h.triangle];
  s.x = (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(s.n) * s.n).normalized();
  s.y = (-s.n).cross(s.x);
  s.lineRate = s.optics.lineRateHz(kSpeed);
  s.lines = static_cast<int>(std::ceil(kPassM / kSpeed * s.lineRate));
  // Surface point under travel coordinate a (from the first line's start) and line coordinate b.
  auto onSurface = [&](double a, double bb) {
    const Eigen::Vector3d o = s.top + s.optics.workingDistanceM * s.n + (kStartS + a) * s.x + bb * s.y;
    return caster->intersect(o, -s.n).point;
  };
  core::PartDefect scratch;  // across the travel (across the light plane), 3 mm long
  scratch.type = core::DefectType::kScratch;
  for (int k = 0; k <= 6; ++k) scratch.points.push_back(onSurface(7.0e-3, 1.0e-3 + k * 0.5e-3));
  scratch.width = 60e-6;
  scratch.depth = 10e-6;
  core::PartDefect dent;
  dent.type = core::DefectType::kDent;
  dent.centre = onSurface(4.0e-3, -3.0e-3);
  dent.radius = 0.5e-3;
  dent.depth = 20e-6;
  core::PartDefect dust;
  dust.type = core::DefectType::kDust;
  dust.centre = onSurface(2.0e-3, 2.0e-3);
  dust.radius = 6e-6;
  s.defects.defects = {scratch, dent, dust};
  return s;
}

struct Rig {
  std::shared_ptr<SimStrobe> strobe;
  std::unique_ptr<SimLineCamera> camera;
};

Rig makeRig(const Scene& s, SimLineCameraParams params = {},
            LinePixelFormat format = LinePixelFormat::kMono8) {
  Rig r;
  r.strobe = std::make_shared<SimStrobe>();
  (void)r.strobe->connect();
  (void)r.strobe->setEnabled(true);
  params.optics = s.optics;
  auto cam = SimLineCamera::create("line camera", s.mesh, s.defects, params, r.strobe);
  if (!cam) qFatal("%s", cam.error().toString().c_str());
  r.camera = std::move(*cam);
  r.camera->setPoseSource([&s](double t) { return s.pose(t); });
  LineCameraConfig cfg;
  cfg.lineRateHz = s.lineRate;
  cfg.linesPerFrame = s.lines;
  cfg.pixelFormat = format;
  auto c = r.camera->configure(cfg);
  if (!c) qFatal("%s", c.error().toString().c_str());
  return r;
}

struct Stats {
  double mean = 0.0, sigma = 0.0;
  size_t count = 0;
};

Stats statsOf(const LineFrame& f, int id, bool onPart = true) {
  double s = 0.0, s2 = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < f.data.size(); ++i) {
    if (f.truthDefectId[i] != id) continue;
    if (onPart && std::isnan(f.truthPoints[3 * i])) continue;
    s += f.data[i];
    s2 += double(f.data[i]) * f.data[i];
    ++n;
  }
  Stats st;
  st.count = n;
  if (n) {
    st.mean = s / n;
    st.sigma = std::sqrt(std::max(0.0, s2 / n - st.mean * st.mean));
  }
  return st;
}

int linesSpanned(const LineFrame& f, int id) {
  int lo = f.lines, hi = -1;
  for (int j = 0; j < f.lines; ++j)
    for (int i = 0; i < f.width; ++i)
      if (f.truthDefectId[size_t(j) * f.width + i] == id) {
        lo = std::min(lo, j);
        hi = std::max(hi, j);
      }
  return hi >= lo ? hi - lo + 1 : 0;
}

}  // namespace

class TestSimLineCamera : public QObject {
  Q_OBJECT
 private:
  Scene scene_ = makeScene();

 private slots:
  void defectsAreBrightOnDarkBackground() {
    Rig rig = makeRig(scene_);
    auto f = rig.camera->renderFrame(0.0);
    QVERIFY2(f.ok(), f.ok() ? "" : f.error().toString().c_str());
    QCOMPARE(f->width, 2048);
    QCOMPARE(f->lines, scene_.lines);
    const Stats bg = statsOf(*f, -1);
    QVERIFY(bg.count > 1000000);
    qInfo("background: mean %.2f DN, sigma %.2f DN over %zu px", bg.mean, bg.sigma, bg.count);
    const char* names[] = {"scratch", "dent", "dust"};
    for (int id = 0; id < 3; ++id) {
      const Stats d = statsOf(*f, id);
      qInfo("%s: %zu px, mean %.1f DN = %.1fx background, %.1f sigma above it", names[id], d.count, d.mean,
            d.mean / bg.mean, (d.mean - bg.mean) / bg.sigma);
      QVERIFY(d.count > 0);
      QVERIFY(d.mean >= 5.0 * bg.mean);
      QVERIFY(d.mean - bg.mean >= 10.0 * bg.sigma);
    }
  }

  void dustIsBelowTheAreaThreshold() {
    Rig rig = makeRig(scene_);
    auto f = rig.camera->renderFrame(0.0);
    QVERIFY(f.ok());
    const Stats bg = statsOf(*f, -1);
    const double threshold = bg.mean + 10.0 * std::max(1.0, bg.sigma);
    // Bright pixels (above threshold) near each defect, and its truth pixels.
    std::map<int, int> bright, truth;
    for (size_t i = 0; i < f->data.size(); ++i) {
      if (f->truthDefectId[i] >= 0) ++truth[f->truthDefectId[i]];
      if (f->data[i] <= threshold || std::isnan(f->truthPoints[3 * i])) continue;
      const Eigen::Vector3d p(f->truthPoints[3 * i], f->truthPoints[3 * i + 1], f->truthPoints[3 * i + 2]);
      for (int id = 0; id < 3; ++id)
        if (scene_.defects.defects[id].distanceTo(p) < 20e-6) ++bright[id];
    }
    qInfo("pixels: scratch %d bright / %d truth, dent %d / %d, dust %d / %d (area threshold 30 px)",
          bright[0], truth[0], bright[1], truth[1], bright[2], truth[2]);
    QVERIFY(bright[2] > 0 && bright[2] < 30);
    QVERIFY(truth[2] > 0 && truth[2] < 30);
    QVERIFY(bright[0] > 30 && bright[1] > 30);
  }

  void truthPointsLieOnTheDefects() {
    Rig rig = makeRig(scene_);
    auto f = rig.camera->renderFrame(0.0);
    QVERIFY(f.ok());
    double worst = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < f->data.size(); ++i) {
      const int id = f->truthDefectId[i];
      if (id < 0) continue;
      QVERIFY(!std::isnan(f->truthPoints[3 * i]));
      const Eigen::Vector3d p(f->truthPoints[3 * i], f->truthPoints[3 * i + 1], f->truthPoints[3 * i + 2]);
      worst = std::max(worst, scene_.defects.defects[id].distanceTo(p));
      ++n;
    }
    qInfo("%zu defect pixels; largest distance of their truth point to the defect: %.2f um", n, worst * 1e6);
    QVERIFY(n > 0);
    QVERIFY(worst < 0.1e-3);
  }

  void strobeOffOrUntriggeredIsDark() {
    Rig rig = makeRig(scene_);
    QVERIFY(rig.strobe->setEnabled(false).ok());
    auto off = rig.camera->renderFrame(0.0);
    QVERIFY(off.ok());
    const Stats all = statsOf(*off, -1, false);
    const Stats scratch = statsOf(*off, 0);
    qInfo("strobe off: background mean %.2f DN, scratch mean %.2f DN", all.mean, scratch.mean);
    QVERIFY(all.mean < 5.0);
    QVERIFY(std::abs(scratch.mean - all.mean) < 1.0);  // no defect signal
    // Pulse mode waiting for software triggers that never come: also dark. With triggers: light again.
    StrobeConfig pc;
    pc.mode = StrobeMode::kPulse;
    pc.triggerSource = StrobeTriggerSource::kSoftware;
    pc.pulseWidthS = 100e-6;
    QVERIFY(rig.strobe->configure(pc).ok());
    QVERIFY(rig.strobe->setEnabled(true).ok());
    auto untriggered = rig.camera->renderFrame(0.0, 200);
    QVERIFY(untriggered.ok());
    QVERIFY(statsOf(*untriggered, -1, false).mean < 5.0);
    // A fault keeps it dark and shows in the health and status.
    rig.strobe->injectFault("over temperature");
    QCOMPARE(rig.strobe->status().state, ConnectionState::kFault);
    QCOMPARE(rig.strobe->health().errors.size(), size_t(1));
    QVERIFY(!rig.strobe->setEnabled(true).ok());
    QCOMPARE(rig.strobe->lightFraction(0.0, 100e-6), 0.0);
    rig.strobe->clearFaults();
    QVERIFY(!rig.strobe
                 ->configure(
                     StrobeConfig{StrobeMode::kContinuous, 150.0, 50e-6, StrobeTriggerSource::kCameraLine})
                 .ok());
  }

  void brightnessScalesTheSignal() {
    Rig rig = makeRig(scene_);
    auto full = rig.camera->renderFrame(0.0);
    StrobeConfig half;
    half.brightnessPercent = 50.0;
    QVERIFY(rig.strobe->configure(half).ok());
    auto dim = rig.camera->renderFrame(0.0);
    QVERIFY(full.ok() && dim.ok());
    const double black = 0.01 * 255;
    const double ratio = (statsOf(*dim, 1).mean - black) / (statsOf(*full, 1).mean - black);
    qInfo("dent signal at 50%% / 100%% brightness: %.3f", ratio);
    QVERIFY(std::abs(ratio - 0.5) < 0.05);
  }

  void doubleLineRateStretchesTwice() {
    Rig rig = makeRig(scene_);
    auto normal = rig.camera->renderFrame(0.0);
    LineCameraConfig cfg = rig.camera->config();
    cfg.lineRateHz *= 2.0;
    cfg.exposureS = 50e-6;
    cfg.linesPerFrame = 2 * scene_.lines;
    QVERIFY(rig.camera->configure(cfg).ok());
    auto fast = rig.camera->renderFrame(0.0);
    QVERIFY(normal.ok() && fast.ok());
    const int a = linesSpanned(*normal, 1), b = linesSpanned(*fast, 1);
    qInfo("dent spans %d lines at the matched rate, %d at 2x (ratio %.3f)", a, b, double(b) / a);
    QVERIFY(a > 100);
    QVERIFY(std::abs(double(b) / a - 2.0) < 0.03);
    // Across the line nothing changes: the dent's width in pixels stays.
    auto widthOf = [](const LineFrame& f, int id) {
      int lo = f.width, hi = -1;
      for (size_t i = 0; i < f.data.size(); ++i)
        if (f.truthDefectId[i] == id) {
          lo = std::min(lo, int(i % f.width));
          hi = std::max(hi, int(i % f.width));
        }
      return hi - lo + 1;
    };
    QVERIFY(std::abs(widthOf(*normal, 1) - widthOf(*fast, 1)) <= 2);
  }

  void deterministicForASeed() {
    Rig a = makeRig(scene_), b = makeRig(scene_);
    SimLineCameraParams other;
    other.seed = 2;
    Rig c = makeRig(scene_, other);
    auto fa = a.camera->renderFrame(0.0, 300), fb = b.camera->renderFrame(0.0, 300),
         fc = c.camera->renderFrame(0.0, 300);
    QVERIFY(fa.ok() && fb.ok() && fc.ok());
    QVERIFY(fa->data == fb->data);
    QVERIFY(fa->truthDefectId == fb->truthDefectId);
    QVERIFY(fa->data != fc->data);
    SimLineCameraParams single;
    single.threads = 1;
    Rig d = makeRig(scene_, single);
    QVERIFY(d.camera->renderFrame(0.0, 300)->data == fa->data);  // threads do not change the image
  }

  void mono12UsesTheFullRange() {
    Rig rig = makeRig(scene_, {}, LinePixelFormat::kMono12);
    auto f = rig.camera->renderFrame(0.0);
    QVERIFY(f.ok());
    QCOMPARE(f->pixelFormat, LinePixelFormat::kMono12);
    const uint16_t mx = *std::max_element(f->data.begin(), f->data.end());
    const Stats bg = statsOf(*f, -1), dent = statsOf(*f, 1);
    qInfo("Mono12: max %u, background %.1f DN, dent %.1f DN", mx, bg.mean, dent.mean);
    QVERIFY(mx <= 4095);
    QVERIFY(mx > 255);
    QVERIFY(dent.mean >= 5.0 * bg.mean);
  }

  void packetLossMarksFramesIncomplete() {
    Rig rig = makeRig(scene_);
    rig.camera->setPacketLoss(0.1, 0.5);
    auto f = rig.camera->renderFrame(0.0, 1000);
    QVERIFY(f.ok());
    qInfo("10%% packet loss, 50%% resent: %d of 1000 lines missing", f->missingLines);
    QVERIFY(f->incomplete);
    QVERIFY(f->missingLines > 20 && f->missingLines < 100);
    int zeroLines = 0;
    for (int j = 0; j < f->lines; ++j) {
      bool zero = true;
      for (int i = 0; i < f->width && zero; ++i) zero = f->at(j, i) == 0;
      zeroLines += zero;
    }
    QCOMPARE(zeroLines, f->missingLines);
  }

  void boundedQueueDropsAndCounts() {
    SimLineCameraParams p;
    p.queueCapacity = 2;
    Rig rig = makeRig(scene_, p);
    LineCameraConfig cfg = rig.camera->config();
    cfg.linesPerFrame = 64;
    QVERIFY(rig.camera->configure(cfg).ok());
    QVERIFY(!rig.camera->start().ok());  // not connected
    QVERIFY(rig.camera->connect().ok());
    rig.camera->setPacketLoss(0.05, 0.5);
    QVERIFY(rig.camera->start().ok());
    QVERIFY(!rig.camera->configure(cfg).ok());  // busy
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (rig.camera->stats().droppedFrames < 3 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    rig.camera->stop();
    const LineCameraStats st = rig.camera->stats();
    qInfo("queue of 2: %s frames delivered, %s dropped, %s lines, %s missing / %s resent packets",
          qPrintable(QString::number(st.frames)), qPrintable(QString::number(st.droppedFrames)),
          qPrintable(QString::number(st.lines)), qPrintable(QString::number(st.missingPackets)),
          qPrintable(QString::number(st.resentPackets)));
    QCOMPARE(st.frames, uint64_t(2));
    QVERIFY(st.droppedFrames >= 3);
    QCOMPARE(st.lines, (st.frames + st.droppedFrames) * 64);
    QVERIFY(st.missingPackets > 0 && st.resentPackets > 0);
    auto f0 = rig.camera->popFrame(0.1), f1 = rig.camera->popFrame(0.1);
    QVERIFY(f0.ok() && f1.ok());
    QCOMPARE(f0->id, uint64_t(0));
    QCOMPARE(f1->id, uint64_t(1));
    QCOMPARE(f1->startTime, 64.0 / scene_.lineRate);
    auto none = rig.camera->popFrame(0.05);
    QVERIFY(!none.ok());
    QCOMPARE(none.error().code, core::ErrorCode::kTimeout);
    // Line-start mode needs a trigger source.
    cfg.triggerMode = LineTriggerMode::kLineStart;
    QVERIFY(rig.camera->configure(cfg).ok());
    QVERIFY(!rig.camera->start().ok());
    QVERIFY(rig.camera->setLineTriggerSource([&](uint64_t k) { return double(k) / scene_.lineRate; }));
    QVERIFY(rig.camera->start().ok());
    auto g = rig.camera->popFrame(5.0);
    rig.camera->stop();
    QVERIFY(g.ok());
    QCOMPARE(g->lines, 64);
  }

  void badConfigsGiveClearErrors_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("offset");
    QTest::addColumn<int>("lines");
    QTest::addColumn<double>("rate");
    QTest::addColumn<double>("exposure");
    QTest::addColumn<int>("mono12");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("rate above max") << 2048 << 0 << 100 << 60000.0 << 10e-6 << 0 << "line rate";
    QTest::newRow("width not x8") << 1020 << 0 << 100 << 7000.0 << 10e-6 << 0 << "multiple of 8";
    QTest::newRow("zero lines") << 2048 << 0 << 0 << 7000.0 << 10e-6 << 0 << "lines per frame";
    QTest::newRow("roi outside") << 1024 << 1536 << 100 << 7000.0 << 10e-6 << 0 << "exceeds the sensor";
    QTest::newRow("exposure > period") << 2048 << 0 << 100 << 20000.0 << 100e-6 << 0 << "line period";
    QTest::newRow("mono12 bandwidth") << 2048 << 0 << 100 << 40000.0 << 10e-6 << 1 << "bandwidth";
  }
  void badConfigsGiveClearErrors() {
    QFETCH(int, width);
    QFETCH(int, offset);
    QFETCH(int, lines);
    QFETCH(double, rate);
    QFETCH(double, exposure);
    QFETCH(int, mono12);
    QFETCH(QString, mentions);
    Rig rig = makeRig(scene_);
    LineCameraConfig cfg;
    cfg.widthPx = width;
    cfg.offsetXPx = offset;
    cfg.linesPerFrame = lines;
    cfg.lineRateHz = rate;
    cfg.exposureS = exposure;
    cfg.pixelFormat = mono12 ? LinePixelFormat::kMono12 : LinePixelFormat::kMono8;
    auto r = rig.camera->configure(cfg);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kInvalidArgument);
    QVERIFY2(QString::fromStdString(r.error().message).contains(mentions), r.error().message.c_str());
  }

  void roiRendersThePartOfTheLine() {
    Rig rig = makeRig(scene_);
    auto full = rig.camera->renderFrame(0.0, 50);
    LineCameraConfig cfg = rig.camera->config();
    cfg.widthPx = 512;
    cfg.offsetXPx = 768;
    QVERIFY(rig.camera->configure(cfg).ok());
    auto roi = rig.camera->renderFrame(0.0, 50);
    QVERIFY(full.ok() && roi.ok());
    QCOMPARE(roi->width, 512);
    for (int j = 0; j < 50; j += 7)
      for (int i = 0; i < 512; i += 31) {
        QCOMPARE(roi->truthPoints[3 * (size_t(j) * 512 + i)],
                 full->truthPoints[3 * (size_t(j) * 2048 + 768 + i)]);
      }
  }

  void renderSpeed() {
    Rig rig = makeRig(scene_);
    const int lines = 4096;
    (void)rig.camera->renderFrame(0.0, 256);  // warm up
    const auto t0 = std::chrono::steady_clock::now();
    auto f = rig.camera->renderFrame(0.0, lines);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY(f.ok());
    const double mpx = 2048.0 * lines / s / 1e6;
    const double realMpx = 2048.0 * scene_.lineRate / 1e6;
    qInfo("render speed: %.1f Mpx/s on %d threads with ground truth (real time %.1f Mpx/s: %.1fx faster)",
          mpx, rig.camera->params().threads, realMpx, mpx / realMpx);
    // Reported, not gated: timings on a shared 2-core CI machine are too noisy for a hard limit. The issue's
    // goal is 10x real time; see the report for the figures measured.
    QVERIFY(mpx > 0.5);
    SimLineCameraParams noTruth;
    noTruth.groundTruth = false;
    Rig bare = makeRig(scene_, noTruth);
    const auto t1 = std::chrono::steady_clock::now();
    auto g = bare.camera->renderFrame(0.0, lines);
    const double s1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    QVERIFY(g.ok() && !g->hasTruth());
    qInfo("render speed without ground truth: %.1f Mpx/s (%.1fx real time)", 2048.0 * lines / s1 / 1e6,
          2048.0 * lines / s1 / 1e6 / realMpx);
    // Steady state of a long run: frames handed back for reuse (no allocation, no first touch), with and
    // without the dense truth point plane.
    auto recycledMpx = [&](Rig& r, double& best) {
      auto w = r.camera->renderFrame(0.0, lines);
      QVERIFY(w.ok());
      r.camera->recycleFrame(std::move(*w));
      best = 0.0;
      for (int k = 0; k < 2; ++k) {
        const auto t = std::chrono::steady_clock::now();
        auto h = r.camera->renderFrame(0.0, lines);
        const double sk = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        QVERIFY(h.ok());
        r.camera->recycleFrame(std::move(*h));
        best = std::max(best, 2048.0 * lines / sk / 1e6);
      }
    };
    double mpxRecycled = 0.0, mpxIds = 0.0, mpxBare = 0.0;
    recycledMpx(rig, mpxRecycled);
    SimLineCameraParams idsOnly;
    idsOnly.truthPoints = false;
    Rig ids = makeRig(scene_, idsOnly);
    recycledMpx(ids, mpxIds);
    recycledMpx(bare, mpxBare);
    qInfo(
        "recycled frames: %.1f Mpx/s with ground truth, %.1f Mpx/s with defect ids only, %.1f Mpx/s "
        "without ground truth",
        mpxRecycled, mpxIds, mpxBare);
  }

  void recycledFramesAreIdentical() {
    // Reused buffers must not leak old contents: render, recycle, render other sizes and lost lines, and
    // compare with fresh frames from a camera that never recycles.
    SimLineCameraParams p;
    Rig a = makeRig(scene_, p), b = makeRig(scene_, p);
    a.camera->setPacketLoss(0.1, 0.5);
    b.camera->setPacketLoss(0.1, 0.5);
    for (int lines : {400, 300, 500}) {
      auto fa = a.camera->renderFrame(0.0, lines, 7), fb = b.camera->renderFrame(0.0, lines, 7);
      QVERIFY(fa.ok() && fb.ok());
      QVERIFY(fa->missingLines > 0);
      QVERIFY(fa->data == fb->data);
      QVERIFY(fa->truthDefectId == fb->truthDefectId);
      QCOMPARE(fa->truthPoints.size(), fb->truthPoints.size());
      QVERIFY(std::memcmp(fa->truthPoints.data(), fb->truthPoints.data(),
                          fa->truthPoints.size() * sizeof(float)) == 0);  // NaN-safe
      a.camera->recycleFrame(std::move(*fa));
    }
    // Without the point plane: the same defect ids, no points.
    p.truthPoints = false;
    Rig c = makeRig(scene_, p);
    c.camera->setPacketLoss(0.1, 0.5);
    auto fc = c.camera->renderFrame(0.0, 300, 7), fb = b.camera->renderFrame(0.0, 300, 7);
    QVERIFY(fc.ok() && fb.ok());
    QVERIFY(fc->hasTruth() && fc->truthPoints.empty());
    QVERIFY(fc->data == fb->data);
    QVERIFY(fc->truthDefectId == fb->truthDefectId);
  }
};

QTEST_GUILESS_MAIN(TestSimLineCamera)
#include "tst_sim_line_camera.moc"
