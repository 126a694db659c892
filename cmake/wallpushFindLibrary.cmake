# wallpushFindLibrary.cmake: wallpush_find_simple_library(PACKAGE HEADER LIBRARY TARGET): the body
# of a Find module for a Debian library that ships neither a CMake config nor what the project
# needs of one: finds HEADER and LIBRARY, sets PACKAGE_FOUND and defines the imported TARGET.
# Included by cmake/FindLibCSV.cmake and cmake/FindLZ4.cmake (installed beside them).
include(FindPackageHandleStandardArgs)
macro(wallpush_find_simple_library package header library target)
  find_path(${package}_INCLUDE_DIR ${header})
  find_library(${package}_LIBRARY ${library})
  find_package_handle_standard_args(${package} REQUIRED_VARS ${package}_LIBRARY ${package}_INCLUDE_DIR)
  if(${package}_FOUND AND NOT TARGET ${target})
    add_library(${target} UNKNOWN IMPORTED)
    set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${${package}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${${package}_INCLUDE_DIR}")
  endif()
  mark_as_advanced(${package}_INCLUDE_DIR ${package}_LIBRARY)
endmacro()
