// MainWindow, the records side: the records database and accounts, who is logged in and what their role
// allows, recipes, the Review stage (review, history, statistics) and the defect markers it shares with the
// 3D view. Kept apart from main_window.cpp, which builds the window and the Part -> Scan stages.
#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <algorithm>

#include "core/common/log.h"
#include "core/records/record_store.h"
#include "core/users/user_store.h"
#include "ui/cell/cell_status.h"
#include "ui/cell/devices_dock.h"
#include "ui/history/history_page.h"
#include "ui/history/statistics_page.h"
#include "ui/main/main_window.h"
#include "ui/plan/plan_dock.h"
#include "ui/review/review_page.h"
#include "ui/scan/scan_dock.h"
#include "ui/users/access_control.h"
#include "ui/users/first_admin_dialog.h"
#include "ui/users/help_browser.h"
#include "ui/users/login_dialog.h"
#include "ui/users/recipe_actions.h"
#include "ui/users/settings_dialog.h"
#include "ui/users/users_dialog.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

/// Marker colour of a defect in the Review stage: the class colour while open, then by decision (a rejected
/// false alarm grey, unsure amber; accepted keeps the class colour).
QRgb reviewMarkerColour(const ReviewMarker& m) {
  if (m.decision && *m.decision == core::ReviewDecision::kReject) return qRgb(150, 150, 150);
  if (m.decision && *m.decision == core::ReviewDecision::kUnsure) return qRgb(255, 179, 0);
  return PartView::defectClassColour(m.defectClass.toStdString()).rgb();
}

}  // namespace

void MainWindow::createRecordsUi(QSplitter* central) {
  access_ = new AccessControl(nullptr, this);
  reviewTabs_ = new QTabWidget(central);
  reviewTabs_->setObjectName(QStringLiteral("reviewTabs"));
  review_ = new ReviewPage(reviewTabs_);
  history_ = new HistoryPage(reviewTabs_);
  statistics_ = new StatisticsPage(reviewTabs_);
  reviewTabs_->addTab(review_, QString());
  reviewTabs_->addTab(history_, QString());
  reviewTabs_->addTab(statistics_, QString());
  central->addWidget(reviewTabs_);
  central->setStretchFactor(0, 2);
  central->setStretchFactor(1, 3);
  reviewTabs_->setVisible(false);

  recipes_ = new RecipeActions(access_, planDock_, this);
  recipes_->setModalDialogsEnabled(modalDialogs_);

  openRecipeAction_ = new QAction(this);
  openRecipeAction_->setObjectName(QStringLiteral("openRecipeAction"));
  connect(openRecipeAction_, &QAction::triggered, recipes_, &RecipeActions::open);
  saveRecipeAction_ = new QAction(this);
  saveRecipeAction_->setObjectName(QStringLiteral("saveRecipeAction"));
  saveRecipeAction_->setShortcut(QKeySequence::Save);
  connect(saveRecipeAction_, &QAction::triggered, recipes_, &RecipeActions::save);
  saveRecipeAsAction_ = new QAction(this);
  saveRecipeAsAction_->setObjectName(QStringLiteral("saveRecipeAsAction"));
  saveRecipeAsAction_->setShortcut(QKeySequence::SaveAs);
  connect(saveRecipeAsAction_, &QAction::triggered, recipes_, &RecipeActions::saveAs);
  loginAction_ = new QAction(this);
  loginAction_->setObjectName(QStringLiteral("loginAction"));
  connect(loginAction_, &QAction::triggered, this, &MainWindow::showLogin);
  logoutAction_ = new QAction(this);
  logoutAction_->setObjectName(QStringLiteral("logoutAction"));
  connect(logoutAction_, &QAction::triggered, access_, &AccessControl::logout);
  usersAction_ = new QAction(this);
  usersAction_->setObjectName(QStringLiteral("usersAction"));
  connect(usersAction_, &QAction::triggered, this, &MainWindow::showUsers);
  settingsAction_ = new QAction(this);
  settingsAction_->setObjectName(QStringLiteral("settingsAction"));
  settingsAction_->setShortcut(QKeySequence::Preferences);
  connect(settingsAction_, &QAction::triggered, this, &MainWindow::showSettings);

  const QList<QAction*> fileActions = fileMenu_->actions();
  QAction* beforeQuit = fileActions.isEmpty() ? nullptr : fileActions.last();
  fileMenu_->insertSeparator(beforeQuit);
  fileMenu_->insertAction(beforeQuit, openRecipeAction_);
  fileMenu_->insertAction(beforeQuit, saveRecipeAction_);
  fileMenu_->insertAction(beforeQuit, saveRecipeAsAction_);
  fileMenu_->insertSeparator(beforeQuit);
  fileMenu_->insertAction(beforeQuit, loginAction_);
  fileMenu_->insertAction(beforeQuit, logoutAction_);
  fileMenu_->insertSeparator(beforeQuit);
  toolsMenu_ = new QMenu(this);
  toolsMenu_->setObjectName(QStringLiteral("toolsMenu"));
  toolsMenu_->addAction(usersAction_);
  toolsMenu_->addAction(settingsAction_);
  menuBar()->insertMenu(helpMenu_->menuAction(), toolsMenu_);
  userGuideAction_ = HelpBrowser::createUserGuideAction(this);
  userGuideAction_->setObjectName(QStringLiteral("userGuideAction"));
  helpMenu_->insertAction(helpMenu_->actions().value(0), userGuideAction_);
  helpMenu_->insertSeparator(helpMenu_->actions().value(1));

  userLabel_ = new QLabel(this);
  userLabel_->setObjectName(QStringLiteral("userLabel"));
  userLabel_->setContentsMargins(6, 0, 6, 0);

  connect(access_, &AccessControl::sessionChanged, this, &MainWindow::onSessionChanged);
  // The review worker's own refusals are reported the same way.
  connect(review_, &ReviewPage::permissionDenied, access_, &AccessControl::permissionDenied);
  connect(access_, &AccessControl::permissionDenied, this, [this](const QString& message) {
    core::logWarning(message.toStdString());
    statusBar()->showMessage(message, 8000);
  });

  connect(recipes_, &RecipeActions::recipeLoaded, this, [this](const QString& part, int version) {
    cellStatus_->setRecipe(part, QString::number(version));
    scanDock_->setRecipe(recipes_->recipe());
    core::logInfo(QStringLiteral("recipe %1 version %2 opened").arg(part).arg(version).toStdString());
  });
  connect(recipes_, &RecipeActions::recipeSaved, this, [this](const QString& path, int version) {
    cellStatus_->setRecipe(QString::fromStdString(recipes_->recipe().partNumber), QString::number(version));
    scanDock_->setRecipe(recipes_->recipe());
    statusBar()->showMessage(
        tr("Recipe saved as version %1 in %2").arg(version).arg(QDir::toNativeSeparators(path)), 8000);
  });
  connect(recipes_, &RecipeActions::actionRefused, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(recipes_, &RecipeActions::partSourceRequested, this, [this](const QString& source) {
    if (source != currentSource()) openSource(source);
  });
  connect(this, &MainWindow::partLoaded, recipes_, &RecipeActions::setPartSource);

  connect(scanDock_, &ScanDock::runRecorded, this, [this](const QString& resultId) {
    lastRunId_ = resultId;
    history_->refresh();
    if (access_->can(core::Permission::kReview)) review_->openRun(resultId, false);
    updateStagePages();
  });
  connect(history_, &HistoryPage::runOpenRequested, this, [this](const QString& resultId, bool readOnly) {
    review_->openRun(resultId, readOnly);
    reviewTabs_->setCurrentWidget(review_);
  });
  connect(review_, &ReviewPage::runOpened, this, [this](const QString&) { updateReviewMarkers(); });
  connect(review_, &ReviewPage::defectsChanged, this, &MainWindow::updateReviewMarkers);
  connect(review_, &ReviewPage::decisionFailed, this, [this](const QString& message) {
    core::logWarning("review decision not stored: " + message.toStdString());
    statusBar()->showMessage(message, 8000);
  });
  connect(review_, &ReviewPage::openFailed, this,
          [this](const QString& message) { core::logWarning("review: " + message.toStdString()); });
  connect(review_, &ReviewPage::reviewClosed, this, [this](const QString& resultId, int verdict) {
    statusBar()->showMessage(
        tr("Review of %1 closed: %2").arg(resultId, reviewVerdictText(static_cast<core::Verdict>(verdict))),
        8000);
    history_->refresh();
    statistics_->refresh();
  });
  connect(review_, &ReviewPage::currentDefectChanged, this,
          [this](long long defectId, bool hasPosition, double x, double y, double z) {
            const int index = reviewMarkerIds_.indexOf(defectId);
            if (index < 0 || !hasPosition) {
              view_->clearHighlightedDefect();
              return;
            }
            view_->setHighlightedDefect(index);
            view_->focusPoint(Eigen::Vector3d(x, y, z));
          });
  connect(view_, &PartView::defectPicked, this, [this](int index) {
    if (stage_ != Stage::kReview || index < 0 || index >= reviewMarkerIds_.size()) return;
    review_->selectDefect(reviewMarkerIds_[index]);
  });
  // The 3D snapshot only when the view shows the run being reported (its part and its defect markers).
  history_->setReportSnapshotProvider([this] {
    const bool shown = review_->isOpen() && review_->resultId() == history_->selectedResultId();
    return shown ? view_->grabFramebuffer() : QImage();
  });
  onSessionChanged();
}

core::Result<void> MainWindow::setRecordsDatabase(const QString& path) {
  const QFileInfo info(path);
  QDir().mkpath(info.absolutePath());
  auto store = core::RecordStore::open(path.toStdString());
  if (!store) return core::Error(store.error()).withContext("opening the records database");
  std::shared_ptr<core::RecordStore> shared(std::move(store).value());
  auto users = core::UserStore::open(*shared, passwordCost_);
  if (!users) return core::Error(users.error()).withContext("opening the user accounts");
  releaseRecords();  // everything that points at the old store lets go of it first
  users_ = std::move(users).value();
  records_ = shared;
  recordsPath_ = info.absoluteFilePath();
  access_->setStore(users_.get());
  // With accounts, the docks check the role where an action is carried out. (A window without a records
  // database has no accounts and no check: its scans could not be recorded anyway.)
  const AccessCheck check = [this](core::Permission p, const QString& action) {
    return access_->require(p, action);
  };
  scanDock_->setAccessCheck(check);
  devicesDock_->setAccessCheck(check);
  scanDock_->setStorePath(recordsPath_);
  review_->setStore(records_, users_);
  history_->setStore(records_);
  statistics_->setStore(records_);
  core::logInfo("records database " + recordsPath_.toStdString());
  onSessionChanged();
  return {};
}

void MainWindow::releaseRecords() {
  // The pages and the accounts let go of the store before it closes (their workers finish first).
  if (review_) review_->setStore(nullptr, nullptr);
  if (history_) history_->setStore(nullptr);
  if (statistics_) statistics_->setStore(nullptr);
  if (access_) access_->setStore(nullptr);
  if (scanDock_) scanDock_->setAccessCheck({});
  if (devicesDock_) devicesDock_->setAccessCheck({});
  users_.reset();
  records_.reset();
}

void MainWindow::startLoginFlow() {
  if (!users_) return;
  if (access_->needsFirstAdmin()) {
    FirstAdminDialog dialog(access_, this);
    dialog.exec();
  } else if (!access_->loggedIn()) {
    LoginDialog dialog(access_, this);
    dialog.exec();
  }
}

void MainWindow::showLogin() {
  if (!users_) {
    statusBar()->showMessage(tr("No records database is open: there are no accounts to log in to."), 8000);
    return;
  }
  if (access_->needsFirstAdmin()) {
    FirstAdminDialog dialog(access_, this);
    dialog.exec();
    return;
  }
  LoginDialog dialog(access_, this);
  dialog.exec();
}

void MainWindow::showUsers() {
  if (const auto allowed = access_->require(core::Permission::kManageUsers, tr("open user management"));
      !allowed) {
    if (modalDialogs_)
      QMessageBox::warning(this, tr("Users"), QString::fromStdString(allowed.error().message));
    return;
  }
  UsersDialog dialog(access_, this);
  dialog.exec();
}

void MainWindow::showSettings() {
  SettingsDialog dialog(this);
  dialog.exec();
}

void MainWindow::onSessionChanged() {
  const bool loggedIn = access_ && access_->loggedIn();
  const core::Session session = access_ ? access_->session() : core::Session{};
  review_->setSession(session);
  scanDock_->setOperatorName(QString::fromStdString(session.user));
  // Setup actions are hidden for roles without them; the action itself checks again when carried out.
  const bool editRecipe = access_ && access_->can(core::Permission::kEditRecipe);
  saveRecipeAction_->setVisible(editRecipe);
  saveRecipeAsAction_->setVisible(editRecipe);
  usersAction_->setVisible(access_ && access_->can(core::Permission::kManageUsers));
  loginAction_->setVisible(!loggedIn);
  logoutAction_->setVisible(loggedIn);
  openRecipeAction_->setEnabled(loggedIn);
  planDock_->setEnabled(!loggedIn || access_->can(core::Permission::kEditPlan) || !users_);
  userLabel_->setText(loggedIn ? access_->sessionText() : tr("not logged in"));
  userLabel_->setToolTip(
      loggedIn ? tr("Logged in since %1 (UTC)").arg(QString::fromStdString(session.loginTimeUtc))
               : tr("File > Log In"));
}

void MainWindow::updateReviewMarkers() {
  reviewMarkerIds_.clear();
  std::vector<Eigen::Vector3d> points;
  std::vector<QRgb> colours;
  std::vector<PartView::OverlayAxis> axes;
  for (const ReviewMarker& m : review_->markers()) {
    if (!m.hasPosition) continue;
    reviewMarkerIds_ << m.defectId;
    points.emplace_back(m.xM, m.yM, m.zM);
    colours.push_back(reviewMarkerColour(m));
    axes.push_back({m.hasAxis, m.axisA, m.axisB});
  }
  // A run has at most a few hundred flagged defects: building their markers is cheap.
  view_->setOverlay(OverlayLayer::kDefects,
                    points.empty() ? nullptr : PartView::prepareOverlay(points, colours, false, axes));
  if (stage_ == Stage::kReview) view_->setOverlayVisible(OverlayLayer::kDefects, true);
}

void MainWindow::onReviewStageEntered() {
  if (!reviewSplitSized_) {
    // First time: the part on the left, the review (gallery and image) with the larger share.
    const int w = std::max(centralSplit_->width(), 800);
    centralSplit_->setSizes({w * 2 / 5, w * 3 / 5});
    reviewSplitSized_ = true;
  }
  if (!records_) return;
  history_->refresh();
  statistics_->refresh();
  if (review_->isOpen()) {
    updateReviewMarkers();
  } else if (!lastRunId_.isEmpty() && access_->can(core::Permission::kReview)) {
    review_->openRun(lastRunId_, false);
  }
}

void MainWindow::retranslateRecordsUi() {
  reviewTabs_->setTabText(0, tr("Review"));
  reviewTabs_->setTabText(1, tr("History"));
  reviewTabs_->setTabText(2, tr("Statistics"));
  openRecipeAction_->setText(tr("Open Reci&pe..."));
  openRecipeAction_->setToolTip(
      tr("Open an inspection recipe: plan, camera, detection and verdict settings"));
  saveRecipeAction_->setText(tr("&Save Recipe"));
  saveRecipeAction_->setToolTip(tr("Save the recipe as a new version (engineers)"));
  saveRecipeAsAction_->setText(tr("Save Recipe &As..."));
  loginAction_->setText(tr("Log &In..."));
  logoutAction_->setText(tr("Log &Out"));
  toolsMenu_->setTitle(tr("&Tools"));
  usersAction_->setText(tr("&Users..."));
  usersAction_->setToolTip(tr("Accounts and roles (admins)"));
  settingsAction_->setText(tr("&Settings..."));
  settingsAction_->setToolTip(tr("Language and theme"));
  userGuideAction_->setText(HelpBrowser::tr("&User Guide"));
  userGuideAction_->setToolTip(HelpBrowser::tr("Open the SpecScan user guide"));
  onSessionChanged();
}

}  // namespace ui
}  // namespace specscan
