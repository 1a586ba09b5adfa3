# Tests of core/detection in their own list (included from tests/CMakeLists.txt).
