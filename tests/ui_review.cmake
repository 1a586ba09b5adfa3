# GUI tests of ui/review (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
