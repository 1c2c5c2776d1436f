# Runs cavoid-sweep with ARGS (a ;-list) in a fresh WORK_DIR for a run whose exit status
# EXPECT_EXIT (e.g. 3, NLopt not certified at some points) still promises a complete output:
# checks the status, that the combined output contains EXPECT_TEXT, and that OUT_FILE exists
# and holds EXPECT_ROWS data rows after its header.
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
if(NOT EXISTS ${WORK_DIR}/${OUT_FILE})
  message(FATAL_ERROR "the complete output ${OUT_FILE} was not written:\n${all}")
endif()
file(STRINGS ${WORK_DIR}/${OUT_FILE} lines)
list(LENGTH lines count)
math(EXPR rows "${count} - 1")
if(NOT rows EQUAL EXPECT_ROWS)
  message(FATAL_ERROR "${OUT_FILE} has ${rows} data rows, expected ${EXPECT_ROWS}")
endif()
