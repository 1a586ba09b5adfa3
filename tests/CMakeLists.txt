# One executable per unit; ctest names <module>.<Unit>; labels core/devices/ui/meta/hw.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-output)

specscan_add_test(NAME core.Result SOURCES core/tst_result.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.MeshLoader SOURCES core/tst_mesh_loader.cpp core/mesh_fixtures.h core/mesh_fixtures.cpp
                  LIBS specscan_core LABELS core TIMEOUT 300)
specscan_add_test(NAME core.MeshStats SOURCES core/tst_mesh_stats.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.DemoParts SOURCES core/tst_demo_parts.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.CadReader SOURCES core/tst_cad_reader.cpp
                  LIBS specscan_core TKernel TKMath TKBRep TKPrim TKTopAlgo TKXSBase TKSTEP TKIGES LABELS core)
target_include_directories(tst_core_CadReader SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
specscan_add_test(NAME core.SurfaceSampler SOURCES core/tst_surface_sampler.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.RayCaster SOURCES core/tst_ray_caster.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.ExteriorFilter SOURCES core/tst_exterior_filter.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.Optics SOURCES core/tst_optics.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.PatchPlanner SOURCES core/tst_patch_planner.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.TourPlanner SOURCES core/tst_tour_planner.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.PlanExport SOURCES core/tst_plan_export.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.ScanPlan SOURCES core/tst_scan_plan.cpp LIBS specscan_core LABELS core TIMEOUT 300)
specscan_add_test(NAME core.RegionSegmenter SOURCES core/tst_region_segmenter.cpp LIBS specscan_core LABELS core
                  TIMEOUT 300)
specscan_add_test(NAME core.DefectDetector SOURCES core/tst_defect_detector.cpp LIBS specscan_core LABELS core)
# A region of a simulated scan (mouse pass 393 at seed 22, crop around the crossing) as the camera gave it.
target_compile_definitions(tst_core_DefectDetector PRIVATE
  SPECSCAN_DETECTOR_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/core/data")
specscan_add_test(NAME core.StreamingDetector SOURCES core/tst_streaming_detector.cpp LIBS specscan_core LABELS core)
# The same crops of simulated scans, streamed in tiles.
target_compile_definitions(tst_core_StreamingDetector PRIVATE
  SPECSCAN_DETECTOR_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/core/data")
specscan_add_test(NAME core.GroundTruth SOURCES core/tst_ground_truth.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.Evaluation SOURCES core/tst_evaluation.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.DefectMapping SOURCES core/tst_defect_mapping.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.UrKinematics SOURCES core/tst_ur_kinematics.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.CellDescription SOURCES core/tst_cell_description.cpp LIBS specscan_core nlohmann_json::nlohmann_json
                  LABELS core)
specscan_add_test(NAME core.PartDefects SOURCES core/tst_part_defects.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME devices.SimRobot SOURCES devices/tst_sim_robot.cpp LIBS specscan_devices LABELS devices)
specscan_add_test(NAME devices.SimLineCamera SOURCES devices/tst_sim_line_camera.cpp LIBS specscan_devices
                  LABELS devices TIMEOUT 300)
specscan_add_test(NAME devices.SimDepthCamera SOURCES devices/tst_sim_depth_camera.cpp LIBS specscan_devices
                  LABELS devices)
specscan_add_test(NAME devices.GardasoftStrobe SOURCES devices/tst_gardasoft_strobe.cpp devices/fake_gardasoft.h
                  devices/fake_gardasoft.cpp LIBS specscan_devices LABELS devices)
specscan_add_test(NAME devices.DashboardClient SOURCES devices/tst_dashboard_client.cpp devices/fake_dashboard.h
                  devices/fake_dashboard.cpp LIBS specscan_devices LABELS devices)

# The command-line tool as a user runs it: exit codes and output.
specscan_add_test(NAME app.CliInfo SOURCES app/tst_cli_info.cpp
                  LIBS specscan_core TKernel TKMath TKBRep TKPrim TKTopAlgo TKXSBase TKSTEP TKIGES LABELS app)
target_include_directories(tst_app_CliInfo SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(tst_app_CliInfo PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliInfo specscan-cli)

specscan_add_test(NAME app.CliPlan SOURCES app/tst_cli_plan.cpp LIBS specscan_core LABELS app TIMEOUT 900)
target_compile_definitions(tst_app_CliPlan PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliPlan specscan-cli)

specscan_add_test(NAME app.CliDetect SOURCES app/tst_cli_detect.cpp LIBS specscan_core Qt5::Gui LABELS app TIMEOUT 300)
target_compile_definitions(tst_app_CliDetect PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliDetect specscan-cli)

if(SPECSCAN_BUILD_UI)
  foreach(area ui ui_review ui_history ui_users ui_view)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endforeach()
endif()

# Areas whose test lists live in their own file (one owner each).
foreach(area registration calibration records run ur linescan depth reachability fuzz users planning detection)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
endforeach()

# Layering: a module must not include a layer above it (house style).
add_test(NAME meta.Layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering.cmake)
set_tests_properties(meta.Layering PROPERTIES LABELS meta TIMEOUT 60)
