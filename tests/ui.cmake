# GUI tests (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
specscan_add_test(NAME ui.MainWindow SOURCES ui/tst_main_window.cpp LIBS specscan_ui specscan_core LABELS ui
                  TIMEOUT 180 XVFB)
specscan_add_test(NAME ui.PlanStage SOURCES ui/tst_plan_stage.cpp
                  LIBS specscan_ui specscan_devices specscan_core LABELS ui TIMEOUT 240 XVFB)
specscan_add_test(NAME ui.LocaliseScan SOURCES ui/tst_localise_scan.cpp ${PROJECT_SOURCE_DIR}/app/gui/sim_cell.cpp
                  LIBS specscan_ui specscan_devices specscan_core LABELS ui TIMEOUT 300 XVFB)
