# Further sources of core/planning (included from core/CMakeLists.txt).
