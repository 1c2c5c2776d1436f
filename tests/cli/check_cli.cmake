# Runs cavoid-sweep with ARGS (a ;-list) in a fresh WORK_DIR and checks: the exit code is
# EXPECT_EXIT, the combined output contains EXPECT_TEXT, and on failure no CSV (nor a
# temporary file) is left behind.
include(${CMAKE_CURRENT_LIST_DIR}/cli_run.cmake)
cli_fresh_work_dir()
cli_run_and_check(${ARGS})
file(GLOB left_behind ${WORK_DIR}/*)
if(NOT EXPECT_EXIT EQUAL 0 AND left_behind)
  message(FATAL_ERROR "a failed run left files behind: ${left_behind}")
endif()
if(NOT EXPECT_EXIT EQUAL 0 AND NOT out STREQUAL "")
  message(FATAL_ERROR "a failed run printed partial output on standard output:\n${out}")
endif()
