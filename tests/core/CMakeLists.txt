file(GLOB VSA_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_core_tests ${VSA_CORE_TEST_SOURCES})
target_link_libraries(vsa_core_tests PRIVATE vsa::core GTest::gtest_main vsa_warnings)
gtest_discover_tests(vsa_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The portable control core is freestanding (issue 12): its object files need no heap,
# exceptions, RTTI, iostreams or threads (only libm). The check is the rig core's (its
# vsa_rig_core_freestanding_check_catches_the_heap proves it can fail).
add_test(NAME vsa_control_freestanding_symbols
         COMMAND bash ${PROJECT_SOURCE_DIR}/hardware/rig/check/freestanding_symbols.sh ${CMAKE_NM}
                 $<TARGET_OBJECTS:vsa_control>
         COMMAND_EXPAND_LISTS)
set_tests_properties(vsa_control_freestanding_symbols PROPERTIES LABELS core)
