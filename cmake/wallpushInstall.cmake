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
