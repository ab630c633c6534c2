# The vsa-sim command line end to end (exit codes, messages, CSV layout).
foreach(case bad-scenario csv lmi table2 io-errors full-disk diverged same-file
             bounded-memory)
  add_test(NAME VsaSim.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
                                       $<TARGET_FILE:vsa-sim> ${case} ${VSA_RESOURCE_DIR})
  set_tests_properties(VsaSim.${case} PROPERTIES LABELS cli)
endforeach()
