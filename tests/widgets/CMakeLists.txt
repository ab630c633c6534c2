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

# vsa-workbench's documented options, each in every spelling (issue 11, item 1: "--session FILE"
# went to Qt's session manager). --print-loaded prints what the window opened and exits.
set(VSA_START_SESSION ${CMAKE_CURRENT_SOURCE_DIR}/window/start_session.vsa.json)
set(VSA_FIG2 ${VSA_RESOURCE_DIR}/studies/fig2_friction_constant_k.json)
function(vsa_workbench_start_test name regex)
  add_test(NAME widgets.workbench_start.${name} COMMAND vsa-workbench --print-loaded ${ARGN})
  # Its own settings folder: the tests do not add to the user's recent files.
  set_tests_properties(widgets.workbench_start.${name} PROPERTIES LABELS widgets
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/start_settings"
                       PASS_REGULAR_EXPRESSION "${regex}" TIMEOUT 60)
endfunction()
vsa_workbench_start_test(study_space "study: [^\n]*fig2_friction_constant_k.json\n" --study ${VSA_FIG2})
vsa_workbench_start_test(study_equals "study: [^\n]*fig2_friction_constant_k.json\n" --study=${VSA_FIG2})
vsa_workbench_start_test(study_short "study: [^\n]*fig2_friction_constant_k.json\n" -s ${VSA_FIG2})
vsa_workbench_start_test(study_short_joined "study: [^\n]*fig2_friction_constant_k.json\n" -s${VSA_FIG2})
# The session's own tab (1, Study) is shown: --tab's default does not override it.
vsa_workbench_start_test(session_space "session: [^\n]*start_session.vsa.json\ntab: study\n" --session ${VSA_START_SESSION})
vsa_workbench_start_test(session_equals "session: [^\n]*start_session.vsa.json\ntab: study\n" --session=${VSA_START_SESSION})
vsa_workbench_start_test(session_and_qt_option "session: [^\n]*start_session.vsa.json\n" -platform offscreen --session ${VSA_START_SESSION})
vsa_workbench_start_test(tab_space "tab: xy\n" --tab xy)
vsa_workbench_start_test(tab_equals "tab: bench\n" --tab=bench)
vsa_workbench_start_test(tab_frequency "tab: frequency\n" --tab frequency)
vsa_workbench_start_test(tab_sweep "tab: sweep\n" --tab sweep)
vsa_workbench_start_test(run "running: yes\n" --run)
vsa_workbench_start_test(bench_arm "bench: connected\n" --bench-arm)
vsa_workbench_start_test(default "study: [^\n]*fig7_tracking_constant_k.json\nvariants: [1-9][^\n]*\nvariant: [^\n]+\nsession: \\(none\\)\ntab: live\nrunning: no\n")
# Issue 11, item 6: a bad session says why and the default study opens, fully built.
vsa_workbench_start_test(bad_session "study: [^\n]*fig7_tracking_constant_k.json\nvariants: [1-9].*status: Session not opened[^\n]*missing.vsa.json[^\n]*default study instead" --session ${CMAKE_CURRENT_BINARY_DIR}/missing.vsa.json)
# Issue 16: --log lays a bench log beside the runs (on the Study tab); a bad one says why.
vsa_workbench_start_test(log "tab: study\n.*logs: 1\n.*status: Imported start_log.csv: 4 rows[^\n]*armed at 12.002 s" --log ${CMAKE_CURRENT_SOURCE_DIR}/window/start_log.csv)
vsa_workbench_start_test(bad_log "logs: 0\n.*status: Log not imported: [^\n]*start_session.vsa.json: no time column" --log ${VSA_START_SESSION})
vsa_workbench_start_test(unknown_tab "unknown tab \"nope\"" --tab nope)
