# Tests of core/planning in their own list (included from tests/CMakeLists.txt).
