# wallpush_install_module(TARGET EXPORT_SET): installs a module's library, its headers from
# <module>/wallpush/ (include paths kept: wallpush/..., wallpush/sim2d/...) and its export set
# <EXPORT_SET>.cmake, which wallpushConfig.cmake includes for that component. Headers under a
# detail/ folder are private to the build (the lock-step loop) and not installed.
function(wallpush_install_module target export_set)
  install(TARGETS ${target} EXPORT ${export_set}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/wallpush/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wallpush
    FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
  install(EXPORT ${export_set} NAMESPACE wallpush:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wallpush)
endfunction()

# wallpush_add_module(NAME [STATIC] SOURCES src... [PUBLIC dep...] [PRIVATE dep...]): a module's
# library wallpush_<NAME> (alias wallpush::<NAME>, exported as <NAME>) built from SOURCES, its
# headers from <module>/ (included as wallpush/<NAME>/...), linking the modules and libraries
# below it, installed with its export set wallpush<Name>Targets (wallpush_install_module).
function(wallpush_add_module name)
  cmake_parse_arguments(A "STATIC" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(type "")
  if(A_STATIC)
    set(type STATIC)
  endif()
  add_library(wallpush_${name} ${type} ${A_SOURCES})
  add_library(wallpush::${name} ALIAS wallpush_${name})
  set_target_properties(wallpush_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(wallpush_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wallpush_${name} PUBLIC ${A_PUBLIC} PRIVATE ${A_PRIVATE})
  string(SUBSTRING ${name} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${name} 1 -1 rest)
  wallpush_install_module(wallpush_${name} wallpush${first}${rest}Targets)
endfunction()
