// The action-level permission check the docks call before they carry out a setup or run action, so the
// rule holds where the action happens and not only where a button is hidden. The window supplies one that
// asks the user store (AccessControl::require, which audits refusals); an empty check allows everything
// (a window without accounts, as in unit tests of one dock).
#pragma once

#include <QString>
#include <functional>

#include "core/common/result.h"
#include "core/users/user_store.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Ok when the logged-in user may do `action` (a short text for the audit log, e.g. "start scan of S-1");
/// otherwise the refusal, whose message says who may not do what. Called on the GUI thread.
using AccessCheck = std::function<core::Result<void>(core::Permission permission, const QString& action)>;

/// Runs `check` if set; ok when it is empty.
inline core::Result<void> checkAccess(const AccessCheck& check, core::Permission permission,
                                      const QString& action) {
  if (!check) return core::Result<void>();
  return check(permission, action);
}

}  // namespace ui
}  // namespace specscan
