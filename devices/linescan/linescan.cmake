# Sources of this module (owned by its module; included from devices/CMakeLists.txt).
# GigE Vision line-scan camera on Aravis 0.8 (Aravis/GLib only in the .cpp files), and the factory that builds
# a cell's devices from its cell file, and the Gardasoft RS-232 transport (POSIX termios) the factory uses.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET GLOBAL aravis-0.8)
target_sources(specscan_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/aravis_line_camera.h
  ${CMAKE_CURRENT_LIST_DIR}/aravis_line_camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/device_factory.h
  ${CMAKE_CURRENT_LIST_DIR}/device_factory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../strobe/gardasoft_serial_transport.h
  ${CMAKE_CURRENT_LIST_DIR}/../strobe/gardasoft_serial_transport.cpp
)
target_link_libraries(specscan_devices PRIVATE PkgConfig::ARAVIS)
