# Further sources of core/inspection (included from core/CMakeLists.txt).
