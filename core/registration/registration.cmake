# Sources of this module (owned by its module; included from core/CMakeLists.txt).
target_sources(specscan_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/depth_io.h
  ${CMAKE_CURRENT_LIST_DIR}/depth_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/part_localiser.h
  ${CMAKE_CURRENT_LIST_DIR}/part_localiser.cpp
)
