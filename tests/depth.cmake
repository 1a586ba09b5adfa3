# Tests of this area (included from tests/CMakeLists.txt).
specscan_add_test(NAME devices.FileDepthCamera SOURCES devices/tst_file_depth_camera.cpp LIBS specscan_devices
                  LABELS devices)
specscan_add_test(NAME devices.OpenNI2DepthCamera SOURCES devices/tst_openni2_depth_camera.cpp
                  LIBS specscan_devices LABELS devices)
