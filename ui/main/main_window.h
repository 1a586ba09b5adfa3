// SpecScan's main window: the part view, the part and log docks, menus, status bar and loading.
#pragma once

#include <QByteArray>
#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <memory>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/users/user_store.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QToolBar;
class QToolButton;
class QActionGroup;
class QStackedWidget;
class QUndoStack;
class QDockWidget;
class QSplitter;
class QTabWidget;

namespace specscan::core {
struct Error;
class RecordStore;
class UserStore;
}  // namespace specscan::core

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class AccessControl;
class HistoryPage;
class RecipeActions;
class ReviewPage;
class StatisticsPage;
class CellHeader;
class CellStatus;
class DevicesDock;
class LiveImageDock;
class LocaliseDock;
class LogDock;
class ScanDock;
class PathPreview;
class PlanDock;
class PlanJob;
struct CellDevices;
struct PlannedPart;
class MeshLoadJob;
class PartInfoDock;
class PartView;
class RecentFiles;
struct LoadedPart;

/// The workflow stages, in order.
enum class Stage { kPart = 0, kPlan = 1, kLocalise = 2, kScan = 3, kReview = 4 };
constexpr int kStageCount = 5;

/// The main window, organised around the workflow Part -> Plan -> Localise -> Scan -> Review (stage tool bar,
/// Ctrl+1..5), with the cell header always on top. Each stage remembers its own dock layout.
/// Loading runs on a worker (MeshLoadJob); the GUI thread only shows results.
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

  /// Hands the cell's devices to the window (the header, the devices dock) and connects them.
  void setDevices(const CellDevices& devices);
  CellStatus* cellStatus() const { return cellStatus_; }
  CellHeader* cellHeader() const { return header_; }
  const core::CellDescription& cellDescription() const { return cell_; }

  Stage stage() const { return stage_; }
  void setStage(Stage stage);

  /// Plans the current part with the Plan dock's parameters (F5); cancels a plan in progress first.
  void startPlan();
  void cancelPlan();
  bool isPlanning() const;
  std::shared_ptr<const PlannedPart> currentPlan() const { return plan_; }
  PlanDock* planDock() const { return planDock_; }
  PathPreview* pathPreview() const { return preview_; }
  DevicesDock* devicesDock() const { return devicesDock_; }
  LocaliseDock* localiseDock() const { return localiseDock_; }
  ScanDock* scanDock() const { return scanDock_; }
  LiveImageDock* liveImageDock() const { return liveDock_; }
  QUndoStack* undoStack() const { return undo_; }
  /// The checkable View > Layers action of a plan layer (index as PlanLayer).
  QAction* layerAction(int layer) const { return layerActions_.value(layer); }

  PartView* partView() const { return view_; }
  LogDock* logDock() const { return logDock_; }
  PartInfoDock* partInfoDock() const { return partDock_; }
  RecentFiles* recentFiles() const { return recent_; }

  bool modalDialogsEnabled() const { return modalDialogs_; }
  void setModalDialogsEnabled(bool enabled) { modalDialogs_ = enabled; }

  /// The dock layout as built, before any saved state was applied (View > Reset Layout returns to it).
  QByteArray defaultState() const { return defaultState_; }

  /// Opens the records database (runs, reviews, accounts; created when missing) that the Scan, Review,
  /// History and Statistics stages and the accounts use. Until it is called the Review stage has nothing
  /// to show and nobody can log in. Errors name the file.
  core::Result<void> setRecordsDatabase(const QString& path);
  QString recordsDatabase() const { return recordsPath_; }
  std::shared_ptr<core::RecordStore> records() const { return records_; }
  /// Password hashing cost for accounts opened by later setRecordsDatabase() calls (tests: minimal()).
  void setPasswordCost(const core::PasswordCost& cost) { passwordCost_ = cost; }
  /// The start-up flow: the first start creates the admin, later starts ask for a login (modal dialogs).
  void startLoginFlow();
  AccessControl* accessControl() const { return access_; }
  RecipeActions* recipeActions() const { return recipes_; }
  ReviewPage* reviewPage() const { return review_; }
  HistoryPage* historyPage() const { return history_; }
  StatisticsPage* statisticsPage() const { return statistics_; }
  QTabWidget* reviewTabs() const { return reviewTabs_; }
  /// Result id of the last run the Scan stage recorded in this session; empty when none.
  QString lastRunId() const { return lastRunId_; }

 signals:
  void partLoaded(const QString& source);
  /// message: the core Error's toString() (technical, untranslated).
  void loadFailed(const QString& message);
  void loadCancelled(const QString& source);
  void planFinished();
  void planFailed(const QString& message);
  void planCancelled();
  void stageChanged(int stage);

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
  void createWorkflow();
  void applyStageDefaults(Stage stage);
  void updatePlanAvailability();
  void updateStagePages();
  void updateViewForStage();
  void updateScanPlan();
  void onPlanFinished(std::shared_ptr<const PlannedPart> result);
  void onPlanFailed(const core::Error& error);
  void onPatchPicked(int patch);
  void onRegionPicked(int region);
  void createRecordsUi(QSplitter* central);
  void retranslateRecordsUi();
  void onSessionChanged();
  void updateReviewMarkers();
  void releaseRecords();
  void onReviewStageEntered();
  void showLogin();
  void showUsers();
  void showSettings();

  PartView* view_ = nullptr;
  LogDock* logDock_ = nullptr;
  PartInfoDock* partDock_ = nullptr;
  QToolBar* mainToolBar_ = nullptr;
  QToolBar* stageToolBar_ = nullptr;
  QToolBar* layerToolBar_ = nullptr;
  QActionGroup* stageGroup_ = nullptr;
  QList<QAction*> stageActions_;
  QList<QAction*> layerActions_;
  QAction* planAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QMenu* layersMenu_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QSplitter* centralSplit_ = nullptr;
  bool reviewSplitSized_ = false;
  QTabWidget* reviewTabs_ = nullptr;
  ReviewPage* review_ = nullptr;
  HistoryPage* history_ = nullptr;
  StatisticsPage* statistics_ = nullptr;
  AccessControl* access_ = nullptr;
  RecipeActions* recipes_ = nullptr;
  std::shared_ptr<core::RecordStore> records_;
  std::shared_ptr<core::UserStore> users_;  ///< shared with the review worker
  core::PasswordCost passwordCost_;
  QString recordsPath_;
  QString lastRunId_;
  QList<long long> reviewMarkerIds_;  ///< defect id of each marker of the defects overlay (Review stage)
  QMenu* toolsMenu_ = nullptr;
  QAction* openRecipeAction_ = nullptr;
  QAction* saveRecipeAction_ = nullptr;
  QAction* saveRecipeAsAction_ = nullptr;
  QAction* loginAction_ = nullptr;
  QAction* logoutAction_ = nullptr;
  QAction* usersAction_ = nullptr;
  QAction* settingsAction_ = nullptr;
  QAction* userGuideAction_ = nullptr;
  QLabel* userLabel_ = nullptr;
  CellStatus* cellStatus_ = nullptr;
  CellHeader* header_ = nullptr;
  DevicesDock* devicesDock_ = nullptr;
  PlanDock* planDock_ = nullptr;
  LocaliseDock* localiseDock_ = nullptr;
  ScanDock* scanDock_ = nullptr;
  LiveImageDock* liveDock_ = nullptr;
  QDockWidget* previewDock_ = nullptr;
  PathPreview* preview_ = nullptr;
  PlanJob* planJob_ = nullptr;
  QUndoStack* undo_ = nullptr;
  std::shared_ptr<const PlannedPart> plan_;
  core::CellDescription cell_;
  Stage stage_ = Stage::kPart;
  QByteArray stageStates_[kStageCount];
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
