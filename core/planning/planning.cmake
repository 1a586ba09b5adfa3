# Further sources of core/planning (included from core/CMakeLists.txt).
target_sources(specscan_core PRIVATE ${CMAKE_CURRENT_LIST_DIR}/gap_fill.h ${CMAKE_CURRENT_LIST_DIR}/gap_fill.cpp
                                    ${CMAKE_CURRENT_LIST_DIR}/point_grid.h
                                    ${CMAKE_CURRENT_LIST_DIR}/parallel_chunks.h
                                    ${CMAKE_CURRENT_LIST_DIR}/pass_grid.h ${CMAKE_CURRENT_LIST_DIR}/pass_grid.cpp
                                    ${CMAKE_CURRENT_LIST_DIR}/surface_coverage.h
                                    ${CMAKE_CURRENT_LIST_DIR}/surface_coverage.cpp)
