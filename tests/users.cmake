# Tests of this area (included from tests/CMakeLists.txt): users and roles, the review workflow, history
# statistics and export, the PDF report, `specscan-cli export`.
specscan_add_test(NAME core.Users SOURCES core/tst_users.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.Review SOURCES core/tst_review.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.Statistics SOURCES core/tst_statistics.cpp LIBS specscan_core
                  nlohmann_json::nlohmann_json LABELS core)
specscan_add_test(NAME app.CliExport SOURCES app/tst_cli_export.cpp LIBS specscan_core nlohmann_json::nlohmann_json
                  LABELS app)
target_compile_definitions(tst_app_CliExport PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliExport specscan-cli)
if(SPECSCAN_BUILD_UI)
  specscan_add_test(NAME ui.ReportWriter SOURCES ui/tst_report_writer.cpp LIBS specscan_ui specscan_core LABELS ui)
endif()
