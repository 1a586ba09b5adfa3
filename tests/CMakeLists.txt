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

# The command-line tool as a user runs it: exit codes and output.
specscan_add_test(NAME app.CliInfo SOURCES app/tst_cli_info.cpp
                  LIBS specscan_core TKernel TKMath TKBRep TKPrim TKTopAlgo TKXSBase TKSTEP TKIGES LABELS app)
target_include_directories(tst_app_CliInfo SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(tst_app_CliInfo PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliInfo specscan-cli)

if(SPECSCAN_BUILD_UI)
  specscan_add_test(NAME ui.MainWindow SOURCES ui/tst_main_window.cpp LIBS specscan_ui specscan_core LABELS ui
                    TIMEOUT 180 XVFB)
endif()

# Layering: a module must not include a layer above it (house style).
add_test(NAME meta.Layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/meta/check_layering.cmake)
set_tests_properties(meta.Layering PROPERTIES LABELS meta TIMEOUT 60)
