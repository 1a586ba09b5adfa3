# specscan_devices: device interfaces, drivers and simulators. Depends on core; no Qt Widgets/Gui, no VTK.
add_library(specscan_devices STATIC
  device.h device.cpp
  robot.h robot.cpp
  line_scan_camera.h line_scan_camera.cpp
  strobe.h strobe.cpp
  depth_camera.h depth_camera.cpp
  sim/sim_robot.h sim/sim_robot.cpp
  sim/sim_line_camera.h sim/sim_line_camera.cpp
  sim/sim_strobe.h sim/sim_strobe.cpp
  sim/sim_depth_camera.h sim/sim_depth_camera.cpp
  strobe/gardasoft_strobe.h strobe/gardasoft_strobe.cpp
  strobe/gardasoft_protocol.h strobe/gardasoft_protocol.cpp
  ur/dashboard_client.h ur/dashboard_client.cpp
  ur/dashboard_protocol.h ur/dashboard_protocol.cpp
  net/tcp_socket.h net/tcp_socket.cpp
)
specscan_target_defaults(specscan_devices)
target_link_libraries(specscan_devices PUBLIC specscan_core PRIVATE nlohmann_json::nlohmann_json)
# Drivers and the scan run, whose source lists live beside them (one owner each).
foreach(module ur linescan depth run)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/${module}.cmake)
endforeach()
