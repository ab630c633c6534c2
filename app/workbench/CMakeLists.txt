# vsa-workbench: the Qt 6 desktop workbench on the simulated plant.
add_executable(vsa-workbench main.cpp)
target_link_libraries(vsa-workbench PRIVATE vsa::widgets vsa_warnings)
set_target_properties(vsa-workbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app)
