// Matching and metrics against hand-computed cases.
#include <QtTest>

#include "core/inspection/evaluation.h"

using namespace specscan::core;

namespace {

Detection det(int x, int y, int w, int h) {
  Detection d;
  d.box = PixelBox{x, y, w, h};
  return d;
}

GroundTruth truthBoxes(std::initializer_list<BoxF> boxes) {
  GroundTruth gt;
  for (const auto& b : boxes) gt.regions.push_back(TruthRegion::fromBox(b));
  return gt;
}

}  // namespace

class TestEvaluation : public QObject {
  Q_OBJECT

 private slots:
  void iouOfBoxes() {
    QCOMPARE(boxIou(PixelBox{0, 0, 10, 10}, BoxF{0, 0, 10, 10}), 1.0);
    // 5x10 overlap of two 10x10 boxes: 50 / 150.
    QVERIFY(qAbs(boxIou(PixelBox{0, 0, 10, 10}, BoxF{5, 0, 15, 10}) - 1.0 / 3.0) < 1e-12);
    QCOMPARE(boxIou(PixelBox{0, 0, 10, 10}, BoxF{10, 0, 20, 10}), 0.0);  // touching, no overlap
    QCOMPARE(boxIou(PixelBox{0, 0, 0, 10}, BoxF{0, 0, 10, 10}), 0.0);    // empty detection
  }

  void metricsAndZeroDivision() {
    DetectionCounts c{20, 3, 0};  // the paper's R1 row
    QVERIFY(qAbs(c.precision() - 0.870) < 5e-4);
    QCOMPARE(c.recall(), 1.0);
    QVERIFY(qAbs(c.f1() - 0.930) < 5e-4);
    DetectionCounts r4{12, 4, 3};  // R4: 0.750 0.800 0.774
    QVERIFY(qAbs(r4.precision() - 0.75) < 1e-12);
    QVERIFY(qAbs(r4.recall() - 0.8) < 1e-12);
    QVERIFY(qAbs(r4.f1() - 0.774) < 5e-4);
    DetectionCounts none{0, 0, 0};  // defect-free and nothing claimed: perfect
    QCOMPARE(none.precision(), 1.0);
    QCOMPARE(none.recall(), 1.0);
    QCOMPARE(none.f1(), 1.0);
    DetectionCounts missed{0, 0, 2};
    QCOMPARE(missed.precision(), 1.0);
    QCOMPARE(missed.recall(), 0.0);
    QCOMPARE(missed.f1(), 0.0);
    DetectionCounts falseAlarm{0, 3, 0};
    QCOMPARE(falseAlarm.precision(), 0.0);
    QCOMPARE(falseAlarm.recall(), 1.0);
    QCOMPARE(falseAlarm.f1(), 0.0);
  }

  void handComputedImage() {
    // Truth A at (0..10), B at (100..110), C at (200..210). Detections: one on A, two on B (fragment), one
    // far away. Expected: TP 2 (A, B), FP 2 (second B fragment, stray), FN 1 (C).
    const GroundTruth gt = truthBoxes({{0, 0, 10, 10}, {100, 100, 110, 110}, {200, 200, 210, 210}});
    const std::vector<Detection> dets = {det(1, 1, 9, 9), det(100, 100, 5, 10), det(105, 100, 5, 10),
                                         det(500, 500, 4, 4)};
    const ImageEvaluation ev = evaluateImage(dets, gt);
    QCOMPARE(ev.counts.tp, 2);
    QCOMPARE(ev.counts.fp, 2);
    QCOMPARE(ev.counts.fn, 1);
    QCOMPARE(ev.truthOfDetection[0], 0);
    QCOMPARE(ev.truthOfDetection[3], -1);
    QCOMPARE(ev.detectionOfTruth[2], -1);
    QVERIFY(ev.detectionOfTruth[1] == 1 || ev.detectionOfTruth[1] == 2);
  }

  void centreInsideVersusIou() {
    // A long thin diagonal truth polygon; a small detection box on its middle has a tiny box IoU.
    GroundTruth gt;
    gt.regions.push_back(TruthRegion::fromPolygon({{0, 0}, {2, 0}, {202, 200}, {200, 200}}));
    const std::vector<Detection> dets = {det(99, 98, 6, 6)};
    QVERIFY(boxIou(dets[0].box, gt.regions[0].box) < 0.1);
    QCOMPARE(evaluateImage(dets, gt).counts.tp, 1);  // centre (102, 101) is inside
    MatchOptions iouOnly;
    iouOnly.centreInside = false;
    QCOMPARE(evaluateImage(dets, gt, iouOnly).counts.tp, 0);
    // A detection whose centre lies in the polygon's box but outside the polygon does not match.
    const std::vector<Detection> off = {det(150, 20, 6, 6)};
    QCOMPARE(evaluateImage(off, gt).counts.tp, 0);
  }

  void oneToOneMaximisesMatches() {
    // Detection 0 overlaps both regions (better with region 0), detection 1 overlaps only region 0. Greedy by
    // IoU would give 1 match; the one-to-one maximum is 2.
    const GroundTruth gt = truthBoxes({{0, 0, 10, 10}, {10, 0, 20, 10}});
    const std::vector<Detection> dets = {det(2, 0, 12, 10), det(0, 0, 4, 10)};
    MatchOptions o;
    o.centreInside = false;
    const ImageEvaluation ev = evaluateImage(dets, gt, o);
    QCOMPARE(ev.counts.tp, 2);
    QCOMPARE(ev.counts.fp, 0);
    QCOMPARE(ev.counts.fn, 0);
    QCOMPARE(ev.truthOfDetection[0], 1);
    QCOMPARE(ev.truthOfDetection[1], 0);
  }

  void maskRegionCentreTest() {
    Image m(3, 3);
    m.at8(0, 0) = 255;  // only the top-left pixel is defect
    GroundTruth gt;
    gt.regions.push_back(TruthRegion::fromMask(m, 10, 10));
    QVERIFY(gt.regions[0].contains(PointF{10.5, 10.5}));
    QVERIFY(!gt.regions[0].contains(PointF{12.5, 12.5}));
  }

  void emptyInputs() {
    const ImageEvaluation a = evaluateImage({}, GroundTruth{});
    QCOMPARE(a.counts.tp + a.counts.fp + a.counts.fn, 0);
    const ImageEvaluation b = evaluateImage({det(0, 0, 5, 5)}, GroundTruth{});
    QCOMPARE(b.counts.fp, 1);
    const ImageEvaluation c = evaluateImage({}, truthBoxes({{0, 0, 5, 5}}));
    QCOMPARE(c.counts.fn, 1);
  }

  void tableTwoLayout() {
    EvaluationTable t;
    t.add("R1", {20, 3, 0});
    t.add("R2", {9, 3, 0});
    const DetectionCounts total = t.total();
    QCOMPARE(total.tp, 29);
    QCOMPARE(total.fp, 6);
    const std::string text = t.format();
    QVERIFY(text.find("Part") != std::string::npos);
    QVERIFY(text.find("F-meas") != std::string::npos);
    QVERIFY(text.find("0.870") != std::string::npos);  // R1 precision
    QVERIFY(text.find("0.930") != std::string::npos);  // R1 F
    QVERIFY(text.find("total") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
