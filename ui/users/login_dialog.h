// The login dialog: user name and password, the store's refusal (wrong password, locked account) in words.
#pragma once

#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class AccessControl;

/// Log in through AccessControl::login() (the password check runs on a worker; the dialog stays responsive
/// and greys its fields meanwhile). Accepted once a session exists; a refusal is shown in the dialog and the
/// password field is cleared. The last user name is pre-filled (user_settings_keys::kLastUser). GUI thread.
class LoginDialog : public QDialog {
  Q_OBJECT

 public:
  explicit LoginDialog(AccessControl* access, QWidget* parent = nullptr);

  QLineEdit* userField() const { return user_; }
  QLineEdit* passwordField() const { return password_; }
  /// The refusal shown, empty when none.
  QString errorText() const;
  /// Same as pressing "Log in".
  void submit();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateEnabled();

  AccessControl* access_ = nullptr;
  QLabel* intro_ = nullptr;
  QLabel* userLabel_ = nullptr;
  QLabel* passwordLabel_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLabel* error_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
  bool waiting_ = false;
};

}  // namespace ui
}  // namespace specscan
