# GUI tests of ui/history (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
