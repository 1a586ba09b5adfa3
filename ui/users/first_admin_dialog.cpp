#include "ui/users/first_admin_dialog.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>

#include "core/users/user_store.h"
#include "ui/users/access_control.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
int minPasswordLength(const AccessControl* access) {
  return access->store() ? access->store()->policy().minPasswordLength
                         : core::AccountPolicy{}.minPasswordLength;
}
}  // namespace

FirstAdminDialog::FirstAdminDialog(AccessControl* access, QWidget* parent)
    : QDialog(parent), access_(access) {
  setObjectName(QStringLiteral("firstAdminDialog"));
  intro_ = new QLabel(this);
  intro_->setWordWrap(true);
  policy_ = new QLabel(this);
  policy_->setWordWrap(true);
  userLabel_ = new QLabel(this);
  passwordLabel_ = new QLabel(this);
  repeatLabel_ = new QLabel(this);
  user_ = new QLineEdit(QStringLiteral("admin"), this);
  user_->setMaxLength(64);
  password_ = new QLineEdit(this);
  password_->setEchoMode(QLineEdit::Password);
  repeat_ = new QLineEdit(this);
  repeat_->setEchoMode(QLineEdit::Password);
  userLabel_->setBuddy(user_);
  passwordLabel_->setBuddy(password_);
  repeatLabel_->setBuddy(repeat_);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("firstAdminError"));
  error_->setWordWrap(true);
  error_->setTextFormat(Qt::PlainText);
  error_->hide();
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);

  auto* form = new QFormLayout;
  form->addRow(userLabel_, user_);
  form->addRow(passwordLabel_, password_);
  form->addRow(repeatLabel_, repeat_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro_);
  layout->addWidget(policy_);
  layout->addLayout(form);
  layout->addWidget(error_);
  layout->addWidget(buttons_);
  setMinimumWidth(460);
  password_->setFocus();

  connect(buttons_, &QDialogButtonBox::accepted, this, &FirstAdminDialog::submit);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(access_, &AccessControl::sessionChanged, this, [this] {
    if (!waiting_ || !access_->loggedIn()) return;
    waiting_ = false;
    accept();
  });
  connect(access_, &AccessControl::loginFailed, this, [this](const QString& message) {
    if (!waiting_) return;
    waiting_ = false;
    showError(message);
  });
  retranslateUi();
}

QString FirstAdminDialog::errorText() const {
  return error_->isHidden() ? QString() : error_->text();
}

void FirstAdminDialog::showError(const QString& text) {
  error_->setText(text);
  error_->show();
  buttons_->setEnabled(true);
}

void FirstAdminDialog::submit() {
  if (waiting_ || access_->isBusy()) return;
  const QString name = user_->text().trimmed();
  static const QRegularExpression nameRe(QStringLiteral("^[A-Za-z0-9._-]{1,64}$"));
  if (!nameRe.match(name).hasMatch()) {
    showError(
        tr("The user name must be 1 to 64 characters: letters A–Z, digits, dot, underscore or hyphen."));
    return;
  }
  const int minLength = minPasswordLength(access_);
  if (password_->text().toUtf8().size() < minLength) {
    showError(tr("The password must have at least %1 characters.").arg(minLength));
    return;
  }
  if (password_->text() == name) {
    showError(tr("The password must not be the user name."));
    return;
  }
  if (password_->text() != repeat_->text()) {
    showError(tr("The two passwords differ. Type the same password twice."));
    repeat_->clear();
    repeat_->setFocus();
    return;
  }
  waiting_ = true;
  error_->hide();
  buttons_->setEnabled(false);
  access_->createFirstAdmin(name, password_->text());
}

void FirstAdminDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDialog::changeEvent(event);
}

void FirstAdminDialog::retranslateUi() {
  setWindowTitle(tr("Create the Administrator"));
  intro_->setText(
      tr("This is the first start of SpecScan on this cell: there are no user accounts yet. Create "
         "the administrator, who then creates the accounts of operators and engineers."));
  policy_->setText(
      tr("Password rules: at least %1 characters, not the user name. Five wrong passwords in a row "
         "lock an account for %2 minutes.")
          .arg(minPasswordLength(access_))
          .arg(QLocale().toString(
              (access_->store() ? access_->store()->policy().lockoutS : core::AccountPolicy{}.lockoutS) /
              60.0)));
  userLabel_->setText(tr("&User name:"));
  passwordLabel_->setText(tr("&Password:"));
  repeatLabel_->setText(tr("&Repeat password:"));
  if (QPushButton* ok = buttons_->button(QDialogButtonBox::Ok)) ok->setText(tr("Create"));
  if (QPushButton* cancel = buttons_->button(QDialogButtonBox::Cancel)) cancel->setText(tr("Cancel"));
}

}  // namespace ui
}  // namespace specscan
