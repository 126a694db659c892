# tests/example/check.cmake: installs the built wallpush into a scratch prefix, builds the
# examples against it with find_package(wallpush) and runs them, then checks that an unknown
# component fails with its message. Script mode (cmake -P). CXX_COMPILER and CXX_FLAGS: the
# build's compiler and flags (sanitizer builds); SCENARIOS: the shipped scenarios folder.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR};-B;${WORK_DIR}/build;-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release;-DCMAKE_CXX_COMPILER=${CXX_COMPILER};-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/build"
    "${WORK_DIR}/build/hello_wall"
    "${WORK_DIR}/build/hello_spring;${SCENARIOS}/spring-step-response.yaml;duration=3")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
  if(step MATCHES "^${WORK_DIR}/build/hello_")
    message(STATUS "${out}")
  endif()
endforeach()

file(WRITE ${WORK_DIR}/unknown/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)\n"
  "project(unknown LANGUAGES NONE)\nfind_package(wallpush REQUIRED COMPONENTS sim2d nosuch)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/unknown -B ${WORK_DIR}/unknown/build
  -DCMAKE_PREFIX_PATH=${prefix} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "wallpush has no component \"nosuch\"")
  message(FATAL_ERROR "an unknown component did not fail with its message (${rc}):\n${out}\n${err}")
endif()
