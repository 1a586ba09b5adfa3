# GUI tests of ui/users (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
