# Sources of this module (owned by its module; included from core/CMakeLists.txt).
target_sources(specscan_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/reachability.h
  ${CMAKE_CURRENT_LIST_DIR}/reachability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pass_variants.h
  ${CMAKE_CURRENT_LIST_DIR}/pass_variants.cpp
)
