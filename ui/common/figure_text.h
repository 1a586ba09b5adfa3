// How figures read in the window: a fraction as a percentage that never shows more than it is.
#pragma once

#include <QLocale>
#include <QString>

namespace specscan {
namespace ui {

/// `fraction` x 100 with `decimals` decimals, rounded down (99.9996 % reads "99.99" at two decimals, not
/// "100.00"), without the unit; "100" for exactly 1 (and above), "0" for 0 and below or not finite.
QString percentRoundedDown(double fraction, int decimals, const QLocale& locale = QLocale());

}  // namespace ui
}  // namespace specscan
