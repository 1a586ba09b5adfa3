#include "ui/users/help_browser.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QKeySequence>
#include <QPointer>
#include <QScrollBar>
#include <QShowEvent>
#include <QTextBrowser>
#include <QTextCursor>
#include <QVBoxLayout>
#include <memory>

// help.qrc is compiled into the static specscan_ui library; referencing its initialiser makes the linker keep
// it (Q_INIT_RESOURCE must be used outside any namespace).
static void initHelpResource() {
  Q_INIT_RESOURCE(help);
}

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr char kResourceGuide[] = ":/specscan/help/user-guide.md";
}  // namespace

HelpBrowser::HelpBrowser(QWidget* parent) : QWidget(parent, Qt::Window) {
  setObjectName(QStringLiteral("helpBrowser"));
  browser_ = new QTextBrowser(this);
  browser_->setObjectName(QStringLiteral("helpText"));
  browser_->setOpenExternalLinks(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(browser_);
  resize(820, 900);
  load();
  retranslateUi();
}

QString HelpBrowser::findUserGuide() {
  initHelpResource();
  QStringList candidates;
  const QString exeDir = QCoreApplication::applicationDirPath();
  candidates << QDir::cleanPath(exeDir + QStringLiteral("/../") +
                                QStringLiteral(SPECSCAN_INSTALLED_USER_GUIDE));
  candidates << QStringLiteral(SPECSCAN_SOURCE_USER_GUIDE);
  for (const QString& path : candidates) {
    if (QFileInfo(path).isFile() && QFileInfo(path).isReadable()) return path;
  }
  return QString::fromLatin1(kResourceGuide);
}

void HelpBrowser::load() {
  source_ = findUserGuide();
  QFile file(source_);
  QString text;
  if (file.open(QIODevice::ReadOnly)) text = QString::fromUtf8(file.readAll());
  if (text.isEmpty() && source_ != QLatin1String(kResourceGuide)) {
    source_ = QString::fromLatin1(kResourceGuide);
    QFile resource(source_);
    if (resource.open(QIODevice::ReadOnly)) text = QString::fromUtf8(resource.readAll());
  }
  if (!source_.startsWith(QLatin1Char(':'))) {
    // Relative links (cell-configuration.md, ...) resolve beside the guide; QTextBrowser renders .md files.
    browser_->setSearchPaths({QFileInfo(source_).absolutePath()});
  }
  if (text.isEmpty()) {
    browser_->setPlainText(tr("The user guide could not be read."));
    return;
  }
  browser_->document()->setMarkdown(text);
  browser_->moveCursor(QTextCursor::Start);
}

void HelpBrowser::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (!event->spontaneous() && !shownOnce_) {
    shownOnce_ = true;
    browser_->verticalScrollBar()->setValue(0);
  }
}

void HelpBrowser::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void HelpBrowser::retranslateUi() {
  setWindowTitle(tr("SpecScan User Guide"));
}

QAction* HelpBrowser::createUserGuideAction(QWidget* window) {
  auto* action = new QAction(window);
  action->setObjectName(QStringLiteral("userGuideAction"));
  action->setText(tr("&User Guide"));
  action->setToolTip(tr("Open the SpecScan user guide"));
  action->setShortcut(QKeySequence::HelpContents);
  action->setShortcutContext(Qt::ApplicationShortcut);
  auto browser = std::make_shared<QPointer<HelpBrowser>>();
  QObject::connect(action, &QAction::triggered, window, [window, browser] {
    if (!*browser) *browser = new HelpBrowser(window);
    (*browser)->show();
    (*browser)->raise();
    (*browser)->activateWindow();
  });
  return action;
}

}  // namespace ui
}  // namespace specscan
