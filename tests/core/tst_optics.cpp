// The paper's optics (eq. 16) and line rate (eq. 17), checked against values computed by hand.
#include <QtTest>
#include <cmath>

#include "core/planning/optics.h"

using namespace specscan::core;

class TestOptics : public QObject {
  Q_OBJECT
 private slots:
  // The paper's cell: 2048 px of 7 um (14.336 mm line), f = 16 mm, f/1.8, w = 15.7 mm, v = 0.05 m/s.
  // By hand: Theta = 2 atan(14.336 / 32) = 48.27 deg; V_F = 2 * 15.7 * 0.448 = 14.067 mm;
  // c = 14.336 / 1500 = 9.557 um; V_D = 2 * 15.7^2 * 1.8 * 0.009557 / 16^2 = 0.03313 mm;
  // phi = 2048 * 50 / 14.067 = 7279 lines/s (the paper quotes 670, which would need V_F = 152.8 mm).
  void papersCell() {
    CameraOptics o;
    o.fNumber = 1.8;  // the lens at full aperture, as the paper's eq. 16 is usually read
    QVERIFY(o.validate().ok());
    QVERIFY(std::abs(o.sensorLengthM() - 0.014336) < 1e-12);
    QVERIFY(std::abs(o.angleOfViewRad() * 180 / M_PI - 48.273) < 0.01);
    QVERIFY(std::abs(o.fieldOfViewM() * 1e3 - 14.0672) < 1e-3);
    QVERIFY(std::abs(o.circleOfConfusionM() * 1e6 - 9.5573) < 1e-3);
    QVERIFY(std::abs(o.depthOfViewM() * 1e3 - 0.033128) < 1e-5);
    QVERIFY(std::abs(o.lineRateHz(0.05) - 7279.4) < 0.5);
    QVERIFY(o.lineRateHz(0.05) < o.maxLineRateHz);
    QVERIFY(std::abs(o.pixelFootprintM() * 1e6 - 6.869) < 1e-3);
  }
  void scalesWithWorkingDistance() {
    CameraOptics o;
    const double vf = o.fieldOfViewM(), vd = o.depthOfViewM();
    o.workingDistanceM *= 2;
    QVERIFY(std::abs(o.fieldOfViewM() - 2 * vf) < 1e-12);
    QVERIFY(std::abs(o.depthOfViewM() - 4 * vd) < 1e-12);  // V_D grows with w^2
  }
  void trapezoid() {
    QCOMPARE(trapezoidTime(0.0, 0.05, 0.05), 0.0);
    // 0.1 m at 0.05 m/s with 0.05 m/s^2: ramps of 1 s each covering 0.025 m each, 0.05 m cruise in 1 s -> 3
    // s.
    QVERIFY(std::abs(trapezoidTime(0.1, 0.05, 0.05) - 3.0) < 1e-12);
    // 0.01 m never reaches cruise: 2 sqrt(d / a) = 2 sqrt(0.2).
    QVERIFY(std::abs(trapezoidTime(0.01, 0.05, 0.05) - 2 * std::sqrt(0.2)) < 1e-12);
  }
  void defaultIsStoppedDown() {
    const CameraOptics o;
    QCOMPARE(o.fNumber, 16.0);
    QVERIFY(std::abs(o.depthOfViewM() * 1e3 - 0.033128 * 16 / 1.8) < 1e-5);  // 0.2945 mm
  }
  void invalid() {
    CameraOptics o;
    o.workingDistanceM = 0;
    QCOMPARE(o.validate().error().code, ErrorCode::kInvalidArgument);
    o = CameraOptics{};
    o.fNumber = std::nan("");
    QVERIFY(!o.validate().ok());
    o = CameraOptics{};
    o.pixels = 0;
    QVERIFY(!o.validate().ok());
  }
};

QTEST_GUILESS_MAIN(TestOptics)
#include "tst_optics.moc"
