// User accounts: first admin, login, lockout and unlock, no clear-text password in the database file, roles
// and action-level permission checks with audit rows.
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <iterator>
#include <thread>

#include "core/users/user_store.h"

using namespace specscan::core;

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().toString().c_str()); \
  } while (0)

namespace {
const char* kAdminPassword = "Adm1n-Secret-Pass";
const char* kOperatorPassword = "Op3rator-Secret-Pass";

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

class TestUsers : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  int n_ = 0;
  std::string freshPath() { return dir_.filePath(QString("users_%1.sqlite").arg(++n_)).toStdString(); }

 private slots:
  void firstAdminOnlyOnce() {
    auto records = RecordStore::open(freshPath());
    REQUIRE_OK(records);
    auto users = UserStore::open(**records, PasswordCost::minimal());
    REQUIRE_OK(users);
    auto needs = (*users)->needsFirstAdmin();
    REQUIRE_OK(needs);
    QVERIFY(*needs);
    auto weak = (*users)->createFirstAdmin("admin", "short");
    QVERIFY(!weak.ok());
    QVERIFY(weak.error().message.find("at least 8") != std::string::npos);
    QVERIFY(!(*users)->createFirstAdmin("bad name!", kAdminPassword).ok());
    auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
    REQUIRE_OK(admin);
    QCOMPARE(admin->role, Role::kAdmin);
    QVERIFY(admin->valid());
    QVERIFY(!*(*users)->needsFirstAdmin());
    auto second = (*users)->createFirstAdmin("mallory", kAdminPassword);
    QVERIFY(!second.ok());
    QVERIFY(second.error().message.find("exists already") != std::string::npos);
    QCOMPARE((*users)->listUsers()->size(), size_t(1));
  }

  void loginLockoutUnlock() {
    auto records = RecordStore::open(freshPath());
    REQUIRE_OK(records);
    AccountPolicy policy;
    policy.maxFailedAttempts = 5;
    policy.lockoutS = 300.0;
    auto users = UserStore::open(**records, PasswordCost::minimal(), policy);
    REQUIRE_OK(users);
    auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
    REQUIRE_OK(admin);
    REQUIRE_OK((*users)->createUser(*admin, "olga", Role::kOperator, kOperatorPassword));
    QVERIFY(!(*users)->createUser(*admin, "olga", Role::kOperator, kOperatorPassword).ok());

    auto ok = (*users)->login("olga", kOperatorPassword);
    REQUIRE_OK(ok);
    QCOMPARE(ok->role, Role::kOperator);
    auto wrong = (*users)->login("olga", "not-the-password");
    QVERIFY(!wrong.ok());
    QVERIFY(wrong.error().message.find("wrong user name or password") != std::string::npos);
    auto unknown = (*users)->login("nobody", "whatever-pass");
    QVERIFY(!unknown.ok());
    QCOMPARE(unknown.error().message, wrong.error().message);  // does not reveal which names exist

    // A success resets the counter: four failures, one success, four failures: still not locked.
    for (int i = 0; i < 3; ++i) QVERIFY(!(*users)->login("olga", "nope-nope").ok());
    REQUIRE_OK((*users)->login("olga", kOperatorPassword));
    for (int i = 0; i < 4; ++i) QVERIFY(!(*users)->login("olga", "nope-nope").ok());
    QVERIFY(!(*users)->user("olga")->locked);
    auto fifth = (*users)->login("olga", "nope-nope");
    QVERIFY(!fifth.ok());
    QVERIFY(fifth.error().message.find("locked") != std::string::npos);
    QVERIFY((*users)->user("olga")->locked);
    auto locked = (*users)->login("olga", kOperatorPassword);  // the right password is refused while locked
    QVERIFY(!locked.ok());
    QVERIFY(locked.error().message.find("locked until") != std::string::npos);

    // Only an admin may unlock.
    QVERIFY(!(*users)->unlock(*ok, "olga").ok());
    REQUIRE_OK((*users)->unlock(*admin, "olga"));
    QVERIFY(!(*users)->user("olga")->locked);
    REQUIRE_OK((*users)->login("olga", kOperatorPassword));

    bool lockAudited = false, unlockAudited = false;
    auto log = (*records)->auditLog();
    REQUIRE_OK(log);
    for (const AuditRow& a : *log) {
      lockAudited |= a.audit.action == "user.locked";
      unlockAudited |= a.audit.action == "user.unlock" && a.audit.user == "admin" &&
                       a.audit.oldValue.find("locked until") == 0 && a.audit.newValue == "unlocked";
    }
    QVERIFY(lockAudited);
    QVERIFY(unlockAudited);
  }

  void lockoutExpires() {
    auto records = RecordStore::open(freshPath());
    REQUIRE_OK(records);
    AccountPolicy policy;
    policy.maxFailedAttempts = 2;
    policy.lockoutS = 0.3;
    auto users = UserStore::open(**records, PasswordCost::minimal(), policy);
    REQUIRE_OK(users);
    REQUIRE_OK((*users)->createFirstAdmin("admin", kAdminPassword));
    QVERIFY(!(*users)->login("admin", "wrong-wrong").ok());
    QVERIFY(!(*users)->login("admin", "wrong-wrong").ok());
    QVERIFY(!(*users)->login("admin", kAdminPassword).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    REQUIRE_OK((*users)->login("admin", kAdminPassword));
  }

  void noClearTextPassword() {
    const std::string path = freshPath();
    {
      auto records = RecordStore::open(path);
      REQUIRE_OK(records);
      auto users = UserStore::open(**records, PasswordCost::minimal());
      REQUIRE_OK(users);
      auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
      REQUIRE_OK(admin);
      REQUIRE_OK((*users)->createUser(*admin, "olga", Role::kOperator, kOperatorPassword));
      REQUIRE_OK((*users)->login("olga", kOperatorPassword));
      QVERIFY(!(*users)->login("olga", "Typo-Of-The-Pass").ok());
      auto olga = (*users)->login("olga", kOperatorPassword);
      REQUIRE_OK(olga);
      REQUIRE_OK((*users)->setPassword(*olga, "olga", kOperatorPassword, "N3w-Operator-Pass"));
      QVERIFY(!(*users)->login("olga", kOperatorPassword).ok());
      REQUIRE_OK((*users)->login("olga", "N3w-Operator-Pass"));
    }
    // The database and its WAL (checkpointed on close, but read whatever is there).
    std::string bytes = fileBytes(path) + fileBytes(path + "-wal");
    QVERIFY(bytes.size() > 1000);
    for (const char* pw : {kAdminPassword, kOperatorPassword, "N3w-Operator-Pass", "Typo-Of-The-Pass"})
      QVERIFY2(bytes.find(pw) == std::string::npos, pw);
    QVERIFY(bytes.find("$argon2id$") != std::string::npos);
  }

  void rolesAndAuthorize() {
    auto records = RecordStore::open(freshPath());
    REQUIRE_OK(records);
    auto users = UserStore::open(**records, PasswordCost::minimal());
    REQUIRE_OK(users);
    auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
    REQUIRE_OK(admin);
    REQUIRE_OK((*users)->createUser(*admin, "olga", Role::kOperator, kOperatorPassword));
    REQUIRE_OK((*users)->createUser(*admin, "erik", Role::kEngineer, "Eng1neer-Pass"));
    auto olga = (*users)->login("olga", kOperatorPassword);
    auto erik = (*users)->login("erik", "Eng1neer-Pass");
    REQUIRE_OK(olga);
    REQUIRE_OK(erik);

    // The operator may scan and review, but not save a recipe.
    REQUIRE_OK((*users)->authorize(*olga, Permission::kRunScan, "start a scan"));
    REQUIRE_OK((*users)->authorize(*olga, Permission::kReview, "review run X"));
    auto refused = (*users)->authorize(*olga, Permission::kEditRecipe, "save recipe 4711-22");
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().code, ErrorCode::kPermissionDenied);
    QVERIFY(refused.error().message.find("permission denied") == 0);
    QVERIFY(refused.error().message.find("save recipe 4711-22") != std::string::npos);
    auto log = (*records)->auditLog();
    REQUIRE_OK(log);
    QVERIFY(!log->empty());
    const AuditRow& last = log->back();
    QCOMPARE(last.audit.user, std::string("olga"));
    QCOMPARE(last.audit.action, std::string("permission.denied"));
    QCOMPARE(last.audit.object, std::string("edit_recipe"));
    QCOMPARE(last.audit.newValue, std::string("save recipe 4711-22"));

    REQUIRE_OK((*users)->authorize(*erik, Permission::kEditRecipe, "save recipe 4711-22"));
    REQUIRE_OK((*users)->authorize(*erik, Permission::kRecoverProtectiveStop, "recover"));
    QVERIFY(!(*users)->authorize(*erik, Permission::kManageUsers, "create a user").ok());
    QVERIFY(!(*users)->createUser(*erik, "eve", Role::kAdmin, "Whatever-Pass1").ok());
    QVERIFY(!(*users)->authorize(Session{}, Permission::kRunScan, "start a scan").ok());

    // Role changes take effect at the next check, not only at the next login; the last admin stays.
    REQUIRE_OK((*users)->setRole(*admin, "olga", Role::kEngineer));
    REQUIRE_OK((*users)->authorize(*olga, Permission::kEditRecipe, "save recipe 4711-22"));
    QVERIFY(!(*users)->setRole(*admin, "admin", Role::kOperator).ok());
    REQUIRE_OK((*users)->setActive(*admin, "erik", false));
    QVERIFY(!(*users)->authorize(*erik, Permission::kRunScan, "start a scan").ok());
    QVERIFY(!(*users)->login("erik", "Eng1neer-Pass").ok());

    QCOMPARE(std::string(roleName(Role::kEngineer)), std::string("engineer"));
    QVERIFY(parseRole("engineer").ok());
    QVERIFY(!parseRole("boss").ok());
    QVERIFY(roleHas(Role::kAdmin, Permission::kEditCell));
    QVERIFY(!roleHas(Role::kOperator, Permission::kEditDevices));
  }

  void auditCarriesOldAndNew() {
    auto records = RecordStore::open(freshPath());
    REQUIRE_OK(records);
    auto users = UserStore::open(**records, PasswordCost::minimal());
    REQUIRE_OK(users);
    auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
    REQUIRE_OK(admin);
    REQUIRE_OK((*users)->createUser(*admin, "olga", Role::kOperator, kOperatorPassword));
    REQUIRE_OK((*users)->setRole(*admin, "olga", Role::kEngineer));
    REQUIRE_OK((*users)->auditChange("admin", "recipe.save", "recipe:4711-22@4",
                                     R"({"verdict":{"max_defects":0}})", R"({"verdict":{"max_defects":1}})"));
    QVERIFY(!(*users)->auditChange("", "recipe.save", "x", "a", "b").ok());
    auto log = (*records)->auditLog();
    REQUIRE_OK(log);
    bool role = false, recipe = false;
    for (const AuditRow& a : *log) {
      if (a.audit.action == "user.role") {
        role = true;
        QCOMPARE(a.audit.object, std::string("user:olga"));
        QCOMPARE(a.audit.oldValue, std::string("role=operator"));
        QCOMPARE(a.audit.newValue, std::string("role=engineer"));
      }
      if (a.audit.action == "recipe.save") {
        recipe = true;
        QVERIFY(a.audit.oldValue.find("\"max_defects\":0") != std::string::npos);
        QVERIFY(a.audit.newValue.find("\"max_defects\":1") != std::string::npos);
        QVERIFY(!a.timeUtc.empty());
      }
    }
    QVERIFY(role);
    QVERIFY(recipe);
  }

  void badInputs() {
    const std::string path = freshPath();
    auto records = RecordStore::open(path);
    REQUIRE_OK(records);
    AccountPolicy bad;
    bad.maxFailedAttempts = 0;
    QVERIFY(!UserStore::open(**records, PasswordCost::minimal(), bad).ok());
    QVERIFY(!UserStore::open(**records, PasswordCost{1, 1}).ok());
    auto ro = RecordStore::open(path, OpenMode::kReadOnly);
    REQUIRE_OK(ro);
    auto roUsers = UserStore::open(**ro, PasswordCost::minimal());
    QVERIFY(!roUsers.ok());
    QVERIFY(roUsers.error().message.find("read-write") != std::string::npos);
    QVERIFY(!validatePassword(AccountPolicy{}, "longusername", "longusername").ok());
    QVERIFY(!validateUserName(std::string(65, 'a')).ok());
    QVERIFY(!validateUserName("").ok());
    auto users = UserStore::open(**records, PasswordCost::minimal());
    REQUIRE_OK(users);
    QVERIFY(!(*users)->login("", "").ok());
    QVERIFY(!(*users)->login("x", std::string(100000, 'x')).ok());
    auto admin = (*users)->createFirstAdmin("admin", kAdminPassword);
    REQUIRE_OK(admin);
    QCOMPARE((*users)->setRole(*admin, "ghost", Role::kAdmin).error().code, ErrorCode::kNotFound);
  }
};

QTEST_GUILESS_MAIN(TestUsers)
#include "tst_users.moc"
