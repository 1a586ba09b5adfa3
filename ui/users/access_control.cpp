#include "ui/users/access_control.h"

#include <QDateTime>
#include <QFutureWatcher>
#include <QLocale>
#include <QRegularExpression>
#include <QtConcurrent>
#include <functional>

#include "core/common/log.h"
#include "ui/main/error_text.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

AccessControl::AccessControl(core::UserStore* store, QObject* parent) : QObject(parent), store_(store) {
  watcher_ = new QFutureWatcher<std::shared_ptr<core::Result<core::Session>>>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, [this] {
    const core::Result<core::Session> result = *watcher_->result();
    busy_ = false;
    emit busyChanged(false);
    if (result.ok()) {
      session_ = result.value();
      core::logInfo("logged in: " + session_.user + " (" + core::roleName(session_.role) + ")");
      emit sessionChanged();
    } else {
      emit loginFailed(loginErrorText(result.error()));
    }
  });
}

AccessControl::~AccessControl() {
  // A login in flight only touches the store (which outlives us); wait so its result has no dangling
  // receiver. Argon2id takes well under a second.
  if (watcher_->isRunning()) watcher_->waitForFinished();
}

void AccessControl::setStore(core::UserStore* store) {
  if (watcher_->isRunning()) watcher_->waitForFinished();
  store_ = store;
  if (session_.valid()) {
    session_ = core::Session{};
    emit sessionChanged();
  }
}

QString AccessControl::sessionText() const {
  if (!session_.valid()) return {};
  return tr("%1 (%2)").arg(QString::fromStdString(session_.user), roleText(session_.role));
}

bool AccessControl::needsFirstAdmin() const {
  if (!store_) return false;
  const auto needs = store_->needsFirstAdmin();
  return needs.ok() && needs.value();
}

void AccessControl::startSessionJob(std::function<std::shared_ptr<core::Result<core::Session>>()> job) {
  busy_ = true;
  emit busyChanged(true);
  watcher_->setFuture(QtConcurrent::run(std::move(job)));
}

void AccessControl::login(const QString& name, const QString& password) {
  if (busy_) return;
  if (!store_) {
    emit loginFailed(tr("No user accounts are available: the records database is not open."));
    return;
  }
  core::UserStore* store = store_;
  const std::string user = name.trimmed().toStdString();
  const std::string pw = password.toStdString();
  startSessionJob(
      [store, user, pw] { return std::make_shared<core::Result<core::Session>>(store->login(user, pw)); });
}

void AccessControl::createFirstAdmin(const QString& name, const QString& password) {
  if (busy_) return;
  if (!store_) {
    emit loginFailed(tr("No user accounts are available: the records database is not open."));
    return;
  }
  core::UserStore* store = store_;
  const std::string user = name.trimmed().toStdString();
  const std::string pw = password.toStdString();
  startSessionJob([store, user, pw] {
    return std::make_shared<core::Result<core::Session>>(store->createFirstAdmin(user, pw));
  });
}

void AccessControl::logout() {
  if (!session_.valid()) return;
  core::logInfo("logged out: " + session_.user);
  session_ = core::Session{};
  emit sessionChanged();
}

bool AccessControl::can(core::Permission permission) const {
  return store_ && session_.valid() && core::roleHas(session_.role, permission);
}

core::Result<void> AccessControl::require(core::Permission permission, const QString& action) {
  if (!store_) {
    core::Error error(
        core::ErrorCode::kPermissionDenied,
        "permission denied: no user accounts (records database not open) to " + action.toStdString());
    emit permissionDenied(tr("Permission denied: no user accounts are available to allow “%1”.").arg(action));
    return error;
  }
  auto allowed = store_->authorize(session_, permission, action.toStdString());
  if (!allowed) {
    core::logWarning(allowed.error().toString());
    emit permissionDenied(
        session_.valid()
            ? tr("Permission denied: %1 may not %2 (needs the permission “%3”).")
                  .arg(sessionText(), action, QString::fromLatin1(core::permissionName(permission)))
            : tr("Permission denied: log in to %1.").arg(action));
  }
  return allowed;
}

core::Result<void> AccessControl::auditChange(const QString& action, const QString& object,
                                              const QString& oldValue, const QString& newValue) {
  if (!store_ || !session_.valid()) {
    return core::makeError(core::ErrorCode::kPermissionDenied, "audit: nobody is logged in");
  }
  return store_->auditChange(session_.user, action.toStdString(), object.toStdString(),
                             oldValue.toStdString(), newValue.toStdString());
}

QString AccessControl::roleText(core::Role role) {
  switch (role) {
    case core::Role::kOperator:
      return tr("Operator");
    case core::Role::kEngineer:
      return tr("Engineer");
    case core::Role::kAdmin:
      return tr("Admin");
  }
  return {};
}

QString AccessControl::loginErrorText(const core::Error& error) {
  const QString message = QString::fromStdString(error.message);
  if (error.code != core::ErrorCode::kInvalidArgument) {
    return tr("%1 %2").arg(errorCodeText(error.code), errorDetails(error));
  }
  static const QRegularExpression lockedRe(
      QStringLiteral("locked until (\\d{4}-\\d{2}-\\d{2}T\\d{2}:\\d{2}:\\d{2}(?:\\.\\d+)?Z)"));
  const QRegularExpressionMatch locked = lockedRe.match(message);
  if (locked.hasMatch()) {
    QDateTime until = QDateTime::fromString(locked.captured(1), Qt::ISODateWithMs);
    const QString when =
        until.isValid() ? QLocale().toString(until.toLocalTime(), QLocale::ShortFormat) : locked.captured(1);
    return tr("The account is locked until %1 after too many wrong passwords. An admin can unlock it.")
        .arg(when);
  }
  if (message.startsWith(QLatin1String("login refused"))) return tr("Wrong user name or password.");
  // Name or password rules (first admin): the store names the rule; shown as is.
  return message;
}

}  // namespace ui
}  // namespace specscan
