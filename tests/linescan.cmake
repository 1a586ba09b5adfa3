# Tests of this area (included from tests/CMakeLists.txt): the Aravis line camera and the cell's devices.
# The tests that start arv-fake-gv-camera-0.8 share the GVCP port on 127.0.0.1: never run them concurrently.
specscan_add_test(NAME devices.AravisLineCamera SOURCES devices/tst_aravis_line_camera.cpp LIBS specscan_devices
                  LABELS devices TIMEOUT 180)
target_compile_definitions(tst_devices_AravisLineCamera PRIVATE
  SPECSCAN_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(devices.AravisLineCamera PROPERTIES RESOURCE_LOCK gige_loopback)

specscan_add_test(NAME app.CliDevices SOURCES app/tst_cli_devices.cpp devices/fake_gardasoft.h
                  devices/fake_gardasoft.cpp devices/fake_ur_controller.h devices/fake_ur_controller.cpp
                  devices/fake_dashboard.h devices/fake_dashboard.cpp LIBS specscan_devices util
                  LABELS app TIMEOUT 180)
target_compile_definitions(tst_app_CliDevices PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>"
  SPECSCAN_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(tst_app_CliDevices specscan-cli)
set_tests_properties(app.CliDevices PROPERTIES RESOURCE_LOCK gige_loopback)

# The Gardasoft RS-232 transport over a pseudo terminal (openpty() from libutil) relayed to the protocol fake.
specscan_add_test(NAME devices.GardasoftSerial SOURCES devices/tst_gardasoft_serial.cpp devices/fake_gardasoft.h
                  devices/fake_gardasoft.cpp LIBS specscan_devices util LABELS devices)

# The device factory: every driver of a cell file, against the protocol fakes, recorded depth data and
# OpenNI2's Dummy device.
specscan_add_test(NAME devices.DeviceFactory SOURCES devices/tst_device_factory.cpp
                  devices/fake_gardasoft.h devices/fake_gardasoft.cpp
                  devices/fake_ur_controller.h devices/fake_ur_controller.cpp
                  devices/fake_dashboard.h devices/fake_dashboard.cpp
                  LIBS specscan_devices util LABELS devices TIMEOUT 120)
