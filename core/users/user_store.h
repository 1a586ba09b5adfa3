// Local user accounts, roles and permission checks at the action level. Accounts live in the records
// database (table `users`, schema version 3), so one file holds the plant's record: who inspected, who
// reviewed, who changed a recipe. Passwords are stored only as libsodium Argon2id strings
// (crypto_pwhash_str); neither the clear text nor a reversible form is ever stored or logged.
// See docs/review-and-users.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/records/record_store.h"

namespace specscan::core {

/// Roles, each including the permissions of the one before.
/// operator: run scans, review; engineer: also recipes, plans, cell, devices, protective-stop recovery;
/// admin: also user management.
enum class Role { kOperator, kEngineer, kAdmin };

/// What an action needs. Checked by authorize() where the action is carried out (not only by hiding a
/// button), so the command line and the GUI obey the same rules.
enum class Permission {
  kRunScan,
  kReview,
  kExport,
  kEditRecipe,
  kEditPlan,
  kEditCell,
  kEditDevices,
  kRecoverProtectiveStop,
  kManageUsers,
};

/// "operator", "engineer", "admin"; "run_scan", "review", "export", "edit_recipe", "edit_plan", "edit_cell",
/// "edit_devices", "recover_protective_stop", "manage_users".
const char* roleName(Role r);
const char* permissionName(Permission p);
/// kInvalidArgument listing the accepted names otherwise.
Result<Role> parseRole(const std::string& name);
/// Whether a role holds a permission.
bool roleHas(Role role, Permission permission);

/// A logged-in user. Obtained from UserStore::login() / createFirstAdmin(); a default Session is nobody and
/// is refused by every authorize().
struct Session {
  std::string user;
  Role role = Role::kOperator;
  std::string loginTimeUtc;  ///< ISO 8601 UTC; empty = not logged in
  bool valid() const { return !user.empty() && !loginTimeUtc.empty(); }
};

/// Argon2id cost (libsodium crypto_pwhash_str). Default INTERACTIVE (2 passes, 64 MiB, 0.22 s measured on the
/// build machine): a login is interactive, the hash file is not reachable from outside the cell PC, and
/// MODERATE (256 MiB, 1.12 s measured) would make every login and user change noticeably slow on a shared
/// machine. Tests pass minimal() (crypto_pwhash_OPSLIMIT_MIN / MEMLIMIT_MIN) to stay fast.
struct PasswordCost {
  unsigned long long opsLimit = 0;  ///< 0 = crypto_pwhash_OPSLIMIT_INTERACTIVE
  size_t memLimitBytes = 0;         ///< 0 = crypto_pwhash_MEMLIMIT_INTERACTIVE
  static PasswordCost interactive() { return {}; }
  static PasswordCost minimal();
};

/// Password and lockout rules.
struct AccountPolicy {
  int minPasswordLength = 8;  ///< characters (bytes of UTF-8); a password equal to the user name is refused
  int maxFailedAttempts = 5;  ///< consecutive failures that lock the account
  double lockoutS = 300.0;    ///< how long a locked account stays locked (s); an admin can unlock earlier
};

/// One account as listed (never the hash).
struct UserInfo {
  std::string name;
  Role role = Role::kOperator;
  bool active = true;
  int failedAttempts = 0;
  std::string lockedUntilUtc;  ///< empty when not locked
  std::string createdUtc;
  std::string lastLoginUtc;
  bool locked = false;  ///< lockedUntilUtc is in the future
};

/// The account store. Needs a RecordStore opened kReadWrite (login writes failure counters); keeps a pointer
/// to it for the audit log, so the RecordStore must outlive the UserStore. Opens its own SQLite connection
/// on the same file (WAL, busy timeout 5 s).
///
/// Audit: every account change (first admin, create, role, password, unlock, deactivate), every failed login,
/// every lockout and every refused authorize() is an audit row (`user.*`, `login.*`, `permission.denied`).
/// Password fields in the audit are written as "(changed)", never as text.
///
/// Errors: kInvalidArgument for a bad name / weak password / permission denied (the message starts with
/// "permission denied" — core::ErrorCode has no dedicated code yet), kNotFound for an unknown user in
/// admin calls; login() answers every failure (unknown user, wrong password, locked, deactivated) with
/// kInvalidArgument, the message says "locked" for a locked account and otherwise does not reveal whether
/// the name exists (an unknown name is verified against a dummy hash, so it takes as long as a wrong
/// password).
///
/// Thread-safety: every method locks one internal mutex.
class UserStore {
 public:
  static Result<std::unique_ptr<UserStore>> open(RecordStore& records, PasswordCost cost = {},
                                                 AccountPolicy policy = {});
  ~UserStore();
  UserStore(const UserStore&) = delete;
  UserStore& operator=(const UserStore&) = delete;

  const AccountPolicy& policy() const;

  /// True while the user table is empty: the first start must create the admin.
  Result<bool> needsFirstAdmin();
  /// Creates the first admin and logs it in; only on an empty user table (kInvalidArgument afterwards).
  Result<Session> createFirstAdmin(const std::string& name, const std::string& password);

  /// Checks the password. A wrong one counts a failure; maxFailedAttempts consecutive failures lock the
  /// account for lockoutS. A correct password on a locked account is still refused. Success resets the
  /// counter.
  Result<Session> login(const std::string& name, const std::string& password);

  /// Admin actions (ManageUsers), each audited with old and new values.
  Result<void> createUser(const Session& admin, const std::string& name, Role role,
                          const std::string& password);
  Result<void> setRole(const Session& admin, const std::string& name, Role role);
  Result<void> unlock(const Session& admin, const std::string& name);
  Result<void> setActive(const Session& admin, const std::string& name, bool active);
  /// A user changes their own password (oldPassword required), or an admin sets anyone's (oldPassword
  /// ignored).
  Result<void> setPassword(const Session& session, const std::string& name, const std::string& oldPassword,
                           const std::string& newPassword);

  Result<std::vector<UserInfo>> listUsers();
  Result<UserInfo> user(const std::string& name);

  /// The action-level permission check: ok when the session is valid, its account still active and its
  /// role (as stored now, not as at login) holds the permission; otherwise kInvalidArgument "permission
  /// denied: <user> (<role>) may not <action>" and an audit row `permission.denied` (object = the
  /// permission name, new value = the action).
  Result<void> authorize(const Session& session, Permission permission, const std::string& action);

  /// Audit helper for changes of recipes, cell, plans, devices: one row with old and new values.
  Result<void> auditChange(const std::string& user, const std::string& action, const std::string& object,
                           const std::string& oldValue, const std::string& newValue);

 private:
  struct Impl;
  explicit UserStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The name rule: 1..64 characters of [A-Za-z0-9._-]; kInvalidArgument naming the value otherwise.
Result<void> validateUserName(const std::string& name);
/// The password rule of the policy; kInvalidArgument saying which rule failed (never echoing the password).
Result<void> validatePassword(const AccountPolicy& policy, const std::string& name,
                              const std::string& password);

}  // namespace specscan::core
