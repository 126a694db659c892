# multibody/: the exact multibody plant: the vehicle on a massless arm about the
# contact point, four degrees of freedom, Kane's equations on a generic scalar. Depends on
# wallpush::core (and Ceres's jet header).
# Ceres only for its header-only jets (automatic differentiation of the linearisation): its
# include directories, no link.
find_package(Ceres REQUIRED)
add_library(wallpush_multibody wallpush/multibody/multibody_plant.cpp wallpush/multibody/multibody_linear.cpp
  wallpush/multibody/multibody_lockstep.cpp)
wallpush_kernel_source(wallpush/multibody/multibody_lockstep.cpp)  # the lock-step kernel (cmake/wallpushKernel.cmake)
add_library(wallpush::multibody ALIAS wallpush_multibody)
set_target_properties(wallpush_multibody PROPERTIES EXPORT_NAME multibody POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_multibody PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_multibody PUBLIC wallpush::core)
target_include_directories(wallpush_multibody SYSTEM PRIVATE $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
wallpush_install_module(wallpush_multibody wallpushMultibodyTargets)
