#include "ui/users/login_dialog.h"

#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "ui/users/access_control.h"
#include "ui/users/user_settings_keys.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

LoginDialog::LoginDialog(AccessControl* access, QWidget* parent) : QDialog(parent), access_(access) {
  setObjectName(QStringLiteral("loginDialog"));
  intro_ = new QLabel(this);
  intro_->setWordWrap(true);
  userLabel_ = new QLabel(this);
  passwordLabel_ = new QLabel(this);
  user_ = new QLineEdit(this);
  user_->setObjectName(QStringLiteral("loginUser"));
  user_->setMaxLength(64);
  password_ = new QLineEdit(this);
  password_->setObjectName(QStringLiteral("loginPassword"));
  password_->setEchoMode(QLineEdit::Password);
  userLabel_->setBuddy(user_);
  passwordLabel_->setBuddy(password_);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("loginError"));
  error_->setWordWrap(true);
  error_->setTextFormat(Qt::PlainText);
  error_->hide();
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);

  auto* form = new QFormLayout;
  form->addRow(userLabel_, user_);
  form->addRow(passwordLabel_, password_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro_);
  layout->addLayout(form);
  layout->addWidget(error_);
  layout->addWidget(buttons_);
  setMinimumWidth(420);

  user_->setText(QSettings().value(QString::fromLatin1(user_settings_keys::kLastUser)).toString());
  if (!user_->text().isEmpty()) password_->setFocus();

  connect(buttons_, &QDialogButtonBox::accepted, this, &LoginDialog::submit);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(user_, &QLineEdit::textChanged, this, &LoginDialog::updateEnabled);
  connect(password_, &QLineEdit::textChanged, this, &LoginDialog::updateEnabled);
  connect(access_, &AccessControl::sessionChanged, this, [this] {
    if (!waiting_ || !access_->loggedIn()) return;
    waiting_ = false;
    QSettings().setValue(QString::fromLatin1(user_settings_keys::kLastUser), user_->text().trimmed());
    accept();
  });
  connect(access_, &AccessControl::loginFailed, this, [this](const QString& message) {
    if (!waiting_) return;
    waiting_ = false;
    error_->setText(message);
    error_->show();
    password_->clear();
    password_->setFocus();
    updateEnabled();
  });
  retranslateUi();
  updateEnabled();
}

QString LoginDialog::errorText() const {
  return error_->isHidden() ? QString() : error_->text();
}

void LoginDialog::submit() {
  if (waiting_ || access_->isBusy() || user_->text().trimmed().isEmpty()) return;
  waiting_ = true;
  error_->clear();
  error_->hide();
  updateEnabled();
  access_->login(user_->text(), password_->text());
}

void LoginDialog::updateEnabled() {
  user_->setEnabled(!waiting_);
  password_->setEnabled(!waiting_);
  if (QPushButton* ok = buttons_->button(QDialogButtonBox::Ok)) {
    ok->setEnabled(!waiting_ && !user_->text().trimmed().isEmpty() && !password_->text().isEmpty());
  }
}

void LoginDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDialog::changeEvent(event);
}

void LoginDialog::retranslateUi() {
  setWindowTitle(tr("Log In"));
  intro_->setText(
      tr("Log in to SpecScan. Operators run scans and review defects; engineers also edit recipes, "
         "plans and the cell."));
  userLabel_->setText(tr("&User name:"));
  passwordLabel_->setText(tr("&Password:"));
  user_->setToolTip(tr("Your SpecScan account (letters, digits, dot, underscore, hyphen)"));
  password_->setToolTip(tr("Five wrong passwords in a row lock the account for a few minutes"));
  if (QPushButton* ok = buttons_->button(QDialogButtonBox::Ok)) ok->setText(tr("Log In"));
  if (QPushButton* cancel = buttons_->button(QDialogButtonBox::Cancel)) cancel->setText(tr("Cancel"));
}

}  // namespace ui
}  // namespace specscan
