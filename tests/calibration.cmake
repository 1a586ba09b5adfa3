# Tests of this area (included from tests/CMakeLists.txt).
specscan_add_test(NAME core.HandEye SOURCES core/tst_hand_eye.cpp LIBS specscan_core LABELS core TIMEOUT 300)
specscan_add_test(NAME core.CameraCalibration SOURCES core/tst_camera_calibration.cpp LIBS specscan_core
                  LABELS core TIMEOUT 300)
specscan_add_test(NAME core.LineCameraMount SOURCES core/tst_line_camera_mount.cpp LIBS specscan_core LABELS core)

specscan_add_test(NAME app.CliCalibrate SOURCES app/tst_cli_calibrate.cpp LIBS specscan_core LABELS app TIMEOUT 300)
target_compile_definitions(tst_app_CliCalibrate PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliCalibrate specscan-cli)
