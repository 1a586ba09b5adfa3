// Accounts, permissions at the action level, settings and help as a user meets them: the first start creates
// the admin, logins lock after five wrong passwords, an operator's recipe save is refused and audited, an
// engineer's is written and audited with old and new content, the language switches live, the dark theme
// applies, the user guide opens. Screenshots of the windows go to SPECSCAN_TEST_OUTPUT_DIR/users_ui.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPalette>
#include <QSettings>
#include <QSignalSpy>
#include <QStyle>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTranslator>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/records/recipe.h"
#include "core/records/record_store.h"
#include "core/users/user_store.h"
#include "ui/main/app_translations.h"
#include "ui/plan/plan_dock.h"
#include "ui/settings_keys.h"
#include "ui/users/access_control.h"
#include "ui/users/first_admin_dialog.h"
#include "ui/users/help_browser.h"
#include "ui/users/login_dialog.h"
#include "ui/users/recipe_actions.h"
#include "ui/users/settings_dialog.h"
#include "ui/users/theme.h"
#include "ui/users/users_dialog.h"

using namespace specscan;
using ui::AccessControl;

namespace {

constexpr int kWaitMs = 20000;
const QString kAdminPassword = QStringLiteral("Adm1n-secret-77");
const QString kOperatorPassword = QStringLiteral("olga-pass-4711");
const QString kEngineerPassword = QStringLiteral("erik-pass-0815");

QString outputDir() {
  const QString dir = QStringLiteral(SPECSCAN_TEST_OUTPUT_DIR) + QStringLiteral("/users_ui");
  QDir().mkpath(dir);
  return dir;
}

void saveShot(QWidget* w, const QString& name) {
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w));
  QTest::qWait(50);
  const QString path = outputDir() + QLatin1Char('/') + name + QStringLiteral(".png");
  QVERIFY2(w->grab().save(path), qPrintable(path));
}

// Logs in through AccessControl and waits for the worker's answer.
bool loginAs(AccessControl& access, const QString& name, const QString& password) {
  QSignalSpy failed(&access, &AccessControl::loginFailed);
  access.login(name, password);
  QElapsedTimer t;
  t.start();
  while (!access.loggedIn() && failed.isEmpty() && t.elapsed() < kWaitMs) QTest::qWait(10);
  if (!failed.isEmpty()) qWarning() << "login failed:" << failed.first().first().toString();
  return access.loggedIn() && QString::fromStdString(access.session().user) == name;
}

}  // namespace

class TestUsersUi : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void firstStartCreatesTheAdmin();
  void adminCreatesAccounts();
  void loginWrongPasswordAndLockout();
  void operatorRecipeSaveIsRefusedAndAudited();
  void engineerRecipeSaveIsWrittenAndAudited();
  void openingARecipeDrivesThePlanPanel();
  void badRecipesAreRefusedNamingTheField();
  void usersDialogRefusesANonAdmin();
  void noClearTextPasswordInTheDatabase();
  void translationsLoadAndTranslateAKnownLabel();
  void settingsSwitchLanguageLive();
  void darkThemeChangesThePalette();
  void helpBrowserShowsTheUserGuide();
  void cleanupTestCase();

 private:
  core::Result<std::vector<core::AuditRow>> audit() { return records_->auditLog(); }

  QTemporaryDir tmp_;
  QString dbPath_;
  std::unique_ptr<core::RecordStore> records_;
  std::unique_ptr<core::UserStore> users_;
};

void TestUsersUi::initTestCase() {
  QVERIFY(tmp_.isValid());
  QCoreApplication::setOrganizationName(QStringLiteral("SpecScanTest"));
  QCoreApplication::setApplicationName(QStringLiteral("tst_ui_Users"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, tmp_.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, tmp_.path());
  QSettings().clear();
  qputenv("SPECSCAN_NO_MODAL_DIALOGS", "1");
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));

  dbPath_ = tmp_.filePath(QStringLiteral("records.sqlite"));
  auto records = core::RecordStore::open(dbPath_.toStdString());
  QVERIFY2(records.ok(), records.ok() ? "" : records.error().toString().c_str());
  records_ = std::move(records.value());
  auto users = core::UserStore::open(*records_, core::PasswordCost::minimal());
  QVERIFY2(users.ok(), users.ok() ? "" : users.error().toString().c_str());
  users_ = std::move(users.value());
}

void TestUsersUi::firstStartCreatesTheAdmin() {
  AccessControl access(users_.get());
  QVERIFY(access.needsFirstAdmin());
  QVERIFY(!access.loggedIn());

  ui::FirstAdminDialog dialog(&access);
  dialog.userField()->setText(QStringLiteral("anna"));
  dialog.passwordField()->setText(QStringLiteral("short"));
  dialog.repeatField()->setText(QStringLiteral("short"));
  dialog.submit();
  QVERIFY2(dialog.errorText().contains(QLatin1String("at least 8")), qPrintable(dialog.errorText()));
  dialog.passwordField()->setText(kAdminPassword);
  dialog.repeatField()->setText(kAdminPassword + QLatin1Char('x'));
  dialog.submit();
  QVERIFY2(dialog.errorText().contains(QLatin1String("differ")), qPrintable(dialog.errorText()));
  QVERIFY(!access.loggedIn());
  saveShot(&dialog, QStringLiteral("first_admin"));

  dialog.repeatField()->setText(kAdminPassword);
  dialog.submit();
  QTRY_VERIFY_WITH_TIMEOUT(access.loggedIn(), kWaitMs);
  QCOMPARE(dialog.result(), int(QDialog::Accepted));
  QCOMPARE(access.session().user, std::string("anna"));
  QCOMPARE(access.session().role, core::Role::kAdmin);
  QVERIFY(!access.needsFirstAdmin());
  QVERIFY(access.can(core::Permission::kManageUsers));

  // Works exactly once.
  AccessControl second(users_.get());
  QSignalSpy failed(&second, &AccessControl::loginFailed);
  second.createFirstAdmin(QStringLiteral("mallory"), QStringLiteral("mallory-pass-1"));
  QTRY_VERIFY_WITH_TIMEOUT(!failed.isEmpty(), kWaitMs);
  QVERIFY(!second.loggedIn());
}

void TestUsersUi::adminCreatesAccounts() {
  AccessControl access(users_.get());
  QVERIFY(loginAs(access, QStringLiteral("anna"), kAdminPassword));
  ui::UsersDialog dialog(&access);
  QSignalSpy finished(&dialog, &ui::UsersDialog::actionFinished);
  dialog.createUser(QStringLiteral("olga"), core::Role::kOperator, kOperatorPassword);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
  dialog.createUser(QStringLiteral("erik"), core::Role::kEngineer, kEngineerPassword);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
  QVERIFY2(finished.at(1).at(0).toBool(), qPrintable(finished.at(1).at(1).toString()));
  // A weak password is refused with the rule named.
  dialog.createUser(QStringLiteral("weak"), core::Role::kOperator, QStringLiteral("weak"));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 3, kWaitMs);
  QVERIFY(!finished.at(2).at(0).toBool());
  QVERIFY2(finished.at(2).at(1).toString().contains(QLatin1String("at least")),
           qPrintable(finished.at(2).at(1).toString()));

  QCOMPARE(dialog.table()->rowCount(), 3);
  QStringList names;
  for (int r = 0; r < dialog.table()->rowCount(); ++r) names << dialog.table()->item(r, 0)->text();
  QVERIFY(names.contains(QStringLiteral("olga")));
  QVERIFY(names.contains(QStringLiteral("erik")));
  dialog.table()->selectRow(names.indexOf(QStringLiteral("olga")));
  saveShot(&dialog, QStringLiteral("users"));

  const auto log = audit();
  QVERIFY(log.ok());
  int created = 0;
  for (const auto& row : log.value()) {
    if (row.audit.action == "user.create" && row.audit.user == "anna") ++created;
  }
  QCOMPARE(created, 2);
}

void TestUsersUi::loginWrongPasswordAndLockout() {
  AccessControl access(users_.get());
  ui::LoginDialog dialog(&access);
  dialog.userField()->setText(QStringLiteral("olga"));
  for (int attempt = 1; attempt <= 5; ++attempt) {
    dialog.passwordField()->setText(QStringLiteral("wrong-%1").arg(attempt));
    dialog.submit();
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.errorText().isEmpty(), kWaitMs);
    if (attempt < 5) {
      QCOMPARE(dialog.errorText(), QStringLiteral("Wrong user name or password."));
    } else {
      QVERIFY2(dialog.errorText().contains(QLatin1String("locked")), qPrintable(dialog.errorText()));
    }
    QVERIFY(dialog.passwordField()->text().isEmpty());
  }
  QVERIFY(!access.loggedIn());
  // Locked: the right password is refused too.
  dialog.passwordField()->setText(kOperatorPassword);
  dialog.submit();
  QTRY_VERIFY_WITH_TIMEOUT(!dialog.errorText().isEmpty(), kWaitMs);
  QVERIFY2(dialog.errorText().contains(QLatin1String("locked")), qPrintable(dialog.errorText()));
  QVERIFY(!access.loggedIn());
  saveShot(&dialog, QStringLiteral("login_locked"));

  // An admin unlocks; the operator can log in through the dialog.
  AccessControl admin(users_.get());
  QVERIFY(loginAs(admin, QStringLiteral("anna"), kAdminPassword));
  ui::UsersDialog users(&admin);
  QSignalSpy finished(&users, &ui::UsersDialog::actionFinished);
  users.unlock(QStringLiteral("olga"));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  QVERIFY2(finished.first().first().toBool(), qPrintable(finished.first().at(1).toString()));

  dialog.passwordField()->setText(kOperatorPassword);
  dialog.submit();
  QTRY_VERIFY_WITH_TIMEOUT(access.loggedIn(), kWaitMs);
  QCOMPARE(dialog.result(), int(QDialog::Accepted));
  QCOMPARE(access.session().role, core::Role::kOperator);
  QCOMPARE(QSettings().value(QStringLiteral("users/lastUser")).toString(), QStringLiteral("olga"));
  access.logout();
  QVERIFY(!access.loggedIn());
}

void TestUsersUi::operatorRecipeSaveIsRefusedAndAudited() {
  AccessControl access(users_.get());
  QVERIFY(loginAs(access, QStringLiteral("olga"), kOperatorPassword));
  QVERIFY(!access.can(core::Permission::kEditRecipe));
  QUndoStack undo;
  ui::PlanDock dock(&undo);
  ui::RecipeActions actions(&access, &dock);
  actions.setModalDialogsEnabled(false);
  actions.setPartSource(QStringLiteral("demo:mirror"));
  QSignalSpy refused(&actions, &ui::RecipeActions::actionRefused);
  QSignalSpy denied(&access, &AccessControl::permissionDenied);
  QSignalSpy saved(&actions, &ui::RecipeActions::recipeSaved);
  const QString path = tmp_.filePath(QStringLiteral("operator.json"));

  const auto before = audit();
  QVERIFY(before.ok());
  QVERIFY(!actions.saveTo(path, QStringLiteral("4711-22")));
  QCOMPARE(refused.count(), 1);
  QCOMPARE(denied.count(), 1);
  QVERIFY2(refused.first().first().toString().contains(QLatin1String("nothing was written")),
           qPrintable(refused.first().first().toString()));
  QTest::qWait(100);
  QCOMPARE(saved.count(), 0);
  QVERIFY(!QFile::exists(path));

  const auto after = audit();
  QVERIFY(after.ok());
  QCOMPARE(after->size(), before->size() + 1);
  const core::AuditRecord& row = after->back().audit;
  QCOMPARE(row.action, std::string("permission.denied"));
  QCOMPARE(row.user, std::string("olga"));
  QCOMPARE(row.object, std::string("edit_recipe"));
  QCOMPARE(row.newValue, std::string("save recipe 4711-22"));
}

void TestUsersUi::engineerRecipeSaveIsWrittenAndAudited() {
  AccessControl access(users_.get());
  QVERIFY(loginAs(access, QStringLiteral("erik"), kEngineerPassword));
  QUndoStack undo;
  ui::PlanDock dock(&undo);
  ui::RecipeActions actions(&access, &dock);
  actions.setModalDialogsEnabled(false);
  actions.setPartSource(QStringLiteral("demo:mirror"));
  QSignalSpy saved(&actions, &ui::RecipeActions::recipeSaved);
  QSignalSpy failed(&actions, &ui::RecipeActions::saveFailed);
  const QString path = tmp_.filePath(QStringLiteral("4711-22.json"));

  dock.setValue(ui::PlanParam::kGammaDeg, 25.0);
  QVERIFY(actions.saveTo(path, QStringLiteral("4711-22")));
  QTRY_VERIFY_WITH_TIMEOUT(!saved.isEmpty() || !failed.isEmpty(), kWaitMs);
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  QCOMPARE(saved.first().at(1).toInt(), 1);
  QVERIFY(QFile::exists(path));
  auto first = core::loadRecipe(path.toStdString());
  QVERIFY2(first.ok(), first.ok() ? "" : first.error().toString().c_str());
  QCOMPARE(first->recipe.version, 1);
  QCOMPARE(first->recipe.partNumber, std::string("4711-22"));
  QCOMPARE(first->recipe.cad.reference, std::string("demo:mirror"));
  QCOMPARE(first->recipe.cad.sha256.size(), size_t(64));
  QVERIFY(std::abs(first->recipe.plan.segmentation.gammaRad * 180.0 / M_PI - 25.0) < 1e-9);

  auto log = audit();
  QVERIFY(log.ok());
  QCOMPARE(log->back().audit.action, std::string("recipe.save"));
  QCOMPARE(log->back().audit.user, std::string("erik"));
  QCOMPARE(log->back().audit.object, std::string("recipe:4711-22@1"));
  QVERIFY(log->back().audit.oldValue.empty());
  QVERIFY(log->back().audit.newValue.find("\"gamma_deg\": 25") != std::string::npos);

  // Save again (File > Save: same path) with another gamma: version 2, audited with old and new content.
  dock.setValue(ui::PlanParam::kGammaDeg, 30.0);
  actions.save();
  QTRY_VERIFY_WITH_TIMEOUT(saved.count() == 2 || !failed.isEmpty(), kWaitMs);
  QVERIFY(failed.isEmpty());
  QCOMPARE(saved.at(1).at(1).toInt(), 2);
  QCOMPARE(actions.recipe().version, 2);
  log = audit();
  QVERIFY(log.ok());
  const core::AuditRecord& row = log->back().audit;
  QCOMPARE(row.action, std::string("recipe.save"));
  QCOMPARE(row.object, std::string("recipe:4711-22@2"));
  QVERIFY(row.oldValue.find("\"version\": 1") != std::string::npos);
  QVERIFY(row.oldValue.find("\"gamma_deg\": 25") != std::string::npos);
  QVERIFY(row.newValue.find("\"version\": 2") != std::string::npos);
  QVERIFY(row.newValue.find("\"gamma_deg\": 30") != std::string::npos);

  // A demotion takes effect at once: the next save is refused although the session says engineer.
  AccessControl admin(users_.get());
  QVERIFY(loginAs(admin, QStringLiteral("anna"), kAdminPassword));
  QVERIFY(users_->setRole(admin.session(), "erik", core::Role::kOperator).ok());
  QSignalSpy refused(&actions, &ui::RecipeActions::actionRefused);
  QVERIFY(!actions.saveTo(path));
  QCOMPARE(refused.count(), 1);
  QCOMPARE(core::loadRecipe(path.toStdString())->recipe.version, 2);
  QVERIFY(users_->setRole(admin.session(), "erik", core::Role::kEngineer).ok());
}

void TestUsersUi::openingARecipeDrivesThePlanPanel() {
  AccessControl access(users_.get());
  QUndoStack undo;
  ui::PlanDock dock(&undo);
  ui::RecipeActions actions(&access, &dock);
  actions.setModalDialogsEnabled(false);
  const QString path = tmp_.filePath(QStringLiteral("4711-22.json"));
  // Nobody logged in: refused.
  QSignalSpy refused(&actions, &ui::RecipeActions::actionRefused);
  QVERIFY(!actions.openPath(path));
  QCOMPARE(refused.count(), 1);

  QVERIFY(loginAs(access, QStringLiteral("olga"), kOperatorPassword));
  QSignalSpy loaded(&actions, &ui::RecipeActions::recipeLoaded);
  QSignalSpy part(&actions, &ui::RecipeActions::partSourceRequested);
  QSignalSpy warnings(&actions, &ui::RecipeActions::warningsShown);
  QVERIFY(actions.openPath(path));
  QCOMPARE(loaded.count(), 1);
  QCOMPARE(loaded.first().at(0).toString(), QStringLiteral("4711-22"));
  QCOMPARE(loaded.first().at(1).toInt(), 2);
  QCOMPARE(part.count(), 1);
  QCOMPARE(part.first().first().toString(), QStringLiteral("demo:mirror"));
  QVERIFY(std::abs(dock.value(ui::PlanParam::kGammaDeg) - 30.0) < 1e-9);
  QVERIFY(undo.count() >= 1);
  // The CAD hash check on the worker finds the same mesh: no warning.
  QTest::qWait(3000);
  QCOMPARE(warnings.count(), 0);
}

void TestUsersUi::badRecipesAreRefusedNamingTheField() {
  AccessControl access(users_.get());
  QVERIFY(loginAs(access, QStringLiteral("erik"), kEngineerPassword));
  QUndoStack undo;
  ui::PlanDock dock(&undo);
  ui::RecipeActions actions(&access, &dock);
  actions.setModalDialogsEnabled(false);
  QSignalSpy failed(&actions, &ui::RecipeActions::openFailed);
  QSignalSpy warnings(&actions, &ui::RecipeActions::warningsShown);

  auto write = [&](const QString& name, const QByteArray& text) {
    const QString p = tmp_.filePath(name);
    QFile f(p);
    if (!f.open(QIODevice::WriteOnly)) return QString();
    f.write(text);
    return p;
  };
  const QString good = tmp_.filePath(QStringLiteral("4711-22.json"));
  QFile goodFile(good);
  QVERIFY(goodFile.open(QIODevice::ReadOnly));
  QByteArray json = goodFile.readAll();

  QByteArray wrongGamma = json;
  wrongGamma.replace("\"gamma_deg\": 30", "\"gamma_deg\": 120");
  QVERIFY(!actions.openPath(write(QStringLiteral("gamma.json"), wrongGamma)));
  QCOMPARE(failed.count(), 1);
  QVERIFY2(failed.last().first().toString().contains(QLatin1String("plan.gamma_deg")),
           qPrintable(failed.last().first().toString()));

  QVERIFY(!actions.openPath(write(QStringLiteral("broken.json"), "{ not json")));
  QCOMPARE(failed.count(), 2);
  QVERIFY(!actions.openPath(tmp_.filePath(QStringLiteral("missing.json"))));
  QCOMPARE(failed.count(), 3);
  QVERIFY(failed.last().first().toString().contains(QLatin1String("missing.json")));

  QByteArray newer = json;
  newer.replace("\"format_version\": 1", "\"format_version\": 99");
  QVERIFY(!actions.openPath(write(QStringLiteral("newer.json"), newer)));
  QCOMPARE(failed.count(), 4);

  QByteArray unknown = json;
  unknown.replace("\"gamma_deg\": 30", "\"gama_deg\": 5, \"gamma_deg\": 30");
  QVERIFY(actions.openPath(write(QStringLiteral("unknown.json"), unknown)));
  QCOMPARE(warnings.count(), 1);
  QVERIFY2(warnings.first().first().toStringList().join(QLatin1Char(' ')).contains(QLatin1String("gama_deg")),
           qPrintable(warnings.first().first().toStringList().join(QLatin1Char(' '))));

  // A failed open keeps the recipe in use.
  QCOMPARE(actions.recipe().partNumber, std::string("4711-22"));
  // Saving without a part number names the field.
  ui::RecipeActions fresh(&access, &dock);
  fresh.setModalDialogsEnabled(false);
  fresh.setPartSource(QStringLiteral("demo:mirror"));
  QSignalSpy saveFailed(&fresh, &ui::RecipeActions::saveFailed);
  QVERIFY(!fresh.saveTo(tmp_.filePath(QStringLiteral("nopart.json"))));
  QCOMPARE(saveFailed.count(), 1);
  QVERIFY(saveFailed.first().first().toString().contains(QLatin1String("part_number")));
  QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("nopart.json"))));
}

void TestUsersUi::usersDialogRefusesANonAdmin() {
  AccessControl access(users_.get());
  QVERIFY(loginAs(access, QStringLiteral("erik"), kEngineerPassword));
  ui::UsersDialog dialog(&access);
  QSignalSpy finished(&dialog, &ui::UsersDialog::actionFinished);
  const auto before = audit();
  QVERIFY(before.ok());
  dialog.createUser(QStringLiteral("mallory"), core::Role::kAdmin, QStringLiteral("mallory-pass-1"));
  QCOMPARE(finished.count(), 1);
  QVERIFY(!finished.first().first().toBool());
  QVERIFY2(finished.first().at(1).toString().contains(QLatin1String("permission denied")),
           qPrintable(finished.first().at(1).toString()));
  QVERIFY(!users_->user("mallory").ok());
  dialog.setRole(QStringLiteral("erik"), core::Role::kAdmin);
  QCOMPARE(finished.count(), 2);
  QVERIFY(!finished.at(1).first().toBool());
  QCOMPARE(users_->user("erik")->role, core::Role::kEngineer);

  const auto after = audit();
  QVERIFY(after.ok());
  QCOMPARE(after->size(), before->size() + 2);
  QCOMPARE(after->back().audit.action, std::string("permission.denied"));
  QCOMPARE(after->back().audit.object, std::string("manage_users"));
  QCOMPARE(after->back().audit.user, std::string("erik"));
}

void TestUsersUi::noClearTextPasswordInTheDatabase() {
  QByteArray bytes;
  for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-journal")}) {
    QFile f(dbPath_ + suffix);
    if (f.open(QIODevice::ReadOnly)) bytes += f.readAll();
  }
  QVERIFY(bytes.size() > 4096);
  QVERIFY(bytes.contains("$argon2id$"));
  for (const QString& pw : {kAdminPassword, kOperatorPassword, kEngineerPassword}) {
    QVERIFY2(!bytes.contains(pw.toUtf8()), qPrintable(pw));
  }
}

void TestUsersUi::translationsLoadAndTranslateAKnownLabel() {
  const QString de = ui::findAppTranslation(QLocale(QLocale::German, QLocale::Germany));
  QVERIFY2(!de.isEmpty(), qPrintable(ui::translationSearchDirs().join(QLatin1Char(';'))));
  QTranslator german;
  QVERIFY(german.load(de));
  QCOMPARE(german.translate("specscan::ui::PlanDock", "Plan"), QStringLiteral("Planen"));
  const QString zh = ui::findAppTranslation(QLocale(QLocale::Chinese, QLocale::China));
  QVERIFY(!zh.isEmpty());
  QTranslator chinese;
  QVERIFY(chinese.load(zh));
  QCOMPARE(chinese.translate("specscan::ui::PlanDock", "Plan"), QStringLiteral("规划"));
}

void TestUsersUi::settingsSwitchLanguageLive() {
  QUndoStack undo;
  ui::PlanDock dock(&undo);
  QCOMPARE(dock.windowTitle(), QStringLiteral("Plan"));
  ui::SettingsDialog settings;
  settings.setLanguage(QStringLiteral("de"));
  QTRY_COMPARE(dock.windowTitle(), QStringLiteral("Planen"));
  QCOMPARE(QSettings().value(QLatin1String(ui::settings_keys::kLanguage)).toString(), QStringLiteral("de"));
  QCOMPARE(QLocale().language(), QLocale::German);
  settings.setLanguage(QStringLiteral("zh_CN"));
  QTRY_COMPARE(dock.windowTitle(), QStringLiteral("规划"));
  settings.setLanguage(QStringLiteral("en"));
  QTRY_COMPARE(dock.windowTitle(), QStringLiteral("Plan"));
  QCOMPARE(settings.languageBox()->currentText(), QStringLiteral("English"));
  // The choice is what a new dialog shows.
  ui::SettingsDialog again;
  QCOMPARE(again.language(), QStringLiteral("en"));
  saveShot(&settings, QStringLiteral("settings"));
}

void TestUsersUi::darkThemeChangesThePalette() {
  ui::SettingsDialog settings;
  settings.setTheme(ui::Theme::kLight);
  ui::applyTheme(ui::Theme::kLight);
  const QColor light = QApplication::palette().color(QPalette::Window);
  QVERIFY(light.lightness() > 180);
  settings.setTheme(ui::Theme::kDark);
  const QColor dark = QApplication::palette().color(QPalette::Window);
  QVERIFY2(dark.lightness() < 80, qPrintable(dark.name()));
  QCOMPARE(ui::storedTheme(), ui::Theme::kDark);
  QCOMPARE(QApplication::style()->objectName().toLower(), QStringLiteral("fusion"));
  // Colour is kept for abnormal states: nothing saturated in either palette.
  for (const ui::Theme theme : {ui::Theme::kLight, ui::Theme::kDark}) {
    const QPalette p = ui::themePalette(theme);
    for (int role = 0; role < QPalette::NColorRoles; ++role) {
      const QColor c = p.color(QPalette::Active, static_cast<QPalette::ColorRole>(role));
      const int chroma = std::max({c.red(), c.green(), c.blue()}) - std::min({c.red(), c.green(), c.blue()});
      QVERIFY2(chroma < 40, qPrintable(QStringLiteral("%1 %2").arg(role).arg(c.name())));
    }
  }
  saveShot(&settings, QStringLiteral("settings_dark"));
  settings.setTheme(ui::Theme::kLight);
  QVERIFY(QApplication::palette().color(QPalette::Window).lightness() > 180);
}

void TestUsersUi::helpBrowserShowsTheUserGuide() {
  // The compiled-in copy (used when neither the installed nor the source copy is found).
  QFile resource(QStringLiteral(":/specscan/help/user-guide.md"));
  QVERIFY(resource.open(QIODevice::ReadOnly));
  QVERIFY(resource.readAll().startsWith("# SpecScan user guide"));
  ui::HelpBrowser help;
  QVERIFY(!help.sourcePath().isEmpty());
  const QString text = help.browser()->document()->toPlainText();
  QVERIFY2(text.contains(QLatin1String("SpecScan user guide")), qPrintable(text.left(200)));
  QVERIFY(text.contains(QLatin1String("Installing and starting")));
  // Rendered, not shown as Markdown source.
  QVERIFY(!text.startsWith(QLatin1Char('#')));
  saveShot(&help, QStringLiteral("help"));

  QWidget window;
  QAction* action = ui::HelpBrowser::createUserGuideAction(&window);
  QCOMPARE(action->shortcut(), QKeySequence(QKeySequence::HelpContents));
  action->trigger();
  auto* opened = window.findChild<ui::HelpBrowser*>();
  QVERIFY(opened);
  QTRY_VERIFY(opened->isVisible());
  action->trigger();
  QCOMPARE(window.findChildren<ui::HelpBrowser*>().size(), 1);
}

void TestUsersUi::cleanupTestCase() {
  users_.reset();
  records_.reset();
}

QTEST_MAIN(TestUsersUi)
#include "tst_users_ui.moc"
