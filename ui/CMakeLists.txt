# specscan_ui: Qt Widgets + VTK. The only module that includes VTK; VTK stays PRIVATE (no VTK in public headers).
add_library(specscan_ui STATIC
  settings_keys.h
  main/app_translations.h main/app_translations.cpp
  main/main_window.h main/main_window.cpp main/main_window_records.cpp
  main/log_dock.h main/log_dock.cpp
  main/part_info_dock.h main/part_info_dock.cpp
  main/about_dialog.h main/about_dialog.cpp
  main/recent_files.h main/recent_files.cpp
  main/mesh_load_job.h main/mesh_load_job.cpp
  main/error_text.h main/error_text.cpp
  views/part_view.h views/part_view.cpp
  cell/cell_status.h cell/cell_status.cpp
  cell/cell_header.h cell/cell_header.cpp
  cell/devices_dock.h cell/devices_dock.cpp
  plan/plan_job.h plan/plan_job.cpp
  plan/plan_dock.h plan/plan_dock.cpp
  plan/path_preview.h plan/path_preview.cpp
  common/post_channel.h common/access_check.h common/local_time.h common/local_time.cpp
  common/figure_text.h common/figure_text.cpp
  localise/localise_job.h localise/localise_job.cpp
  localise/localise_dock.h localise/localise_dock.cpp
  scan/tapped_line_camera.h scan/tapped_line_camera.cpp
  scan/scan_controller.h scan/scan_controller.cpp
  scan/line_image_view.h scan/line_image_view.cpp
  scan/scan_dock.h scan/scan_dock.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
specscan_target_defaults(specscan_ui)
set_target_properties(specscan_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(specscan_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(specscan_ui
  PUBLIC specscan_core specscan_devices Qt5::Core Qt5::Gui Qt5::Widgets
  PRIVATE Qt5::Concurrent ${VTK_LIBRARIES})
# Registers the OpenGL2 / FreeType object factories for the VTK modules this library uses.
vtk_module_autoinit(TARGETS specscan_ui MODULES ${VTK_LIBRARIES})
# Areas whose source lists live beside them (one owner each).
foreach(area reports review history users)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}/${area}.cmake)
endforeach()
# Where the translations target writes its .qm files, searched before the installed location.
target_compile_definitions(specscan_ui PRIVATE
  SPECSCAN_BUILD_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/translations"
  SPECSCAN_INSTALL_TRANSLATIONS_SUBDIR="${CMAKE_INSTALL_DATADIR}/specscan/translations")
# Anything that links the UI (the app, the UI test) gets compiled translations next to it.
add_dependencies(specscan_ui specscan_translations)

install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/specscan.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/specscan_48.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/48x48/apps RENAME specscan.png)
install(FILES ${PROJECT_SOURCE_DIR}/resources/specscan.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
