# Sources of this module (owned by its module; included from devices/CMakeLists.txt).
target_sources(specscan_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/rtde_protocol.h ${CMAKE_CURRENT_LIST_DIR}/rtde_protocol.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtde_client.h ${CMAKE_CURRENT_LIST_DIR}/rtde_client.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ur_control_script.h ${CMAKE_CURRENT_LIST_DIR}/ur_control_script.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ur_robot.h ${CMAKE_CURRENT_LIST_DIR}/ur_robot.cpp)
