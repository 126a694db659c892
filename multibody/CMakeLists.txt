# multibody/: the exact multibody plant: the vehicle on a massless arm about the
# contact point, four degrees of freedom, Kane's equations on a generic scalar. Depends on
# wallpush::core (and Ceres's jet header).
# Ceres only for its header-only jets (automatic differentiation of the linearisation): its
# include directories, no link.
find_package(Ceres REQUIRED)
wallpush_add_module(multibody
  SOURCES wallpush/multibody/multibody_plant.cpp
    wallpush/multibody/multibody_linear.cpp
    wallpush/multibody/multibody_lockstep.cpp
  PUBLIC wallpush::core)
wallpush_kernel_source(wallpush/multibody/multibody_lockstep.cpp)  # the lock-step kernel (cmake/wallpushKernel.cmake)
target_include_directories(wallpush_multibody SYSTEM PRIVATE $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
