# specscan_core: algorithms and data, C++17. No Qt, no VTK (they are not on its include path).
add_library(specscan_core STATIC
  common/result.h common/result.cpp
  common/job_context.h common/job_context.cpp
  common/log.h common/log.cpp
  common/paths.h common/paths.cpp
  mesh/mesh.h mesh/mesh.cpp
  mesh/mesh_stats.h mesh/mesh_stats.cpp
  mesh/mesh_cleaner.h mesh/mesh_cleaner.cpp
  mesh/mesh_loader.h mesh/mesh_loader.cpp
  mesh/assimp_reader.h mesh/assimp_reader.cpp
  mesh/stl_probe.h mesh/stl_probe.cpp
  mesh/cad_reader.h mesh/cad_reader.cpp
  mesh/demo_parts.h mesh/demo_parts.cpp
  version.h ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
specscan_target_defaults(specscan_core)
target_include_directories(specscan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(specscan_core SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(specscan_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE assimp::assimp embree TKernel TKMath TKBRep TKG3d TKMesh TKTopAlgo TKXSBase TKSTEP TKIGES TKShHealing)
target_compile_definitions(specscan_core PRIVATE
  SPECSCAN_SOURCE_DATA_DIR="${SPECSCAN_SOURCE_DATA_DIR}"
  SPECSCAN_INSTALL_DATA_DIR="${SPECSCAN_INSTALL_DATA_DIR}")
