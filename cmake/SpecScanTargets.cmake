# Shared per-target settings: C++17, warnings (strict option), no global flags.
function(specscan_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                             -Wno-deprecated-copy)
    if(SPECSCAN_STRICT_WARNINGS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

# specscan_add_test(NAME core.MeshLoader SOURCES tst_x.cpp LIBS specscan_core LABELS core [TIMEOUT 60] [XVFB])
# XVFB: the test needs an X display with OpenGL; it runs under its own `xvfb-run -a` so it passes with or
# without a display (and under scripts/test's Xvfb).
function(specscan_add_test)
  cmake_parse_arguments(T "XVFB" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  string(REPLACE "." "_" exe "tst_${T_NAME}")
  add_executable(${exe} ${T_SOURCES})
  specscan_target_defaults(${exe})
  target_link_libraries(${exe} PRIVATE Qt5::Test ${T_LIBS})
  set_target_properties(${exe} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${exe} PRIVATE
    SPECSCAN_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    SPECSCAN_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
  if(T_XVFB)
    find_program(SPECSCAN_XVFB_RUN xvfb-run REQUIRED)
    add_test(NAME ${T_NAME} COMMAND ${SPECSCAN_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${exe}>)
  else()
    add_test(NAME ${T_NAME} COMMAND ${exe})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "SPECSCAN_DATA_DIR=${PROJECT_SOURCE_DIR}/resources/data")
endfunction()
