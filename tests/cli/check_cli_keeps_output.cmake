# Runs EXE with ARGS (a ;-list; the text @OUT@ is replaced by an existing file's path) in a fresh
# WORK_DIR where that file holds a sentinel, and checks: the exit code is EXPECT_EXIT (non-zero),
# the output contains EXPECT_TEXT, and the existing file is byte-for-byte untouched with no
# temporary file left beside it.
include(${CMAKE_CURRENT_LIST_DIR}/cli_run.cmake)
cli_fresh_work_dir()
set(target ${WORK_DIR}/existing.csv)
file(WRITE ${target} "precious,contents\n")
string(REPLACE "@OUT@" "${target}" args "${ARGS}")
cli_run_and_check(${args})
file(READ ${target} after)
if(NOT after STREQUAL "precious,contents\n")
  message(FATAL_ERROR "the existing output file was changed:\n${after}")
endif()
file(GLOB left_behind ${WORK_DIR}/*)
list(REMOVE_ITEM left_behind ${target})
if(left_behind)
  message(FATAL_ERROR "a failed run left files behind: ${left_behind}")
endif()
