# vsa::rig_core — the rig side of the protocol as firmware runs it (issue 12). Freestanding like
# the codec: compiled without exceptions or RTTI; no heap, iostreams, Boost, threads or chrono
# (CTest vsa_rig_core_freestanding_symbols checks the object files).
add_library(
  vsa_rig_core STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/rig_core.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/on_rig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/wire_control.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/serial_link.cpp)
add_library(vsa::rig_core ALIAS vsa_rig_core)
target_include_directories(vsa_rig_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                               ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_compile_options(vsa_rig_core PRIVATE -fno-exceptions -fno-rtti)
# The θ̇ estimator is the control core's (core/portable), shared with the simulation.
target_link_libraries(vsa_rig_core PUBLIC vsa::control PRIVATE vsa_warnings)
set_target_properties(vsa_rig_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The rig core's public headers alone, as firmware includes them.
add_library(vsa_rig_core_check OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/check/rig_core_freestanding.cpp)
target_include_directories(vsa_rig_core_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_compile_options(vsa_rig_core_check PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(vsa_rig_core_check PRIVATE vsa::control vsa_warnings)

# The port template compiles as firmware would (it links only against a board's HAL).
add_library(vsa_rig_port_template OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/port_template/board_port.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/port_template/main.cpp)
target_include_directories(vsa_rig_port_template PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                         ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_compile_options(vsa_rig_port_template PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(vsa_rig_port_template PRIVATE vsa::control vsa_warnings)
