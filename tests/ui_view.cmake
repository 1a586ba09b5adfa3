# GUI tests of ui/views (included from tests/CMakeLists.txt when SPECSCAN_BUILD_UI is on).
specscan_add_test(NAME ui.PartViewLod SOURCES ${CMAKE_CURRENT_LIST_DIR}/ui/tst_part_view_lod.cpp
                  ${CMAKE_CURRENT_LIST_DIR}/ui/ui_test_support.h
                  LIBS specscan_ui specscan_core LABELS ui TIMEOUT 180 XVFB)
specscan_add_test(NAME ui.FigureText SOURCES ${CMAKE_CURRENT_LIST_DIR}/ui/tst_figure_text.cpp
                  LIBS specscan_ui specscan_core LABELS ui)
