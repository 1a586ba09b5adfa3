// Block-wise detection on worker threads equals whole-image detection; border-straddling defects found once.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "core/inspection/defect_detector.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"
#include "core/inspection/image.h"
#include "core/inspection/streaming_detector.h"

using namespace specscan::core;

namespace {

DetectorParams params(DetectorStrategy s) {
  return detectorPreset(DetectorPreset::kDarkField, s);
}

std::vector<Detection> streamed(const Image& img, const DetectorParams& p, int blockRows, StreamingOptions o,
                                StreamingStats* stats = nullptr) {
  auto sd = StreamingDetector::create(img.width(), img.format(), p, o);
  if (!sd) qFatal("create failed: %s", sd.error().toString().c_str());
  for (int y = 0; y < img.height(); y += blockRows) {
    auto r = (*sd)->pushBlock(img.view().rows(y, std::min(blockRows, img.height() - y)));
    if (!r) qFatal("push failed: %s", r.error().toString().c_str());
  }
  auto dets = (*sd)->finish();
  if (!dets) qFatal("finish failed: %s", dets.error().toString().c_str());
  if (stats) *stats = (*sd)->stats();
  return std::move(*dets);
}

std::vector<Detection> whole(const Image& img, const DetectorParams& p) {
  auto r = detectDefects(img.view(), p);
  if (!r) qFatal("detect failed: %s", r.error().toString().c_str());
  return std::move(*r);
}

bool sameDetections(const std::vector<Detection>& a, const std::vector<Detection>& b, QString& why) {
  if (a.size() != b.size()) {
    why = QString("count %1 vs %2").arg(a.size()).arg(b.size());
    return false;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    const Detection& x = a[i];
    const Detection& y = b[i];
    if (!(x.box == y.box) || x.areaPx != y.areaPx || x.defectClass != y.defectClass ||
        std::abs(x.score - y.score) > 1e-12 || x.meanIntensity != y.meanIntensity ||
        x.maxIntensity != y.maxIntensity || !(x.contour == y.contour) || x.centreX != y.centreX ||
        x.centreY != y.centreY || x.circleRadiusPx != y.circleRadiusPx) {
      why = QString("detection %1 differs: box (%2,%3 %4x%5) vs (%6,%7 %8x%9)")
                .arg(i)
                .arg(x.box.x)
                .arg(x.box.y)
                .arg(x.box.width)
                .arg(x.box.height)
                .arg(y.box.x)
                .arg(y.box.y)
                .arg(y.box.width)
                .arg(y.box.height);
      return false;
    }
  }
  return true;
}

// Paints a bright disc (a pit) or a line (a scratch) into a dark image.
void disc(Image& img, double cx, double cy, double r, int value) {
  for (int y = std::max(0, int(cy - r - 2)); y < std::min(img.height(), int(cy + r + 2)); ++y)
    for (int x = std::max(0, int(cx - r - 2)); x < std::min(img.width(), int(cx + r + 2)); ++x)
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r) img.at8(x, y) = static_cast<std::uint8_t>(value);
}

}  // namespace

class TestStreamingDetector : public QObject {
  Q_OBJECT

 private slots:
  void equalsWholeImageDetection_data() {
    QTest::addColumn<int>("strategy");
    QTest::addColumn<int>("blockRows");
    QTest::addColumn<int>("tileRows");
    QTest::addColumn<int>("threads");
    QTest::newRow("default 512/1024 x2") << int(DetectorStrategy::kDefault) << 512 << 1024 << 2;
    QTest::newRow("default 100/512 x3") << int(DetectorStrategy::kDefault) << 100 << 512 << 3;
    QTest::newRow("default 3000/4096 x2") << int(DetectorStrategy::kDefault) << 3000 << 4096 << 2;
    QTest::newRow("paper 512/1024 x2") << int(DetectorStrategy::kPaper) << 512 << 1024 << 2;
    QTest::newRow("paper 77/256 x1") << int(DetectorStrategy::kPaper) << 77 << 256 << 1;
  }
  void equalsWholeImageDetection() {
    QFETCH(int, strategy);
    QFETCH(int, blockRows);
    QFETCH(int, tileRows);
    QFETCH(int, threads);
    SyntheticSceneOptions so;
    so.width = 2048;
    so.height = 3000;  // not a multiple of the tile or the cell size
    so.scratches = 14;
    so.pits = 14;
    so.seed = 7;
    const SyntheticScene scene = makeSyntheticScene(so);
    const DetectorParams p = params(static_cast<DetectorStrategy>(strategy));
    StreamingOptions o;
    o.tileRows = tileRows;
    o.threads = threads;
    o.maxDefectRows = 400;  // the scene's scratches are at most 360 px long
    StreamingStats stats;
    const auto a = streamed(scene.image, p, blockRows, o, &stats);
    const auto b = whole(scene.image, p);
    QString why;
    QVERIFY2(sameDetections(a, b, why), qPrintable(why));
    QVERIFY(!a.empty());
    QCOMPARE(stats.rows, 3000);
    QCOMPARE(stats.clipped, 0);
    QVERIFY(stats.tiles >= 3000 / ((tileRows + 15) / 16 * 16));
    // Bounded memory: the ring and the windows are a fraction of a long frame, independent of its length.
    QVERIFY(stats.ringBytes <= static_cast<size_t>(2048) * (std::max(tileRows, 256) + 2 * stats.marginRows));
  }

  void simulatedCropsEqualWholeImage_data() {
    QTest::addColumn<QString>("file");
    // Crops of simulated scans that exercise the splits, the judged parts, the dent beside a highlight and
    // the frame's end (tests/core/data; see tst_defect_detector.cpp), each stacked four times into one frame
    // (a crop is shorter than a tile's context of 448-912 rows), so that tiles see parts of the frame. The
    // workers' buffers, grown to a full window, are taller than a frame's last window: the rows below it held
    // an earlier window's data, which the filters read (four of these frames differed at their last rows).
    for (const char* f : {"crossing_highlight.png", "dent_beside_highlight.png", "scratch_along_side.png",
                          "scratch_at_frame_end.png", "scratch_by_dent.png", "scratch_into_highlight.png",
                          "shallow_crossing.png", "streak_on_dent.png", "wide_scratch_cut_piece.png"})
      QTest::newRow(f) << QString(f);
  }
  void simulatedCropsEqualWholeImage() {
    QFETCH(QString, file);
    auto crop = loadImage(std::string(SPECSCAN_DETECTOR_DATA_DIR) + "/" + file.toStdString());
    QVERIFY2(crop.ok(), crop ? "" : crop.error().toString().c_str());
    QCOMPARE(crop->format(), PixelFormat::kMono8);
    constexpr int kCopies = 4;
    const int h = crop->height();
    Image frame(crop->width(), kCopies * h);
    for (int y = 0; y < kCopies * h; ++y)
      std::copy(crop->row(y % h), crop->row(y % h) + crop->width(), frame.row(y));
    const Image* img = &frame;
    const DetectorParams p = params(DetectorStrategy::kDefault);
    const auto b = whole(*img, p);
    QVERIFY(!b.empty());
    StreamingOptions o;
    o.tileRows = 64;  // several tiles per crop, defects across their borders
    o.threads = 2;
    o.maxDefectRows = 0;
    for (const Detection& d : b) o.maxDefectRows = std::max(o.maxDefectRows, d.box.height + 1);
    StreamingStats stats;
    const auto a = streamed(*img, p, 50, o, &stats);
    QString why;
    QVERIFY2(sameDetections(a, b, why), qPrintable(why));
    QVERIFY(stats.tiles >= 3);
  }

  void borderStraddlingDefectFoundOnce() {
    Image img(1024, 2048);
    for (int y = 0; y < img.height(); ++y) std::fill(img.row(y), img.row(y) + img.width(), std::uint8_t(20));
    // Tiles of 512 rows: a pit centred on the border at row 512, another at 1024, a scratch across 1536.
    disc(img, 300, 512, 10, 200);
    disc(img, 700, 1024.5, 8, 180);
    for (int y = 1500; y < 1580; ++y) {
      img.at8(500 + (y - 1500) / 4, y) = 220;
      img.at8(501 + (y - 1500) / 4, y) = 220;
    }
    GroundTruth gt;
    gt.regions.push_back(TruthRegion::fromBox(BoxF{290, 502, 310, 522}));
    gt.regions.push_back(TruthRegion::fromBox(BoxF{692, 1016, 708, 1033}));
    gt.regions.push_back(TruthRegion::fromBox(BoxF{500, 1500, 522, 1580}));
    for (auto s : {DetectorStrategy::kDefault, DetectorStrategy::kPaper}) {
      StreamingOptions o;
      o.tileRows = 512;
      for (int block : {512, 64, 1000}) {
        const auto dets = streamed(img, params(s), block, o);
        QCOMPARE(static_cast<int>(dets.size()), 3);
        const ImageEvaluation ev = evaluateImage(dets, gt);
        QCOMPARE(ev.counts.tp, 3);
        QCOMPARE(ev.counts.fp, 0);
        QString why;
        QVERIFY2(sameDetections(dets, whole(img, params(s)), why), qPrintable(why));
      }
    }
  }

  void thinLineAcrossATileBorderFoundOnce() {
    // A dashed line 1 px wide, 30 grey levels above the surface, across the tile border at row 512: only the
    // unsmoothed image finds it (thinLineMinLengthPx); once, as the whole image does.
    Image img(1024, 1024);
    for (int y = 0; y < img.height(); ++y) std::fill(img.row(y), img.row(y) + img.width(), std::uint8_t(20));
    for (int y = 400; y < 640; ++y)
      if (y % 12 < 9) img.at8(300 + (y - 400) / 12, y) = 50;
    DetectorParams p = params(DetectorStrategy::kDefault);
    p.thinLineMinLengthPx = 40.0;
    StreamingOptions o;
    o.tileRows = 512;
    for (int block : {512, 64, 1000}) {
      const auto dets = streamed(img, p, block, o);
      QCOMPARE(static_cast<int>(dets.size()), 1);
      QCOMPARE(dets[0].defectClass, DefectClass::kScratch);
      QVERIFY(dets[0].box.y <= 400 && dets[0].box.bottom() >= 636);
      QString why;
      QVERIFY2(sameDetections(dets, whole(img, p), why), qPrintable(why));
    }
    DetectorParams off = p;
    off.thinLineMinLengthPx = 0.0;
    QVERIFY(streamed(img, off, 512, o).empty());
  }

  void largeDentAcrossTileBordersFoundOnce() {
    // A ring-profile dent 240 px across (background opening, relative fragment merging) straddling a tile
    // border, next to shading at the frame's bottom edge: streamed exactly as on the whole frame.
    Image img(1024, 2200);
    unsigned state = 17;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        state = state * 1664525u + 1013904223u;
        double v = 18 + (state >> 29);
        const double r = std::hypot(x - 400.0, y - 1024.0) / 120.0;
        if (r < 1.0) v += 90.0 * (0.35 + 0.65 * r * (1.0 - r * r) / 0.3849001794597505);
        v += 40.0 * std::exp(-std::pow((img.height() - y) / 80.0, 2.0));  // lobe rising to the last line
        img.at8(x, y) = static_cast<std::uint8_t>(std::min(255.0, v));
      }
    const DetectorParams p = params(DetectorStrategy::kDefault);
    const auto ref = whole(img, p);
    QCOMPARE(static_cast<int>(ref.size()), 1);
    QVERIFY(ref[0].circleRadiusPx > 0.0);  // its centre is its rim's circle's, streamed or not
    StreamingOptions o;
    o.tileRows = 512;
    o.maxDefectRows = 256;
    for (int block : {512, 100}) {
      const auto dets = streamed(img, p, block, o);
      QString why;
      QVERIFY2(sameDetections(dets, ref, why), qPrintable(why));
    }
  }

  void crossingScratchesAcrossATileBorderSplitOnce() {
    // Two scratches crossing (an X) on a tile border: split into the same two lines as on the whole frame.
    Image img(1024, 1600);
    unsigned state = 19;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        state = state * 1664525u + 1013904223u;
        double v = 18 + (state >> 29);
        auto near = [&](double x0, double y0, double x1, double y1) {
          const double dx = x1 - x0, dy = y1 - y0;
          const double t = std::clamp(((x - x0) * dx + (y - y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
          return std::hypot(x - (x0 + t * dx), y - (y0 + t * dy)) <= 3.0;
        };
        if (near(200, 512, 700, 512)) v += 70;
        if (near(300, 300, 550, 733)) v += 70;
        img.at8(x, y) = static_cast<std::uint8_t>(std::min(255.0, v));
      }
    // Both ways of splitting: Hough lines and the skeleton (the preset's).
    for (bool skeleton : {false, true}) {
      DetectorParams p = params(DetectorStrategy::kDefault);
      p.splitMinAngleDeg = 20.0;
      p.splitBySkeleton = skeleton;
      const auto ref = whole(img, p);
      QCOMPARE(static_cast<int>(ref.size()), 2);
      StreamingOptions o;
      o.tileRows = 512;
      o.maxDefectRows = 512;
      for (int block : {512, 77}) {
        const auto dets = streamed(img, p, block, o);
        QString why;
        QVERIFY2(sameDetections(dets, ref, why), qPrintable(why));
      }
    }
  }

  void tallDefectReportedOnceAndClipped() {
    Image img(512, 1600);
    for (int y = 0; y < img.height(); ++y) std::fill(img.row(y), img.row(y) + img.width(), std::uint8_t(20));
    for (int y = 100; y < 1500; ++y) img.at8(256, y) = img.at8(257, y) = 200;  // 1400 rows along the scan
    StreamingOptions o;
    o.tileRows = 256;
    o.maxDefectRows = 64;
    StreamingStats stats;
    const auto dets = streamed(img, params(DetectorStrategy::kDefault), 128, o, &stats);
    QCOMPARE(static_cast<int>(dets.size()), 1);
    QVERIFY(dets[0].clipped);
    QVERIFY(qAbs(dets[0].box.y - 100) <= 2);  // top kept (smoothing spreads it by a pixel) ...
    QVERIFY(dets[0].box.bottom() < 1400);     // ... the rest is cut at the owning tile's lower margin
    QCOMPARE(stats.clipped, 1);
  }

  void reusableAcrossFrames() {
    SyntheticSceneOptions so;
    so.width = 1024;
    so.height = 1500;
    const SyntheticScene a = makeSyntheticScene(so);
    so.seed = 2;
    const SyntheticScene b = makeSyntheticScene(so);
    const DetectorParams p = params(DetectorStrategy::kDefault);
    StreamingOptions o;
    o.tileRows = 512;
    auto sd = StreamingDetector::create(1024, PixelFormat::kMono8, p, o);
    QVERIFY(sd.ok());
    for (const SyntheticScene* s : {&a, &b, &a}) {
      for (int y = 0; y < s->image.height(); y += 256)
        QVERIFY((*sd)->pushBlock(s->image.view().rows(y, std::min(256, s->image.height() - y))).ok());
      auto dets = (*sd)->finish();
      QVERIFY(dets.ok());
      QString why;
      QVERIFY2(sameDetections(*dets, whole(s->image, p), why), qPrintable(why));
    }
  }

  void errors() {
    QCOMPARE(StreamingDetector::create(0, PixelFormat::kMono8, DetectorParams{}).error().code,
             ErrorCode::kInvalidArgument);
    DetectorParams bad;
    bad.backgroundCells = 4;
    QCOMPARE(StreamingDetector::create(64, PixelFormat::kMono8, bad).error().code,
             ErrorCode::kInvalidArgument);
    StreamingOptions o;
    o.threads = 0;
    QCOMPARE(StreamingDetector::create(64, PixelFormat::kMono8, DetectorParams{}, o).error().code,
             ErrorCode::kInvalidArgument);

    auto sd = StreamingDetector::create(64, PixelFormat::kMono8, DetectorParams{});
    QVERIFY(sd.ok());
    Image wrong(32, 10);
    QCOMPARE((*sd)->pushBlock(wrong.view()).error().code, ErrorCode::kInvalidArgument);
    QCOMPARE((*sd)->finish().error().code, ErrorCode::kEmpty);

    // Destroying a detector with work pending must not hang or crash.
    auto busy = StreamingDetector::create(1024, PixelFormat::kMono8, DetectorParams{});
    Image rows(1024, 512);
    for (int i = 0; i < 20; ++i) QVERIFY((*busy)->pushBlock(rows.view()).ok());
    busy->reset();
  }

  void cancelledFinish() {
    auto sd = StreamingDetector::create(256, PixelFormat::kMono8, DetectorParams{});
    Image rows(256, 256);
    QVERIFY((*sd)->pushBlock(rows.view()).ok());
    JobContext job;
    job.cancel();
    auto r = (*sd)->finish(&job);
    // A tiny frame may finish before the first cancellation check; either outcome is valid, none may crash.
    QVERIFY(r.ok() || r.error().code == ErrorCode::kCancelled);
    if (!r.ok()) QCOMPARE((*sd)->pushBlock(rows.view()).error().code, ErrorCode::kCancelled);
  }
};

QTEST_GUILESS_MAIN(TestStreamingDetector)
#include "tst_streaming_detector.moc"
