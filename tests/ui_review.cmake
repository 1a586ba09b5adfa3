# GUI tests of ui/review (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
specscan_add_test(NAME ui.ReviewPage SOURCES ui/tst_review_page.cpp
                  LIBS specscan_ui specscan_devices specscan_core LABELS ui TIMEOUT 180 XVFB)
