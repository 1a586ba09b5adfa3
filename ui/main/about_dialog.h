// Help > About SpecScan: version, build, library versions, license and data credits.
#pragma once

#include <QDialog>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Modal dialog; all text is built at construction (translated). GUI thread only.
class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  /// The dialog's full text as plain text (for tests and for "copy to clipboard").
  QString plainText() const { return plainText_; }

 private:
  QString plainText_;
};

}  // namespace ui
}  // namespace specscan
