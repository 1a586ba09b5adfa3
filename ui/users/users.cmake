# Sources of ui/users (included from ui/CMakeLists.txt).
