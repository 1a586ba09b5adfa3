# Sources of ui/history (included from ui/CMakeLists.txt): the History and Statistics pages.
# Qt Charts (Debian libqt5charts5-dev) draws the statistics; it stays PRIVATE (no Charts type in a header).
find_package(Qt5 COMPONENTS Charts REQUIRED)
target_sources(specscan_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/history_page.h ${CMAKE_CURRENT_LIST_DIR}/history_page.cpp
  ${CMAKE_CURRENT_LIST_DIR}/statistics_page.h ${CMAKE_CURRENT_LIST_DIR}/statistics_page.cpp)
target_link_libraries(specscan_ui PRIVATE Qt5::Charts)
