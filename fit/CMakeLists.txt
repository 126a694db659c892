# fit/: identification of the inertias (the report's rigid model or the exact multibody model)
# and the wall friction from lab logs (wallpush::fit). Depends on the core and wallpush::multibody
# (the exact model's equations); Ceres for the least squares, libcsv for CSV.
find_package(Ceres REQUIRED)
find_package(LibCSV REQUIRED)  # cmake/FindLibCSV.cmake

add_library(wallpush_fit
  wallpush/fit/csv_reader.cpp
  wallpush/fit/log.cpp
  wallpush/fit/formats/raw_table.cpp
  wallpush/fit/formats/ati.cpp
  wallpush/fit/formats/motive.cpp
  wallpush/fit/formats/ulog.cpp
  wallpush/fit/formats/ulog2csv.cpp
  wallpush/fit/mapping.cpp
  wallpush/fit/frames.cpp
  wallpush/fit/resampling.cpp
  wallpush/fit/clock_offset.cpp
  wallpush/fit/streams.cpp
  wallpush/fit/inspect.cpp
  wallpush/fit/lab_log_layouts.cpp
  wallpush/fit/lab_log_writer.cpp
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
target_link_libraries(wallpush_fit PUBLIC wallpush::core wallpush::multibody Ceres::ceres PRIVATE LibCSV::csv)
wallpush_install_module(wallpush_fit wallpushFitTargets)
