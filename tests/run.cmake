# Tests of the inspection run (included from tests/CMakeLists.txt).
specscan_add_test(NAME devices.ScanRun SOURCES devices/tst_scan_run.cpp LIBS specscan_devices LABELS devices
                  TIMEOUT 300)
specscan_add_test(NAME app.CliScan SOURCES app/tst_cli_scan.cpp LIBS specscan_core LABELS app TIMEOUT 300)
target_compile_definitions(tst_app_CliScan PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliScan specscan-cli)
