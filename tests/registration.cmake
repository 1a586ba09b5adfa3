# Tests of this area (included from tests/CMakeLists.txt).
specscan_add_test(NAME core.DepthIo SOURCES core/tst_depth_io.cpp LIBS specscan_core Qt5::Gui LABELS core)
specscan_add_test(NAME core.Registration SOURCES core/tst_registration.cpp
                  LIBS specscan_core specscan_devices LABELS core TIMEOUT 300)
specscan_add_test(NAME core.RegistrationRealData SOURCES core/tst_registration_real.cpp
                  LIBS specscan_core LABELS core TIMEOUT 300)
target_include_directories(tst_core_RegistrationRealData SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tst_core_RegistrationRealData PRIVATE ${PCL_LIBRARIES} ${OpenCV_LIBS})
specscan_add_test(NAME app.CliLocalise SOURCES app/tst_cli_localise.cpp LIBS specscan_core LABELS app TIMEOUT 600)
target_compile_definitions(tst_app_CliLocalise PRIVATE SPECSCAN_CLI_PATH="$<TARGET_FILE:specscan-cli>")
add_dependencies(tst_app_CliLocalise specscan-cli)
