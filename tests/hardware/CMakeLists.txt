# Tests of vsa::hardware: codec, framing, transports over ptys and socket pairs, virtual rig,
# bench loop, logging. All run in well under a minute on two cores.
file(GLOB VSA_HW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_hardware_tests ${VSA_HW_TEST_SOURCES})
target_link_libraries(vsa_hardware_tests PRIVATE vsa::hardware GTest::gtest_main vsa_warnings)
gtest_discover_tests(vsa_hardware_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hardware TIMEOUT 60)
if(VSA_MATIO_LIB AND VSA_MATIO_INCLUDE)
  target_include_directories(vsa_hardware_tests SYSTEM PRIVATE ${VSA_MATIO_INCLUDE})
  target_link_libraries(vsa_hardware_tests PRIVATE ${VSA_MATIO_LIB})
endif()
