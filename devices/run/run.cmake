# The inspection run (owned by devices/run; included from devices/CMakeLists.txt).
target_sources(specscan_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/scan_run.h
  ${CMAKE_CURRENT_LIST_DIR}/scan_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_cell.h
  ${CMAKE_CURRENT_LIST_DIR}/sim_cell.cpp
)
# Pass images are stored as PNG (OpenCV imgcodecs, used in scan_run.cpp only).
target_include_directories(specscan_devices SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(specscan_devices PRIVATE ${OpenCV_LIBS})
