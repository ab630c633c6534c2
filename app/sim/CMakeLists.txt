# vsa-sim: the command line (run, bench, lmi, table2, …). One file per subcommand.
file(GLOB VSA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT VSA_BUILD_GUI)
  list(FILTER VSA_SIM_SOURCES EXCLUDE REGEX "cmd_plot\\.cpp$")  # vsa-sim plot needs Qt
endif()
add_executable(vsa-sim ${VSA_SIM_SOURCES})
target_link_libraries(vsa-sim PRIVATE vsa::core vsa::hardware CLI11::CLI11 vsa_warnings)
if(VSA_BUILD_GUI)
  target_link_libraries(vsa-sim PRIVATE vsa::widgets)
  target_compile_definitions(vsa-sim PRIVATE VSA_SIM_PLOT)
endif()
