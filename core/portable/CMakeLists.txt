# vsa::control — the portable control core (issue 12): the PD, SMC and DOB-SMC laws with the
# observer, the reference, the stiffness the laws use for T_vs and gain validation, compiled as a
# rig's firmware would be: no exceptions, no RTTI, no heap, no iostreams (docs/model.md, "The
# portable control core"). vsa::core adapts it for the host.
file(GLOB VSA_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vsa_control STATIC ${VSA_CONTROL_SOURCES})
add_library(vsa::control ALIAS vsa_control)
target_include_directories(vsa_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(vsa_control PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(vsa_control PRIVATE vsa_warnings)
set_target_properties(vsa_control PROPERTIES POSITION_INDEPENDENT_CODE ON)
