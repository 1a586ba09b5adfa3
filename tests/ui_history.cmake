# GUI tests of ui/history (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
# The test inspects the statistics charts' series, so it includes Qt Charts itself.
find_package(Qt5 COMPONENTS Charts REQUIRED)
specscan_add_test(NAME ui.HistoryPage SOURCES ui/tst_history_page.cpp LIBS specscan_ui specscan_core Qt5::Charts
                  LABELS ui TIMEOUT 180 XVFB)
