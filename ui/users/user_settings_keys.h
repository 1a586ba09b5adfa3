// The QSettings keys of the users / settings area (ui/users). The language key is shared with the main
// window and lives in ui/settings_keys.h (settings_keys::kLanguage).
#pragma once

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {
namespace user_settings_keys {

/// QString: "light" or "dark"; missing = light.
inline constexpr char kTheme[] = "ui/theme";
/// QString: the user name last logged in on this PC (pre-filled in the login dialog; never a password).
inline constexpr char kLastUser[] = "users/lastUser";
/// QString: folder of the last recipe opened or saved.
inline constexpr char kLastRecipeDir[] = "files/lastRecipeDir";

}  // namespace user_settings_keys
}  // namespace ui
}  // namespace specscan
