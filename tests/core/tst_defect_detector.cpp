// Both detection strategies on generated dark-field images (scratches, pits, dust, vignetting, noise) and on
// a few BSData photographs.
#include <QtTest>
#include <functional>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>

#include "core/inspection/defect_detector.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"
#include "core/inspection/image.h"

using namespace specscan::core;

namespace {

DetectorParams params(DetectorStrategy s) {
  return detectorPreset(DetectorPreset::kDarkField, s);
}

std::vector<Detection> detect(const Image& img, const DetectorParams& p) {
  auto r = detectDefects(img.view(), p);
  if (!r) qFatal("detection failed: %s", r.error().toString().c_str());
  return std::move(*r);
}

// Micro-averaged counts over a set of seeded scenes.
DetectionCounts syntheticCounts(DetectorStrategy s, int scenes) {
  DetectionCounts total;
  for (int i = 0; i < scenes; ++i) {
    SyntheticSceneOptions o;
    o.width = 1024;
    o.height = 1024;
    o.seed = 100 + i;
    const SyntheticScene scene = makeSyntheticScene(o);
    total += evaluateImage(detect(scene.image, params(s)), scene.truth).counts;
  }
  return total;
}

// A dark, slightly noisy surface (seeded) of the dark-field cell.
// A crop of a simulated scan from tests/core/data.
Result<Image> fixture(const std::string& name) {
  return loadImage(std::string(SPECSCAN_DETECTOR_DATA_DIR) + "/" + name);
}

Image darkSurface(int w, int h, unsigned seed) {
  Image img(w, h);
  unsigned state = seed;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      state = state * 1664525u + 1013904223u;
      img.row(y)[x] = static_cast<std::uint8_t>(18 + (state >> 29));  // 18..25
    }
  return img;
}

// Adds `v` to a pixel, saturating.
void addAt(Image& img, int x, int y, double v) {
  if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) return;
  img.row(y)[x] = static_cast<std::uint8_t>(std::min(255.0, img.row(y)[x] + v));
}

// Adds a straight stroke (step walls) of `width` px from (x0, y0) to (x1, y1).
void stroke(Image& img, double x0, double y0, double x1, double y1, double width, double v) {
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const double t = std::clamp(((x - x0) * dx + (y - y0) * dy) / len2, 0.0, 1.0);
      if (std::hypot(x - (x0 + t * dx), y - (y0 + t * dy)) <= 0.5 * width) addAt(img, x, y, v);
    }
}

// Adds a Gaussian lobe (a specular highlight) of `peak` grey levels, sigma sx x sy px, centred at (cx, cy).
void addLobe(Image& img, double cx, double cy, double sx, double sy, double peak) {
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const double dx = (x - cx) / sx, dy = (y - cy) / sy;
      addAt(img, x, y, peak * std::exp(-0.5 * (dx * dx + dy * dy)));
    }
}

// Adds a dent of `radius` px as the simulator renders it in dark field: the slope profile
// 0.35 + 0.65 r (1 - r^2) / max, a bright ring around a dimmer plateau.
void addDent(Image& img, double cx, double cy, double radius, double gain = 90.0) {
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const double r = std::hypot(x - cx, y - cy) / radius;
      if (r < 1.0) addAt(img, x, y, gain * (0.35 + 0.65 * r * (1.0 - r * r) / 0.3849001794597505));
    }
}

// Two detections: one scratch whose box satisfies `scratchBox`, one other (the dent) satisfying `dentBox`.
void expectScratchAndDent(const std::vector<Detection>& dets,
                          const std::function<bool(const PixelBox&)>& scratchBox,
                          const std::function<bool(const PixelBox&)>& dentBox) {
  QCOMPARE(static_cast<int>(dets.size()), 2);
  int scratches = 0;
  for (const Detection& d : dets)
    if (d.defectClass == DefectClass::kScratch) {
      ++scratches;
      QVERIFY(scratchBox(d.box));
    } else {
      QVERIFY(dentBox(d.box));
    }
  QCOMPARE(scratches, 1);
}

}  // namespace

class TestDefectDetector : public QObject {
  Q_OBJECT

 private slots:
  void blankImageHasNoDetections() {
    Image flat(640, 480);
    for (int y = 0; y < 480; ++y) std::fill(flat.row(y), flat.row(y) + 640, std::uint8_t(40));
    SyntheticSceneOptions o;
    o.width = 640;
    o.height = 480;
    o.scratches = o.pits = o.dust = 0;
    const SyntheticScene noisy = makeSyntheticScene(o);  // vignetting + noise, no defects
    for (auto s : {DetectorStrategy::kPaper, DetectorStrategy::kDefault}) {
      QVERIFY(detect(flat, params(s)).empty());
      QCOMPARE(static_cast<int>(detect(noisy.image, params(s)).size()), 0);
    }
  }

  void findsScratchesAndPits() {
    SyntheticSceneOptions o;
    o.width = 1024;
    o.height = 1024;
    o.dust = 0;
    const SyntheticScene scene = makeSyntheticScene(o);
    const auto dets = detect(scene.image, params(DetectorStrategy::kDefault));
    const ImageEvaluation ev = evaluateImage(dets, scene.truth);
    QCOMPARE(ev.counts.fn, 0);
    QCOMPARE(ev.counts.fp, 0);
    for (size_t i = 0; i < dets.size(); ++i) {
      const Detection& d = dets[i];
      QVERIFY(d.score >= 0.0 && d.score <= 1.0);
      QVERIFY(d.areaPx >= params(DetectorStrategy::kDefault).minAreaPx);
      QVERIFY(d.maxIntensity >= d.meanIntensity);
      QVERIFY(d.contrast > 0.0);
      QVERIFY(d.contour.size() >= 2);
      const std::string& truthLabel = scene.truth.regions[ev.truthOfDetection[i]].label;
      // The class follows the shape: lines are scratches, discs are pits.
      QCOMPARE(std::string(defectClassName(d.defectClass)), truthLabel);
    }
  }

  void dustBelowAreaThresholdIsRejected() {
    SyntheticSceneOptions o;
    o.width = 800;
    o.height = 600;
    o.scratches = o.pits = 0;
    o.dust = 60;
    const SyntheticScene scene = makeSyntheticScene(o);
    QVERIFY(scene.dust.size() > 40);
    for (auto s : {DetectorStrategy::kPaper, DetectorStrategy::kDefault}) {
      const auto dets = detect(scene.image, params(s));
      QVERIFY2(dets.empty(), strategyName(s));
    }
    // With reportDust the default strategy labels them instead of dropping them silently.
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.reportDust = true;
    const auto dust = detect(scene.image, p);
    QVERIFY(dust.size() > scene.dust.size() / 2);
    for (const auto& d : dust) {
      QCOMPARE(d.defectClass, DefectClass::kDust);
      QVERIFY(d.score <= 0.5);
    }
  }

  void defaultIsAtLeastAsGoodAsThePaper() {
    const DetectionCounts paper = syntheticCounts(DetectorStrategy::kPaper, 6);
    const DetectionCounts mine = syntheticCounts(DetectorStrategy::kDefault, 6);
    qInfo("synthetic set: paper TP %d FP %d FN %d F %.3f; default TP %d FP %d FN %d F %.3f", paper.tp,
          paper.fp, paper.fn, paper.f1(), mine.tp, mine.fp, mine.fn, mine.f1());
    QVERIFY(mine.f1() >= paper.f1());
    QVERIFY(mine.f1() >= 0.95);
  }

  void darkPolarityAndMono16() {
    // Dark pits on a bright surface: found only with dark (or both) polarity.
    Image img(400, 300, PixelFormat::kMono16);
    for (int y = 0; y < 300; ++y)
      for (int x = 0; x < 400; ++x) {
        const bool pit = (x - 200) * (x - 200) + (y - 150) * (y - 150) < 64;
        img.at16(x, y) = static_cast<std::uint16_t>((pit ? 800 : 3000) + ((x * 7 + y * 13) % 5) * 16);
      }
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(detect(img, p).empty());
    p.polarity = DefectPolarity::kDark;
    auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kPit);
    QVERIFY(dets[0].meanIntensity < 1500);  // reported in input units
    QVERIFY(qAbs(dets[0].box.x + dets[0].box.width / 2.0 - 200) < 2);
    p.polarity = DefectPolarity::kBoth;
    QCOMPARE(static_cast<int>(detect(img, p).size()), 1);
    QCOMPARE(static_cast<int>(detect(img, params(DetectorStrategy::kPaper)).size()),
             1);  // Canny is polarity-blind
  }

  void largeRingDentIsOneDetection() {
    // A dent 320 px across rendered as the simulator does (dark field): the slope profile
    // 0.35 + 0.65 r (1 - r^2) / max, a bright ring around a dimmer plateau. It is larger than the median's
    // 80 px window, so without the background opening it is taken for background.
    Image img = darkSurface(1024, 1024, 3);
    const double cx = 500, cy = 520;
    addDent(img, cx, cy, 160);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.x + dets[0].box.width / 2.0 - cx) < 8);
    QVERIFY(qAbs(dets[0].box.y + dets[0].box.height / 2.0 - cy) < 8);
    QVERIFY(dets[0].box.width > 280);
    DetectorParams noOpening = params(DetectorStrategy::kDefault);
    noOpening.backgroundOpeningCells = 0;
    const auto before = detect(img, noOpening);
    qInfo("ring dent without the background opening: %d detections", static_cast<int>(before.size()));
    QVERIFY(before.size() != 1 || before[0].box.width < 280);
  }

  void ringArcsOfADentMergeIntoOne() {
    // Three arcs of one ring 200 px across with gaps of ~50 px (more than the fixed 32 px merge distance):
    // merged by the distance relative to their size.
    Image img = darkSurface(800, 800, 5);
    const double cx = 400, cy = 400, radius = 100;
    const double pi = 3.14159265358979;
    for (int k = 0; k < 3; ++k) {
      const double a0 = k * 2.0 * pi / 3.0, a1 = a0 + 2.0 * pi / 3.0 - 0.55;  // ~55 px gap each
      for (double a = a0; a < a1; a += 0.002)
        for (int t = -3; t <= 3; ++t)
          addAt(img, static_cast<int>(cx + (radius + t) * std::cos(a)),
                static_cast<int>(cy + (radius + t) * std::sin(a)), 80);
    }
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    DetectorParams fixedOnly = params(DetectorStrategy::kDefault);
    fixedOnly.mergeRelative = 0.0;
    QVERIFY(detect(img, fixedOnly).size() > 1);
  }

  void twoWholeDentsStayApart() {
    // Two dents (320 and 160 px across) 100 px apart, within half the larger's size: two defects, as both are
    // solid and of comparable size. A small solid piece 60 px below the larger one (a rim fragment, under a
    // quarter of its size) still joins it.
    Image img = darkSurface(1024, 1024, 7);
    addDent(img, 250, 400, 160);
    addDent(img, 590, 400, 80);
    for (int y = 620; y < 644; ++y)
      for (int x = 238; x < 262; ++x) addAt(img, x, y, 70.0);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QCOMPARE(p.mergeSolidApartRatio, 0.25);
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    QVERIFY(dets[0].box.x < 100 && dets[0].box.bottom() > 640);  // the larger dent with its piece
    QVERIFY(dets[1].box.x > 500);
    DetectorParams anyReach = p;
    anyReach.mergeSolidApartRatio = 0.0;
    QCOMPARE(static_cast<int>(detect(img, anyReach).size()), 1);
  }

  void scratchRunningOutOfADentIsItsOwnDetection() {
    // A dent 240 px across and a scratch 8 px wide that starts inside it and runs 380 px out are one region:
    // the part a disk of splitBlobRadiusPx fits in is the dent, the long thin rest the scratch.
    Image img = darkSurface(1024, 1024, 19);
    addDent(img, 400, 400, 120);
    stroke(img, 420, 420, 720, 650, 8, 60);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QCOMPARE(p.splitBlobRadiusPx, 16);
    expectScratchAndDent(
        detect(img, p), [](const PixelBox& b) { return b.x > 480 && b.right() > 700; },  // outside the dent
        [](const PixelBox& b) { return b.x < 290 && b.right() < 540; });
    DetectorParams whole = p;
    whole.splitBlobRadiusPx = 0;
    whole.splitBrightStrokeGrey = 0.0;  // it needs the radius
    whole.splitDentOnShading = false;   // so does this
    QCOMPARE(static_cast<int>(detect(img, whole).size()), 1);
  }

  void scratchOutOfACutDentIsItsOwnDetection() {
    // A dent 200 px across cut by the frame's left side to a segment 25 px deep, with a scratch running out
    // of it: the disk fits only with the segment continued beyond the side, and its outline off the side is
    // an arc whose chord is the segment's contact with the side (132 px), so the two are split.
    Image img = darkSurface(700, 600, 29);
    addDent(img, -75, 300, 100);
    stroke(img, 10, 300, 400, 420, 8, 60);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitCutDentArc);
    expectScratchAndDent(
        detect(img, p), [](const PixelBox& b) { return b.x > 20 && b.right() > 380; },
        [](const PixelBox& b) { return b.x == 0 && b.right() < 40; });
  }

  void scratchAlongTheFrameSideIsOneDetection() {
    // A 240 x 600 px crop of the simulated bottle pass 955 (seed 51): a bent scratch runs 79 px along the
    // frame's left side. Continued beyond the side, its band there holds the dent's disk; its outline is an
    // arc whose chord at the side (171 px) is twice the contact, so it is no cut dent and stays one scratch.
    auto img = fixture("scratch_along_side.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    DetectorParams byDisk = p;
    byDisk.splitCutDentArc = false;
    QCOMPARE(static_cast<int>(detect(*img, byDisk).size()), 2);
  }

  void bentScratchPassingADentStaysApart() {
    // A dent 200 px across and a bent scratch 50 px beside it: beyond the fixed merging distance, within
    // the dent's relative reach (half its size). The bent scratch's hull is hollow, so the solid-apart test
    // does not see it whole; its outline spans 170-300 px from the dent's centre (a rim arc would span its
    // own width).
    Image img = darkSurface(1024, 1024, 37);
    addDent(img, 300, 300, 100);
    stroke(img, 450, 150, 470, 330, 8, 60);
    stroke(img, 470, 330, 440, 560, 8, 60);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QCOMPARE(p.mergeRadialSpreadRatio, 0.5);
    QCOMPARE(static_cast<int>(detect(img, p).size()), 2);
    DetectorParams gather = p;
    gather.mergeRadialSpreadRatio = 0.0;
    QCOMPARE(static_cast<int>(detect(img, gather).size()), 1);
  }

  void brightScratchAcrossADentIsItsOwnDetection() {
    // A scratch 8 px wide, 106 px long, that lies on a dent 240 px across and runs only 28 px out of it (too
    // little for the dent split's reach): brighter than the dent's broad level by ~80 grey levels, it is the
    // part of the region above the region's grey opening.
    Image img = darkSurface(1024, 1024, 31);
    addDent(img, 400, 400, 120);
    stroke(img, 430, 430, 510, 500, 8, 80);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QCOMPARE(p.splitBrightStrokeGrey, 24.0);
    expectScratchAndDent(
        detect(img, p), [](const PixelBox& b) { return b.x >= 420 && b.right() <= 520 && b.width > 70; },
        [](const PixelBox& b) { return b.x < 290 && b.width > 200; });
    DetectorParams shapeOnly = p;
    shapeOnly.splitBrightStrokeGrey = 0.0;
    QCOMPARE(static_cast<int>(detect(img, shapeOnly).size()), 1);
    // A dent alone holds no such stroke: its broad ring is its own level.
    Image plain = darkSurface(1024, 1024, 31);
    addDent(plain, 400, 400, 120);
    QCOMPARE(static_cast<int>(detect(plain, p).size()), 1);
  }

  void shallowCrossingWithAGapInItsSkeletonIsSplit() {
    // A thin and a wide curved scratch crossing at a shallow angle, cut from a simulated scan (mouse
    // pass 393 at seed 22): thinning leaves a 2 px cycle at the crossing, so the skeleton has two junctions
    // 2 px apart that no branch joins, each with a loop.
    auto img = fixture("shallow_crossing.png");
    QVERIFY2(img.ok(), img.ok() ? "" : img.error().message.c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitJunctionGap);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    for (const Detection& d : dets) QCOMPARE(d.defectClass, DefectClass::kScratch);
    DetectorParams joinedOnly = p;
    joinedOnly.splitJunctionGap = false;
    QCOMPARE(static_cast<int>(detect(*img, joinedOnly).size()), 1);
  }

  void scratchAcrossAHighlightIsFound() {
    // A broad highlight (a Gaussian lobe, sigma 60 px) with a sharp scratch 180 px long inside it: the region
    // is the lobe's, whose soft outline the shading tests reject. The stroke above the region's broad level
    // is kept on its own.
    Image img = darkSurface(1024, 1024, 41);
    addLobe(img, 500, 500, 60, 60, 120);
    stroke(img, 420, 460, 580, 540, 8, 70);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitBrightStrokeOnShading);
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    QVERIFY(dets[0].box.x >= 410 && dets[0].box.right() <= 592 && dets[0].box.width > 150);
    DetectorParams whole = p;
    whole.splitBrightStrokeOnShading = false;
    QVERIFY(detect(img, whole).empty());
    // The highlight alone stays rejected.
    Image plain = darkSurface(1024, 1024, 41);
    addLobe(plain, 500, 500, 60, 60, 120);
    QVERIFY(detect(plain, p).empty());
  }

  void dentBesideAHighlightIsFound() {
    // A 480 x 420 px crop of the simulated mirror pass 1595 (seed 41): a dent 370 px across, cut by the
    // line's end, with a broad saturated highlight across its lower half that runs on to the left. Dent and
    // highlight are one region, whose soft outline the sharpness test rejects. The steep arc of the dent's
    // rim is found on the region's outline and the part inside its circle is kept as the dent.
    auto img = fixture("dent_beside_highlight.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitDentOnShading);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    const PixelBox& b = dets[0].box;
    QVERIFY2(std::abs(b.x - 110) <= 6 && std::abs(b.y - 80) <= 6 && b.right() == img->width() &&
                 std::abs(b.height - 335) <= 8,
             qPrintable(QString("%1 %2 %3 x %4").arg(b.x).arg(b.y).arg(b.width).arg(b.height)));
    QVERIFY(dets[0].circleRadiusPx > 150.0);  // centred on its rim's circle
    DetectorParams whole = p;
    whole.splitDentOnShading = false;
    QVERIFY(detect(*img, whole).empty());
  }

  void scratchAcrossAHighlightStreakIsFound() {
    // A 400 x 300 px crop of the simulated mouse pass 503 (seed 53): a scratch 18 px wide crosses a
    // highlight streak about as thick. Scratch and streak are one region, rejected for the streak's soft
    // outline; split into its two crossing strokes, the scratch passes the sharpness test alone, the streak
    // does not.
    auto img = fixture("crossing_highlight.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitCrossingOnShading);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    const PixelBox& b = dets[0].box;
    QVERIFY2(std::abs(b.x - 79) <= 4 && std::abs(b.y - 25) <= 4 && std::abs(b.width - 42) <= 6 &&
                 std::abs(b.height - 236) <= 6,
             qPrintable(QString("%1 %2 %3 x %4").arg(b.x).arg(b.y).arg(b.width).arg(b.height)));
    DetectorParams whole = p;
    whole.splitCrossingOnShading = false;
    QVERIFY(detect(*img, whole).empty());
  }

  void scratchEndingByADentIsADefectOfItsOwn() {
    // A 720 x 400 px crop of the simulated mouse pass 281 (seed 51): a bent scratch ends 1-2 px from a
    // whole dent. Within the fixed merge distance, yet it spans distances from the dent's centre far beyond
    // the dent's rim: two defects.
    auto img = fixture("scratch_by_dent.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeRadialSpreadNear);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    int pits = 0, scratches = 0;
    for (const Detection& d : dets) {
      pits += d.defectClass == DefectClass::kPit ? 1 : 0;
      scratches += d.defectClass == DefectClass::kScratch ? 1 : 0;
    }
    QCOMPARE(pits, 1);
    QCOMPARE(scratches, 1);
    DetectorParams near = p;
    near.mergeRadialSpreadNear = false;
    QCOMPARE(static_cast<int>(detect(*img, near).size()), 1);
  }

  void wideScratchsPieceAtTheSideJoinsIt() {
    // The simulated bottle pass 418 (seed 11, 240 x 348 px): a scratch 30 px wide, of which the frame's side
    // leaves a compact, solid piece 35 x 29 px with a gap of a few pixels. The piece is no dent (it is hardly
    // wider than the stroke), so the fixed distance still joins them.
    auto img = fixture("wide_scratch_cut_piece.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeRadialSpreadNear);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    QCOMPARE(dets[0].box.x, 0);
  }

  void highlightPartsOfSplitsAreDropped_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("cls");
    // Mouse pass 503 at seed 51 (380 x 240 px): a highlight streak across a dent, split from it as a
    // scratch running out of the dent.
    QTest::newRow("streak on a dent") << "streak_on_dent.png" << static_cast<int>(DefectClass::kPit);
    // Bottle pass 277 at seed 51 (the last 400 lines): a scratch ends in a highlight at the frame's end;
    // the brighter scratch was split from the highlight, which was kept as a dent.
    QTest::newRow("scratch into a highlight")
        << "scratch_into_highlight.png" << static_cast<int>(DefectClass::kScratch);
  }
  void highlightPartsOfSplitsAreDropped() {
    QFETCH(QString, file);
    QFETCH(int, cls);
    auto img = fixture(file.toStdString());
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.judgeSplitParts);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(static_cast<int>(dets[0].defectClass), cls);
    DetectorParams asSplit = p;
    asSplit.judgeSplitParts = false;
    QCOMPARE(static_cast<int>(detect(*img, asSplit).size()), 2);
  }

  void overlappingDentsAreTwoDetections() {
    // Two dents 200 px across whose centres lie 150 px apart: one region, the union of two disks with a
    // bright lens where both bowls add. Cut at its two cusps, its outline is two arcs of two circles: two
    // pits, each centred on its own rim.
    Image img = darkSurface(700, 500, 41);
    addDent(img, 250, 250, 100);
    addDent(img, 400, 250, 100);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitOverlappingDents);
    auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    std::sort(dets.begin(), dets.end(),
              [](const Detection& a, const Detection& b) { return a.centreX < b.centreX; });
    const double cx[2] = {250.0, 400.0};
    for (int k = 0; k < 2; ++k) {
      const Detection& d = dets[static_cast<size_t>(k)];
      QCOMPARE(d.defectClass, DefectClass::kPit);
      QVERIFY2(std::abs(d.centreX - cx[k]) <= 4.0 && std::abs(d.centreY - 250.0) <= 4.0 &&
                   std::abs(d.circleRadiusPx - 100.0) <= 5.0,
               qPrintable(QString("%1, %2 r %3").arg(d.centreX).arg(d.centreY).arg(d.circleRadiusPx)));
    }
    DetectorParams whole = p;
    whole.splitOverlappingDents = false;
    QCOMPARE(static_cast<int>(detect(img, whole).size()), 1);
  }

  void singleDentIsNotSplit() {
    // One dent: no cusp, nothing to split (its dark bowl centre is a hole, not a cavity of its outline).
    Image one = darkSurface(500, 500, 43);
    addDent(one, 250, 250, 120);
    QCOMPARE(static_cast<int>(detect(one, params(DetectorStrategy::kDefault)).size()), 1);
    // Cut by the frame's left side through its centre: the dark centre reaches the side.
    Image cut = darkSurface(400, 500, 47);
    addDent(cut, 0, 250, 120);
    QCOMPARE(static_cast<int>(detect(cut, params(DetectorStrategy::kDefault)).size()), 1);
  }

  void overlappingDentsCutByTheFrameAreTwoDetections() {
    // The last 363 lines of the simulated mouse pass 169 (seed 71, the first 800 px of its width): two dents
    // overlap, the left one cut by the line's start, both by the frame's end. One cusp lies in the frame, the
    // other beyond its end; the left dent's outline lies on both sides of the side it is cut by.
    auto img = fixture("overlapping_dents_cut.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    std::sort(dets.begin(), dets.end(),
              [](const Detection& a, const Detection& b) { return a.box.x < b.box.x; });
    QCOMPARE(dets[0].box.x, 0);
    QVERIFY2(dets[1].box.x > 250 && dets[1].box.right() > 650,
             qPrintable(QString("%1 .. %2").arg(dets[1].box.x).arg(dets[1].box.right())));
    for (const Detection& d : dets) QCOMPARE(d.defectClass, DefectClass::kPit);
    DetectorParams whole = p;
    whole.splitOverlappingDents = false;
    QCOMPARE(static_cast<int>(detect(*img, whole).size()), 1);
  }

  void dentAcrossABendIsOneDetection() {
    // The first 400 lines of the simulated mirror pass 1825 (seed 81): one dent, cut by the line's start and
    // the frame's first line, shows a small lobe where the surface bends. Its outline has a cusp and two
    // arcs, but the small arc's circle (83 px) has its centre inside the large one's (246 px, 193 px away):
    // one dent, not two overlapping (the previous build split off a sliver of 45 x 117 px).
    auto img = fixture("dent_across_bend.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const auto dets = detect(*img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kPit);
    QVERIFY2(dets[0].box.x < 310 && dets[0].box.right() >= img->width() - 1 && dets[0].box.y == 0,
             qPrintable(QString("%1 %2 %3 x %4")
                            .arg(dets[0].box.x)
                            .arg(dets[0].box.y)
                            .arg(dets[0].box.width)
                            .arg(dets[0].box.height)));
  }

  void dentCapsAtTheFramesEndsAreDents() {
    // Dents cut to caps 97 rows tall by the frame's last line (mouse pass 373 at seed 81: its last 300
    // lines, columns 150-949) and by its first line (mirror pass 765 at seed 83: its first 300 lines,
    // columns 940-1739). Each cap is elongated by the cut (4.0-4.1) and its rim measures sharpness
    // 0.167-0.170, under the elongated limit: as for a region cut by the left or right border, the cut limit.
    for (const char* name : {"dent_cap_at_frame_end.png", "dent_cap_at_first_line.png"}) {
      auto img = fixture(name);
      QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
      const DetectorParams p = params(DetectorStrategy::kDefault);
      QVERIFY(p.cutDentAtFrameEnd);
      const auto dets = detect(*img, p);
      QCOMPARE(static_cast<int>(dets.size()), 1);
      QCOMPARE(dets[0].defectClass, DefectClass::kPit);
      QVERIFY(dets[0].box.y == 0 || dets[0].box.bottom() == img->height());
      QVERIFY2(std::abs(dets[0].box.height - 97) <= 2 && dets[0].box.width > 380, name);
      // The cap's circle: its centre beyond the cut line, its radius at least half the cap's chord.
      const Detection& cap = dets[0];
      const bool atEnd = cap.box.bottom() == img->height();
      QVERIFY2((atEnd ? cap.centreY > img->height() : cap.centreY < 0.0) &&
                   cap.circleRadiusPx >= 0.5 * cap.box.width && cap.circleRadiusPx < cap.box.width,
               qPrintable(QString("%1: r %2 centre %3, %4")
                              .arg(name)
                              .arg(cap.circleRadiusPx)
                              .arg(cap.centreX)
                              .arg(cap.centreY)));
      DetectorParams byShape = p;
      byShape.cutDentAtFrameEnd = false;
      QVERIFY2(detect(*img, byShape).empty(), name);
    }
  }

  void thinScratchIsFoundInTheUnsmoothedImage() {
    // Columns 0-239 of the last 321 lines of the simulated mouse pass 634 (seed 81): a scratch 1 px wide,
    // 19-60 grey levels above a surface of 4-6, drawn in dashes of 9 rows 3-4 rows apart. The smoothing
    // leaves only dashes too small to judge; the unsmoothed image's dashes group into one line, the truth's
    // box.
    auto img = fixture("thin_scratch.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.thinLineMinLengthPx > 0.0);
    const auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    const PixelBox& b = dets[0].box;
    QVERIFY2(std::abs(b.x - 46) <= 2 && std::abs(b.y - 88) <= 2 && std::abs(b.width - 19) <= 2 &&
                 std::abs(b.height - 233) <= 2,
             qPrintable(QString("%1 %2 %3 x %4").arg(b.x).arg(b.y).arg(b.width).arg(b.height)));
    p.thinLineMinLengthPx = 0.0;
    QVERIFY(detect(*img, p).empty());
  }

  void shadingRisingToTheFramesEndIsNoThinLine() {
    // The last 240 lines of the simulated bottle pass 1168 (seed 73): the surface brightens from 20 to 27
    // grey levels over the frame's last 5 lines. Its pixels above the threshold lie in a band 131 x 5 px
    // along the end, as thin and long as a line, but not a ridge: nothing beyond the end, the surface
    // only a little darker before it.
    auto img = fixture("ramp_at_frame_end.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.thinLineMinLengthPx = 40.0;
    QVERIFY(detect(*img, p).empty());
  }

  void thinLinesAreNeitherNoiseNorDuplicates() {
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.thinLineMinLengthPx = 40.0;
    DetectorParams off = p;
    off.thinLineMinLengthPx = 0.0;
    // A dashed line 1 px wide, 30 grey levels: one scratch, which the smoothed image alone misses.
    Image dashed = darkSurface(600, 600, 5);
    for (int y = 100; y < 400; ++y)
      if (y % 12 < 9) addAt(dashed, 200 + (y - 100) / 12, y, 30.0);
    const auto line = detect(dashed, p);
    QCOMPARE(static_cast<int>(line.size()), 1);
    QCOMPARE(line[0].defectClass, DefectClass::kScratch);
    QVERIFY(line[0].box.y <= 101 && line[0].box.bottom() >= 395);
    QVERIFY(detect(dashed, off).empty());
    // The same dots 8 px apart do not group into a line.
    Image dots = darkSurface(600, 600, 5);
    for (int y = 100; y < 400; y += 8) addAt(dots, 200 + (y - 100) / 12, y, 30.0);
    QVERIFY(detect(dots, p).empty());
    // Noise of sigma 4.6 (10..38): a few pixels above the threshold, never a line.
    Image noisy(800, 800);
    unsigned state = 17;
    for (int y = 0; y < noisy.height(); ++y)
      for (int x = 0; x < noisy.width(); ++x) {
        int v = 10;
        for (int k = 0; k < 4; ++k) {
          state = state * 1664525u + 1013904223u;
          v += static_cast<int>(state >> 29);
        }
        noisy.row(y)[x] = static_cast<std::uint8_t>(v);
      }
    QVERIFY(detect(noisy, p).empty());
    // A scratch the smoothed image finds is found once.
    Image wide = darkSurface(600, 600, 5);
    stroke(wide, 100, 150, 450, 420, 3.0, 60.0);
    QCOMPARE(static_cast<int>(detect(wide, p).size()), 1);
    QCOMPARE(static_cast<int>(detect(wide, off).size()), 1);
  }

  void scratchesCrossingAtTheFirstLineAreTwo() {
    // The first 300 lines of the simulated mouse pass 137 (seed 72, columns 300-899): a thin scratch meets a
    // wide one within the wide one's width of the frame's first line. The thin one's stub beyond the
    // crossing ends at the line, and the wide one runs 44 px from the crossing: as the frame cuts both, the
    // stub is an arm (no spur) and the wide one need not be a scratch's length. The thinning also leaves a
    // small loop at the crossing that took the pixel joining the wide one's arm to it.
    auto img = fixture("crossing_at_first_line.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitSideArms);
    auto dets = detect(*img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    std::sort(dets.begin(), dets.end(),
              [](const Detection& a, const Detection& b) { return a.box.x < b.box.x; });
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);  // the thin one, 426 px across
    QVERIFY2(dets[0].box.width > 400 && dets[1].box.x > 470 && dets[1].box.width < 40 && dets[1].box.y <= 1,
             qPrintable(QString("%1 x %2 at %3; %4 x %5 at %6, %7")
                            .arg(dets[0].box.width)
                            .arg(dets[0].box.height)
                            .arg(dets[0].box.x)
                            .arg(dets[1].box.width)
                            .arg(dets[1].box.height)
                            .arg(dets[1].box.x)
                            .arg(dets[1].box.y)));
    DetectorParams pruned = p;
    pruned.splitSideArms = false;
    QCOMPARE(static_cast<int>(detect(*img, pruned).size()), 1);
  }

  void glintCoreInAHighlightIsNoDent() {
    // The last 440 lines of the simulated bottle pass 1233 (seed 72): a glint, rejected as a highlight,
    // whose steep core lies on a circle and passes the sharpness test alone (0.15). It peaks like a glint
    // (peak ratio 2.5), so it is no dent in the highlight.
    auto img = fixture("glint_lobe_core.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.dentOnShadingGlint);
    QVERIFY(detect(*img, p).empty());
    DetectorParams bySharpness = p;
    bySharpness.dentOnShadingGlint = false;
    QCOMPARE(static_cast<int>(detect(*img, bySharpness).size()), 1);
  }

  void scratchAtTheFrameEndIsWhole() {
    // The last 208 lines of the simulated bottle pass 521 (seed 51): a wide scratch runs into the frame's
    // end. Its edges raise the sigma of the last row of cells; continued beyond the end as a rising ramp,
    // that sigma outlasted the noise's opening and raised the threshold there, and the scratch lost its
    // middle (two detections, 124 and 40 px long).
    auto img = fixture("scratch_at_frame_end.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    const auto dets = detect(*img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    const PixelBox& b = dets[0].box;
    QVERIFY2(b.x == 0 && std::abs(b.width - 224) <= 4 && b.bottom() >= img->height() - 1,
             qPrintable(QString("%1 %2 %3 x %4").arg(b.x).arg(b.y).arg(b.width).arg(b.height)));
  }

  void highlightAloneIsNotADentOnShading() {
    // A long, broad highlight (a Gaussian lobe, sigma 50 x 600 px) running beside the frame's right side:
    // its outline holds no steep arc, so it stays rejected.
    Image img = darkSurface(320, 2400, 43);
    addLobe(img, 150, 1200, 50, 600, 200);
    QVERIFY(detect(img, params(DetectorStrategy::kDefault)).empty());
  }

  void dentInAFramesCornerIsFound() {
    // A dent 120 px across cut by the frame's right side and its last line (97 x 97 px left in the frame,
    // like bottle pass 996 at seed 1). Beyond two reflected edges the background grid is reflected twice:
    // the cut dent became a bright quadrant there, the background opening took the dent for background and
    // the region's mean fell below it.
    Image img = darkSurface(450, 700, 23);
    addDent(img, 449 - 36, 699 - 36, 60);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].box.right() >= 449 && dets[0].box.bottom() >= 699);
    QVERIFY(dets[0].box.width > 80 && dets[0].box.height > 80);
  }

  void bluntPeakedElongatedRegionIsAHighlight() {
    // An elongated lobe with soft flanks (a highlight) and an elongated plateau with soft flanks (a dent seen
    // obliquely): both blunt, only the lobe peaked (2.1 against 1.2). The other edge and glint tests are
    // opened up so that this one decides.
    Image img = darkSurface(1024, 1024, 29);
    addLobe(img, 300, 500, 14, 90, 90);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double px = std::abs(x - 700.0) - 14.0, py = std::abs(y - 500.0) - 140.0;
        const double out = std::max(px, py);  // > 0 outside the plateau's rectangle
        if (out < 12.0) addAt(img, x, y, 60.0 * std::min(1.0, (12.0 - out) / 12.0));
      }
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.minEdgeSharpness = p.minEdgeSharpnessElongated = p.minEdgeSharpnessCut = 0.001;
    p.maxPeakRatio = 100.0;
    p.minEdgeStep = p.minEdgeStepCut = 0.0;
    p.maxPeakRatioBlunt = 0.0;
    const auto both = detect(img, p);
    QCOMPARE(static_cast<int>(both.size()), 2);
    const Detection& lobe = both[0].box.x < 500 ? both[0] : both[1];
    const Detection& plateau = both[0].box.x < 500 ? both[1] : both[0];
    QVERIFY(lobe.elongation >= p.scratchElongation && plateau.elongation >= p.scratchElongation);
    QVERIFY2(lobe.peakRatio > plateau.peakRatio + 0.2,
             qPrintable(QString("lobe %1, plateau %2").arg(lobe.peakRatio).arg(plateau.peakRatio)));
    p.maxPeakRatioBlunt = 0.5 * (lobe.peakRatio + plateau.peakRatio);
    p.bluntEdgeSharpness = std::max(lobe.edgeSharpness, plateau.edgeSharpness) + 0.01;
    const auto kept = detect(img, p);
    QCOMPARE(static_cast<int>(kept.size()), 1);
    QVERIFY(kept[0].box.x > 500);  // the plateau
    const DetectorParams preset = params(DetectorStrategy::kDefault);
    QCOMPARE(preset.maxPeakRatioBlunt, 1.6);
    QCOMPARE(preset.bluntEdgeSharpness, 0.23);
  }

  void faintDashedScratchIsOneDetection() {
    // A faint scratch broken into 5 dashes of 120 px with 45 px gaps (grazing light): one detection.
    Image img = darkSurface(1200, 400, 7);
    for (int d = 0; d < 5; ++d)
      for (int x = 60 + d * 165; x < 60 + d * 165 + 120; ++x)
        for (int t = -1; t <= 1; ++t) addAt(img, x, 200 + x / 20 + t, 30);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    QVERIFY(dets[0].box.width > 700);
  }

  void pointLikeDustIsRejectedAtAnyBrightness() {
    // Particles below a pixel, bright enough that smoothing spreads them over >= minAreaPx pixels: still
    // dust.
    Image img = darkSurface(640, 480, 9);
    int particles = 0;
    for (int y = 40; y < 440; y += 60)
      for (int x = 40; x < 600; x += 70, ++particles)
        for (int dy = 0; dy < 3; ++dy)
          for (int dx = 0; dx < 3; ++dx) addAt(img, x + dx, y + dy, 235);
    DetectorParams p = params(DetectorStrategy::kDefault);
    DetectorParams noExtent = p;
    noExtent.dustMaxExtentPx = 0;
    noExtent.maxPeakRatio = 0.0;  // a blurred point is peaked as well: judge it by its extent alone
    const int byArea = static_cast<int>(detect(img, noExtent).size());
    qInfo("%d particles: %d pass the area threshold alone", particles, byArea);
    QVERIFY(byArea > 0);
    QVERIFY(detect(img, p).empty());
    p.reportDust = true;
    const auto dust = detect(img, p);
    QCOMPARE(static_cast<int>(dust.size()), particles);
    for (const auto& d : dust) QCOMPARE(d.defectClass, DefectClass::kDust);
  }

  void dustAtTheFramesEndIsDust() {
    // The last 177 lines of the simulated mouse pass 288 (seed 73, columns 200-599): a dust speck 5 rows tall
    // 2 rows above the frame's end. The smoothing reflects the frame there, and the box reaches the last row:
    // 6 x 8 px, 7 rows without the edge's own. Dust; the previous build reported a pit.
    auto img = fixture("dust_at_frame_end.png");
    QVERIFY2(img.ok(), img ? "" : img.error().toString().c_str());
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(detect(*img, p).empty());
    p.reportDust = true;
    const auto dust = detect(*img, p);
    QCOMPARE(static_cast<int>(dust.size()), 1);
    QCOMPARE(dust[0].defectClass, DefectClass::kDust);
    QCOMPARE(dust[0].box.bottom(), img->height());  // one past its last row
    QCOMPARE(dust[0].box.height, p.dustMaxExtentPx + 1);
  }

  void smoothShadingHasNoEdgeAndIsNotADefect() {
    // A specular lobe (Gaussian hump, sigma 60 px, 60 grey levels) narrower than the background opening
    // crosses the threshold without an edge: shading. A dent of the same height with a rim is kept.
    Image img = darkSurface(1024, 1024, 11);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double r2 = (x - 300.0) * (x - 300.0) + (y - 500.0) * (y - 500.0);
        addAt(img, x, y, 60.0 * std::exp(-r2 / (2.0 * 60.0 * 60.0)));
        if (std::hypot(x - 750.0, y - 500.0) < 60.0) addAt(img, x, y, 60.0);
      }
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.x + dets[0].box.width / 2.0 - 750) < 4);
    DetectorParams noEdge = params(DetectorStrategy::kDefault);
    noEdge.minEdgeStep = 0.0;
    QCOMPARE(static_cast<int>(detect(img, noEdge).size()), 1);  // the sharpness test rejects it as well
    noEdge.minEdgeSharpness = 0.0;
    noEdge.minEdgeSharpnessElongated = 0.0;
    QCOMPARE(static_cast<int>(detect(img, noEdge).size()), 2);
  }

  void smoothHighlightIsRejectedSharpScratchKept() {
    // An elongated specular glint (Gaussian, sigma 60 x 5 px, 120 grey levels: far steeper than the edge-step
    // test tolerates) and a scratch 4 px wide of the same contrast and length with step walls.
    Image img = darkSurface(1024, 512, 12);
    addLobe(img, 300, 150, 60, 5, 120);
    for (int y = 350; y < 354; ++y)
      for (int x = 600; x < 840; ++x) addAt(img, x, y, 120.0);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.y - 350) <= 3);
    QVERIFY(dets[0].edgeSharpness >= 0.3);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    DetectorParams noSharpness = params(DetectorStrategy::kDefault);
    noSharpness.minEdgeSharpness = 0.0;
    noSharpness.minEdgeSharpnessElongated = 0.0;
    noSharpness.maxPeakRatio = 0.0;  // the glint's peaked profile alone rejects it too
    QCOMPARE(static_cast<int>(detect(img, noSharpness).size()), 2);
  }

  void dentCutByTheFrameBorderIsFound() {
    // A dent 180 px across whose centre lies beyond the frame's right border (a narrow field, 320 px): a
    // bright plateau behind a sharp rim, cut by the border, is found once and reaches the border.
    Image img = darkSurface(320, 1024, 21);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 320; ++x)
        if (std::hypot(x - 330.0, y - 500.0) < 90.0) addAt(img, x, y, 90.0);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].box.right() >= 318);
    QVERIFY(qAbs(dets[0].box.y + dets[0].box.height / 2.0 - 500) < 8);
  }

  void dentCutByTheImagesSideIsCentredOnItsRim() {
    // Dents 240 px across as the simulator renders them, whose centres lie beyond the line's start (x = -50)
    // and before the first line (y = -40), and one whole: each is centred on the circle of its rim, not on
    // its box, and that circle's radius is the dent's. A scratch keeps its box's centre.
    Image img = darkSurface(1024, 1024, 5);
    addDent(img, -50, 600, 120);
    addDent(img, 600, -40, 120);
    addDent(img, 700, 600, 120);
    stroke(img, 200, 900, 500, 960, 6, 80);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 4);
    const std::vector<std::array<double, 2>> dents = {{-50, 600}, {600, -40}, {700, 600}};
    int scratches = 0;
    for (const Detection& d : dets) {
      if (d.defectClass == DefectClass::kScratch) {
        ++scratches;
        QCOMPARE(d.circleRadiusPx, 0.0);
        QCOMPARE(d.centreX, d.box.x + 0.5 * (d.box.width - 1));
        QCOMPARE(d.centreY, d.box.y + 0.5 * (d.box.height - 1));
        continue;
      }
      const auto near = std::min_element(dents.begin(), dents.end(), [&](const auto& a, const auto& b) {
        return std::hypot(d.centreX - a[0], d.centreY - a[1]) <
               std::hypot(d.centreX - b[0], d.centreY - b[1]);
      });
      const double err = std::hypot(d.centreX - (*near)[0], d.centreY - (*near)[1]);
      const double boxErr =
          std::hypot(d.box.x + 0.5 * d.box.width - (*near)[0], d.box.y + 0.5 * d.box.height - (*near)[1]);
      qInfo("dent at (%.0f, %.0f): centre off by %.1f px (box centre %.1f px), radius %.1f px", (*near)[0],
            (*near)[1], err, boxErr, d.circleRadiusPx);
      QVERIFY2(err < 4.0, qPrintable(QString::number(err)));
      QVERIFY(std::abs(d.circleRadiusPx - 120.0) < 6.0);
      if ((*near)[0] < 0 || (*near)[1] < 0) QVERIFY(boxErr > 40.0);  // what the box's centre would give
    }
    QCOMPARE(scratches, 1);
    // The paper strategy maps its boxes, as the paper did.
    for (const Detection& d : detect(img, params(DetectorStrategy::kPaper))) QCOMPARE(d.circleRadiusPx, 0.0);
  }

  void dentCutToASegmentIsAPit() {
    // A dent 240 px across whose centre lies 80 px beyond the line's start shows a segment 40 x 180 px:
    // elongated like a scratch, but its outline runs along the side and off it is one arc centred beyond
    // the side. A scratch crossing the side and one running along it stay scratches.
    Image img = darkSurface(1024, 1024, 13);
    addDent(img, -80, 300, 120);
    stroke(img, -20, 700, 300, 820, 8, 80);  // crossing the side
    stroke(img, 2, 900, 2, 1010, 6, 80);     // along the side
    const DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.classifyCutDents);
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 3);
    for (const Detection& d : dets) {
      if (d.box.y < 500) {
        QCOMPARE(d.defectClass, DefectClass::kPit);
        QVERIFY2(std::hypot(d.centreX + 80.0, d.centreY - 300.0) < 6.0,
                 qPrintable(QString("%1 %2").arg(d.centreX).arg(d.centreY)));
      } else {
        QCOMPARE(d.defectClass, DefectClass::kScratch);
      }
    }
    DetectorParams byShape = p;
    byShape.classifyCutDents = false;
    const auto before = detect(img, byShape);
    QCOMPARE(static_cast<int>(before.size()), 3);
    for (const Detection& d : before) QCOMPARE(d.defectClass, DefectClass::kScratch);
  }

  void roundishRegionOffACircleKeepsItsBoxCentre() {
    // A solid square plateau is a pit, but its outline is not a circle: its centre stays its box's centre.
    Image img = darkSurface(512, 512, 9);
    for (int y = 200; y < 300; ++y)
      for (int x = 150; x < 250; ++x) addAt(img, x, y, 90.0);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].defectClass, DefectClass::kPit);
    QCOMPARE(dets[0].circleRadiusPx, 0.0);
    QCOMPARE(dets[0].centreX, dets[0].box.x + 0.5 * (dets[0].box.width - 1));
  }

  void shadingRisingToTheFramesLastLinesIsNotADefect() {
    // A frame of 1012 lines (its last statistics cell holds 4 lines) whose last lines brighten smoothly, as
    // shading does at a pass's end: the threshold follows the background to the last line, nothing is found.
    // A scratch in the same frame is still found.
    const int h = 1012;
    Image img = darkSurface(1024, h, 23);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < 1024; ++x) addAt(img, x, y, 70.0 * std::exp((y - (h - 1)) / 25.0));
    for (int x = 300; x < 600; ++x)
      for (int t = -1; t <= 1; ++t) addAt(img, x, 400 + t, 60.0);
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.y - 399) <= 3);
  }

  void crossingScratchesAreTwoDetections() {
    // Two scratches 6 px wide crossing at 60 degrees (an X) are one connected region: split into one
    // detection per line, each a scratch whose box matches its own line.
    DetectorParams split = params(DetectorStrategy::kDefault);
    split.splitMinAngleDeg = 20.0;
    split.splitBySkeleton = false;  // the Hough split (the preset uses the skeleton's)
    Image img = darkSurface(1024, 1024, 31);
    stroke(img, 200, 300, 700, 300, 6, 70);  // horizontal
    stroke(img, 300, 100, 550, 533, 6, 70);  // 60 degrees, crossing the first near x = 415
    const auto dets = detect(img, split);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    for (const auto& d : dets) QCOMPARE(d.defectClass, DefectClass::kScratch);
    GroundTruth truth;
    truth.width = truth.height = 1024;
    truth.regions.push_back(TruthRegion::fromBox(BoxF{197, 297, 703, 303}, "scratch"));
    truth.regions.push_back(TruthRegion::fromBox(BoxF{297, 97, 553, 536}, "scratch"));
    const ImageEvaluation ev = evaluateImage(dets, truth);
    QCOMPARE(ev.counts.tp, 2);
    QCOMPARE(ev.counts.fp, 0);
    DetectorParams noSplit = split;
    noSplit.splitMinAngleDeg = 0.0;
    QCOMPARE(static_cast<int>(detect(img, noSplit).size()), 1);
    // A T (one scratch ending on the other) splits too; a bent scratch (a V: two lines meeting at their
    // ends) and a single straight one stay one detection.
    Image t = darkSurface(1024, 1024, 32);
    stroke(t, 200, 300, 700, 300, 6, 70);
    stroke(t, 450, 303, 450, 700, 6, 70);
    QCOMPARE(static_cast<int>(detect(t, split).size()), 2);
    Image v = darkSurface(1024, 1024, 33);
    stroke(v, 200, 300, 500, 300, 6, 70);
    stroke(v, 500, 300, 750, 600, 6, 70);
    QCOMPARE(static_cast<int>(detect(v, split).size()), 1);
    Image one = darkSurface(1024, 1024, 34);
    stroke(one, 200, 200, 700, 650, 6, 70);
    QCOMPARE(static_cast<int>(detect(one, split).size()), 1);
  }

  void dashesOfACurvedScratchAreOneDetection() {
    // A scratch 6 px wide along an arc of radius 400 px, broken into dashes of ~120 px with gaps of ~40 px
    // (beyond mergeDistancePx): successive dashes turn by ~23 degrees, too much for the straight collinear
    // rule, but each gap continues both dashes smoothly. Two dashes meeting at 60 degrees across a gap of the
    // same size stay apart.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeCurveTurnDeg > 0.0);
    Image img = darkSurface(1024, 1024, 49);
    const double cx = 100.0, cy = 500.0, r = 400.0;
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double a = std::atan2(y - cy, x - cx);
        if (a < -0.8 || a > 0.8) continue;
        const double s = (a + 0.8) * r;  // arc length from the start
        if (std::fmod(s, 160.0) > 120.0) continue;
        if (std::abs(std::hypot(x - cx, y - cy) - r) <= 3.0) addAt(img, x, y, 70.0);
      }
    QCOMPARE(static_cast<int>(detect(img, p).size()), 1);
    DetectorParams straightOnly = p;
    straightOnly.mergeCurveTurnDeg = 0.0;
    QVERIFY(detect(img, straightOnly).size() > 1);
    Image v = darkSurface(1024, 1024, 50);
    stroke(v, 200, 500, 400, 500, 6, 70);
    stroke(v, 440 + 20, 500 - 35, 440 + 120, 500 - 208, 6, 70);
    QCOMPARE(static_cast<int>(detect(v, p).size()), 2);
  }

  void cutRegionIsJudgedByTheCutLimit() {
    // A large dent cut down its length by the frame's right border: 40 px of it inside a frame 320 px wide,
    // 240 px tall, so elongated (~6) by the cut only. The elongated limit (set impossibly high here) does
    // not judge it when a limit for cut regions is set; the same shape away from the border still meets the
    // elongated limit.
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.minEdgeSharpnessElongated = 5.0;
    p.minEdgeSharpnessCut = 0.0;
    Image img = darkSurface(320, 1024, 47);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 320; ++x)
        if (std::hypot(x - 480.0, y - 500.0) < 200.0) addAt(img, x, y, 90.0);
    QCOMPARE(static_cast<int>(detect(img, p).size()), 0);
    p.minEdgeSharpnessCut = 0.12;
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].box.right() >= 319);
    Image inside = darkSurface(320, 1024, 48);
    for (int y = 300; y < 540; ++y)
      for (int x = 140; x < 180; ++x) addAt(inside, x, y, 90.0);
    QCOMPARE(static_cast<int>(detect(inside, p).size()), 0);
  }

  void crossingScratchesSplitByTheirSkeleton() {
    // The skeleton split follows curved and wide strokes: a wide (10 px) arc crossing a straight scratch is
    // two detections, each matching its own stroke; an X and a T of straight strokes split as well; a bent
    // scratch (a V), a single arc, a straight scratch and a dent's ring (a loop) stay one.
    DetectorParams split = params(DetectorStrategy::kDefault);
    split.splitMinAngleDeg = 20.0;
    split.splitBySkeleton = true;
    auto arc = [](Image& img, double cx, double cy, double r, double a0, double a1, double width, double v) {
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
          const double a = std::atan2(y - cy, x - cx);
          if (a < a0 || a > a1) continue;
          if (std::abs(std::hypot(x - cx, y - cy) - r) <= 0.5 * width) addAt(img, x, y, v);
        }
    };
    Image curved = darkSurface(1024, 1024, 41);
    stroke(curved, 150, 500, 850, 500, 6, 70);      // straight, horizontal
    arc(curved, 200, 500, 350, -1.2, 1.2, 10, 70);  // an arc of radius 350 px crossing it at x = 550
    const auto dets = detect(curved, split);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    GroundTruth truth;
    truth.width = truth.height = 1024;
    truth.regions.push_back(TruthRegion::fromBox(BoxF{147, 497, 853, 503}, "scratch"));
    truth.regions.push_back(TruthRegion::fromBox(
        BoxF{200 + 345 * std::cos(1.2), 500 - 355 * std::sin(1.2), 555, 500 + 355 * std::sin(1.2)},
        "scratch"));
    const ImageEvaluation ev = evaluateImage(dets, truth);
    QCOMPARE(ev.counts.tp, 2);
    QCOMPARE(ev.counts.fp, 0);
    DetectorParams hough = split;
    hough.splitBySkeleton = false;
    QCOMPARE(static_cast<int>(detect(curved, hough).size()), 1);  // two chords do not cover the arc

    Image x = darkSurface(1024, 1024, 42);
    stroke(x, 200, 300, 700, 300, 6, 70);
    stroke(x, 300, 100, 550, 533, 6, 70);
    QCOMPARE(static_cast<int>(detect(x, split).size()), 2);
    Image t = darkSurface(1024, 1024, 43);
    stroke(t, 200, 300, 700, 300, 6, 70);
    stroke(t, 450, 303, 450, 700, 6, 70);
    QCOMPARE(static_cast<int>(detect(t, split).size()), 2);
    Image v = darkSurface(1024, 1024, 44);
    stroke(v, 200, 300, 500, 300, 6, 70);
    stroke(v, 500, 300, 750, 600, 6, 70);
    QCOMPARE(static_cast<int>(detect(v, split).size()), 1);
    Image single = darkSurface(1024, 1024, 45);
    arc(single, 200, 500, 350, -1.2, 1.2, 10, 70);
    QCOMPARE(static_cast<int>(detect(single, split).size()), 1);
    Image ring = darkSurface(1024, 1024, 46);
    arc(ring, 500, 500, 120, -M_PI, M_PI, 8, 70);
    stroke(ring, 620, 500, 640, 500, 6, 70);  // a short spur on the ring
    QCOMPARE(static_cast<int>(detect(ring, split).size()), 1);
  }

  void glintProfileIsRejectedPlateauKept() {
    // A narrow glint (the lobe on a tightly curved surface: 12 px across, peaked across and along, its flanks
    // steep enough for the sharpness test) and a scratch 6 px wide with a flat top.
    Image img = darkSurface(1024, 512, 36);
    for (int y = 0; y < 512; ++y)
      for (int x = 300; x < 700; ++x) {
        const double d = std::abs(y - 150.0) / 6.0;
        const double along = (x - 500.0) / 90.0;
        if (d < 1.0) addAt(img, x, y, 240.0 * std::exp(-0.5 * along * along) * (1.0 - d) * (1.0 - d));
        if (y >= 347 && y < 353) addAt(img, x, y, 80.0);
      }
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.y - 347) <= 3);
    QVERIFY(dets[0].peakRatio >= 1.0 && dets[0].peakRatio < 1.6);
    DetectorParams noProfile = params(DetectorStrategy::kDefault);
    noProfile.maxPeakRatio = 0.0;
    const auto both = detect(img, noProfile);
    QCOMPARE(static_cast<int>(both.size()), 2);  // only the profile test rejects the glint
  }

  void fadingScratchIsNotAGlint() {
    // A straight scratch 6 px wide with flat walls whose brightness fades along its length (from 20 to 200
    // grey levels above the surface, squared: the light it scatters grows with the angle) is peaked along
    // it like a glint, flat across. Over the whole region it exceeds maxPeakRatio; across (slices along its
    // axis) it is a plateau, so it is kept. The narrow glint of glintProfileIsRejectedPlateauKept stays
    // rejected across its slices.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.maxPeakRatioAcross > 0.0);
    Image img = darkSurface(1024, 1024, 51);
    for (int y = 100; y < 900; ++y)
      for (int x = 497; x < 503; ++x) {
        const double t = (y - 100.0) / 800.0;
        addAt(img, x, y, 20.0 + 180.0 * t * t * t);
      }
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].box.height > 600);
    QVERIFY(dets[0].peakRatio > p.maxPeakRatio);
    QVERIFY(dets[0].peakRatioAcross > 0.0 && dets[0].peakRatioAcross <= p.maxPeakRatioAcross);
    DetectorParams whole = p;
    whole.maxPeakRatioAcross = 0.0;
    QCOMPARE(static_cast<int>(detect(img, whole).size()), 0);  // the whole region's ratio calls it a glint

    Image glint = darkSurface(1024, 512, 36);
    for (int y = 0; y < 512; ++y)
      for (int x = 300; x < 700; ++x) {
        const double d = std::abs(y - 150.0) / 6.0;
        const double along = (x - 500.0) / 90.0;
        if (d < 1.0) addAt(glint, x, y, 240.0 * std::exp(-0.5 * along * along) * (1.0 - d) * (1.0 - d));
      }
    QCOMPARE(static_cast<int>(detect(glint, p).size()), 0);
  }

  void shortDashJoinsItsScratch() {
    // A scratch 6 px wide broken into a long dash (300 px) and, after a gap of 60 px (beyond
    // mergeDistancePx), a short one of 24 px, too short to be elongated (~3.5) but directed: one detection.
    // A round pit at the same distance off the scratch's end stays a detection of its own.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeDashMinElongation > 0.0);
    Image img = darkSurface(1024, 1024, 52);
    stroke(img, 200, 200, 412, 412, 6, 70);
    stroke(img, 455, 455, 472, 472, 6, 70);
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].box.right() >= 472);
    DetectorParams off = p;
    off.mergeDashMinElongation = 0.0;
    QCOMPARE(static_cast<int>(detect(img, off).size()), 2);
    Image pit = darkSurface(1024, 1024, 53);
    stroke(pit, 200, 200, 412, 412, 6, 70);
    for (int y = 440; y < 480; ++y)
      for (int x = 440; x < 480; ++x)
        if (std::hypot(x - 460.0, y - 460.0) <= 9.0) addAt(pit, x, y, 70.0);
    QCOMPARE(static_cast<int>(detect(pit, p).size()), 2);
  }

  void thinStubOnAWideScratchIsItsOwnLine() {
    // A thin scratch (4 px) ends on a wide one (16 px) with a stub of 45 px, the rest of it beyond a gap of
    // 50 px. Judged by the wide stroke's width the stub is shorter than a scratch and stays part of the wide
    // one; judged by its own width it is a line: split off, and joined to the rest of the thin scratch.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.splitOwnStrokeWidth);
    Image img = darkSurface(1024, 1024, 54);
    stroke(img, 100, 600, 900, 600, 16, 70);
    const double c = std::cos(0.9), s = std::sin(0.9);  // the thin scratch runs down-right at 52 degrees
    stroke(img, 500 - 53 * c, 600 - 53 * s, 500, 600, 4, 70);
    stroke(img, 500 - 300 * c, 600 - 300 * s, 500 - 103 * c, 600 - 103 * s, 4, 70);
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 2);
    const auto wide =
        std::find_if(dets.begin(), dets.end(), [](const Detection& d) { return d.box.width > 700; });
    QVERIFY(wide != dets.end());
    QVERIFY(wide->box.height < 30);  // the stub is not part of the wide scratch
    const auto thin =
        std::find_if(dets.begin(), dets.end(), [](const Detection& d) { return d.box.width < 400; });
    QVERIFY(thin != dets.end());
    QVERIFY(thin->box.bottom() >= 585 && thin->box.y <= 600 - 290 * s);
    DetectorParams regionWidth = p;
    regionWidth.splitOwnStrokeWidth = false;
    const auto old = detect(img, regionWidth);
    QVERIFY(std::any_of(old.begin(), old.end(),
                        [](const Detection& d) { return d.box.width > 700 && d.box.height > 30; }));
  }

  void scratchInsideADiagonalScratchsBoxStaysApart() {
    // A long diagonal scratch's box covers much surface it does not: a second scratch 200 px off its line
    // but inside its box is a defect of its own (measured between outlines); by boxes alone they merge.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeOutlineGap);
    p.mergeMaxScratchAngleDeg = 0.0;  // the outline test alone
    Image img = darkSurface(1024, 1024, 55);
    stroke(img, 100, 100, 700, 700, 6, 70);
    stroke(img, 480, 200, 620, 200, 6, 70);
    QCOMPARE(static_cast<int>(detect(img, p).size()), 2);
    DetectorParams boxes = p;
    boxes.mergeOutlineGap = false;
    QCOMPARE(static_cast<int>(detect(img, boxes).size()), 1);
    // Two scratches at 60 degrees, 20 px apart (within mergeDistancePx), are two defects.
    Image angle = darkSurface(1024, 1024, 57);
    stroke(angle, 200, 500, 400, 500, 6, 70);
    stroke(angle, 420, 480, 520, 307, 6, 70);
    DetectorParams byAngle = params(DetectorStrategy::kDefault);
    QVERIFY(byAngle.mergeMaxScratchAngleDeg > 0.0);
    QCOMPARE(static_cast<int>(detect(angle, byAngle).size()), 2);
    QCOMPARE(static_cast<int>(detect(angle, p).size()), 1);  // any angle: merged by the fixed distance
    // Dashes of one scratch closer than mergeDistancePx still merge.
    Image dashes = darkSurface(1024, 1024, 56);
    stroke(dashes, 100, 100, 400, 400, 6, 70);
    stroke(dashes, 415, 415, 700, 700, 6, 70);
    QCOMPARE(static_cast<int>(detect(dashes, p).size()), 1);
  }

  void gapBendingOneWayMayTurnMoreAtOneEnd() {
    // Two straight scratches 45 px apart: the gap turns 10 degrees off the first and the second turns 24
    // degrees further the same way (one arc; the chord of a curved piece lags its tangent at the gap): one
    // detection with mergeCurveArc, two without. The same turns in opposite senses (an S) stay apart.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeCurveArc);
    QCOMPARE(p.mergeCurveTurnDeg, 20.0);
    const double deg = std::acos(-1.0) / 180.0;
    const double bx = 400.0 + 45.0 * std::cos(10 * deg), by = 500.0 + 45.0 * std::sin(10 * deg);
    auto scene = [&](double secondDeg, unsigned seed) {
      Image img = darkSurface(1024, 1024, seed);
      stroke(img, 200, 500, 400, 500, 6, 70);
      stroke(img, bx, by, bx + 200.0 * std::cos(secondDeg * deg), by + 200.0 * std::sin(secondDeg * deg), 6,
             70);
      return img;
    };
    const Image arc = scene(34.0, 61);
    QCOMPARE(static_cast<int>(detect(arc, p).size()), 1);
    DetectorParams perEnd = p;
    perEnd.mergeCurveArc = false;
    QCOMPARE(static_cast<int>(detect(arc, perEnd).size()), 2);
    QCOMPARE(static_cast<int>(detect(scene(-14.0, 62), p).size()), 2);
    // Beyond 1.5x the limit at one end (31 degrees) they stay apart.
    QCOMPARE(static_cast<int>(detect(scene(41.0, 63), p).size()), 2);
  }

  void longCurvedFragmentsJoinByTheirEndTangents() {
    // A scratch 6 px wide along an arc of radius 300 px, broken once by a gap of 45 px: the long piece's
    // chord runs 34 degrees off its tangent at the gap, beyond mergeCurveTurnDeg, but the gap continues the
    // tangents at both ends.
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.mergeEndTangent = true;  // off in the preset: not a gain on the simulated scans (docs/detection.md)
    Image img = darkSurface(1024, 1024, 59);
    const double cx = 200.0, cy = 500.0, r = 300.0;
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double a = std::atan2(y - cy, x - cx);
        if (a < -1.2 || a > 0.6 || (a > 0.0 && a < 0.15)) continue;
        if (std::abs(std::hypot(x - cx, y - cy) - r) <= 3.0) addAt(img, x, y, 70.0);
      }
    QCOMPARE(static_cast<int>(detect(img, p).size()), 1);
    DetectorParams chords = p;
    chords.mergeEndTangent = false;
    QCOMPARE(static_cast<int>(detect(img, chords).size()), 2);
  }

  void faintDentCutByTheBorderIsJudgedByItsSharpness() {
    // A faint dent cut by the frame's left border: steep rims at its top and bottom, its brightness fading
    // towards the frame's inside, where the threshold cuts its flank. The step averaged along the outline is
    // below minEdgeStep (mostly the fading flank); the border's lower limit keeps it. A smooth highlight cut
    // by the same border has no steep rim and stays rejected by the sharpness test.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.minEdgeStepCut > 0.0 && p.minEdgeStepCut < p.minEdgeStep);
    Image img = darkSurface(400, 1024, 61);
    for (int y = 350; y < 650; ++y)
      for (int x = 0; x < 120; ++x) addAt(img, x, y, 30.0 * (1.0 - x / 120.0));
    const auto dets = detect(img, p);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QCOMPARE(dets[0].box.x, 0);
    QVERIFY(qAbs(dets[0].box.y + dets[0].box.height / 2.0 - 500) < 8);
    DetectorParams uncut = p;
    uncut.minEdgeStepCut = 0.0;  // the general limit for every region
    QVERIFY(detect(img, uncut).empty());
    // Kept by the lower step limit only, it must reach minEdgeSharpnessCut whatever its shape (its own
    // sharpness is ~0.21): a cut limit above that rejects it, while with a full step (no step test) the
    // shape's lower limit applies.
    DetectorParams strictRim = p;
    strictRim.minEdgeSharpnessCut = 0.3;
    QVERIFY(detect(img, strictRim).empty());
    strictRim.minEdgeStep = 0.0;
    QCOMPARE(static_cast<int>(detect(img, strictRim).size()), 1);
    Image lobe = darkSurface(400, 1024, 62);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 400; ++x)
        addAt(lobe, x, y,
              40.0 * std::exp(-(std::pow(x + 10.0, 2) + std::pow(y - 500.0, 2) / 9.0) / (2.0 * 1600.0)));
    QVERIFY(detect(lobe, p).empty());
  }

  void rimPiecesJoinThroughTheirShadingBowl() {
    // Two short, sharp pieces of a dent's rim 88 px apart (beyond mergeDistancePx and the relative reach of
    // either) on both sides of the dent's smoothly shading bowl, which the edge tests reject: one detection
    // through the bowl, which itself is never reported; two without mergeThroughShading. The bowl alone is
    // no detection.
    DetectorParams p = params(DetectorStrategy::kDefault);
    QVERIFY(p.mergeThroughShading);
    auto scene = [](bool rims, bool bowl) {
      Image img = darkSurface(600, 1024, 63);
      for (int y = 0; y < 1024; ++y)
        for (int x = 0; x < 600; ++x) {
          if (bowl)
            addAt(img, x, y, 40.0 * std::exp(-(std::pow(x - 250.0, 2) + std::pow(y - 500.0, 2)) / 512.0));
          if (rims && (std::hypot(x - 200.0, y - 500.0) <= 6.0 || std::hypot(x - 300.0, y - 500.0) <= 6.0))
            addAt(img, x, y, 60.0);
        }
      return img;
    };
    const auto joined = detect(scene(true, true), p);
    QCOMPARE(static_cast<int>(joined.size()), 1);
    QVERIFY(joined[0].box.x <= 195 && joined[0].box.right() >= 305);
    QVERIFY(!joined[0].bridge);
    DetectorParams apart = p;
    apart.mergeThroughShading = false;
    QCOMPARE(static_cast<int>(detect(scene(true, true), apart).size()), 2);
    QVERIFY(detect(scene(false, true), p).empty());
  }

  void newParametersAreValidated() {
    DetectorParams s;
    s.minEdgeSharpness = -0.1;
    QCOMPARE(validateParams(s).error().code, ErrorCode::kInvalidArgument);
    s = DetectorParams{};
    s.minEdgeSharpnessElongated = std::nan("");
    QCOMPARE(validateParams(s).error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(params(DetectorStrategy::kPaper).minEdgeSharpness, 0.0);
    DetectorParams e;
    e.minEdgeStep = -1.0;
    QCOMPARE(validateParams(e).error().code, ErrorCode::kInvalidArgument);
    DetectorParams p;
    p.backgroundOpeningCells = -1;
    QCOMPARE(validateParams(p).error().code, ErrorCode::kInvalidArgument);
    p = DetectorParams{};
    p.mergeRelative = -0.5;
    QCOMPARE(validateParams(p).error().code, ErrorCode::kInvalidArgument);
    p = DetectorParams{};
    p.dustMaxExtentPx = -2;
    QCOMPARE(validateParams(p).error().code, ErrorCode::kInvalidArgument);
    // Each bad value of a field is refused with the field named.
    const auto refused = [](const char* field, std::initializer_list<double> values,
                            const std::function<void(DetectorParams&, double)>& set) {
      for (double bad : values) {
        DetectorParams q;
        set(q, bad);
        const auto r = validateParams(q);
        QVERIFY2(!r.ok(), field);
        QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
        QVERIFY2(r.error().message.find(field) != std::string::npos, r.error().message.c_str());
      }
    };
    refused("splitMinAngleDeg", {-1.0, 2.0, 91.0, std::nan("")},
            [](DetectorParams& q, double v) { q.splitMinAngleDeg = v; });
    refused("maxPeakRatio", {-1.0, 0.5, 101.0, std::nan("")},
            [](DetectorParams& q, double v) { q.maxPeakRatio = v; });
    refused("minPeakEdgeSharpness", {-0.5}, [](DetectorParams& q, double v) { q.minPeakEdgeSharpness = v; });
    refused("minEdgeSharpnessCut", {-0.1, 11.0, std::nan("")},
            [](DetectorParams& q, double v) { q.minEdgeSharpnessCut = v; });
    refused("minEdgeStepCut", {-0.5, 256.0, std::nan("")},
            [](DetectorParams& q, double v) { q.minEdgeStepCut = v; });
    refused("thinLineMinLengthPx", {-1.0, 1e6, std::nan(""), std::numeric_limits<double>::infinity()},
            [](DetectorParams& q, double v) { q.thinLineMinLengthPx = v; });
    refused("mergeCurveTurnDeg", {-1.0, 46.0, std::nan("")},
            [](DetectorParams& q, double v) { q.mergeCurveTurnDeg = v; });
    refused("mergeDashMinElongation", {-1.0, 0.5, 101.0, std::nan("")},
            [](DetectorParams& q, double v) { q.mergeDashMinElongation = v; });
    refused("splitBlobRadiusPx", {-1.0, 257.0},
            [](DetectorParams& q, double v) { q.splitBlobRadiusPx = static_cast<int>(v); });
    refused("splitBrightStrokeGrey", {-1.0, 256.0, std::nan(""), 24.0},  // 24 without splitBlobRadiusPx
            [](DetectorParams& q, double v) { q.splitBrightStrokeGrey = v; });
    {
      DetectorParams q;
      q.splitDentOnShading = true;  // without splitBlobRadiusPx
      const auto r = validateParams(q);
      QVERIFY(!r.ok());
      QVERIFY(r.error().message.find("splitDentOnShading") != std::string::npos);
    }
    refused("mergeRadialSpreadRatio", {-0.1, 11.0, std::nan("")},
            [](DetectorParams& q, double v) { q.mergeRadialSpreadRatio = v; });
    refused("splitBrightStrokeSharpness", {-0.1, 11.0, std::nan("")},
            [](DetectorParams& q, double v) { q.splitBrightStrokeSharpness = v; });
    refused("maxPeakRatioBlunt", {-1.0, 0.5, 101.0, std::nan("")},
            [](DetectorParams& q, double v) { q.maxPeakRatioBlunt = v; });
    refused("bluntEdgeSharpness", {-0.1, 11.0, std::nan("")},
            [](DetectorParams& q, double v) { q.bluntEdgeSharpness = v; });
    refused("mergeSolidApartRatio", {-0.1, 1.5, std::nan("")},
            [](DetectorParams& q, double v) { q.mergeSolidApartRatio = v; });
    refused("mergeMaxScratchAngleDeg", {-1.0, 91.0, std::nan("")},
            [](DetectorParams& q, double v) { q.mergeMaxScratchAngleDeg = v; });
    refused("maxPeakRatioAcross", {-1.0, 0.5, 101.0, std::nan("")},
            [](DetectorParams& q, double v) { q.maxPeakRatioAcross = v; });
    // The paper's strategy stays the published pipeline.
    const DetectorParams paper = params(DetectorStrategy::kPaper);
    QCOMPARE(paper.backgroundOpeningCells, 0);
    QCOMPARE(paper.mergeRelative, 0.0);
    QCOMPARE(paper.dustMaxExtentPx, 0);
    QCOMPARE(paper.minEdgeStep, 0.0);
    QCOMPARE(paper.minEdgeStepCut, 0.0);
    QCOMPARE(paper.mergeThroughShading, false);
    QCOMPARE(paper.splitMinAngleDeg, 0.0);
    QCOMPARE(paper.maxPeakRatio, 0.0);
    QCOMPARE(paper.minEdgeSharpnessCut, 0.0);
    QCOMPARE(paper.splitBySkeleton, false);
    QCOMPARE(paper.mergeCurveTurnDeg, 0.0);
    QCOMPARE(paper.mergeDashMinElongation, 0.0);
    QCOMPARE(paper.splitOwnStrokeWidth, false);
    QCOMPARE(paper.mergeOutlineGap, false);
    QCOMPARE(paper.mergeEndTangent, false);
    QCOMPARE(paper.mergeCurveArc, false);
    QCOMPARE(paper.mergeSolidApartRatio, 0.0);
    QCOMPARE(paper.splitBlobRadiusPx, 0);
    QCOMPARE(paper.splitBrightStrokeGrey, 0.0);
    QCOMPARE(paper.mergeRadialSpreadRatio, 0.0);
    QCOMPARE(paper.splitBrightStrokeOnShading, false);
    QCOMPARE(paper.splitDentOnShading, false);
    QCOMPARE(paper.classifyCutDents, false);
    QCOMPARE(paper.mergeRadialSpreadNear, false);
    QCOMPARE(paper.judgeSplitParts, false);
    QCOMPARE(paper.splitCutDentArc, false);
    QCOMPARE(paper.splitOverlappingDents, false);
    QCOMPARE(paper.splitSideArms, false);
    QCOMPARE(paper.cutDentAtFrameEnd, false);
    QCOMPARE(paper.thinLineMinLengthPx, 0.0);
    QCOMPARE(paper.dentOnShadingGlint, false);
    QCOMPARE(paper.splitCrossingOnShading, false);
    QCOMPARE(paper.splitJunctionGap, false);
    QCOMPARE(paper.splitJunctionGap, false);
    QCOMPARE(paper.splitBrightStrokeSharpness, 0.0);
    QCOMPARE(paper.maxPeakRatioBlunt, 0.0);
    QCOMPARE(params(DetectorStrategy::kDefault).mergeEndTangent, false);
    QCOMPARE(paper.mergeMaxScratchAngleDeg, 0.0);
    QCOMPARE(paper.maxPeakRatioAcross, 0.0);
  }

  void invalidInputsAreErrors() {
    Image img(64, 64);
    DetectorParams p;
    p.gaussianKernel = 4;
    QCOMPARE(detectDefects(img.view(), p).error().code, ErrorCode::kInvalidArgument);
    p = DetectorParams{};
    p.cannyHigh = 10;
    p.cannyLow = 20;
    QCOMPARE(detectDefects(img.view(), p).error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(detectDefects(ImageView{}, DetectorParams{}).error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(parseStrategy("canny").error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(parseStrategy("paper").value(), DetectorStrategy::kPaper);
    JobContext job;
    job.cancel();
    QCOMPARE(detectDefects(img.view(), DetectorParams{}, &job).error().code, ErrorCode::kCancelled);
  }

  void imageFiles() {
    QTemporaryDir dir;
    SyntheticSceneOptions o;
    o.width = 300;
    o.height = 200;
    const SyntheticScene scene = makeSyntheticScene(o);
    const std::string png = dir.filePath("scene.png").toStdString();
    QVERIFY(saveImage(scene.image.view(), png).ok());
    auto back = loadImage(png);
    QVERIFY(back.ok());
    QCOMPARE(back->width(), 300);
    QCOMPARE(back->format(), PixelFormat::kMono8);
    QVERIFY(std::equal(back->row(0), back->row(0) + 300 * 200, scene.image.row(0)));

    const std::string empty = dir.filePath("empty.png").toStdString();
    std::ofstream(empty, std::ios::binary).flush();
    auto e = loadImage(empty);
    QCOMPARE(e.error().code, ErrorCode::kEmpty);
    QVERIFY(e.error().message.find("empty.png") != std::string::npos);

    // A PNG cut in half, and text with an image extension.
    std::ifstream in(png, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string cut = dir.filePath("cut.png").toStdString();
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 40);
    QCOMPARE(loadImage(cut).error().code, ErrorCode::kCorruptData);
    const std::string text = dir.filePath("text.jpg").toStdString();
    std::ofstream(text, std::ios::binary) << "definitely not a jpeg";
    QCOMPARE(loadImage(text).error().code, ErrorCode::kCorruptData);

    QCOMPARE(loadImage(dir.filePath("missing.png").toStdString()).error().code, ErrorCode::kNotFound);
    QCOMPARE(loadImage(dir.path().toStdString()).error().code, ErrorCode::kUnreadable);  // a directory
    QCOMPARE(saveImage(ImageView{}, png).error().code, ErrorCode::kInvalidArgument);
  }

  void bsdataBothStrategies() {
    const QString root = QStringLiteral(SPECSCAN_SHARED_DATA_DIR "/defects/bsdata_pitting");
    const QStringList labels = QDir(root + "/label").entryList({"*.json"}, QDir::Files, QDir::Name);
    if (labels.isEmpty()) QSKIP("BSData not available");
    DetectionCounts counts[2];
    int images = 0;
    for (int i = 0; i < labels.size() && images < 8; i += 9, ++images) {
      const QString base = QFileInfo(labels[i]).completeBaseName();
      auto img = loadImage((root + "/data/" + base + ".jpg").toStdString());
      QVERIFY2(img.ok(), img.ok() ? "" : img.error().toString().c_str());
      QCOMPARE(img->format(), PixelFormat::kMono8);  // RGB JPEG -> grey
      auto gt = loadLabelmeTruth((root + "/label/" + labels[i]).toStdString());
      QVERIFY(gt.ok());
      QCOMPARE(img->width(), gt->width);
      int k = 0;
      for (auto s : {DetectorStrategy::kPaper, DetectorStrategy::kDefault}) {
        auto dets = detectDefects(img->view(), detectorPreset(DetectorPreset::kBrightFieldPitting, s));
        QVERIFY(dets.ok());
        counts[k++] += evaluateImage(*dets, *gt).counts;
      }
    }
    qInfo("BSData (%d images): paper P %.3f R %.3f F %.3f; default P %.3f R %.3f F %.3f", images,
          counts[0].precision(), counts[0].recall(), counts[0].f1(), counts[1].precision(),
          counts[1].recall(), counts[1].f1());
    QVERIFY(counts[1].tp + counts[1].fn > 0);
  }
};

QTEST_GUILESS_MAIN(TestDefectDetector)
#include "tst_defect_detector.moc"
