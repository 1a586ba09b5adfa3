# Sources of ui/history (included from ui/CMakeLists.txt).
