# vsa-sim: the command line (run, bench, lmi, table2, …). One file per subcommand.
file(GLOB VSA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vsa-sim ${VSA_SIM_SOURCES})
target_link_libraries(vsa-sim PRIVATE vsa::core vsa::hardware CLI11::CLI11 vsa_warnings)
