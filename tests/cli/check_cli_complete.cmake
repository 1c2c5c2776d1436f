# Runs cavoid-sweep with ARGS (a ;-list) in a fresh WORK_DIR for a run whose exit status
# EXPECT_EXIT (e.g. 3, NLopt not certified at some points) still promises a complete output:
# checks the status, that the combined output contains EXPECT_TEXT, and that OUT_FILE exists
# and holds EXPECT_ROWS data rows after its header.
include(${CMAKE_CURRENT_LIST_DIR}/cli_run.cmake)
cli_fresh_work_dir()
cli_run_and_check(${ARGS})
if(NOT EXISTS ${WORK_DIR}/${OUT_FILE})
  message(FATAL_ERROR "the complete output ${OUT_FILE} was not written:\n${all}")
endif()
file(STRINGS ${WORK_DIR}/${OUT_FILE} lines)
list(LENGTH lines count)
math(EXPR rows "${count} - 1")
if(NOT rows EQUAL EXPECT_ROWS)
  message(FATAL_ERROR "${OUT_FILE} has ${rows} data rows, expected ${EXPECT_ROWS}")
endif()
