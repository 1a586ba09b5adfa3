// Percentages in the window never read more than the figure is: 99.9996 % is not "100".
#include <QtTest>
#include <cmath>
#include <limits>

#include "ui/common/figure_text.h"

using specscan::ui::percentRoundedDown;

class TestFigureText : public QObject {
  Q_OBJECT
 private slots:
  void roundsDown() {
    const QLocale c = QLocale::c();
    QCOMPARE(percentRoundedDown(0.999996, 2, c), QString("99.99"));
    QCOMPARE(percentRoundedDown(0.999996, 4, c), QString("99.9996"));
    QCOMPARE(percentRoundedDown(0.9999999, 4, c), QString("99.9999"));
    QCOMPARE(percentRoundedDown(0.5, 2, c), QString("50.00"));
    QCOMPARE(percentRoundedDown(0.123456, 0, c), QString("12"));
  }
  void onlyAllReadsHundred() {
    const QLocale c = QLocale::c();
    QCOMPARE(percentRoundedDown(1.0, 2, c), QString("100"));
    QCOMPARE(percentRoundedDown(1.5, 2, c), QString("100"));
    QCOMPARE(percentRoundedDown(1.0 - 1e-15, 1, c), QString("99.9"));
  }
  void badValuesReadZero() {
    const QLocale c = QLocale::c();
    QCOMPARE(percentRoundedDown(0.0, 2, c), QString("0"));
    QCOMPARE(percentRoundedDown(-0.3, 2, c), QString("0"));
    QCOMPARE(percentRoundedDown(std::nan(""), 2, c), QString("0"));
    QCOMPARE(percentRoundedDown(std::numeric_limits<double>::infinity(), 2, c), QString("0"));
  }
  void followsTheLocale() {
    QCOMPARE(percentRoundedDown(0.25, 1, QLocale(QLocale::German)), QString("25,0"));
  }
};

QTEST_GUILESS_MAIN(TestFigureText)
#include "tst_figure_text.moc"
