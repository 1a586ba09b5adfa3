// Light and dark themes. Both keep colour for abnormal states: the normal palette is greys only (no saturated
// accent colour), so red / amber / green in the cell header and in defect markers stand out.
#pragma once

#include <QPalette>
#include <QString>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

enum class Theme { kLight, kDark };

/// "light" / "dark" (the QSettings value).
QString themeName(Theme theme);
/// Parses themeName(); anything else is kLight.
Theme parseTheme(const QString& name);

/// The palette of a theme: neutral greys, with a desaturated grey-blue selection.
QPalette themePalette(Theme theme);

/// Applies the theme to the running QApplication: the Fusion style (draws the palette the same on every
/// platform) and themePalette(). Widgets get QEvent::PaletteChange. GUI thread; needs a QApplication.
void applyTheme(Theme theme);

/// The theme stored in QSettings (user_settings_keys::kTheme).
Theme storedTheme();
void storeTheme(Theme theme);

}  // namespace ui
}  // namespace specscan
