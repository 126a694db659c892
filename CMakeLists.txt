# wallpush: simulator and identification toolkit for multirotor aerial manipulators pushing
# against walls. Modules, bottom layer first (ARCHITECTURE.md): src/ (the core), the plants
# sim2d/, multibody/, spring3d/, logs/ (lab-log readers), sensors/ (the simulator's sensor model),
# fit/ (Ceres identification), study/ (sweeps), modules/ (the registered module list), then
# app/ (the program) and python/ (the Python package) on top; tests/, bench/. Each module links
# only modules of the layers below it (tests/layers checks every #include).
cmake_minimum_required(VERSION 3.25)
project(wallpush VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WALLPUSH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WALLPUSH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The Python package (python/): built against the Debian interpreter (not a pyenv one on the PATH,
# which may lack NumPy); on by default when pybind11 and Python's headers are found.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python package is built for")
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python_FOUND)
  set(wallpush_python_default ON)
else()
  set(wallpush_python_default OFF)
endif()
option(WALLPUSH_PYTHON "Build the Python package (python/, needs pybind11-dev, python3-dev)" ${wallpush_python_default})

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)  # FindLibCSV.cmake, FindLZ4.cmake
include(wallpushInstall)
include(wallpushKernel)  # wallpush_kernel_source: the lock-step kernels' flags
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# -ffp-contract=off: no multiply-add contraction, so the scalar loop and the lock-step kernel
# (compiled for a wider instruction set with FMA) compute the same bits (fast_math.hpp).
add_compile_options(-Wall -Wextra -ffp-contract=off)

# Bottom layer first: the core, the plants, the lab logs and the sensor model, identification,
# studies, the module list, the commands as library calls, then the program that composes them.
add_subdirectory(src)
add_subdirectory(sliding)
add_subdirectory(sim2d)
add_subdirectory(multibody)
add_subdirectory(spring3d)
add_subdirectory(logs)
add_subdirectory(sensors)
add_subdirectory(fit)
add_subdirectory(study)
add_subdirectory(modules)
add_subdirectory(commands)
add_subdirectory(app)

if(WALLPUSH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WALLPUSH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(WALLPUSH_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python_FOUND)
    message(FATAL_ERROR "WALLPUSH_PYTHON is on but pybind11 or Python's headers were not found "
                        "(Debian: pybind11-dev, python3-dev); turn it off with -DWALLPUSH_PYTHON=OFF")
  endif()
  add_subdirectory(python)  # binds everything above; its pytest suite runs under ctest
endif()

# find_package(wallpush [COMPONENTS sim2d multibody spring3d logs sensors fit study modules]) for users who link their own controller
# or use the modules (each module installs its own export set, see cmake/wallpushInstall.cmake).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/wallpushConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wallpushConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wallpush)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wallpushConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wallpushConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/wallpushConfigVersion.cmake
  cmake/FindLibCSV.cmake cmake/FindLZ4.cmake cmake/wallpushFindLibrary.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wallpush)
