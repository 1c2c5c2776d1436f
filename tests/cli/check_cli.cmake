# Runs cavoid-sweep with ARGS (a ;-list) in a fresh WORK_DIR and checks: the exit code is
# EXPECT_EXIT, the combined output contains EXPECT_TEXT, and on failure no CSV (nor a
# temporary file) is left behind.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${EXE} ${ARGS} WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT exit_code EQUAL EXPECT_EXIT)
  message(FATAL_ERROR "expected exit ${EXPECT_EXIT}, got ${exit_code}\n${all}")
endif()
string(FIND "${all}" "${EXPECT_TEXT}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "output lacks '${EXPECT_TEXT}':\n${all}")
endif()
file(GLOB left_behind ${WORK_DIR}/*)
if(NOT EXPECT_EXIT EQUAL 0 AND left_behind)
  message(FATAL_ERROR "a failed run left files behind: ${left_behind}")
endif()
if(NOT EXPECT_EXIT EQUAL 0 AND NOT out STREQUAL "")
  message(FATAL_ERROR "a failed run printed partial output on standard output:\n${out}")
endif()
