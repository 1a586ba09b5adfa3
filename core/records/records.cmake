# Sources of this module (owned by its module; included from core/CMakeLists.txt).
target_sources(specscan_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/record_store.h ${CMAKE_CURRENT_LIST_DIR}/record_store.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recipe.h ${CMAKE_CURRENT_LIST_DIR}/recipe.cpp
  ${CMAKE_CURRENT_LIST_DIR}/review.h ${CMAKE_CURRENT_LIST_DIR}/review.cpp
  ${CMAKE_CURRENT_LIST_DIR}/statistics.h ${CMAKE_CURRENT_LIST_DIR}/statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/export.h ${CMAKE_CURRENT_LIST_DIR}/export.cpp)
# SHA-256 of images and recipes: libsodium (Debian libsodium-dev).
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(specscan_core PRIVATE SQLite::SQLite3 PkgConfig::SODIUM)
