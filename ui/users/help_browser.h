// Help > User Guide (F1): docs/user-guide.md in a browser window.
#pragma once

#include <QString>
#include <QWidget>

class QAction;
class QTextBrowser;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// The user guide rendered from Markdown (QTextDocument::setMarkdown). The file is looked up in this order:
/// the installed copy (<prefix>/share/doc/specscan/user-guide.md, relative to the executable's bin/), the
/// source tree the program was built from, and the copy compiled into the program as a Qt resource (so Help
/// always works). Links to the other documents open in the same window when those files are there. GUI
/// thread.
class HelpBrowser : public QWidget {
  Q_OBJECT

 public:
  explicit HelpBrowser(QWidget* parent = nullptr);

  /// Path of the guide that is shown: a file path or ":/specscan/help/user-guide.md".
  static QString findUserGuide();
  QString sourcePath() const { return source_; }
  QTextBrowser* browser() const { return browser_; }

  /// Help > User Guide with the standard help shortcut (F1) and a tooltip; triggering it shows one browser
  /// window per `window` (created on first use, raised afterwards).
  static QAction* createUserGuideAction(QWidget* window);

 protected:
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void load();
  void retranslateUi();

  QTextBrowser* browser_ = nullptr;
  QString source_;
  bool shownOnce_ = false;
};

}  // namespace ui
}  // namespace specscan
