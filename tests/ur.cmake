# Tests of this area (included from tests/CMakeLists.txt).
specscan_add_test(NAME devices.RtdeProtocol SOURCES devices/tst_rtde_protocol.cpp LIBS specscan_devices
                  LABELS devices)
specscan_add_test(NAME devices.UrRobot SOURCES devices/tst_ur_robot.cpp devices/fake_ur_controller.h
                  devices/fake_ur_controller.cpp devices/fake_dashboard.h devices/fake_dashboard.cpp
                  LIBS specscan_devices LABELS devices)
