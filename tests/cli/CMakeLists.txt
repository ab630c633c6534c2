# The vsa-sim command line end to end (exit codes, messages, CSV layout).
set(VSA_CLI_CASES bad-scenario csv summary-values bench keys lmi table2 io-errors full-disk diverged same-file bounded-memory)
list(APPEND VSA_CLI_CASES sweep-bad-input sweep-io-errors sweep-shard-merge)  # vsa-sim sweep
if(VSA_BUILD_GUI)
  list(APPEND VSA_CLI_CASES plot-io-errors)  # vsa-sim plot exists only in GUI builds
endif()
foreach(case ${VSA_CLI_CASES})
  add_test(NAME VsaSim.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
                                       $<TARGET_FILE:vsa-sim> ${case} ${VSA_RESOURCE_DIR})
  set_tests_properties(VsaSim.${case} PROPERTIES LABELS cli)
endforeach()
# vsa-sim bode and frf (issue 14).
foreach(case bode bode-bad-input frf frf-bad-input spectrum spectrum-bad-input)
  add_test(NAME VsaSim.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/freq_cli_test.sh
                                       $<TARGET_FILE:vsa-sim> ${case} ${VSA_RESOURCE_DIR})
  set_tests_properties(VsaSim.${case} PROPERTIES LABELS cli)
endforeach()
# vsa-sim identify (issue 15).
foreach(case identify identify-bad-input)
  add_test(NAME VsaSim.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/identify_cli_test.sh
                                       $<TARGET_FILE:vsa-sim> ${case} ${VSA_RESOURCE_DIR})
  set_tests_properties(VsaSim.${case} PROPERTIES LABELS cli)
endforeach()
