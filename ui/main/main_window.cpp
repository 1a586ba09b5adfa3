#include "ui/main/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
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
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QUrl>
#include <algorithm>

#include "core/common/log.h"
#include "core/mesh/mesh_loader.h"
#include "ui/main/about_dialog.h"
#include "ui/main/error_text.h"
#include "ui/main/log_dock.h"
#include "ui/main/mesh_load_job.h"
#include "ui/main/part_info_dock.h"
#include "ui/main/recent_files.h"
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

  view_ = new PartView(this);
  setCentralWidget(view_);
  job_ = new MeshLoadJob(this);
  recent_ = new RecentFiles(this);

  createActions();
  createMenus();
  createDocks();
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

  // Every dock and toolbar exists now: the default layout can be captured and the saved one applied.
  restoreLayout();
}

MainWindow::~MainWindow() = default;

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
  connect(cancelAction_, &QAction::triggered, this, &MainWindow::cancelLoad);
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

  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(cellLabel_);
  statusBar()->addPermanentWidget(partLabel_);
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
  cancelAction_->setToolTip(tr("Cancel loading (Esc)"));
  helpMenu_->setTitle(tr("&Help"));
  aboutAction_->setText(tr("&About SpecScan"));
  aboutQtAction_->setText(tr("About &Qt"));
  progress_->setToolTip(tr("Loading progress"));
  updatePartLabel();
  updateTitle();
  setCellFile(cellFile_);
}

void MainWindow::restoreLayout() {
  resize(1280, 820);
  resizeDocks({partDock_}, {400}, Qt::Horizontal);
  resizeDocks({logDock_}, {150}, Qt::Vertical);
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
  const QByteArray state = settings.value(QLatin1String(settings_keys::kMainWindowState)).toByteArray();
  if (!state.isEmpty()) restoreState(state, settings_keys::kMainWindowStateVersion);
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue(QLatin1String(settings_keys::kMainWindowGeometry), saveGeometry());
  settings.setValue(QLatin1String(settings_keys::kMainWindowState),
                    saveState(settings_keys::kMainWindowStateVersion));
}

void MainWindow::resetLayout() {
  restoreState(defaultState_, settings_keys::kMainWindowStateVersion);
  partDock_->show();
  logDock_->show();
  mainToolBar_->show();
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
  return partLabel_->text();
}

void MainWindow::updatePartLabel() {
  if (!part_) {
    partLabel_->setText(tr("No part loaded"));
    return;
  }
  const QLocale locale;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  if (!part_->stats.bounds.isEmpty()) size = part_->stats.bounds.sizes() * kMmPerMetre;
  partLabel_->setText(tr("%1 — %2 × %3 × %4 mm, %5 triangles")
                          .arg(part_->source, locale.toString(size.x(), 'f', 1),
                               locale.toString(size.y(), 'f', 1), locale.toString(size.z(), 'f', 1),
                               locale.toString(static_cast<qulonglong>(part_->stats.triangles))));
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
  cancelAction_->setEnabled(loading);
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
  view_->showPart(part_->view, part_->source);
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
