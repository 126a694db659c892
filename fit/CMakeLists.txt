# fit/: identification of the inertias (the report's rigid model or the exact multibody model)
# and the wall friction from lab logs (wallpush::fit). Depends on the core, logs (the lab log
# it reads) and wallpush::multibody (the exact model's equations); Ceres for the least squares.
find_package(Ceres REQUIRED)

wallpush_add_module(fit
  SOURCES wallpush/fit/parameters.cpp
    wallpush/fit/gmm.cpp
    wallpush/fit/inertia_fit.cpp
    wallpush/fit/multibody_fit.cpp
    wallpush/fit/friction_fit.cpp
    wallpush/fit/fit_report.cpp
    wallpush/fit/fit_request.cpp
  PUBLIC wallpush::logs wallpush::multibody wallpush::core Ceres::ceres)
