#include "ui/common/figure_text.h"

#include <algorithm>
#include <cmath>

namespace specscan {
namespace ui {

QString percentRoundedDown(double fraction, int decimals, const QLocale& locale) {
  if (!std::isfinite(fraction) || fraction <= 0.0) return locale.toString(0);
  if (fraction >= 1.0) return locale.toString(100);
  decimals = std::clamp(decimals, 0, 6);
  const double scale = std::pow(10.0, decimals);
  // A hair of tolerance, so 0.5 (exactly representable) stays 50 and not 49.99...
  const double shown = std::floor(fraction * 100.0 * scale + 1e-9) / scale;
  return locale.toString(std::min(shown, 100.0 - 1.0 / scale), 'f', decimals);
}

}  // namespace ui
}  // namespace specscan
