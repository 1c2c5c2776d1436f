# Runs EXE with ARGS (a ;-list; the text @OUT@ is replaced by an existing file's path) in a fresh
# WORK_DIR where that file holds a sentinel, and checks: the exit code is EXPECT_EXIT (non-zero),
# the output contains EXPECT_TEXT, and the existing file is byte-for-byte untouched with no
# temporary file left beside it.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(target ${WORK_DIR}/existing.csv)
file(WRITE ${target} "precious,contents\n")
string(REPLACE "@OUT@" "${target}" args "${ARGS}")
execute_process(COMMAND ${EXE} ${args} WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT exit_code EQUAL EXPECT_EXIT)
  message(FATAL_ERROR "expected exit ${EXPECT_EXIT}, got ${exit_code}\n${all}")
endif()
string(FIND "${all}" "${EXPECT_TEXT}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "output lacks '${EXPECT_TEXT}':\n${all}")
endif()
file(READ ${target} after)
if(NOT after STREQUAL "precious,contents\n")
  message(FATAL_ERROR "the existing output file was changed:\n${after}")
endif()
file(GLOB left_behind ${WORK_DIR}/*)
list(REMOVE_ITEM left_behind ${target})
if(left_behind)
  message(FATAL_ERROR "a failed run left files behind: ${left_behind}")
endif()
