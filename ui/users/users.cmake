# Sources of ui/users (included from ui/CMakeLists.txt): log in, first admin, users, settings (language,
# theme), the help browser and the recipe file actions.
target_sources(specscan_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/user_settings_keys.h
  ${CMAKE_CURRENT_LIST_DIR}/access_control.h ${CMAKE_CURRENT_LIST_DIR}/access_control.cpp
  ${CMAKE_CURRENT_LIST_DIR}/login_dialog.h ${CMAKE_CURRENT_LIST_DIR}/login_dialog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/first_admin_dialog.h ${CMAKE_CURRENT_LIST_DIR}/first_admin_dialog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/users_dialog.h ${CMAKE_CURRENT_LIST_DIR}/users_dialog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/theme.h ${CMAKE_CURRENT_LIST_DIR}/theme.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings_dialog.h ${CMAKE_CURRENT_LIST_DIR}/settings_dialog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/help_browser.h ${CMAKE_CURRENT_LIST_DIR}/help_browser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recipe_actions.h ${CMAKE_CURRENT_LIST_DIR}/recipe_actions.cpp
  # The user guide compiled in, so Help works without an installed or source copy.
  ${CMAKE_CURRENT_LIST_DIR}/help.qrc
)
# Where HelpBrowser looks for the guide before the compiled-in copy: the installed file (relative to the
# executable's ../) and this source tree.
target_compile_definitions(specscan_ui PRIVATE
  SPECSCAN_INSTALLED_USER_GUIDE="${CMAKE_INSTALL_DATADIR}/doc/specscan/user-guide.md"
  SPECSCAN_SOURCE_USER_GUIDE="${PROJECT_SOURCE_DIR}/docs/user-guide.md")
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/specscan)
