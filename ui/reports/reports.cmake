# Sources of the report writer (included from ui/CMakeLists.txt).
target_sources(specscan_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/report_writer.h ${CMAKE_CURRENT_LIST_DIR}/report_writer.cpp)
