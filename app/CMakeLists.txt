# Composition root: the two executables.
add_executable(specscan-cli
  cli/specscan_cli_main.cpp
  cli/cli_info.h cli/cli_info.cpp
  cli/cli_common.h cli/cli_common.cpp
  cli/cli_plan.h cli/cli_plan.cpp
  cli/cli_bench.h cli/cli_bench.cpp
  cli/cli_detect.h cli/cli_detect.cpp
  cli/cli_bench_detection.h cli/cli_bench_detection.cpp
  cli/cli_bench_sim.h cli/cli_bench_sim.cpp
)
foreach(command localise calibrate scan devices export)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli/${command}.cmake)
endforeach()
specscan_target_defaults(specscan-cli)
target_link_libraries(specscan-cli PRIVATE specscan_core specscan_devices Qt5::Core)
install(TARGETS specscan-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SPECSCAN_BUILD_UI)
  # --- GUI executable (owned by the UI work; keep edits inside this block) ---
  add_executable(specscan
    gui/specscan_main.cpp
    gui/sim_cell.h gui/sim_cell.cpp
  )
  specscan_target_defaults(specscan)
  set_target_properties(specscan PROPERTIES AUTOMOC ON AUTORCC ON)
  target_link_libraries(specscan PRIVATE specscan_ui specscan_devices specscan_core Qt5::Widgets)
  add_dependencies(specscan specscan_translations)
  install(TARGETS specscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # --- end GUI block ---
endif()
