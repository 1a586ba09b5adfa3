// Tools > Users (admins): the accounts with role, state and last login; create, change role, unlock,
// (de)activate, reset password. Every action goes through UserStore, which checks ManageUsers and audits.
#pragma once

#include <QDialog>
#include <QString>
#include <functional>
#include <vector>

#include "core/common/result.h"
#include "core/users/user_store.h"

class QLabel;
class QPushButton;
class QTableWidget;

template <typename T>
class QFutureWatcher;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class AccessControl;

/// The account list and the admin actions. Each action first runs AccessControl::require(kManageUsers, ...)
/// (a non-admin is refused there and the refusal is audited), then the UserStore call on a worker (creating a
/// user and setting a password hash with Argon2id). The path-taking methods below are what the buttons call
/// after asking for input; each ends in actionFinished(). GUI thread.
class UsersDialog : public QDialog {
  Q_OBJECT

 public:
  explicit UsersDialog(AccessControl* access, QWidget* parent = nullptr);
  ~UsersDialog() override;

  void createUser(const QString& name, core::Role role, const QString& password);
  void setRole(const QString& name, core::Role role);
  void unlock(const QString& name);
  void setActive(const QString& name, bool active);
  void resetPassword(const QString& name, const QString& password);
  /// Re-reads the list from the store.
  void refresh();
  bool isBusy() const { return busy_; }

  QTableWidget* table() const { return table_; }
  /// The message of the last action (translated), shown under the list.
  QString statusText() const;

 signals:
  /// ok: the store accepted the action; message: what happened or why it was refused.
  void actionFinished(bool ok, const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateButtons();
  QString selectedUser() const;
  /// Checks ManageUsers for `action`, then runs `job` on a worker; `done` is the translated success text.
  void run(const QString& action, std::function<core::Result<void>(const core::Session&)> job,
           const QString& done);
  void finish(bool ok, const QString& message);

  void onCreate();
  void onChangeRole();
  void onUnlock();
  void onToggleActive();
  void onResetPassword();

  AccessControl* access_ = nullptr;
  QLabel* intro_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* createButton_ = nullptr;
  QPushButton* roleButton_ = nullptr;
  QPushButton* unlockButton_ = nullptr;
  QPushButton* activeButton_ = nullptr;
  QPushButton* passwordButton_ = nullptr;
  QPushButton* closeButton_ = nullptr;
  std::vector<core::UserInfo> users_;
  QFutureWatcher<core::Result<void>>* watcher_ = nullptr;
  QString doneText_;
  bool busy_ = false;
};

}  // namespace ui
}  // namespace specscan
