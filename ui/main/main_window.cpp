#include "ui/main/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

#include "core/common/log.h"
#include "core/mesh/mesh_loader.h"
#include "ui/cell/cell_header.h"
#include "ui/cell/cell_status.h"
#include "ui/cell/devices_dock.h"
#include "ui/common/figure_text.h"
#include "ui/localise/localise_dock.h"
#include "ui/main/about_dialog.h"
#include "ui/main/error_text.h"
#include "ui/main/log_dock.h"
#include "ui/main/mesh_load_job.h"
#include "ui/main/part_info_dock.h"
#include "ui/main/recent_files.h"
#include "ui/plan/path_preview.h"
#include "ui/plan/plan_dock.h"
#include "ui/plan/plan_job.h"
#include "ui/scan/line_image_view.h"
#include "ui/scan/scan_dock.h"
#include "ui/settings_keys.h"
#include "ui/views/part_view.h"

// Resources compiled into this static library must be registered explicitly, from the global namespace.
static void initSpecScanResources() {
  Q_INIT_RESOURCE(resources);
}

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr double kMmPerMetre = 1000.0;
constexpr int kProgressSteps = 1000;
constexpr int kPartLabelMaxWidth = 380;  ///< status bar part text, px (elided beyond)

/// Demo parts offered in File > Open Demo Part, with their translated menu labels.
struct DemoPart {
  const char* source;
  const char* label;  // translated in context specscan::ui::MainWindow
};
constexpr DemoPart kDemoParts[] = {
    {"demo:mirror", QT_TRANSLATE_NOOP("specscan::ui::MainWindow", "Car &Mirror Housing")},
    {"demo:mouse", QT_TRANSLATE_NOOP("specscan::ui::MainWindow", "Computer M&ouse Shell")},
    {"demo:bottle", QT_TRANSLATE_NOOP("specscan::ui::MainWindow", "&Bottle")},
    {"demo:ycb-bottle", QT_TRANSLATE_NOOP("specscan::ui::MainWindow", "&YCB Mustard Bottle (scanned)")},
};

bool noModalDialogsFromEnvironment() {
  return qEnvironmentVariable("SPECSCAN_NO_MODAL_DIALOGS") == QLatin1String("1");
}

QStringList supportedExtensions() {
  QStringList list;
  for (const std::string& e : core::supportedMeshExtensions()) list << QString::fromStdString(e).toLower();
  return list;
}

/// A local file in the drag, if its extension is one loadMesh accepts.
QString droppableFile(const QMimeData* mime) {
  if (!mime || !mime->hasUrls()) return {};
  const QStringList extensions = supportedExtensions();
  for (const QUrl& url : mime->urls()) {
    if (!url.isLocalFile()) continue;
    const QFileInfo info(url.toLocalFile());
    if (extensions.contains(info.suffix().toLower())) return info.absoluteFilePath();
  }
  return {};
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  initSpecScanResources();
  setObjectName(QStringLiteral("mainWindow"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/specscan.svg")));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  modalDialogs_ = !noModalDialogsFromEnvironment();

  cellStatus_ = new CellStatus(this);
  auto* central = new QWidget(this);
  central->setObjectName(QStringLiteral("centralArea"));
  auto* centralLayout = new QVBoxLayout(central);
  centralLayout->setContentsMargins(0, 0, 0, 0);
  centralLayout->setSpacing(0);
  header_ = new CellHeader(cellStatus_, central);
  centralLayout->addWidget(header_);
  // Part, Plan, Localise and Scan show the 3D view alone; Review puts the review, history and statistics
  // pages beside it (the 3D view stays where it is: a VTK widget is never re-parented).
  auto* split = new QSplitter(Qt::Horizontal, central);
  split->setObjectName(QStringLiteral("centralSplitter"));
  split->setChildrenCollapsible(false);
  pages_ = new QStackedWidget(split);
  pages_->setObjectName(QStringLiteral("stagePages"));
  view_ = new PartView(pages_);
  pages_->addWidget(view_);
  split->addWidget(pages_);
  centralLayout->addWidget(split, 1);
  setCentralWidget(central);
  centralSplit_ = split;
  job_ = new MeshLoadJob(this);
  planJob_ = new PlanJob(this);
  undo_ = new QUndoStack(this);
  recent_ = new RecentFiles(this);

  createActions();
  createMenus();
  createDocks();
  createWorkflow();
  createRecordsUi(centralSplit_);
  createStatusBar();
  retranslateUi();
  rebuildRecentMenu();
  setLoadingUi(false);
  updatePartLabel();
  updateTitle();

  connect(job_, &MeshLoadJob::started, this, &MainWindow::onLoadStarted);
  connect(job_, &MeshLoadJob::progressChanged, this, &MainWindow::onLoadProgress);
  connect(job_, &MeshLoadJob::finished, this, &MainWindow::onLoadFinished);
  connect(job_, &MeshLoadJob::failed, this, &MainWindow::onLoadFailed);
  connect(job_, &MeshLoadJob::cancelled, this, &MainWindow::onLoadCancelled);
  connect(recent_, &RecentFiles::changed, this, &MainWindow::rebuildRecentMenu);
  connect(planJob_, &PlanJob::started, this, [this] {
    planDock_->setRunning(true);
    cancelAction_->setEnabled(true);
    statusBar()->showMessage(tr("Planning %1...").arg(currentSource()));
  });
  connect(planJob_, &PlanJob::progressChanged, planDock_, &PlanDock::setProgress);
  connect(planJob_, &PlanJob::finished, this, &MainWindow::onPlanFinished);
  connect(planJob_, &PlanJob::failed, this, &MainWindow::onPlanFailed);
  connect(planJob_, &PlanJob::previewReady, this, [this](std::shared_ptr<const PreviewPoses> poses) {
    if (!plan_ || !poses) return;
    core::logInfo(QStringLiteral("path preview: %1 of %2 poses unreachable by the arm")
                      .arg(poses->unreachable)
                      .arg(poses->poses.size())
                      .toStdString());
    preview_->setPoses(std::move(poses));
  });
  connect(planJob_, &PlanJob::cancelled, this, [this] {
    planDock_->setRunning(false);
    setLoadingUi(job_->isRunning());
    core::logInfo("planning cancelled");
    statusBar()->showMessage(tr("Planning cancelled"), 5000);
    emit planCancelled();
  });
  connect(planDock_, &PlanDock::planRequested, this, &MainWindow::startPlan);
  connect(planDock_, &PlanDock::cancelRequested, this, &MainWindow::cancelPlan);
  connect(view_, &PartView::patchPicked, this, &MainWindow::onPatchPicked);
  connect(view_, &PartView::regionPicked, this, &MainWindow::onRegionPicked);
  connect(cellStatus_, &CellStatus::changed, this, &MainWindow::updateStagePages);
  updatePlanAvailability();
  updateStagePages();

  // Every dock and toolbar exists now: the default layout can be captured and the saved one applied.
  restoreLayout();
  updateViewForStage();
}

MainWindow::~MainWindow() {
  releaseRecords();
}

void MainWindow::createActions() {
  openAction_ = new QAction(this);
  openAction_->setObjectName(QStringLiteral("openAction"));
  openAction_->setShortcut(QKeySequence::Open);
  openAction_->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
  connect(openAction_, &QAction::triggered, this, &MainWindow::openFileDialog);

  for (const DemoPart& demo : kDemoParts) {
    auto* action = new QAction(this);
    const QString source = QString::fromLatin1(demo.source);
    action->setData(source);
    connect(action, &QAction::triggered, this, [this, source] { openSource(source); });
    demoActions_ << action;
  }

  clearRecentAction_ = new QAction(this);
  connect(clearRecentAction_, &QAction::triggered, recent_, &RecentFiles::clear);

  quitAction_ = new QAction(this);
  quitAction_->setObjectName(QStringLiteral("quitAction"));
  quitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  cancelAction_ = new QAction(this);
  cancelAction_->setObjectName(QStringLiteral("cancelLoadAction"));
  cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancelAction_->setShortcutContext(Qt::WindowShortcut);
  cancelAction_->setIcon(style()->standardIcon(QStyle::SP_DialogCancelButton));
  connect(cancelAction_, &QAction::triggered, this, [this] {
    cancelLoad();
    cancelPlan();
    if (localiseDock_) localiseDock_->cancel();
  });
  addAction(cancelAction_);  // Esc works wherever the focus is in the window

  resetCameraAction_ = new QAction(this);
  resetCameraAction_->setObjectName(QStringLiteral("resetCameraAction"));
  resetCameraAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  resetCameraAction_->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  connect(resetCameraAction_, &QAction::triggered, view_, &PartView::resetCamera);

  resetLayoutAction_ = new QAction(this);
  resetLayoutAction_->setObjectName(QStringLiteral("resetLayoutAction"));
  connect(resetLayoutAction_, &QAction::triggered, this, &MainWindow::resetLayout);

  aboutAction_ = new QAction(this);
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::showAbout);
  aboutQtAction_ = new QAction(this);
  aboutQtAction_->setMenuRole(QAction::AboutQtRole);
  connect(aboutQtAction_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->setObjectName(QStringLiteral("fileMenu"));
  fileMenu_->addAction(openAction_);
  demoMenu_ = fileMenu_->addMenu(QString());
  demoMenu_->setObjectName(QStringLiteral("demoMenu"));
  demoMenu_->addActions(demoActions_);
  recentMenu_ = fileMenu_->addMenu(QString());
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  fileMenu_->addSeparator();
  fileMenu_->addAction(quitAction_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->setObjectName(QStringLiteral("viewMenu"));

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->setObjectName(QStringLiteral("helpMenu"));
  helpMenu_->addAction(aboutAction_);
  helpMenu_->addAction(aboutQtAction_);

  mainToolBar_ = addToolBar(QString());
  mainToolBar_->setObjectName(QStringLiteral("mainToolBar"));
  mainToolBar_->setMovable(false);
  mainToolBar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  mainToolBar_->addAction(openAction_);
  mainToolBar_->addAction(resetCameraAction_);
}

void MainWindow::createDocks() {
  partDock_ = new PartInfoDock(this);
  addDockWidget(Qt::RightDockWidgetArea, partDock_);
  logDock_ = new LogDock(this);
  addDockWidget(Qt::BottomDockWidgetArea, logDock_);

  viewMenu_->addAction(partDock_->toggleViewAction());
  viewMenu_->addAction(logDock_->toggleViewAction());
  viewMenu_->addAction(mainToolBar_->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(resetCameraAction_);
  viewMenu_->addAction(resetLayoutAction_);
}

void MainWindow::createStatusBar() {
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("loadProgress"));
  progress_->setRange(0, kProgressSteps);
  progress_->setMaximumWidth(260);
  progress_->setTextVisible(true);
  cancelButton_ = new QToolButton(this);
  cancelButton_->setObjectName(QStringLiteral("cancelLoadButton"));
  cancelButton_->setDefaultAction(cancelAction_);
  cancelButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  cancelButton_->setAutoRaise(true);
  cellLabel_ = new QLabel(this);
  cellLabel_->setObjectName(QStringLiteral("cellLabel"));
  cellLabel_->setFrameStyle(QFrame::StyledPanel | QFrame::Sunken);
  cellLabel_->setContentsMargins(6, 0, 6, 0);
  partLabel_ = new QLabel(this);
  partLabel_->setObjectName(QStringLiteral("partStatusLabel"));
  partLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  partLabel_->setContentsMargins(6, 0, 6, 0);
  // The part's text is elided to a bounded width (its full text is in the tooltip), so the labels beside it
  // keep their place on any window width.
  partLabel_->setMaximumWidth(kPartLabelMaxWidth);

  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(cellLabel_);
  statusBar()->addPermanentWidget(partLabel_);
  statusBar()->addPermanentWidget(userLabel_);
}

void MainWindow::retranslateUi() {
  fileMenu_->setTitle(tr("&File"));
  openAction_->setText(tr("&Open..."));
  openAction_->setToolTip(
      tr("Open a mesh or CAD file (%1)").arg(openAction_->shortcut().toString(QKeySequence::NativeText)));
  demoMenu_->setTitle(tr("Open &Demo Part"));
  for (int i = 0; i < demoActions_.size(); ++i) {
    demoActions_[i]->setText(tr(kDemoParts[i].label));
    demoActions_[i]->setToolTip(QString::fromLatin1(kDemoParts[i].source));
  }
  recentMenu_->setTitle(tr("Open &Recent"));
  clearRecentAction_->setText(tr("&Clear Menu"));
  quitAction_->setText(tr("&Quit"));
  viewMenu_->setTitle(tr("&View"));
  mainToolBar_->setWindowTitle(tr("Main Toolbar"));
  resetCameraAction_->setText(tr("Reset &Camera"));
  resetCameraAction_->setToolTip(tr("Show the whole part again"));
  resetLayoutAction_->setText(tr("Reset &Layout"));
  cancelAction_->setText(tr("Cancel"));
  cancelAction_->setToolTip(tr("Cancel loading or planning (Esc)"));
  const QString stageNames[kStageCount] = {tr("1 Part"), tr("2 Plan"), tr("3 Localise"), tr("4 Scan"),
                                           tr("5 Review")};
  const QString stageTips[kStageCount] = {tr("Load and check the part (Ctrl+1)"),
                                          tr("Plan the scan and preview the path (Ctrl+2)"),
                                          tr("Find the part on the table with the depth camera (Ctrl+3)"),
                                          tr("Run the scan (Ctrl+4)"), tr("Review the detections (Ctrl+5)")};
  for (int i = 0; i < kStageCount; ++i) {
    stageActions_[i]->setText(stageNames[i]);
    stageActions_[i]->setToolTip(stageTips[i]);
  }
  stageToolBar_->setWindowTitle(tr("Workflow"));
  layerToolBar_->setWindowTitle(tr("Layers"));
  layersMenu_->setTitle(tr("&Layers"));
  const QString layerNames[kPlanLayerCount] = {tr("Regions"), tr("Patches"),    tr("Cameras"),
                                               tr("Tour"),    tr("Coverage"),   tr("Cell"),
                                               tr("Robot"),   tr("Unreachable")};
  const QString layerTips[kPlanLayerCount] = {tr("Exterior points coloured by region"),
                                              tr("Patch outlines with their scan direction"),
                                              tr("The line camera at the start of every pass"),
                                              tr("The tour through the passes, numbered"),
                                              tr("Passes covering each point; uncovered points in red"),
                                              tr("Table, robot base and depth camera"),
                                              tr("The arm at the path preview's pose"),
                                              tr("Passes the arm cannot follow where the part lies, in red")};
  for (int k = 0; k < kPlanLayerCount; ++k) {
    layerActions_[k]->setText(layerNames[k]);
    layerActions_[k]->setToolTip(layerTips[k]);
  }
  editMenu_->setTitle(tr("&Edit"));
  undoAction_->setText(tr("&Undo"));
  redoAction_->setText(tr("&Redo"));
  planAction_->setText(tr("&Plan"));
  planAction_->setToolTip(tr("Plan the scan of the loaded part (F5)"));
  previewDock_->setWindowTitle(tr("Path Preview"));
  updateStagePages();
  helpMenu_->setTitle(tr("&Help"));
  aboutAction_->setText(tr("&About SpecScan"));
  aboutQtAction_->setText(tr("About &Qt"));
  progress_->setToolTip(tr("Loading progress"));
  retranslateRecordsUi();
  updatePartLabel();
  updateTitle();
  setCellFile(cellFile_);
}

void MainWindow::restoreLayout() {
  resize(1280, 820);
  resizeDocks({partDock_}, {400}, Qt::Horizontal);
  resizeDocks({planDock_, devicesDock_}, {380, 360}, Qt::Horizontal);
  resizeDocks({logDock_}, {170}, Qt::Vertical);
  defaultState_ = saveState(settings_keys::kMainWindowStateVersion);

  QSettings settings;
  const QByteArray geometry = settings.value(QLatin1String(settings_keys::kMainWindowGeometry)).toByteArray();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) {
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
      const QRect available = screen->availableGeometry();
      resize(size().boundedTo(available.size() * 0.9));
      move(available.center() - rect().center());
    }
  }
  for (int i = 0; i < kStageCount; ++i) {
    stageStates_[i] =
        settings.value(QLatin1String(settings_keys::kStageStatePrefix) + QString::number(i)).toByteArray();
  }
  const int saved = settings.value(QLatin1String(settings_keys::kStage), 0).toInt();
  stage_ = static_cast<Stage>(std::clamp(saved, 0, kStageCount - 1));
  stageActions_[static_cast<int>(stage_)]->setChecked(true);
  reviewTabs_->setVisible(stage_ == Stage::kReview);
  if (stageStates_[static_cast<int>(stage_)].isEmpty() ||
      !restoreState(stageStates_[static_cast<int>(stage_)], settings_keys::kMainWindowStateVersion)) {
    applyStageDefaults(stage_);
  }
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue(QLatin1String(settings_keys::kMainWindowGeometry), saveGeometry());
  settings.setValue(QLatin1String(settings_keys::kMainWindowState),
                    saveState(settings_keys::kMainWindowStateVersion));
  settings.setValue(QLatin1String(settings_keys::kStage), static_cast<int>(stage_));
  for (int i = 0; i < kStageCount; ++i) {
    const QByteArray state =
        i == static_cast<int>(stage_) ? saveState(settings_keys::kMainWindowStateVersion) : stageStates_[i];
    settings.setValue(QLatin1String(settings_keys::kStageStatePrefix) + QString::number(i), state);
  }
}

void MainWindow::resetLayout() {
  stageStates_[static_cast<int>(stage_)].clear();
  applyStageDefaults(stage_);
}

void MainWindow::applyStageDefaults(Stage stage) {
  restoreState(defaultState_, settings_keys::kMainWindowStateVersion);
  const bool part = stage == Stage::kPart;
  const bool plan = stage == Stage::kPlan;
  const bool cell = stage == Stage::kLocalise || stage == Stage::kScan;
  partDock_->setVisible(part);
  planDock_->setVisible(plan);
  localiseDock_->setVisible(stage == Stage::kLocalise);
  scanDock_->setVisible(stage == Stage::kScan);
  liveDock_->setVisible(stage == Stage::kScan);
  if (stage == Stage::kScan) resizeDocks({liveDock_}, {300}, Qt::Vertical);  // room for the live image
  previewDock_->setVisible(plan);
  devicesDock_->setVisible(cell);
  logDock_->setVisible(true);
  mainToolBar_->setVisible(true);
  stageToolBar_->setVisible(true);
  layerToolBar_->setVisible(plan);
}

void MainWindow::setStage(Stage stage) {
  if (stage == stage_) {
    stageActions_[static_cast<int>(stage)]->setChecked(true);
    return;
  }
  stageStates_[static_cast<int>(stage_)] = saveState(settings_keys::kMainWindowStateVersion);
  stage_ = stage;
  stageActions_[static_cast<int>(stage)]->setChecked(true);
  reviewTabs_->setVisible(stage == Stage::kReview);
  const QByteArray& saved = stageStates_[static_cast<int>(stage)];
  if (saved.isEmpty() || !restoreState(saved, settings_keys::kMainWindowStateVersion))
    applyStageDefaults(stage);
  updateStagePages();
  updateViewForStage();
  if (stage == Stage::kReview) onReviewStageEntered();
  emit stageChanged(static_cast<int>(stage));
}

void MainWindow::createWorkflow() {
  stageToolBar_ = new QToolBar(this);
  stageToolBar_->setObjectName(QStringLiteral("stageToolBar"));
  stageToolBar_->setMovable(false);
  stageToolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  stageGroup_ = new QActionGroup(this);
  stageGroup_->setExclusive(true);
  const char* names[kStageCount] = {"stagePartAction", "stagePlanAction", "stageLocaliseAction",
                                    "stageScanAction", "stageReviewAction"};
  for (int i = 0; i < kStageCount; ++i) {
    auto* a = new QAction(this);
    a->setObjectName(QLatin1String(names[i]));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
    stageGroup_->addAction(a);
    stageToolBar_->addAction(a);
    connect(a, &QAction::triggered, this, [this, i] { setStage(static_cast<Stage>(i)); });
    stageActions_ << a;
  }
  stageActions_.first()->setChecked(true);
  // The stage bar reads as the main navigation: put it first.
  insertToolBar(mainToolBar_, stageToolBar_);

  planAction_ = new QAction(this);
  planAction_->setObjectName(QStringLiteral("planAction"));
  planAction_->setShortcut(QKeySequence(Qt::Key_F5));
  planAction_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  connect(planAction_, &QAction::triggered, this, &MainWindow::startPlan);
  mainToolBar_->addAction(planAction_);

  undoAction_ = undo_->createUndoAction(this);
  undoAction_->setObjectName(QStringLiteral("undoAction"));
  undoAction_->setShortcut(QKeySequence::Undo);
  redoAction_ = undo_->createRedoAction(this);
  redoAction_->setObjectName(QStringLiteral("redoAction"));
  redoAction_->setShortcut(QKeySequence::Redo);
  editMenu_ = new QMenu(this);
  editMenu_->setObjectName(QStringLiteral("editMenu"));
  editMenu_->addAction(undoAction_);
  editMenu_->addAction(redoAction_);
  editMenu_->addSeparator();
  editMenu_->addAction(planAction_);
  menuBar()->insertMenu(viewMenu_->menuAction(), editMenu_);

  planDock_ = new PlanDock(undo_, this);
  addDockWidget(Qt::LeftDockWidgetArea, planDock_);
  previewDock_ = new QDockWidget(this);
  previewDock_->setObjectName(QStringLiteral("pathPreviewDock"));
  preview_ = new PathPreview(view_, previewDock_);
  previewDock_->setWidget(preview_);
  addDockWidget(Qt::BottomDockWidgetArea, previewDock_);
  splitDockWidget(logDock_, previewDock_, Qt::Horizontal);
  devicesDock_ = new DevicesDock(cellStatus_, this);
  addDockWidget(Qt::RightDockWidgetArea, devicesDock_);
  connect(planDock_, &PlanDock::paramsChanged, this, &MainWindow::updatePlanAvailability);
  connect(planDock_, &PlanDock::paramsChanged, this, &MainWindow::updateScanPlan);

  localiseDock_ = new LocaliseDock(view_, this);
  localiseDock_->setCell(cell_);
  addDockWidget(Qt::LeftDockWidgetArea, localiseDock_);
  liveDock_ = new LiveImageDock(this);
  addDockWidget(Qt::BottomDockWidgetArea, liveDock_);
  splitDockWidget(logDock_, liveDock_, Qt::Horizontal);
  scanDock_ = new ScanDock(view_, liveDock_, this);
  scanDock_->setCell(cell_);
  addDockWidget(Qt::LeftDockWidgetArea, scanDock_);
  connect(localiseDock_, &LocaliseDock::acceptedPoseChanged, this, [this] {
    scanDock_->setAcceptedPose(localiseDock_->acceptedPartPose());
    updateStagePages();
  });
  connect(localiseDock_, &LocaliseDock::localiseFinished, this, [this] {
    statusBar()->showMessage(tr("Localisation: %1").arg(localiseDock_->verdictText()), 5000);
  });

  layerToolBar_ = new QToolBar(this);
  layerToolBar_->setObjectName(QStringLiteral("layerToolBar"));
  layerToolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  addToolBar(Qt::TopToolBarArea, layerToolBar_);
  layersMenu_ = new QMenu(this);
  layersMenu_->setObjectName(QStringLiteral("layersMenu"));
  const char* layerNames[kPlanLayerCount] = {
      "layerRegionsAction",  "layerPatchesAction", "layerFrustumsAction", "layerTourAction",
      "layerCoverageAction", "layerCellAction",    "layerRobotAction",    "layerUnreachableAction"};
  for (int k = 0; k < kPlanLayerCount; ++k) {
    auto* a = new QAction(this);
    a->setObjectName(QLatin1String(layerNames[k]));
    a->setCheckable(true);
    a->setChecked(view_->layerVisible(static_cast<PlanLayer>(k)));
    connect(a, &QAction::toggled, this,
            [this, k](bool on) { view_->setLayerVisible(static_cast<PlanLayer>(k), on); });
    layerToolBar_->addAction(a);
    layersMenu_->addAction(a);
    layerActions_ << a;
  }
  viewMenu_->insertMenu(viewMenu_->actions().value(0), layersMenu_);
  viewMenu_->insertAction(viewMenu_->actions().value(1), planDock_->toggleViewAction());
  viewMenu_->insertAction(viewMenu_->actions().value(1), previewDock_->toggleViewAction());
  viewMenu_->insertAction(viewMenu_->actions().value(1), devicesDock_->toggleViewAction());
  viewMenu_->insertAction(viewMenu_->actions().value(1), localiseDock_->toggleViewAction());
  viewMenu_->insertAction(viewMenu_->actions().value(1), scanDock_->toggleViewAction());
  viewMenu_->insertAction(viewMenu_->actions().value(1), liveDock_->toggleViewAction());
}

void MainWindow::setDevices(const CellDevices& devices) {
  cellStatus_->setDevices(devices);
  localiseDock_->setDevices(devices);
  scanDock_->setDevices(devices);
  if (devices.lineCamera) planDock_->setMaxLineRateHz(devices.lineCamera->limits().maxLineRateHz);
  cellStatus_->connectAll();
  updateStagePages();
}

void MainWindow::updatePlanAvailability() {
  QString reason;
  if (!part_) {
    reason = tr("Load a part first (Part stage).");
  } else if (const core::Result<void> ok = planDock_->params().validate(); !ok) {
    reason = tr("Check the parameters: %1").arg(QString::fromStdString(ok.error().message));
  }
  planDock_->setPlanEnabled(reason.isEmpty(), reason);
  planAction_->setEnabled(reason.isEmpty());
}

void MainWindow::updateStagePages() {
  if (!reviewTabs_) return;
  const int reviewStage = static_cast<int>(Stage::kReview);
  if (stageActions_.size() > reviewStage)
    stageActions_[reviewStage]->setToolTip(
        records_ ? tr("Review the detections, browse the history and the statistics (Ctrl+5)")
                 : tr("Review (Ctrl+5): no records database is open"));
}

void MainWindow::updateViewForStage() {
  if (!localiseDock_) return;
  // Plan layers would hide the cell's overlays and the defect markers under patch outlines.
  const bool cellStage = stage_ == Stage::kLocalise || stage_ == Stage::kScan || stage_ == Stage::kReview;
  view_->setPlanLayersSuppressed(cellStage);
  localiseDock_->setOverlaysShown(stage_ == Stage::kLocalise);
  view_->setOverlayVisible(OverlayLayer::kDefects, stage_ == Stage::kScan || stage_ == Stage::kReview);
}

void MainWindow::updateScanPlan() {
  if (!scanDock_) return;
  std::shared_ptr<const core::ScanPlan> plan;
  if (plan_) plan = std::shared_ptr<const core::ScanPlan>(plan_, &plan_->plan);
  scanDock_->setPlan(plan, planDock_->params(), planDock_->isStale());
}

void MainWindow::startPlan() {
  updatePlanAvailability();
  if (!part_ || job_->isRunning()) return;
  const core::PlanParams params = planDock_->params();
  if (const core::Result<void> ok = params.validate(); !ok) {
    core::logWarning("plan parameters: " + ok.error().toString());
    return;
  }
  if (stage_ != Stage::kPlan && stage_ != Stage::kPart) setStage(Stage::kPlan);
  core::logInfo("planning " + part_->source.toStdString());
  // The mesh stays alive with the part while the worker uses it.
  std::shared_ptr<const core::Mesh> mesh(part_, &part_->loaded.mesh);
  planJob_->start(part_->source, mesh, params, cell_);
}

void MainWindow::cancelPlan() {
  if (!planJob_->isRunning()) return;
  core::logInfo("cancel requested for planning");
  statusBar()->showMessage(tr("Cancelling..."));
  planJob_->cancel();
}

bool MainWindow::isPlanning() const {
  return planJob_->isRunning();
}

void MainWindow::onPlanFinished(std::shared_ptr<const PlannedPart> result) {
  planDock_->setRunning(false);
  setLoadingUi(job_->isRunning());
  if (!result) return;
  std::shared_ptr<const PlannedPart> previous = std::move(plan_);
  plan_ = std::move(result);
  view_->showPlan(plan_->view);
  planDock_->showResult(*plan_);
  updateScanPlan();
  preview_->setPoses(nullptr);  // until the preview's inverse kinematics arrive
  // The previous plan (up to millions of points and their VTK arrays) is freed on a worker, not here.
  if (previous) QtConcurrent::run([old = std::move(previous)]() mutable { old.reset(); });
  const core::PlanStats& s = plan_->plan.stats;
  const QLocale c = QLocale::c();
  core::logInfo(
      QStringLiteral("planned %1: N_M %2, N_E %3, N_R %4, %5 patches, coverage %6 %, ready after %7 s")
          .arg(plan_->source, QString::number(s.sampled), QString::number(s.exterior),
               QString::number(s.regions), QString::number(s.patches), percentRoundedDown(s.coverage, 4, c),
               c.toString(plan_->wallS, 'f', 2))
          .toStdString());
  statusBar()->showMessage(
      tr("Planned %1: %2 regions, %3 patches").arg(plan_->source).arg(s.regions).arg(s.patches), 5000);
  updateStagePages();
  emit planFinished();
}

void MainWindow::onPlanFailed(const core::Error& error) {
  planDock_->setRunning(false);
  setLoadingUi(job_->isRunning());
  const QString details = errorDetails(error);
  core::logError("planning failed: " + error.toString());
  planDock_->setPlanEnabled(true, tr("Planning failed: %1").arg(details));
  statusBar()->showMessage(tr("Planning failed"), 8000);
  emit planFailed(details);
}

void MainWindow::onPatchPicked(int patch) {
  if (!plan_ || patch < 0 || static_cast<size_t>(patch) >= plan_->plan.patches.size()) return;
  const core::Patch& p = plan_->plan.patches[static_cast<size_t>(patch)];
  const QLocale l;
  int step = -1;
  const auto& order = plan_->plan.tour.order;
  for (size_t k = 0; k < order.size(); ++k) {
    if (order[k] == patch) step = static_cast<int>(k);
  }
  // Whether the arm can follow it (the plan's reachability check, tour position `step`).
  QString reach;
  if (const core::ReachabilityReport* r = plan_->reachability.get()) {
    if (step >= 0 && static_cast<size_t>(step) < r->patches.size()) {
      const core::PatchReachability& pr = r->patches[static_cast<size_t>(step)];
      reach = pr.reachable ? tr("<br>Reachable by the arm")
                           : tr("<br><span style='color:#e62828'>Unreachable:</span> %1")
                                 .arg(QString::fromStdString(pr.message).toHtmlEscaped());
    }
  }
  planDock_->showPickInfo(
      tr("<b>Patch %1</b> (region %2, pass %3 of the tour)<br>%4 × %5 mm, depth %6 mm, max. angle %7°<br>"
         "%8 points, %9 lines at %10 kHz, ROI %11 px from %12")
          .arg(patch)
          .arg(p.region)
          .arg(step + 1)
          .arg(l.toString(p.lengthM * 1000.0, 'f', 1), l.toString(p.widthM * 1000.0, 'f', 1),
               l.toString(p.depthM * 1000.0, 'f', 2),
               l.toString(p.maxAngleRad * 180.0 / 3.14159265358979323846, 'f', 1))
          .arg(p.points.size())
          .arg(p.lines)
          .arg(l.toString(p.lineRateHz / 1000.0, 'f', 2))
          .arg(p.roiWidthPx)
          .arg(p.roiOffsetPx) +
      reach);
}

void MainWindow::onRegionPicked(int region) {
  if (!plan_ || region < 0 || static_cast<size_t>(region) >= plan_->plan.regions.regionCount()) return;
  const core::Segmentation& s = plan_->plan.regions;
  int patches = 0;
  for (const core::Patch& p : plan_->plan.patches) patches += p.region == region ? 1 : 0;
  const Eigen::Vector3d n = s.meanNormals[static_cast<size_t>(region)];
  const QLocale l;
  const QColor c = PartView::regionColour(region);
  planDock_->showPickInfo(
      tr("<b><span style='color:%1'>■</span> Region %2</b><br>%3 points, %4 patches, "
         "max. angle to the mean normal %5°<br>mean normal (%6, %7, %8)")
          .arg(c.name())
          .arg(region)
          .arg(region < static_cast<int>(s.sizes.size()) ? s.sizes[static_cast<size_t>(region)] : 0)
          .arg(patches)
          .arg(
              l.toString(s.maxAngleRad[static_cast<size_t>(region)] * 180.0 / 3.14159265358979323846, 'f', 1),
              l.toString(n.x(), 'f', 3), l.toString(n.y(), 'f', 3), l.toString(n.z(), 'f', 3)));
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList entries = recent_->entries();
  for (int i = 0; i < entries.size(); ++i) {
    const QString& source = entries[i];
    const QString name = source.startsWith(QLatin1String("demo:")) ? source : QFileInfo(source).fileName();
    // Keyboard accelerators 1..9, 0 for the tenth; '&' in file names must not become one.
    const QString accel = i < 9 ? QString::number(i + 1) : QStringLiteral("0");
    QString escaped = name;
    escaped.replace(QLatin1Char('&'), QStringLiteral("&&"));
    QAction* action = recentMenu_->addAction(QStringLiteral("&%1  %2").arg(accel, escaped));
    action->setToolTip(QDir::toNativeSeparators(source));
    action->setStatusTip(QDir::toNativeSeparators(source));
    connect(action, &QAction::triggered, this, [this, source] { openSource(source); });
  }
  recentMenu_->addSeparator();
  recentMenu_->addAction(clearRecentAction_);
  clearRecentAction_->setEnabled(!entries.isEmpty());
  recentMenu_->setToolTipsVisible(true);
}

void MainWindow::openSource(const QString& source) {
  if (source.trimmed().isEmpty()) return;
  core::logInfo("loading " + source.toStdString());
  job_->start(source);
}

void MainWindow::cancelLoad() {
  if (!job_->isRunning()) return;
  core::logInfo("cancel requested for " + job_->currentSource().toStdString());
  statusBar()->showMessage(tr("Cancelling..."));
  job_->cancel();
}

bool MainWindow::isLoading() const {
  return job_->isRunning();
}

void MainWindow::setCellFile(const QString& path) {
  if (!path.isEmpty() && path != cellFile_) {
    core::logInfo("cell file: " + QDir::toNativeSeparators(path).toStdString());
  }
  if (!path.isEmpty() && path != cellFile_) {
    std::vector<std::string> warnings;
    core::Result<core::CellDescription> cell = core::loadCellDescription(path.toStdString(), &warnings);
    for (const std::string& w : warnings) core::logWarning(w);
    if (cell) {
      cell_ = std::move(cell).value();
      if (localiseDock_) localiseDock_->setCell(cell_);
      if (scanDock_) scanDock_->setCell(cell_);
    } else {
      core::logError("cell file not used, the default cell is shown: " + cell.error().toString());
    }
  }
  cellFile_ = path;
  cellLabel_->setVisible(!path.isEmpty());
  if (!path.isEmpty()) {
    cellLabel_->setText(tr("Cell: %1").arg(QFileInfo(path).fileName()));
    cellLabel_->setToolTip(QDir::toNativeSeparators(QFileInfo(path).absoluteFilePath()));
  }
  updateTitle();
}

QString MainWindow::currentSource() const {
  return part_ ? part_->source : QString();
}

QString MainWindow::partStatusText() const {
  return partLabel_->toolTip();
}

void MainWindow::updatePartLabel() {
  QString text = tr("No part loaded");
  if (part_) {
    const QLocale locale;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    if (!part_->stats.bounds.isEmpty()) size = part_->stats.bounds.sizes() * kMmPerMetre;
    text = tr("%1 — %2 × %3 × %4 mm, %5 triangles")
               .arg(part_->source, locale.toString(size.x(), 'f', 1), locale.toString(size.y(), 'f', 1),
                    locale.toString(size.z(), 'f', 1),
                    locale.toString(static_cast<qulonglong>(part_->stats.triangles)));
  }
  const int room =
      kPartLabelMaxWidth - partLabel_->contentsMargins().left() - partLabel_->contentsMargins().right();
  partLabel_->setText(partLabel_->fontMetrics().elidedText(text, Qt::ElideMiddle, room));
  partLabel_->setToolTip(text);
}

void MainWindow::updateTitle() {
  const QString part =
      part_ ? (part_->source.startsWith(QLatin1String("demo:")) ? part_->source
                                                                : QFileInfo(part_->source).fileName())
            : QString();
  const QString cell = cellFile_.isEmpty() ? QString() : QFileInfo(cellFile_).fileName();
  if (part.isEmpty() && cell.isEmpty()) {
    setWindowTitle(tr("SpecScan"));
  } else if (cell.isEmpty()) {
    setWindowTitle(tr("%1 — SpecScan").arg(part));
  } else if (part.isEmpty()) {
    setWindowTitle(tr("SpecScan — cell %1").arg(cell));
  } else {
    setWindowTitle(tr("%1 — SpecScan — cell %2").arg(part, cell));
  }
}

void MainWindow::setLoadingUi(bool loading) {
  progress_->setVisible(loading);
  cancelButton_->setVisible(loading);
  cancelAction_->setEnabled(loading || (planJob_ && planJob_->isRunning()));
  if (!loading) progress_->reset();
}

void MainWindow::openFileDialog() {
  QStringList patterns;
  for (const QString& e : supportedExtensions())
    patterns << QStringLiteral("*.") + e << QStringLiteral("*.") + e.toUpper();
  const QString filter = tr("Meshes and CAD files (%1)").arg(patterns.join(QLatin1Char(' '))) +
                         QStringLiteral(";;") + tr("All files (*)");
  QSettings settings;
  const QString dir = settings.value(QLatin1String(settings_keys::kLastOpenDir), QDir::homePath()).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Part"), dir, filter);
  if (path.isEmpty()) return;
  settings.setValue(QLatin1String(settings_keys::kLastOpenDir), QFileInfo(path).absolutePath());
  openSource(path);
}

void MainWindow::showAbout() {
  AboutDialog dialog(this);
  dialog.exec();
}

void MainWindow::onLoadStarted(const QString& source) {
  loadingSource_ = source;
  setLoadingUi(true);
  progress_->setValue(0);
  progress_->setFormat(tr("Loading: %p%"));
  statusBar()->showMessage(tr("Loading %1...").arg(source));
}

void MainWindow::onLoadProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kProgressSteps));
  // Stage names come from the core untranslated; they are short technical words.
  progress_->setFormat(stage.isEmpty() ? tr("Loading: %p%") : tr("%1: %p%").arg(stage));
}

void MainWindow::onLoadFinished(std::shared_ptr<const LoadedPart> part) {
  setLoadingUi(false);
  if (!part) return;
  part_ = std::move(part);
  planJob_->cancel();
  plan_.reset();
  view_->showPart(part_->view, part_->source);
  planDock_->clearResult();
  {
    std::shared_ptr<const core::Mesh> mesh(part_, &part_->loaded.mesh);
    localiseDock_->setPart(mesh, part_->source);
    scanDock_->setPart(mesh, part_->source);
    view_->setOverlay(OverlayLayer::kDefects, nullptr);
    updateScanPlan();
  }
  preview_->setPoses(nullptr);
  updatePlanAvailability();
  updateStagePages();
  partDock_->setPart(part_);
  updatePartLabel();
  updateTitle();
  recent_->add(part_->source);
  statusBar()->showMessage(tr("Loaded %1").arg(part_->source), 5000);
  // Logs stay English and locale-independent (they end up in bug reports); the status bar is translated.
  const Eigen::Vector3d sizeMm = part_->stats.bounds.isEmpty()
                                     ? Eigen::Vector3d::Zero().eval()
                                     : (part_->stats.bounds.sizes() * kMmPerMetre).eval();
  const QLocale c = QLocale::c();
  core::logInfo(QStringLiteral("loaded %1: %2 x %3 x %4 mm, %5 triangles (%6)")
                    .arg(part_->source, c.toString(sizeMm.x(), 'f', 1), c.toString(sizeMm.y(), 'f', 1),
                         c.toString(sizeMm.z(), 'f', 1), QString::number(part_->stats.triangles),
                         QString::fromStdString(part_->loaded.report.format))
                    .toStdString());
  emit partLoaded(part_->source);
}

void MainWindow::onLoadFailed(const QString& source, const core::Error& error) {
  setLoadingUi(false);
  const QString details = errorDetails(error);
  core::logError("cannot load " + source.toStdString() + ": " + error.toString());
  statusBar()->showMessage(tr("Could not open %1").arg(source), 8000);
  if (error.code == core::ErrorCode::kNotFound) recent_->remove(source);
  emit loadFailed(details);
  if (!modalDialogs_) return;
  // Window-modal and non-blocking: no nested event loop inside this slot.
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Cannot Open Part"),
                              tr("Could not open %1.").arg(source), QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("loadErrorBox"));
  box->setInformativeText(errorCodeText(error.code) + QStringLiteral("\n\n") + details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::onLoadCancelled(const QString& source) {
  setLoadingUi(false);
  core::logInfo("loading " + source.toStdString() + " cancelled");
  statusBar()->showMessage(tr("Loading %1 cancelled").arg(source), 5000);
  emit loadCancelled(source);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  job_->cancel();
  planJob_->cancel();
  saveLayout();
  QMainWindow::closeEvent(event);
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppableFile(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppableFile(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  openSource(path);
}

}  // namespace ui
}  // namespace specscan
