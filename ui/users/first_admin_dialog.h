// First start: the user table is empty, so the first admin account is created (and logged in) here.
#pragma once

#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class AccessControl;

/// Name, password twice, the password policy shown. Checks the name and policy before the store does (in
/// the user's language); AccessControl::createFirstAdmin() runs on a worker and works only on an empty user
/// table. Accepted once the admin exists and is logged in. GUI thread.
class FirstAdminDialog : public QDialog {
  Q_OBJECT

 public:
  explicit FirstAdminDialog(AccessControl* access, QWidget* parent = nullptr);

  QLineEdit* userField() const { return user_; }
  QLineEdit* passwordField() const { return password_; }
  QLineEdit* repeatField() const { return repeat_; }
  QString errorText() const;
  /// Same as pressing "Create".
  void submit();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void showError(const QString& text);

  AccessControl* access_ = nullptr;
  QLabel* intro_ = nullptr;
  QLabel* policy_ = nullptr;
  QLabel* userLabel_ = nullptr;
  QLabel* passwordLabel_ = nullptr;
  QLabel* repeatLabel_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLineEdit* repeat_ = nullptr;
  QLabel* error_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
  bool waiting_ = false;
};

}  // namespace ui
}  // namespace specscan
