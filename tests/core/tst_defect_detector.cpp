// Both detection strategies on generated dark-field images (scratches, pits, dust, vignetting, noise) and on
// a few BSData photographs.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/inspection/defect_detector.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"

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
    const double cx = 500, cy = 520, radius = 160, gain = 90;
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double r = std::hypot(x - cx, y - cy) / radius;
        if (r >= 1.0) continue;
        addAt(img, x, y, gain * (0.35 + 0.65 * r * (1.0 - r * r) / 0.3849001794597505));
      }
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
    const int byArea = static_cast<int>(detect(img, noExtent).size());
    qInfo("%d particles: %d pass the area threshold alone", particles, byArea);
    QVERIFY(byArea > 0);
    QVERIFY(detect(img, p).empty());
    p.reportDust = true;
    const auto dust = detect(img, p);
    QCOMPARE(static_cast<int>(dust.size()), particles);
    for (const auto& d : dust) QCOMPARE(d.defectClass, DefectClass::kDust);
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
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double dx = (x - 300.0) / 60.0, dy = (y - 150.0) / 5.0;
        addAt(img, x, y, 120.0 * std::exp(-0.5 * (dx * dx + dy * dy)));
        if (y >= 350 && y < 354 && x >= 600 && x < 840) addAt(img, x, y, 120.0);
      }
    const auto dets = detect(img, params(DetectorStrategy::kDefault));
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(qAbs(dets[0].box.y - 350) <= 3);
    QVERIFY(dets[0].edgeSharpness >= 0.3);
    QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
    DetectorParams noSharpness = params(DetectorStrategy::kDefault);
    noSharpness.minEdgeSharpness = 0.0;
    noSharpness.minEdgeSharpnessElongated = 0.0;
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
    // The paper's strategy stays the published pipeline.
    const DetectorParams paper = params(DetectorStrategy::kPaper);
    QCOMPARE(paper.backgroundOpeningCells, 0);
    QCOMPARE(paper.mergeRelative, 0.0);
    QCOMPARE(paper.dustMaxExtentPx, 0);
    QCOMPARE(paper.minEdgeStep, 0.0);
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
