# Sources of this module (owned by its module; included from devices/CMakeLists.txt).
target_sources(specscan_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/file_depth_camera.h
  ${CMAKE_CURRENT_LIST_DIR}/file_depth_camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/openni2_depth_camera.h
  ${CMAKE_CURRENT_LIST_DIR}/openni2_depth_camera.cpp
)
# OpenNI2 (Debian libopenni2-dev): headers in /usr/include/openni2, library OpenNI2.
pkg_check_modules(OPENNI2 IMPORTED_TARGET libopenni2)
if(OPENNI2_FOUND)
  target_link_libraries(specscan_devices PRIVATE PkgConfig::OPENNI2)
else()
  find_path(OPENNI2_INCLUDE_DIR OpenNI.h PATH_SUFFIXES openni2 REQUIRED)
  find_library(OPENNI2_LIBRARY OpenNI2 REQUIRED)
  target_include_directories(specscan_devices SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIR})
  target_link_libraries(specscan_devices PRIVATE ${OPENNI2_LIBRARY})
endif()
