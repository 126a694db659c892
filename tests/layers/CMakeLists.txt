# tests/layers/: the layering checks (check_layers.py, tier `unit`): every #include points down the
# module table, no plant's name or output is looked up in the core or in study, and
# ARCHITECTURE.md's module table is the CMake targets' link lists.
# The Debian interpreter the top CMakeLists names (Python_EXECUTABLE); the script needs only
# the standard library.
foreach(check includes names architecture)
  add_test(NAME layers_${check} COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${check}
    ${PROJECT_SOURCE_DIR})
  set_tests_properties(layers_${check} PROPERTIES LABELS "unit;layers" TIMEOUT 60)
endforeach()
