// Who is logged in, and the action-level permission check the GUI runs before every protected action.
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "core/common/result.h"
#include "core/users/user_store.h"

template <typename T>
class QFutureWatcher;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Holds the account store and the current core::Session. can() is for hiding and disabling controls;
/// require() is the check where an action is carried out (UserStore::authorize: the role as stored now,
/// a refusal written to the audit log as `permission.denied`), so a control that is still reachable (a
/// shortcut, a script, a stale button) is refused all the same.
///
/// login() and createFirstAdmin() hash with Argon2id (~0.2 s at the production cost) on a worker thread; the
/// result comes back as sessionChanged() or loginFailed(). The store must outlive this object and any login
/// in flight. GUI thread only.
class AccessControl : public QObject {
  Q_OBJECT

 public:
  /// `store` may be null (no records database open): then nobody can log in and every require() is refused.
  explicit AccessControl(core::UserStore* store, QObject* parent = nullptr);
  ~AccessControl() override;

  core::UserStore* store() const { return store_; }
  /// Replaces the store (another records database opened, or null when closed). Ends the session, since it
  /// belonged to the old store's accounts; waits for a login in flight against the old store first.
  void setStore(core::UserStore* store);
  const core::Session& session() const { return session_; }
  bool loggedIn() const { return session_.valid(); }
  /// "olga (operator)", or an empty string when nobody is logged in (translated role name).
  QString sessionText() const;

  /// True while the store has no account yet (the first start must create the admin); false without a
  /// store or when the store cannot be read.
  bool needsFirstAdmin() const;

  /// Starts a login; ends in sessionChanged() (logged in) or loginFailed(). Ignored while one is running.
  void login(const QString& name, const QString& password);
  /// Creates the first admin and logs it in (first start only); ends like login().
  void createFirstAdmin(const QString& name, const QString& password);
  bool isBusy() const { return busy_; }
  /// Ends the session (no-op when nobody is logged in).
  void logout();

  /// Whether the current session's role holds `permission` (as at login; for the look of the GUI only).
  bool can(core::Permission permission) const;
  /// The action-level check: UserStore::authorize(). On refusal emits permissionDenied() with the store's
  /// message ("permission denied: olga (operator) may not save recipe 4711-22 (needs edit_recipe)").
  core::Result<void> require(core::Permission permission, const QString& action);

  /// One audit row for a change of a recipe, the cell, a plan or device settings by the current user.
  core::Result<void> auditChange(const QString& action, const QString& object, const QString& oldValue,
                                 const QString& newValue);

  /// Translated name of a role ("Operator", "Engineer", "Admin").
  static QString roleText(core::Role role);
  /// The translated sentence for a failed login (wrong name or password, locked until <local time>, ...).
  static QString loginErrorText(const core::Error& error);

 signals:
  void sessionChanged();
  /// A login or first-admin creation failed; `message` is translated (loginErrorText()).
  void loginFailed(const QString& message);
  void permissionDenied(const QString& message);
  void busyChanged(bool busy);

 private:
  void startSessionJob(std::function<std::shared_ptr<core::Result<core::Session>>()> job);

  core::UserStore* store_ = nullptr;
  core::Session session_;
  bool busy_ = false;
  QFutureWatcher<std::shared_ptr<core::Result<core::Session>>>* watcher_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
