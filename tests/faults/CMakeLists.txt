# Fault scripts (tests/faults/run_faults.sh) through the nasgrasp binary.
foreach(fault full_disk lock kill_resume rerun_resolved dataset_full_disk)
  add_test(NAME Faults.${fault}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_faults.sh $<TARGET_FILE:nasgrasp> ${fault})
  set_tests_properties(Faults.${fault} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
