# libFuzzer targets for the device protocol parsers (label fuzz). The project builds with gcc; libFuzzer needs
# clang, so the fuzzers are compiled by clang++ directly from the few protocol sources they need, and only when
# clang++ is found. They are not part of `all`: the test fuzz.Build builds them, fuzz.Rtde / fuzz.Dashboard run
# each for a bounded time from the seed corpus in tests/fuzz/corpus (new inputs go to the build tree, crash
# artifacts to <build>/fuzz/artifacts).
find_program(SPECSCAN_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT SPECSCAN_CLANGXX)
  message(STATUS "clang++ not found: fuzz tests not registered")
  return()
endif()

set(SPECSCAN_FUZZ_DIR ${PROJECT_BINARY_DIR}/fuzz)
get_target_property(_specscan_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_specscan_fuzz_flags -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -I${PROJECT_SOURCE_DIR})
foreach(dir IN LISTS _specscan_eigen_include)
  list(APPEND _specscan_fuzz_flags -isystem ${dir})
endforeach()

# specscan_add_fuzzer(<name> <ctest name> <corpus folder> <sources...>)
function(specscan_add_fuzzer name test corpus)
  set(sources ${ARGN})
  set(exe ${SPECSCAN_FUZZ_DIR}/${name})
  add_custom_command(OUTPUT ${exe}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${SPECSCAN_FUZZ_DIR}
                     COMMAND ${SPECSCAN_CLANGXX} ${_specscan_fuzz_flags} ${sources} -o ${exe}
                     DEPENDS ${sources}
                     COMMENT "Building fuzzer ${name} with clang++"
                     COMMAND_EXPAND_LISTS VERBATIM)
  add_custom_target(${name} DEPENDS ${exe})
  set(work ${SPECSCAN_FUZZ_DIR}/corpus-${corpus})
  add_test(NAME ${test}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   ${exe} -max_total_time=20 -rss_limit_mb=1024 -print_final_stats=1
                   -artifact_prefix=${SPECSCAN_FUZZ_DIR}/artifacts/ ${work}
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${corpus})
  set_tests_properties(${test} PROPERTIES LABELS fuzz TIMEOUT 120 FIXTURES_REQUIRED specscan_fuzzers)
  set_property(GLOBAL APPEND PROPERTY SPECSCAN_FUZZ_TARGETS ${name})
  set_property(GLOBAL APPEND PROPERTY SPECSCAN_FUZZ_WORKDIRS ${work})
endfunction()

set(_ur ${PROJECT_SOURCE_DIR}/devices/ur)
specscan_add_fuzzer(fuzz_rtde_parser fuzz.Rtde rtde ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rtde_parser.cpp
                    ${_ur}/rtde_protocol.cpp ${PROJECT_SOURCE_DIR}/core/common/result.cpp)
specscan_add_fuzzer(fuzz_dashboard_parser fuzz.Dashboard dashboard
                    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_dashboard_parser.cpp ${_ur}/dashboard_protocol.cpp
                    ${PROJECT_SOURCE_DIR}/devices/robot.cpp ${PROJECT_SOURCE_DIR}/core/common/result.cpp)

get_property(_specscan_fuzz_targets GLOBAL PROPERTY SPECSCAN_FUZZ_TARGETS)
get_property(_specscan_fuzz_workdirs GLOBAL PROPERTY SPECSCAN_FUZZ_WORKDIRS)
add_test(NAME fuzz.Build COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${_specscan_fuzz_targets})
set_tests_properties(fuzz.Build PROPERTIES LABELS fuzz TIMEOUT 600 FIXTURES_SETUP specscan_fuzzers)
foreach(dir IN LISTS _specscan_fuzz_workdirs)
  file(MAKE_DIRECTORY ${dir})
endforeach()
file(MAKE_DIRECTORY ${SPECSCAN_FUZZ_DIR}/artifacts)
