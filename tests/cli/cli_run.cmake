# Shared steps of the CLI check scripts (included by check_cli*.cmake).

# Empties and recreates WORK_DIR.
macro(cli_fresh_work_dir)
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR})
endmacro()

# Runs EXE with the given arguments in WORK_DIR and checks that the exit code is
# EXPECT_EXIT and that the combined output contains EXPECT_TEXT. Leaves the standard
# output in `out` and the combined output in `all`.
macro(cli_run_and_check)
  execute_process(COMMAND ${EXE} ${ARGN} WORKING_DIRECTORY ${WORK_DIR}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  if(NOT exit_code EQUAL EXPECT_EXIT)
    message(FATAL_ERROR "expected exit ${EXPECT_EXIT}, got ${exit_code}\n${all}")
  endif()
  string(FIND "${all}" "${EXPECT_TEXT}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "output lacks '${EXPECT_TEXT}':\n${all}")
  endif()
endmacro()

# Checks the CSV on standard output (`out`, after cli_run_and_check): no nan or inf anywhere
# and at least one data row under the header. Leaves its lines (the final newline dropped) in
# `lines`.
macro(cli_csv_lines)
  string(TOLOWER "${out}" lower)
  if(lower MATCHES "nan|inf")
    message(FATAL_ERROR "non-finite number in the CSV:\n${out}")
  endif()
  string(REGEX REPLACE "\n$" "" trimmed "${out}")
  string(REPLACE "\n" ";" lines "${trimmed}")
  list(LENGTH lines line_count)
  if(line_count LESS 2)
    message(FATAL_ERROR "no data row:\n${all}")
  endif()
endmacro()
