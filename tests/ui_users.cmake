# GUI tests of ui/users (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
specscan_add_test(NAME ui.Users SOURCES ui/tst_users_ui.cpp LIBS specscan_ui specscan_core LABELS ui TIMEOUT 180
                  XVFB)
