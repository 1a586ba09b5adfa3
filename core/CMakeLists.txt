# specscan_core: algorithms and data, C++17. No Qt, no VTK (they are not on its include path).
add_library(specscan_core STATIC
  common/result.h common/result.cpp
  common/job_context.h common/job_context.cpp
  common/log.h common/log.cpp
  common/motion_profile.h
  geometry/voxel_key.h
  common/paths.h common/paths.cpp
  mesh/mesh.h mesh/mesh.cpp
  mesh/mesh_stats.h mesh/mesh_stats.cpp
  mesh/mesh_cleaner.h mesh/mesh_cleaner.cpp
  mesh/mesh_loader.h mesh/mesh_loader.cpp
  mesh/assimp_reader.h mesh/assimp_reader.cpp
  mesh/stl_probe.h mesh/stl_probe.cpp
  mesh/cad_reader.h mesh/cad_reader.cpp
  mesh/demo_parts.h mesh/demo_parts.cpp
  geometry/ray_caster.h geometry/ray_caster.cpp
  planning/surface_sampler.h planning/surface_sampler.cpp
  planning/exterior_filter.h planning/exterior_filter.cpp
  planning/region_segmenter.h planning/region_segmenter.cpp
  planning/optics.h planning/optics.cpp
  planning/patch_planner.h planning/patch_planner.cpp
  planning/tour_planner.h planning/tour_planner.cpp
  planning/plan_export.h planning/plan_export.cpp
  planning/normal_estimator.h planning/normal_estimator.cpp
  planning/coverage.h planning/coverage.cpp
  planning/scan_plan.h planning/scan_plan.cpp
  inspection/image.h inspection/image.cpp
  inspection/defect_detector.h inspection/defect_detector.cpp
  inspection/streaming_detector.h inspection/streaming_detector.cpp
  inspection/ground_truth.h inspection/ground_truth.cpp
  inspection/evaluation.h inspection/evaluation.cpp
  inspection/defect_mapping.h inspection/defect_mapping.cpp
  kinematics/ur_kinematics.h kinematics/ur_kinematics.cpp
  cell/cell_description.h cell/cell_description.cpp
  simulation/part_defects.h simulation/part_defects.cpp
  version.h ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
# Modules whose source lists live beside them (one owner each).
foreach(module registration calibration records kinematics users planning inspection)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/${module}.cmake)
endforeach()
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
specscan_target_defaults(specscan_core)
target_include_directories(specscan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(specscan_core SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR} ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(specscan_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE assimp::assimp embree ${PCL_LIBRARIES} ${OpenCV_LIBS} nlohmann_json::nlohmann_json TKernel TKMath TKBRep TKG3d TKMesh TKTopAlgo TKXSBase TKSTEP TKIGES TKShHealing)
target_compile_definitions(specscan_core PRIVATE
  SPECSCAN_SOURCE_DATA_DIR="${SPECSCAN_SOURCE_DATA_DIR}"
  SPECSCAN_INSTALL_DATA_DIR="${SPECSCAN_INSTALL_DATA_DIR}")
