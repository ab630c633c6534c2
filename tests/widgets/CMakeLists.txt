# GUI tests: QTest on the offscreen platform, driven by GoogleTest.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
file(GLOB VSA_WIDGETS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_widgets_tests ${VSA_WIDGETS_TEST_SOURCES} main.cpp)
target_link_libraries(vsa_widgets_tests PRIVATE vsa::widgets Qt6::Test GTest::gtest vsa_warnings)
gtest_discover_tests(vsa_widgets_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS widgets ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 60)

if(VSA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(vsa_widgets_bench bench/widgets_bench.cpp)
  target_link_libraries(vsa_widgets_bench PRIVATE vsa::widgets benchmark::benchmark Qt6::Test vsa_warnings)
endif()
