# fit/: identification of the inertias (the report's rigid model or the exact multibody model)
# and the wall friction from lab logs (wallpush::fit). Depends on the core, logs (the lab log
# it reads) and wallpush::multibody (the exact model's equations); Ceres for the least squares.
find_package(Ceres REQUIRED)

add_library(wallpush_fit
  wallpush/fit/parameters.cpp
  wallpush/fit/gmm.cpp
  wallpush/fit/inertia_fit.cpp
  wallpush/fit/multibody_fit.cpp
  wallpush/fit/friction_fit.cpp
  wallpush/fit/fit_report.cpp
  wallpush/fit/fit_request.cpp
)
add_library(wallpush::fit ALIAS wallpush_fit)
set_target_properties(wallpush_fit PROPERTIES EXPORT_NAME fit POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_fit PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_fit PUBLIC wallpush::logs wallpush::multibody wallpush::core Ceres::ceres)
wallpush_install_module(wallpush_fit wallpushFitTargets)
