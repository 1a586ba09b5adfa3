# Sources of this module (included from core/CMakeLists.txt). Argon2id password hashes: libsodium
# (Debian libsodium-dev); the accounts live in the records database (SQLite).
target_sources(specscan_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/user_store.h ${CMAKE_CURRENT_LIST_DIR}/user_store.cpp)
if(NOT TARGET PkgConfig::SODIUM)
  pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
endif()
target_link_libraries(specscan_core PRIVATE SQLite::SQLite3 PkgConfig::SODIUM)
