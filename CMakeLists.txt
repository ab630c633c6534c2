cmake_minimum_required(VERSION 3.25)
project(vsa_workbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSA_BUILD_GUI "Build the Qt 6 widgets and the vsa-workbench GUI" ON)
option(VSA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VSA_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VsaWarnings)
include(VsaCcache)
include(VsaVersion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(VSA_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resources)

add_subdirectory(core)
vsa_add_build_info(vsa_core)
add_subdirectory(hardware)
if(VSA_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
include(VsaPackaging)  # install rules, man pages, cpack -G DEB

if(VSA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Qt-free libraries stay Qt-free (issue 10): configuring fails if one of them links Qt.
include(VsaQtFree)
vsa_check_qt_free(vsa_core vsa_hardware vsa_workbench_model)
