# GUI tests: QTest on the offscreen platform, driven by GoogleTest.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
# The tests mirror the rooms of widgets/ (plots/, panels/, bench/, window/).
file(GLOB_RECURSE VSA_WIDGETS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_widgets_tests ${VSA_WIDGETS_TEST_SOURCES} main.cpp)
target_include_directories(vsa_widgets_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_support.hpp
target_link_libraries(vsa_widgets_tests PRIVATE vsa::widgets Qt6::Test GTest::gtest vsa_warnings)
gtest_discover_tests(vsa_widgets_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS widgets ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 60)

if(VSA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(vsa_widgets_bench benchmark/widgets_bench.cpp)
  target_link_libraries(vsa_widgets_bench PRIVATE vsa::widgets benchmark::benchmark Qt6::Test vsa_warnings)
endif()

# vsa-sim plot renders a study without a display (the figure itself is checked by study_figure_test).
add_test(NAME widgets.vsa_sim_plot
         COMMAND vsa-sim plot ${VSA_RESOURCE_DIR}/studies/fig2_friction_constant_k.json
                 --set sim.duration=0.02 --out ${CMAKE_CURRENT_BINARY_DIR}/vsa_sim_plot.svg)
set_tests_properties(widgets.vsa_sim_plot PROPERTIES LABELS widgets ENVIRONMENT QT_QPA_PLATFORM=offscreen)
