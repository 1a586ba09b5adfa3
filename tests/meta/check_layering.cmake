# Fails when a module includes a layer above it (see docs/architecture.md, "Who may depend on whom"):
#   core    : no Qt, no VTK, no devices/ui/app headers
#   devices : no Qt Widgets/Gui, no VTK, no ui/app headers
#   ui      : no concrete driver (devices/ur, linescan, strobe, depth, sim), no app headers
# Run: cmake -DSOURCE_DIR=<repo> -P check_layering.cmake
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "SOURCE_DIR not set")
endif()

set(violations "")
function(check_module module regex why)
  file(GLOB_RECURSE files "${SOURCE_DIR}/${module}/*.h" "${SOURCE_DIR}/${module}/*.hpp" "${SOURCE_DIR}/${module}/*.cpp"
       "${SOURCE_DIR}/${module}/*.in")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
    set(n 0)
    foreach(line IN LISTS lines)
      if(line MATCHES "${regex}")
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
        set(violations "${violations}\n  ${rel}: ${line}  (${why})" PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
endfunction()

check_module(core "[<\"](Q[A-Za-z]+|Qt[A-Za-z]*/|vtk[A-Za-z0-9_]*\\.h|devices/|ui/|app/)" "core must not use Qt, VTK or upper layers")
check_module(devices "[<\"](QtWidgets|QtGui|QWidget|QMainWindow|QApplication|QGuiApplication|QPixmap|QImage|vtk[A-Za-z0-9_]*\\.h|ui/|app/)" "devices must not use Qt Widgets/Gui, VTK or upper layers")
check_module(ui "[<\"](devices/(ur|linescan|strobe|depth|sim)/|app/)" "ui must not include a concrete driver or the app")

if(violations)
  message(FATAL_ERROR "Layering violations:${violations}")
endif()
message(STATUS "layering OK")
