file(GLOB VSA_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_core_tests ${VSA_CORE_TEST_SOURCES})
target_link_libraries(vsa_core_tests PRIVATE vsa::core GTest::gtest_main vsa_warnings)
gtest_discover_tests(vsa_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
