# src/: the core library wallpush::core (vehicle, rigid model, controllers, LQR design,
# scenarios, simulation loop, outputs). Depends on nothing else of wallpush.
configure_file(wallpush/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/wallpush/version.hpp @ONLY)

wallpush_add_module(core
  SOURCES wallpush/error.cpp
    wallpush/vehicle.cpp
    wallpush/rigid_plant.cpp
    wallpush/mixer.cpp
    wallpush/noise.cpp
    wallpush/contact_controller.cpp
    wallpush/baseline_controller.cpp
    wallpush/lqr.cpp
    wallpush/design.cpp
    wallpush/schedule.cpp
    wallpush/simulation.cpp
    wallpush/yaml_reader.cpp
    wallpush/registry.cpp
    wallpush/scenario.cpp
    wallpush/output_files.cpp
    wallpush/csv_sink.cpp
    wallpush/plot_envelope.cpp
    wallpush/plots.cpp
    wallpush/process.cpp
    wallpush/run.cpp
    wallpush/lockstep.cpp
    wallpush/lockstep_rigid.cpp
    wallpush/interrupt.cpp
    wallpush/limits.cpp
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
# The noise block draw vectorises only without errno and trap semantics (-fno-math-errno,
# -fno-trapping-math, as the lock-step kernel): neither changes a result (sqrt's argument is
# never negative; the selects of fast_sincos become blends).
set_source_files_properties(wallpush/noise.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
wallpush_kernel_source(wallpush/lockstep_rigid.cpp)  # the rigid plant's lock-step kernel
target_include_directories(wallpush_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_compile_features(wallpush_core PUBLIC cxx_std_20)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/wallpush/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wallpush)
