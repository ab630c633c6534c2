# Tests of vsa::hardware: codec, framing, transports over ptys and socket pairs, virtual rig,
# bench loop, logging. All run in well under a minute on two cores.
file(GLOB VSA_HW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vsa_hardware_tests ${VSA_HW_TEST_SOURCES})
target_link_libraries(vsa_hardware_tests PRIVATE vsa::hardware GTest::gtest_main vsa_warnings)
target_compile_definitions(
  vsa_hardware_tests PRIVATE VSA_RIG_SIM_PATH="$<TARGET_FILE:vsa-rig-sim>"
  VSA_SIM_PATH="$<TARGET_FILE:vsa-sim>"
  VSA_FIG12_STUDY="${VSA_RESOURCE_DIR}/studies/fig12_experiment.json"
  VSA_PROTOCOL_DOC="${PROJECT_SOURCE_DIR}/docs/protocol.md"
  VSA_HW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(vsa_hardware_tests vsa-rig-sim vsa-sim)
# The suites whose host loop must keep a 1 kHz deadline against the virtual rig, and those with an
# on-rig virtual rig at 10 kHz (OnRig, RigProcess: with its 1 µs plant step it needs a good part of
# a core, and its host must read 2 500 frames a second), run alone (RUN_SERIAL): sharing the two
# cores with other tests' computation they were starved, the safety checks rightly refused the
# late frames and disarmed before the test's point, or the rig's frames overflowed the pty (the
# local CI run of 2026-12-17: IdentifyOnRig.* both, next to each other, "no valid telemetry for
# 400 ms", and BenchSafety.ABacklog…; 20 runs as a non-root user under two CPU hogs, same day:
# OnRig.TheSessionRuns… beside Log.KillMinusNine…, 253 sample gaps). The other suites with a
# virtual rig pacing itself in real time (VirtualRig, 1 kHz) run one at a time (RESOURCE_LOCK)
# beside the rest. The others run in parallel as before.
set(VSA_HW_SERIAL_TESTS "Bench.*:BenchSafety.*:IdentifyOnRig.*:OnRig.*:RigProcess.*")
set(VSA_HW_REALTIME_TESTS "VirtualRig.*:VirtualRigPacing.*")
gtest_discover_tests(vsa_hardware_tests
                     TEST_FILTER "*-${VSA_HW_SERIAL_TESTS}:${VSA_HW_REALTIME_TESTS}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hardware TIMEOUT 60)
gtest_discover_tests(vsa_hardware_tests TEST_FILTER "${VSA_HW_SERIAL_TESTS}" DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hardware TIMEOUT 60 RUN_SERIAL TRUE)
gtest_discover_tests(vsa_hardware_tests TEST_FILTER "${VSA_HW_REALTIME_TESTS}" DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hardware TIMEOUT 60 RESOURCE_LOCK vsa_realtime_rig)
if(VSA_MATIO_LIB AND VSA_MATIO_INCLUDE)
  target_include_directories(vsa_hardware_tests SYSTEM PRIVATE ${VSA_MATIO_INCLUDE})
  target_link_libraries(vsa_hardware_tests PRIVATE ${VSA_MATIO_LIB})
endif()

# The command line end to end: vsa-sim rig against its in-process virtual rig (lockstep, so the
# outcome does not depend on the machine's load), with the CSV log and the .mat export. Each case
# checks the exit code and the outcome's words (rig_cli_case.sh). The two completed runs give the
# host 0.5 s (1000 periods) of silence and frame age: the virtual rig's link is a socket pair (no
# tty worker to hold a frame back), but under two CPU hogs a user's process was seen waiting
# 133 ms at a time for a core and a frame arrived 229 ms old (docs/architecture.md).
set(VSA_RIG_CLI ${CMAKE_CURRENT_SOURCE_DIR}/rig_cli_case.sh)
set(VSA_STUDIES ${VSA_RESOURCE_DIR}/studies)
add_test(NAME vsa_sim_rig_virtual
         COMMAND bash ${VSA_RIG_CLI} 0 "\"outcome\": \"completed\"" $<TARGET_FILE:vsa-sim> rig
                 --virtual --lockstep --study ${VSA_STUDIES}/fig12_experiment.json --variant 1
                 --rate 2000 --watchdog-periods 1000 --duration 1 --torque-limit 60
                 --log ${CMAKE_CURRENT_BINARY_DIR}/rig_cli.csv
                 --mat ${CMAKE_CURRENT_BINARY_DIR}/rig_cli.mat)
# The same run checked by what it wrote: the log's rows and values, the sidecar and the .mat.
add_test(NAME vsa_sim_rig_virtual_log_contents
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_cli_log_check.sh $<TARGET_FILE:vsa-sim>
                 ${VSA_STUDIES}/fig12_experiment.json ${CMAKE_CURRENT_BINARY_DIR}/rig_log_check)
# Figure 7's gains through a 1 kHz loop saturate 100 N·m in most instants: refused before arming.
add_test(NAME vsa_sim_rig_refuses_gains_unstable_at_the_bench_rate
         COMMAND bash ${VSA_RIG_CLI} 2 "arm refused: the gains saturate the torque limit"
                 $<TARGET_FILE:vsa-sim> rig --virtual --lockstep
                 --study ${VSA_STUDIES}/fig7_tracking_constant_k.json --rate 1000
                 --watchdog-periods 400 --duration 1 --torque-limit 100)
# The expert override arms them anyway; the sustained-saturation disarm then ends the run.
add_test(NAME vsa_sim_rig_override_still_disarms_on_sustained_saturation
         COMMAND bash ${VSA_RIG_CLI} 2 "sustained saturation: the command sat at the torque limit"
                 $<TARGET_FILE:vsa-sim> rig --virtual --lockstep
                 --study ${VSA_STUDIES}/fig7_tracking_constant_k.json --rate 1000
                 --watchdog-periods 400 --duration 1 --torque-limit 100 --allow-unverified-gains)
# A torque limit the reference cannot be tracked with: refused with the key, nothing armed.
add_test(NAME vsa_sim_rig_refuses_a_reference_beyond_the_host_torque_limit
         COMMAND bash ${VSA_RIG_CLI} 2 "more than controller.torque_limit_Nm"
                 $<TARGET_FILE:vsa-sim> rig --virtual --lockstep
                 --study ${VSA_STUDIES}/fig12_experiment.json --variant 1 --rate 2000
                 --watchdog-periods 400 --duration 1)
# A log that cannot be written is an I/O error naming the path (exit 4), before anything arms.
add_test(NAME vsa_sim_rig_unwritable_log_is_an_io_error
         COMMAND bash ${VSA_RIG_CLI} 4 "/dev/full" $<TARGET_FILE:vsa-sim> rig --virtual --lockstep
                 --study ${VSA_STUDIES}/fig12_experiment.json --variant 1 --rate 2000
                 --watchdog-periods 400 --duration 1 --torque-limit 60 --log /dev/full)
# The on-rig loop (protocol v2) from the command line: Figure 7's controller at 10 kHz on the
# virtual rig, logged and exported; a control rate the wire cannot carry is refused (exit 1).
add_test(NAME vsa_sim_rig_on_rig_virtual
         COMMAND bash ${VSA_RIG_CLI} 0 "\"outcome\": \"completed\"" $<TARGET_FILE:vsa-sim> rig
                 --virtual --on-rig --study ${VSA_STUDIES}/fig7_tracking_constant_k.json
                 --duration 1 --torque-limit 100
                 --log ${CMAKE_CURRENT_BINARY_DIR}/rig_cli_on_rig.csv
                 --mat ${CMAKE_CURRENT_BINARY_DIR}/rig_cli_on_rig.mat)
add_test(NAME vsa_sim_rig_on_rig_refuses_a_control_rate_above_20kHz
         COMMAND bash ${VSA_RIG_CLI} 1 "control rate 30000 Hz: must be 1…20000 Hz"
                 $<TARGET_FILE:vsa-sim> rig --virtual --on-rig
                 --study ${VSA_STUDIES}/fig7_tracking_constant_k.json --control-rate 30000)
# Options of the other loop are refused, not ignored (CLI11's exit codes for a bad command line).
add_test(NAME vsa_sim_rig_on_rig_refuses_the_host_loops_lockstep
         COMMAND bash ${VSA_RIG_CLI} 108 "--lockstep excludes --on-rig" $<TARGET_FILE:vsa-sim> rig
                 --virtual --on-rig --lockstep --study ${VSA_STUDIES}/fig7_tracking_constant_k.json)
add_test(NAME vsa_sim_rig_control_rate_needs_on_rig
         COMMAND bash ${VSA_RIG_CLI} 107 "--control-rate requires --on-rig" $<TARGET_FILE:vsa-sim>
                 rig --virtual --control-rate 5000
                 --study ${VSA_STUDIES}/fig7_tracking_constant_k.json)
set_tests_properties(vsa_sim_rig_on_rig_virtual
                     vsa_sim_rig_on_rig_refuses_the_host_loops_lockstep
                     vsa_sim_rig_control_rate_needs_on_rig
                     vsa_sim_rig_on_rig_refuses_a_control_rate_above_20kHz
                     PROPERTIES LABELS hardware TIMEOUT 60)
set_tests_properties(vsa_sim_rig_on_rig_virtual PROPERTIES RUN_SERIAL TRUE)
set_tests_properties(vsa_sim_rig_virtual vsa_sim_rig_virtual_log_contents
                     vsa_sim_rig_unwritable_log_is_an_io_error
                     vsa_sim_rig_refuses_gains_unstable_at_the_bench_rate
                     vsa_sim_rig_override_still_disarms_on_sustained_saturation
                     vsa_sim_rig_refuses_a_reference_beyond_the_host_torque_limit
                     PROPERTIES LABELS hardware TIMEOUT 60)

# Performance numbers (not run by ctest): vsa-hw-bench loop|maxrate|machine|log|codec.
if(VSA_BUILD_BENCHMARKS)
  add_executable(vsa-hw-bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/hw_bench.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/bench/machine.cpp)
  target_link_libraries(vsa-hw-bench PRIVATE vsa::hardware CLI11::CLI11 vsa_warnings)
  # ns per 10 kHz period of the rig core's protocol work: vsa-rig-core-bench.
  find_package(benchmark REQUIRED)
  add_executable(vsa-rig-core-bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/rig_core_bench.cpp)
  target_link_libraries(vsa-rig-core-bench PRIVATE vsa::rig_core benchmark::benchmark vsa_warnings)
endif()

# The rig core is freestanding (issue 12): its object files need no heap, exceptions, RTTI,
# iostreams or threads. The same check on vsa_hardware's objects must fail (it proves the check
# can fail).
set(VSA_FREESTANDING_CHECK ${PROJECT_SOURCE_DIR}/hardware/rig/check/freestanding_symbols.sh)
add_test(NAME vsa_rig_core_freestanding_symbols
         COMMAND bash ${VSA_FREESTANDING_CHECK} ${CMAKE_NM} $<TARGET_OBJECTS:vsa_rig_core>
         COMMAND_EXPAND_LISTS)
add_test(NAME vsa_rig_core_freestanding_check_catches_the_heap
         COMMAND bash ${VSA_FREESTANDING_CHECK} ${CMAKE_NM} $<TARGET_OBJECTS:vsa_hardware>
         COMMAND_EXPAND_LISTS)
set_tests_properties(vsa_rig_core_freestanding_check_catches_the_heap PROPERTIES WILL_FAIL TRUE)
set_tests_properties(vsa_rig_core_freestanding_symbols
                     vsa_rig_core_freestanding_check_catches_the_heap PROPERTIES LABELS hardware)
