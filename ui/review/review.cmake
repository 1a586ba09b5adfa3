# Sources of ui/review (included from ui/CMakeLists.txt).
target_sources(specscan_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/review_page.h ${CMAKE_CURRENT_LIST_DIR}/review_page.cpp
  ${CMAKE_CURRENT_LIST_DIR}/review_job.h ${CMAKE_CURRENT_LIST_DIR}/review_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/defect_image_view.h ${CMAKE_CURRENT_LIST_DIR}/defect_image_view.cpp)
