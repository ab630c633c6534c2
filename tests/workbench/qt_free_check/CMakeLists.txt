# A project that must fail vsa_check_qt_free: fake_model reaches Qt6::Core through fake_core's
# interface, behind a generator expression.
cmake_minimum_required(VERSION 3.25)
project(vsa_qt_free_check LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH ${VSA_CMAKE_DIR})
include(VsaQtFree)
add_library(Qt6::Core INTERFACE IMPORTED)
add_library(fake_core INTERFACE)
target_link_libraries(fake_core INTERFACE $<BUILD_INTERFACE:Qt6::Core>)
add_library(fake_clean INTERFACE)
vsa_check_qt_free(fake_clean)  # passes: links nothing
add_library(fake_model INTERFACE)
target_link_libraries(fake_model INTERFACE fake_core)
vsa_check_qt_free(fake_model)
