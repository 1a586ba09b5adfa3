cmake_minimum_required(VERSION 3.22)
project(SpecScan VERSION 0.1.0 DESCRIPTION "Robotic line-scan inspection of specular free-form parts" LANGUAGES C CXX)

option(SPECSCAN_STRICT_WARNINGS "Treat compiler warnings as errors" OFF)
option(SPECSCAN_BUILD_UI "Build the Qt/VTK GUI (specscan_ui, specscan)" ON)
option(SPECSCAN_BUILD_TESTS "Build the test suite" ON)
option(SPECSCAN_HW_TESTS "Register tests that need real hardware (label hw)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(SpecScanTargets)

find_program(SPECSCAN_CCACHE ccache)
if(SPECSCAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${SPECSCAN_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SPECSCAN_CCACHE}")
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency is a Debian 12 package installed by scripts/setup; nothing is downloaded here.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree features segmentation sample_consensus filters
             registration surface io)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(PkgConfig REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
             Visualization ApplicationFramework DataExchange)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Concurrent Test SerialPort)
if(SPECSCAN_BUILD_UI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Gui Widgets LinguistTools)
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore FiltersSources RenderingCore
               RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle InteractionWidgets
               GUISupportQt IOImage)
endif()

# Where the product's data (shipped parts) lives in the source tree and once installed.
set(SPECSCAN_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources/data")
set(SPECSCAN_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/specscan")

add_subdirectory(core)
add_subdirectory(devices)
if(SPECSCAN_BUILD_UI)
  add_subdirectory(translations)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(SPECSCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY resources/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/specscan)
