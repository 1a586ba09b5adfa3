// SpecScan's main window: the part view, the part and log docks, menus, status bar and loading.
#pragma once

#include <QByteArray>
#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <memory>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QToolBar;
class QToolButton;

namespace specscan::core {
struct Error;
}

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class LogDock;
class MeshLoadJob;
class PartInfoDock;
class PartView;
class RecentFiles;
struct LoadedPart;

/// The first window. Loading runs on a worker (MeshLoadJob); the GUI thread only shows results.
/// Layout (geometry and dock state) is restored at construction and saved on close. GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT
  /// When false, load failures are only logged and signalled (no message box). Defaults to false when the
  /// environment variable SPECSCAN_NO_MODAL_DIALOGS is 1, true otherwise. Tests switch it off.
  Q_PROPERTY(bool modalDialogsEnabled READ modalDialogsEnabled WRITE setModalDialogsEnabled)

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Starts loading `source` (a mesh/CAD file path or demo:name); cancels a load in progress.
  /// Ends in partLoaded(), loadFailed() or loadCancelled(). Never throws; returns at once.
  void openSource(const QString& source);
  /// Cancels the running load, if any (also Esc and the status bar's Cancel button).
  void cancelLoad();
  bool isLoading() const;

  /// The cell description file given with --cell (already checked to be readable), shown in title and status.
  void setCellFile(const QString& path);
  QString cellFile() const { return cellFile_; }

  /// Source of the part currently shown; empty when none.
  QString currentSource() const;
  /// Text of the status bar's part label, "<source> — W × D × H mm, N triangles" (translated, QLocale
  /// numbers).
  QString partStatusText() const;
  std::shared_ptr<const LoadedPart> currentPart() const { return part_; }

  PartView* partView() const { return view_; }
  LogDock* logDock() const { return logDock_; }
  PartInfoDock* partInfoDock() const { return partDock_; }
  RecentFiles* recentFiles() const { return recent_; }

  bool modalDialogsEnabled() const { return modalDialogs_; }
  void setModalDialogsEnabled(bool enabled) { modalDialogs_ = enabled; }

  /// The dock layout as built, before any saved state was applied (View > Reset Layout returns to it).
  QByteArray defaultState() const { return defaultState_; }

 signals:
  void partLoaded(const QString& source);
  /// message: the core Error's toString() (technical, untranslated).
  void loadFailed(const QString& message);
  void loadCancelled(const QString& source);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createStatusBar();
  void createDocks();
  void retranslateUi();
  void restoreLayout();
  void saveLayout() const;
  void rebuildRecentMenu();
  void updateTitle();
  void updatePartLabel();
  void setLoadingUi(bool loading);

  void openFileDialog();
  void showAbout();
  void resetLayout();

  void onLoadStarted(const QString& source);
  void onLoadProgress(double fraction, const QString& stage);
  void onLoadFinished(std::shared_ptr<const LoadedPart> part);
  void onLoadFailed(const QString& source, const core::Error& error);
  void onLoadCancelled(const QString& source);

  PartView* view_ = nullptr;
  LogDock* logDock_ = nullptr;
  PartInfoDock* partDock_ = nullptr;
  QToolBar* mainToolBar_ = nullptr;
  MeshLoadJob* job_ = nullptr;
  RecentFiles* recent_ = nullptr;

  QMenu* fileMenu_ = nullptr;
  QMenu* demoMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* helpMenu_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* clearRecentAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* resetCameraAction_ = nullptr;
  QAction* resetLayoutAction_ = nullptr;
  QAction* aboutAction_ = nullptr;
  QAction* aboutQtAction_ = nullptr;
  QList<QAction*> demoActions_;

  QLabel* partLabel_ = nullptr;
  QLabel* cellLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancelButton_ = nullptr;

  std::shared_ptr<const LoadedPart> part_;
  QString loadingSource_;
  QString cellFile_;
  QByteArray defaultState_;
  bool modalDialogs_ = true;
};

}  // namespace ui
}  // namespace specscan
