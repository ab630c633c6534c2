# The workbench model's tests: no Qt anywhere in this executable (VsaQtFree checks the library).
file(GLOB VSA_WORKBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_workbench_tests ${VSA_WORKBENCH_TEST_SOURCES})
target_link_libraries(vsa_workbench_tests PRIVATE vsa::workbench_model GTest::gtest_main vsa_warnings)
gtest_discover_tests(vsa_workbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS workbench TIMEOUT 120)

# The Qt-free check itself: a target that reaches Qt through another one fails to configure.
add_test(NAME workbench.qt_free_check_refuses_qt
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/qt_free_check
                 -B ${CMAKE_CURRENT_BINARY_DIR}/qt_free_check -DVSA_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake)
set_tests_properties(workbench.qt_free_check_refuses_qt PROPERTIES LABELS workbench
                     PASS_REGULAR_EXPRESSION "fake_model must not link Qt")

# GCC 12 with -fsanitize=address at -O2 warns -Wmaybe-uninitialized inside libstdc++'s <regex>
# (std::function in _StateT, a known false positive); the lesson test's number scan uses regex.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(lesson_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
