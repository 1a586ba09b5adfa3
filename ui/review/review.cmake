# Sources of ui/review (included from ui/CMakeLists.txt).
