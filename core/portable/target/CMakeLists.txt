# The control core and the rig core for a Cortex-M7 with the double-precision FPU (issue 12),
# built with toolchain-cortex-m7.cmake by tests/core's CTests (run_target.sh), not by the host
# build: the test vectors and the benchmark as images for QEMU's mps2-an500, and both cores as
# static libraries for arm-none-eabi-size.
cmake_minimum_required(VERSION 3.20)
project(vsa_target LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

get_filename_component(VSA_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Werror)

file(GLOB VSA_CONTROL_SOURCES CONFIGURE_DEPENDS ${VSA_ROOT}/core/portable/src/*.cpp)
add_library(vsa_control_m7 STATIC ${VSA_CONTROL_SOURCES})
target_include_directories(vsa_control_m7 PUBLIC ${VSA_ROOT}/core/portable/include)

file(GLOB VSA_RIG_SOURCES CONFIGURE_DEPENDS ${VSA_ROOT}/hardware/rig/src/*.cpp)
add_library(vsa_rig_core_m7 STATIC ${VSA_RIG_SOURCES})
target_include_directories(vsa_rig_core_m7 PUBLIC ${VSA_ROOT}/hardware/rig/include
                                                  ${VSA_ROOT}/hardware/include)
target_link_libraries(vsa_rig_core_m7 PUBLIC vsa_control_m7)

# An image for QEMU's mps2-an500: startup, the linker script, semihosting output.
function(vsa_m7_image name source)
  add_executable(${name} ${source} startup.c)
  target_link_libraries(${name} PRIVATE vsa_control_m7)
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld
                      -Wl,-Map=${name}.map)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS
                                           ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
endfunction()
vsa_m7_image(vsa_control_vectors test_vectors.cpp)
vsa_m7_image(vsa_control_bench bench_target.cpp)
# The vectors' inputs must be the same bits as on the host (which has no FMA): no contraction in
# the program itself; the cores keep the target's defaults (VFMA.F64 included).
set_source_files_properties(test_vectors.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
