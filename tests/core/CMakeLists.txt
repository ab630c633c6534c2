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

# The control core on a real target (issue 12): the test vectors built for the host here and for
# a Cortex-M7 (core/portable/target/, the cross toolchain), run under qemu-system-arm and compared
# within 1e-12 relative. Without the toolchain or QEMU the test fails naming the Debian packages.
add_executable(vsa_control_vectors ${PROJECT_SOURCE_DIR}/core/portable/target/test_vectors.cpp)
target_link_libraries(vsa_control_vectors PRIVATE vsa::control vsa_warnings)
target_compile_options(vsa_control_vectors PRIVATE -ffp-contract=off)
set(VSA_TARGET_RUN ${PROJECT_SOURCE_DIR}/core/portable/target/run_target.sh)
set(VSA_TARGET_BUILD ${CMAKE_CURRENT_BINARY_DIR}/cortex-m7)
add_test(NAME vsa_control_target_vectors
         COMMAND bash ${VSA_TARGET_RUN} vectors ${VSA_TARGET_BUILD}
                 $<TARGET_FILE:vsa_control_vectors>)
# The rig core's size on the target (hardware/rig/src cross-compiled as it is).
add_test(NAME vsa_rig_core_target_size COMMAND bash ${VSA_TARGET_RUN} rig ${VSA_TARGET_BUILD})
# One cross build directory: the two never build at once.
set_tests_properties(vsa_control_target_vectors vsa_rig_core_target_size
                     PROPERTIES LABELS core TIMEOUT 300 RESOURCE_LOCK vsa_cortex_m7_build)
