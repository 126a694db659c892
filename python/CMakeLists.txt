# python/: the `wallpush` Python package: the extension wallpush._wallpush (pybind11,
# built against the Debian interpreter /usr/bin/python3) and the pure-Python wallpush/__init__.py,
# laid out in ${CMAKE_CURRENT_BINARY_DIR} (build/python/wallpush/) so that directory is importable.
# At the top of the dependency graph: it binds the core and every registered module.
set(WALLPUSH_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/wallpush)

pybind11_add_module(_wallpush MODULE NO_EXTRAS src/module.cpp src/commands_py.cpp src/convert.cpp src/py_controller.cpp)
target_link_libraries(_wallpush PRIVATE wallpush::commands wallpush::modules wallpush::core)
set_target_properties(_wallpush PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${WALLPUSH_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied next to the extension at build time (edits need a rebuild).
set(WALLPUSH_PYTHON_SOURCES wallpush/__init__.py)
foreach(f IN LISTS WALLPUSH_PYTHON_SOURCES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND WALLPUSH_PYTHON_OUTPUTS ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
add_custom_target(wallpush_python ALL DEPENDS ${WALLPUSH_PYTHON_OUTPUTS} _wallpush)

# `cmake --install build --component python`: the package into the interpreter's site directory
# (an alternative to the .pth file .ci/setup.sh writes, see python/README.md).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE WALLPUSH_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS _wallpush LIBRARY DESTINATION ${WALLPUSH_PYTHON_SITE}/wallpush COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${WALLPUSH_PYTHON_SOURCES} DESTINATION ${WALLPUSH_PYTHON_SITE}/wallpush COMPONENT python EXCLUDE_FROM_ALL)

if(WALLPUSH_BUILD_TESTS)
  # The pytest suite (python/tests), with the build's package first on the path, no __pycache__
  # written into the source tree, and the program it compares with.
  add_test(NAME python_pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES LABELS python
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};WALLPUSH_EXE=$<TARGET_FILE:wallpush>;WALLPUSH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # examples/python/: each script asserts its own outcome; run as a user runs it, into a
  # scratch folder of the build tree.
  foreach(example traversal_controller slip_study identification_round_trip)
    add_test(NAME python_example_${example}
      COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
              ${CMAKE_CURRENT_BINARY_DIR}/examples/${example})
    set_tests_properties(python_example_${example} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
