// Every QSettings key the UI uses, in one place (layout and user preferences only; recipes live in files).
#pragma once

namespace specscan {
namespace ui {
namespace settings_keys {

/// QByteArray from QMainWindow::saveGeometry().
inline constexpr char kMainWindowGeometry[] = "mainWindow/geometry";
/// QByteArray from QMainWindow::saveState(kMainWindowStateVersion): docks and toolbars.
inline constexpr char kMainWindowState[] = "mainWindow/state";
/// Bump when docks/toolbars change incompatibly; an old saved state is then ignored.
inline constexpr int kMainWindowStateVersion = 2;
/// QByteArray per workflow stage: append the stage number 0..4 (Part, Plan, Localise, Scan, Review).
inline constexpr char kStageStatePrefix[] = "mainWindow/stageState";
/// int: the stage shown when the window closed.
inline constexpr char kStage[] = "mainWindow/stage";
/// QStringList, most recent first: file paths and demo sources that loaded successfully.
inline constexpr char kRecentFiles[] = "files/recent";
/// QString: directory of the last file opened with File > Open.
inline constexpr char kLastOpenDir[] = "files/lastOpenDir";
/// QString: UI language ("de", "zh_CN"); empty = system locale. --lang overrides it for one run.
inline constexpr char kLanguage[] = "ui/language";

}  // namespace settings_keys
}  // namespace ui
}  // namespace specscan
