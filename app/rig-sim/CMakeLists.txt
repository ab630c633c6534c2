# vsa-rig-sim: the virtual rig (core plant behind the rig protocol) on a pseudo-terminal.
add_executable(vsa-rig-sim main.cpp)
target_link_libraries(vsa-rig-sim PRIVATE vsa::hardware CLI11::CLI11 vsa_warnings)
