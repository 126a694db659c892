# tests/: the GoogleTest suites, one executable per module (tests/<module>/), the program's tests
# (tests/cli/), the conformance matrix, the layering checks, the fuzz targets and the
# installed-package example. Every test carries ctest labels (docs/testing.md): its tier,
# `unit` (needs neither the program nor a long simulation), `cli` (runs the program), `slow`,
# `calibration`, `python` or `fuzz`, and its module's name. `ctest -L unit` is the fast tier.
find_package(GTest REQUIRED)
include(GoogleTest)

# wallpush_discover_tests(TARGET [TIER unit|cli|calibration] LABELS l... [CLI filter...]
#                         [SLOW filter...] [TIMEOUT s]): the target's gtest cases as ctest tests.
# The cases of the gtest filters CLI (they run the program) get `cli`, those of SLOW `slow` (and
# TIER unless it is unit), the rest TIER (default `unit`); every case also gets LABELS. The
# filters must not overlap. (gtest_discover_tests passes a property's value on only when it is
# one word, so the label lists are set by an include file of ctest's, after the discovery.)
function(wallpush_discover_tests target)
  cmake_parse_arguments(A "" "TIER;TIMEOUT" "LABELS;CLI;SLOW" ${ARGN})
  if(NOT A_TIER)
    set(A_TIER unit)
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 600)
  endif()
  set(groups "")
  set(taken "")
  if(A_CLI)
    list(APPEND groups cli)
    list(JOIN A_CLI ":" filter_cli)
    set(labels_cli cli ${A_LABELS})
    list(APPEND taken ${A_CLI})
  endif()
  if(A_SLOW)
    list(APPEND groups slow)
    list(JOIN A_SLOW ":" filter_slow)
    set(labels_slow slow ${A_LABELS})
    if(NOT A_TIER STREQUAL "unit")
      list(APPEND labels_slow ${A_TIER})
    endif()
    list(APPEND taken ${A_SLOW})
  endif()
  list(APPEND groups rest)
  if(taken)
    list(JOIN taken ":" f)
    set(filter_rest "-${f}")
  else()
    set(filter_rest "*")
  endif()
  set(labels_rest ${A_TIER} ${A_LABELS})
  set(script "")
  foreach(g IN LISTS groups)
    gtest_discover_tests(${target} TEST_FILTER "${filter_${g}}" TEST_LIST ${target}_${g}_tests DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT ${A_TIMEOUT})
    list(JOIN labels_${g} ";" l)
    string(APPEND script "foreach(t IN LISTS ${target}_${g}_tests)\n"
                         "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${l}\")\n"
                         "endforeach()\n")
  endforeach()
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${labels_file} "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

# The suites' shared helpers (tests/support: scratch folders, files, damaged inputs and, with
# WALLPUSH_EXE, running the program).
set(WALLPUSH_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_subdirectory(core)
add_subdirectory(sliding)
add_subdirectory(sim2d)
add_subdirectory(multibody)
add_subdirectory(spring3d)
add_subdirectory(logs)
add_subdirectory(fit)
add_subdirectory(study)
add_subdirectory(commands)
add_subdirectory(conformance)
add_subdirectory(cli)
add_subdirectory(layers)
add_subdirectory(fuzz)

# The examples (hello_wall: core; hello_spring: sim2d multibody spring3d logs sensors fit study
# modules), built against an installed wallpush (find_package) and run, with this build's
# compiler and flags (a sanitizer build's static libraries need the sanitizer runtime).
add_test(NAME example_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/example
          -DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example-check -P ${CMAKE_CURRENT_SOURCE_DIR}/example/check.cmake)
set_tests_properties(example_find_package PROPERTIES TIMEOUT 600 LABELS "slow;example")
