#include "core/users/user_store.h"

#include <sodium.h>
#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <mutex>

namespace specscan::core {

const char* roleName(Role r) {
  switch (r) {
    case Role::kOperator:
      return "operator";
    case Role::kEngineer:
      return "engineer";
    case Role::kAdmin:
      return "admin";
  }
  return "operator";
}

const char* permissionName(Permission p) {
  switch (p) {
    case Permission::kRunScan:
      return "run_scan";
    case Permission::kReview:
      return "review";
    case Permission::kExport:
      return "export";
    case Permission::kEditRecipe:
      return "edit_recipe";
    case Permission::kEditPlan:
      return "edit_plan";
    case Permission::kEditCell:
      return "edit_cell";
    case Permission::kEditDevices:
      return "edit_devices";
    case Permission::kRecoverProtectiveStop:
      return "recover_protective_stop";
    case Permission::kManageUsers:
      return "manage_users";
  }
  return "unknown";
}

Result<Role> parseRole(const std::string& name) {
  for (Role r : {Role::kOperator, Role::kEngineer, Role::kAdmin})
    if (name == roleName(r)) return r;
  return makeError(ErrorCode::kInvalidArgument,
                   "unknown role '" + name + "' (accepted: operator, engineer, admin)");
}

bool roleHas(Role role, Permission permission) {
  switch (permission) {
    case Permission::kRunScan:
    case Permission::kReview:
    case Permission::kExport:
      return true;
    case Permission::kEditRecipe:
    case Permission::kEditPlan:
    case Permission::kEditCell:
    case Permission::kEditDevices:
    case Permission::kRecoverProtectiveStop:
      return role == Role::kEngineer || role == Role::kAdmin;
    case Permission::kManageUsers:
      return role == Role::kAdmin;
  }
  return false;
}

PasswordCost PasswordCost::minimal() {
  return {crypto_pwhash_OPSLIMIT_MIN, crypto_pwhash_MEMLIMIT_MIN};
}

Result<void> validateUserName(const std::string& name) {
  if (name.empty() || name.size() > 64)
    return makeError(ErrorCode::kInvalidArgument,
                     "user name must have 1 to 64 characters, got " + std::to_string(name.size()));
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok)
      return makeError(ErrorCode::kInvalidArgument,
                       "user name '" + name + "' may only contain letters, digits, '.', '_' and '-'");
  }
  return {};
}

Result<void> validatePassword(const AccountPolicy& policy, const std::string& name,
                              const std::string& password) {
  if (static_cast<int>(password.size()) < policy.minPasswordLength)
    return makeError(ErrorCode::kInvalidArgument, "the password of " + name + " must have at least " +
                                                      std::to_string(policy.minPasswordLength) +
                                                      " characters");
  if (password == name)
    return makeError(ErrorCode::kInvalidArgument,
                     "the password of " + name + " must differ from the user name");
  if (password.size() > 1024)
    return makeError(ErrorCode::kInvalidArgument,
                     "the password of " + name + " is longer than 1024 characters");
  return {};
}

namespace {

/// UTC ISO 8601 (same format as utcNowIso()) of now + offset seconds.
std::string utcIsoIn(double offsetS) {
  const auto t =
      std::chrono::system_clock::now() +
      std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(offsetS));
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count() % 1000;
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

struct Row {
  long long id = 0;
  UserInfo info;
  std::string hash;
};

}  // namespace

struct UserStore::Impl {
  RecordStore* records = nullptr;
  sqlite3* db = nullptr;
  PasswordCost cost;
  AccountPolicy policy;
  std::string dummyHash;  // verified against for unknown names, so a login takes as long either way
  std::mutex mutex;

  ~Impl() {
    if (db) sqlite3_close_v2(db);
  }

  Error sqlError(const std::string& what) const {
    return makeError(ErrorCode::kIoError, what + " in " + records->path() + ": " + sqlite3_errmsg(db));
  }

  Result<std::string> hash(const std::string& password) const {
    char out[crypto_pwhash_STRBYTES];
    if (crypto_pwhash_str(out, password.data(), password.size(), cost.opsLimit, cost.memLimitBytes) != 0)
      return makeError(ErrorCode::kInternal, "hashing the password failed (out of memory for Argon2id)");
    return std::string(out);
  }

  Result<std::optional<Row>> find(const std::string& name) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db,
                       "SELECT id, name, role, password_hash, active, failed_attempts, locked_until, "
                       "created_time, last_login_time FROM users WHERE name = ?",
                       -1, &s, nullptr);
    sqlite3_bind_text(s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
    const int rc = sqlite3_step(s);
    std::optional<Row> out;
    if (rc == SQLITE_ROW) out = readRow(s);
    sqlite3_finalize(s);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) return sqlError("reading user " + name);
    return out;
  }

  static Row readRow(sqlite3_stmt* s) {
    auto text = [s](int c) {
      const unsigned char* t = sqlite3_column_text(s, c);
      return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
    };
    Row r;
    r.id = sqlite3_column_int64(s, 0);
    r.info.name = text(1);
    auto role = parseRole(text(2));
    r.info.role = role ? *role : Role::kOperator;
    r.hash = text(3);
    r.info.active = sqlite3_column_int(s, 4) != 0;
    r.info.failedAttempts = sqlite3_column_int(s, 5);
    r.info.lockedUntilUtc = text(6);
    r.info.createdUtc = text(7);
    r.info.lastLoginUtc = text(8);
    r.info.locked = !r.info.lockedUntilUtc.empty() && r.info.lockedUntilUtc > utcNowIso();
    if (!r.info.locked) r.info.lockedUntilUtc.clear();
    return r;
  }

  /// Runs one statement with text / integer parameters ("s" / "i" per char of `types`).
  Result<void> run(const char* sql, const std::vector<std::string>& args, const std::string& what) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) return sqlError(what);
    for (size_t i = 0; i < args.size(); ++i)
      sqlite3_bind_text(s, static_cast<int>(i) + 1, args[i].c_str(), -1, SQLITE_TRANSIENT);
    const int rc = sqlite3_step(s);
    sqlite3_finalize(s);
    if (rc != SQLITE_DONE) return sqlError(what);
    return {};
  }

  Result<void> audit(const std::string& user, const std::string& action, const std::string& object,
                     const std::string& oldValue, const std::string& newValue) {
    auto r = records->appendAudit(
        {user.empty() ? std::string("(unknown)") : user, action, object, oldValue, newValue});
    if (!r) return r.error();
    return {};
  }

  /// Session check for admin calls: valid, active, still holding ManageUsers.
  Result<void> requirePermission(const Session& s, Permission p, const std::string& action) {
    std::string reason;
    if (!s.valid()) {
      reason = "nobody is logged in";
    } else {
      auto row = find(s.user);
      if (!row) return row.error();
      if (!*row || !(*row)->info.active)
        reason = s.user + " has no active account";
      else if (!roleHas((*row)->info.role, p))
        reason = s.user + " (" + roleName((*row)->info.role) + ") may not " + action;
    }
    if (reason.empty()) return {};
    auto a = audit(s.user, "permission.denied", permissionName(p), "", action);
    if (!a) return a;
    return makeError(ErrorCode::kPermissionDenied,
                     "permission denied: " + reason + " (needs " + permissionName(p) + ")");
  }

  Result<Row> require(const std::string& name) {
    auto row = find(name);
    if (!row) return row.error();
    if (!*row) return makeError(ErrorCode::kNotFound, "no user '" + name + "'");
    return **row;
  }
};

UserStore::UserStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UserStore::~UserStore() = default;

const AccountPolicy& UserStore::policy() const {
  return impl_->policy;
}

Result<std::unique_ptr<UserStore>> UserStore::open(RecordStore& records, PasswordCost cost,
                                                   AccountPolicy policy) {
  if (records.mode() != OpenMode::kReadWrite)
    return makeError(ErrorCode::kIoError, "the user accounts need " + records.path() +
                                              " opened read-write (logins record failed attempts)");
  if (policy.minPasswordLength < 1 || policy.maxFailedAttempts < 1 || !(policy.lockoutS >= 0.0))
    return makeError(
        ErrorCode::kInvalidArgument,
        "account policy: min password length and max failed attempts must be >= 1, lockout >= 0 s");
  if (sodium_init() < 0) return makeError(ErrorCode::kInternal, "libsodium failed to initialise");
  if (cost.opsLimit == 0) cost.opsLimit = crypto_pwhash_OPSLIMIT_INTERACTIVE;
  if (cost.memLimitBytes == 0) cost.memLimitBytes = crypto_pwhash_MEMLIMIT_INTERACTIVE;
  if (cost.opsLimit < crypto_pwhash_OPSLIMIT_MIN || cost.memLimitBytes < crypto_pwhash_MEMLIMIT_MIN)
    return makeError(ErrorCode::kInvalidArgument, "password cost below libsodium's minimum");
  auto impl = std::make_unique<Impl>();
  impl->records = &records;
  impl->cost = cost;
  impl->policy = policy;
  const int rc = sqlite3_open_v2(records.path().c_str(), &impl->db,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK)
    return makeError(ErrorCode::kIoError,
                     "cannot open the user accounts in " + records.path() + ": " + sqlite3_errstr(rc));
  sqlite3_busy_timeout(impl->db, 5000);
  {
    unsigned char random[16];
    randombytes_buf(random, sizeof random);
    auto dummy = impl->hash(std::string(reinterpret_cast<const char*>(random), sizeof random));
    if (!dummy) return dummy.error();
    impl->dummyHash = *dummy;
  }
  sqlite3_exec(impl->db, "PRAGMA synchronous = FULL", nullptr, nullptr, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(impl->db, "SELECT count(*) FROM sqlite_master WHERE name = 'users'", -1, &s, nullptr);
  const bool has = sqlite3_step(s) == SQLITE_ROW && sqlite3_column_int(s, 0) == 1;
  sqlite3_finalize(s);
  if (!has)
    return makeError(ErrorCode::kUnsupportedFormat,
                     records.path() + " has no user table (schema older than version 3)");
  return std::unique_ptr<UserStore>(new UserStore(std::move(impl)));
}

Result<bool> UserStore::needsFirstAdmin() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(impl_->db, "SELECT count(*) FROM users", -1, &s, nullptr);
  const int rc = sqlite3_step(s);
  const long long n = rc == SQLITE_ROW ? sqlite3_column_int64(s, 0) : -1;
  sqlite3_finalize(s);
  if (n < 0) return impl_->sqlError("counting users");
  return n == 0;
}

Result<Session> UserStore::createFirstAdmin(const std::string& name, const std::string& password) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto v = validateUserName(name); !v) return v.error();
  if (auto v = validatePassword(impl_->policy, name, password); !v) return v.error();
  auto h = impl_->hash(password);
  if (!h) return h.error();
  const std::string now = utcNowIso();
  // One statement: inserts only while the table is empty, so two first starts cannot both win.
  auto r = impl_->run(
      "INSERT INTO users(name, role, password_hash, created_time, last_login_time) "
      "SELECT ?, 'admin', ?, ?, ? WHERE NOT EXISTS (SELECT 1 FROM users)",
      {name, *h, now, now}, "creating the first admin");
  if (!r) return r.error();
  if (sqlite3_changes(impl_->db) != 1)
    return makeError(ErrorCode::kInvalidArgument,
                     "the first admin exists already; ask an admin to create the account '" + name + "'");
  if (auto a = impl_->audit(name, "user.create_first_admin", "user:" + name, "", "role=admin"); !a)
    return a.error();
  return Session{name, Role::kAdmin, now};
}

Result<Session> UserStore::login(const std::string& name, const std::string& password) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const Error refused = makeError(ErrorCode::kInvalidArgument, "login refused: wrong user name or password");
  auto found = impl_->find(name);
  if (!found) return found.error();
  if (!*found) {
    const int ignored = crypto_pwhash_str_verify(impl_->dummyHash.c_str(), password.data(), password.size());
    static_cast<void>(ignored);
    if (auto a = impl_->audit(name, "login.failed", "user:" + name, "", "unknown user"); !a) return a.error();
    return refused;
  }
  Row row = **found;
  if (!row.info.active) {
    if (auto a = impl_->audit(name, "login.failed", "user:" + name, "", "deactivated"); !a) return a.error();
    return refused;
  }
  if (row.info.locked) {
    if (auto a = impl_->audit(name, "login.failed", "user:" + name, "", "locked"); !a) return a.error();
    return makeError(ErrorCode::kInvalidArgument, "login refused: the account " + name + " is locked until " +
                                                      row.info.lockedUntilUtc +
                                                      " UTC; an admin can unlock it");
  }
  if (crypto_pwhash_str_verify(row.hash.c_str(), password.data(), password.size()) != 0) {
    const int failures = row.info.failedAttempts + 1;
    const bool lockNow = failures >= impl_->policy.maxFailedAttempts;
    const std::string until = lockNow ? utcIsoIn(impl_->policy.lockoutS) : std::string();
    auto u = impl_->run("UPDATE users SET failed_attempts = ?, locked_until = ? WHERE id = ?",
                        {std::to_string(lockNow ? 0 : failures), until, std::to_string(row.id)},
                        "counting a failed login");
    if (!u) return u.error();
    if (auto a = impl_->audit(name, "login.failed", "user:" + name, "", "wrong password"); !a)
      return a.error();
    if (lockNow) {
      if (auto a = impl_->audit(name, "user.locked", "user:" + name, "", "locked until " + until); !a)
        return a.error();
      return makeError(ErrorCode::kInvalidArgument, "login refused: " + std::to_string(failures) +
                                                        " failed attempts; the account " + name +
                                                        " is locked until " + until + " UTC");
    }
    return refused;
  }
  // Rehash when the configured cost changed (e.g. raised after an upgrade).
  std::string newHash = row.hash;
  if (crypto_pwhash_str_needs_rehash(row.hash.c_str(), impl_->cost.opsLimit, impl_->cost.memLimitBytes) !=
      0) {
    auto h = impl_->hash(password);
    if (h) newHash = *h;
  }
  const std::string now = utcNowIso();
  auto u = impl_->run(
      "UPDATE users SET failed_attempts = 0, locked_until = '', last_login_time = ?, password_hash = ? WHERE "
      "id = ?",
      {now, newHash, std::to_string(row.id)}, "recording a login");
  if (!u) return u.error();
  return Session{name, row.info.role, now};
}

Result<void> UserStore::createUser(const Session& admin, const std::string& name, Role role,
                                   const std::string& password) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto p = impl_->requirePermission(admin, Permission::kManageUsers, "create the user " + name); !p)
    return p;
  if (auto v = validateUserName(name); !v) return v;
  if (auto v = validatePassword(impl_->policy, name, password); !v) return v;
  auto existing = impl_->find(name);
  if (!existing) return existing.error();
  if (*existing) return makeError(ErrorCode::kInvalidArgument, "the user '" + name + "' exists already");
  auto h = impl_->hash(password);
  if (!h) return h.error();
  auto r = impl_->run("INSERT INTO users(name, role, password_hash, created_time) VALUES(?,?,?,?)",
                      {name, roleName(role), *h, utcNowIso()}, "creating the user " + name);
  if (!r) return r;
  return impl_->audit(admin.user, "user.create", "user:" + name, "", std::string("role=") + roleName(role));
}

Result<void> UserStore::setRole(const Session& admin, const std::string& name, Role role) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto p = impl_->requirePermission(admin, Permission::kManageUsers, "change the role of " + name); !p)
    return p;
  auto row = impl_->require(name);
  if (!row) return row.error();
  if (row->info.role == Role::kAdmin && role != Role::kAdmin) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(impl_->db, "SELECT count(*) FROM users WHERE role = 'admin' AND active = 1", -1, &s,
                       nullptr);
    const long long admins = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int64(s, 0) : 0;
    sqlite3_finalize(s);
    if (admins <= 1)
      return makeError(ErrorCode::kInvalidArgument,
                       "cannot demote " + name + ": it is the last active admin");
  }
  auto r = impl_->run("UPDATE users SET role = ? WHERE id = ?", {roleName(role), std::to_string(row->id)},
                      "changing the role of " + name);
  if (!r) return r;
  return impl_->audit(admin.user, "user.role", "user:" + name,
                      std::string("role=") + roleName(row->info.role), std::string("role=") + roleName(role));
}

Result<void> UserStore::unlock(const Session& admin, const std::string& name) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto p = impl_->requirePermission(admin, Permission::kManageUsers, "unlock " + name); !p) return p;
  auto row = impl_->require(name);
  if (!row) return row.error();
  auto r = impl_->run("UPDATE users SET failed_attempts = 0, locked_until = '' WHERE id = ?",
                      {std::to_string(row->id)}, "unlocking " + name);
  if (!r) return r;
  return impl_->audit(admin.user, "user.unlock", "user:" + name,
                      row->info.locked ? "locked until " + row->info.lockedUntilUtc : "not locked",
                      "unlocked");
}

Result<void> UserStore::setActive(const Session& admin, const std::string& name, bool active) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto p = impl_->requirePermission(admin, Permission::kManageUsers, "activate or deactivate " + name);
      !p)
    return p;
  auto row = impl_->require(name);
  if (!row) return row.error();
  if (!active && name == admin.user)
    return makeError(ErrorCode::kInvalidArgument, "an admin cannot deactivate their own account");
  auto r = impl_->run("UPDATE users SET active = ? WHERE id = ?",
                      {active ? "1" : "0", std::to_string(row->id)}, "changing the account of " + name);
  if (!r) return r;
  return impl_->audit(admin.user, "user.active", "user:" + name, row->info.active ? "active" : "inactive",
                      active ? "active" : "inactive");
}

Result<void> UserStore::setPassword(const Session& session, const std::string& name,
                                    const std::string& oldPassword, const std::string& newPassword) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!session.valid())
    return makeError(ErrorCode::kPermissionDenied, "permission denied: nobody is logged in");
  auto row = impl_->require(name);
  if (!row) return row.error();
  if (session.user == name) {
    if (crypto_pwhash_str_verify(row->hash.c_str(), oldPassword.data(), oldPassword.size()) != 0) {
      if (auto a =
              impl_->audit(session.user, "user.password.refused", "user:" + name, "", "wrong old password");
          !a)
        return a;
      return makeError(ErrorCode::kInvalidArgument, "the current password of " + name + " is wrong");
    }
  } else if (auto p =
                 impl_->requirePermission(session, Permission::kManageUsers, "set the password of " + name);
             !p) {
    return p;
  }
  if (auto v = validatePassword(impl_->policy, name, newPassword); !v) return v;
  auto h = impl_->hash(newPassword);
  if (!h) return h.error();
  auto r =
      impl_->run("UPDATE users SET password_hash = ?, failed_attempts = 0, locked_until = '' WHERE id = ?",
                 {*h, std::to_string(row->id)}, "setting the password of " + name);
  if (!r) return r;
  return impl_->audit(session.user, "user.password", "user:" + name, "(hidden)", "(changed)");
}

Result<std::vector<UserInfo>> UserStore::listUsers() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(
      impl_->db,
      "SELECT id, name, role, password_hash, active, failed_attempts, locked_until, created_time, "
      "last_login_time FROM users ORDER BY name",
      -1, &s, nullptr);
  std::vector<UserInfo> out;
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) out.push_back(Impl::readRow(s).info);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) return impl_->sqlError("listing users");
  return out;
}

Result<UserInfo> UserStore::user(const std::string& name) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto row = impl_->require(name);
  if (!row) return row.error();
  return row->info;
}

Result<void> UserStore::authorize(const Session& session, Permission permission, const std::string& action) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->requirePermission(session, permission, action);
}

Result<void> UserStore::auditChange(const std::string& user, const std::string& action,
                                    const std::string& object, const std::string& oldValue,
                                    const std::string& newValue) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (user.empty() || action.empty())
    return makeError(ErrorCode::kInvalidArgument, "audit: user and action must not be empty");
  return impl_->audit(user, action, object, oldValue, newValue);
}

}  // namespace specscan::core
