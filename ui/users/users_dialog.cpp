#include "ui/users/users_dialog.h"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "ui/common/local_time.h"
#include "ui/main/error_text.h"
#include "ui/users/access_control.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

enum Column { kName = 0, kRole, kActive, kLocked, kLastLogin, kColumnCount };

// The input the New User and Reset Password buttons ask for.
struct AccountInput {
  QString name;
  core::Role role = core::Role::kOperator;
  QString password;
};

bool askAccount(QWidget* parent, const QString& title, bool withNameAndRole, const QString& fixedName,
                AccountInput* out) {
  QDialog dialog(parent);
  dialog.setWindowTitle(title);
  auto* form = new QFormLayout;
  QLineEdit* name = nullptr;
  QComboBox* role = nullptr;
  if (withNameAndRole) {
    name = new QLineEdit(&dialog);
    name->setMaxLength(64);
    form->addRow(UsersDialog::tr("&User name:"), name);
    role = new QComboBox(&dialog);
    for (const core::Role r : {core::Role::kOperator, core::Role::kEngineer, core::Role::kAdmin}) {
      role->addItem(AccessControl::roleText(r), static_cast<int>(r));
    }
    form->addRow(UsersDialog::tr("&Role:"), role);
  } else {
    form->addRow(UsersDialog::tr("User:"), new QLabel(fixedName, &dialog));
  }
  auto* password = new QLineEdit(&dialog);
  password->setEchoMode(QLineEdit::Password);
  auto* repeat = new QLineEdit(&dialog);
  repeat->setEchoMode(QLineEdit::Password);
  form->addRow(UsersDialog::tr("&Password:"), password);
  form->addRow(UsersDialog::tr("R&epeat password:"), repeat);
  auto* mismatch = new QLabel(&dialog);
  mismatch->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addLayout(form);
  layout->addWidget(mismatch);
  layout->addWidget(buttons);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, [&] {
    if (password->text() != repeat->text()) {
      mismatch->setText(UsersDialog::tr("The two passwords differ."));
      return;
    }
    dialog.accept();
  });
  if (dialog.exec() != QDialog::Accepted) return false;
  out->name = name ? name->text().trimmed() : fixedName;
  out->role = role ? static_cast<core::Role>(role->currentData().toInt()) : core::Role::kOperator;
  out->password = password->text();
  return true;
}

}  // namespace

UsersDialog::UsersDialog(AccessControl* access, QWidget* parent) : QDialog(parent), access_(access) {
  setObjectName(QStringLiteral("usersDialog"));
  intro_ = new QLabel(this);
  intro_->setWordWrap(true);
  table_ = new QTableWidget(0, kColumnCount, this);
  table_->setObjectName(QStringLiteral("usersTable"));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("usersStatus"));
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::PlainText);
  createButton_ = new QPushButton(this);
  roleButton_ = new QPushButton(this);
  unlockButton_ = new QPushButton(this);
  activeButton_ = new QPushButton(this);
  passwordButton_ = new QPushButton(this);
  closeButton_ = new QPushButton(this);

  auto* buttons = new QVBoxLayout;
  for (QPushButton* b : {createButton_, roleButton_, unlockButton_, activeButton_, passwordButton_}) {
    b->setAutoDefault(false);
    buttons->addWidget(b);
  }
  buttons->addStretch(1);
  buttons->addWidget(closeButton_);
  auto* row = new QHBoxLayout;
  row->addWidget(table_, 1);
  row->addLayout(buttons);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro_);
  layout->addLayout(row, 1);
  layout->addWidget(status_);
  resize(720, 380);

  watcher_ = new QFutureWatcher<core::Result<void>>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, [this] {
    const core::Result<void> result = watcher_->result();
    busy_ = false;
    refresh();
    if (result.ok()) {
      finish(true, doneText_);
    } else {
      finish(false, tr("Refused: %1").arg(errorDetails(result.error())));
    }
  });
  connect(createButton_, &QPushButton::clicked, this, &UsersDialog::onCreate);
  connect(roleButton_, &QPushButton::clicked, this, &UsersDialog::onChangeRole);
  connect(unlockButton_, &QPushButton::clicked, this, &UsersDialog::onUnlock);
  connect(activeButton_, &QPushButton::clicked, this, &UsersDialog::onToggleActive);
  connect(passwordButton_, &QPushButton::clicked, this, &UsersDialog::onResetPassword);
  connect(closeButton_, &QPushButton::clicked, this, &QDialog::accept);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &UsersDialog::updateButtons);
  connect(access_, &AccessControl::sessionChanged, this, &UsersDialog::updateButtons);
  retranslateUi();
  refresh();
}

UsersDialog::~UsersDialog() {
  if (watcher_->isRunning()) watcher_->waitForFinished();
}

QString UsersDialog::statusText() const {
  return status_->text();
}

void UsersDialog::refresh() {
  const QString keep = selectedUser();
  users_.clear();
  if (access_->store()) {
    auto list = access_->store()->listUsers();
    if (list) {
      users_ = std::move(list.value());
    } else {
      status_->setText(tr("Cannot read the accounts: %1").arg(errorDetails(list.error())));
    }
  }
  table_->setRowCount(static_cast<int>(users_.size()));
  for (int r = 0; r < static_cast<int>(users_.size()); ++r) {
    const core::UserInfo& u = users_[static_cast<size_t>(r)];
    const QString cells[kColumnCount] = {
        QString::fromStdString(u.name), AccessControl::roleText(u.role), u.active ? tr("yes") : tr("no"),
        u.locked ? tr("until %1").arg(localTimeText(u.lockedUntilUtc)) : tr("no"),
        u.lastLoginUtc.empty() ? tr("never") : localTimeText(u.lastLoginUtc)};
    for (int c = 0; c < kColumnCount; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      table_->setItem(r, c, item);
    }
    if (QString::fromStdString(u.name) == keep) table_->selectRow(r);
  }
  table_->resizeColumnsToContents();
  updateButtons();
}

QString UsersDialog::selectedUser() const {
  const auto rows = table_->selectionModel() ? table_->selectionModel()->selectedRows() : QModelIndexList{};
  if (rows.isEmpty()) return {};
  const QTableWidgetItem* item = table_->item(rows.first().row(), kName);
  return item ? item->text() : QString();
}

void UsersDialog::updateButtons() {
  const bool admin = access_->can(core::Permission::kManageUsers);
  const bool selected = !selectedUser().isEmpty();
  createButton_->setEnabled(admin && !busy_);
  for (QPushButton* b : {roleButton_, unlockButton_, activeButton_, passwordButton_}) {
    b->setEnabled(admin && selected && !busy_);
  }
  bool active = true;
  for (const core::UserInfo& u : users_) {
    if (QString::fromStdString(u.name) == selectedUser()) active = u.active;
  }
  activeButton_->setText(active ? tr("&Deactivate") : tr("&Activate"));
  if (!admin) {
    intro_->setText(tr("Only an admin can change accounts. You can see the list."));
  } else {
    intro_->setText(
        tr("Accounts of this cell. Every change is written to the audit log with the old and the "
           "new value."));
  }
}

void UsersDialog::finish(bool ok, const QString& message) {
  status_->setText(message);
  updateButtons();
  emit actionFinished(ok, message);
}

void UsersDialog::run(const QString& action, std::function<core::Result<void>(const core::Session&)> job,
                      const QString& done) {
  if (busy_) {
    finish(false, tr("Another account change is still running."));
    return;
  }
  auto allowed = access_->require(core::Permission::kManageUsers, action);
  if (!allowed) {
    finish(false, tr("Refused: %1").arg(errorDetails(allowed.error())));
    return;
  }
  busy_ = true;
  doneText_ = done;
  updateButtons();
  const core::Session session = access_->session();
  watcher_->setFuture(QtConcurrent::run([job = std::move(job), session] { return job(session); }));
}

void UsersDialog::createUser(const QString& name, core::Role role, const QString& password) {
  core::UserStore* store = access_->store();
  const std::string n = name.trimmed().toStdString();
  const std::string pw = password.toStdString();
  run(
      tr("create user %1").arg(name),
      [store, n, role, pw](const core::Session& s) { return store->createUser(s, n, role, pw); },
      tr("Created %1 (%2).").arg(name, AccessControl::roleText(role)));
}

void UsersDialog::setRole(const QString& name, core::Role role) {
  core::UserStore* store = access_->store();
  const std::string n = name.toStdString();
  run(
      tr("change the role of %1").arg(name),
      [store, n, role](const core::Session& s) { return store->setRole(s, n, role); },
      tr("%1 is now %2.").arg(name, AccessControl::roleText(role)));
}

void UsersDialog::unlock(const QString& name) {
  core::UserStore* store = access_->store();
  const std::string n = name.toStdString();
  run(
      tr("unlock %1").arg(name), [store, n](const core::Session& s) { return store->unlock(s, n); },
      tr("%1 is unlocked.").arg(name));
}

void UsersDialog::setActive(const QString& name, bool active) {
  core::UserStore* store = access_->store();
  const std::string n = name.toStdString();
  run(
      active ? tr("activate %1").arg(name) : tr("deactivate %1").arg(name),
      [store, n, active](const core::Session& s) { return store->setActive(s, n, active); },
      active ? tr("%1 is active.").arg(name) : tr("%1 is deactivated.").arg(name));
}

void UsersDialog::resetPassword(const QString& name, const QString& password) {
  core::UserStore* store = access_->store();
  const std::string n = name.toStdString();
  const std::string pw = password.toStdString();
  run(
      tr("set the password of %1").arg(name),
      [store, n, pw](const core::Session& s) { return store->setPassword(s, n, {}, pw); },
      tr("The password of %1 is set.").arg(name));
}

void UsersDialog::onCreate() {
  AccountInput input;
  if (!askAccount(this, tr("New User"), true, {}, &input)) return;
  createUser(input.name, input.role, input.password);
}

void UsersDialog::onChangeRole() {
  const QString name = selectedUser();
  if (name.isEmpty()) return;
  QStringList roles;
  for (const core::Role r : {core::Role::kOperator, core::Role::kEngineer, core::Role::kAdmin}) {
    roles << AccessControl::roleText(r);
  }
  bool ok = false;
  const QString chosen =
      QInputDialog::getItem(this, tr("Change Role"), tr("Role of %1:").arg(name), roles, 0, false, &ok);
  if (!ok) return;
  setRole(name, static_cast<core::Role>(roles.indexOf(chosen)));
}

void UsersDialog::onUnlock() {
  const QString name = selectedUser();
  if (!name.isEmpty()) unlock(name);
}

void UsersDialog::onToggleActive() {
  const QString name = selectedUser();
  for (const core::UserInfo& u : users_) {
    if (QString::fromStdString(u.name) == name) setActive(name, !u.active);
  }
}

void UsersDialog::onResetPassword() {
  const QString name = selectedUser();
  if (name.isEmpty()) return;
  AccountInput input;
  if (!askAccount(this, tr("Set Password"), false, name, &input)) return;
  resetPassword(name, input.password);
}

void UsersDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateUi();
    refresh();
  }
  QDialog::changeEvent(event);
}

void UsersDialog::retranslateUi() {
  setWindowTitle(tr("Users"));
  table_->setHorizontalHeaderLabels({tr("User"), tr("Role"), tr("Active"), tr("Locked"), tr("Last login")});
  createButton_->setText(tr("&New User..."));
  createButton_->setToolTip(tr("Create an account with a role and an initial password"));
  roleButton_->setText(tr("Change &Role..."));
  roleButton_->setToolTip(
      tr("Operator: scans and reviews; engineer: also recipes, plans, cell and devices; "
         "admin: also users"));
  unlockButton_->setText(tr("&Unlock"));
  unlockButton_->setToolTip(tr("Unlock an account locked after too many wrong passwords"));
  activeButton_->setToolTip(tr("A deactivated account cannot log in; its records stay"));
  passwordButton_->setText(tr("Set &Password..."));
  passwordButton_->setToolTip(tr("Set a new password for the selected account"));
  closeButton_->setText(tr("Close"));
  updateButtons();
}

}  // namespace ui
}  // namespace specscan
