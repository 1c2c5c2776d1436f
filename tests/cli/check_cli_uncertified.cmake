# Runs EXE with ARGS (a ;-list) in a fresh WORK_DIR for a run that exits EXPECT_EXIT (3: a
# plan written but not certified) with its CSV on standard output: checks the status, that the
# combined output contains EXPECT_TEXT, and that the CSV has a data row and no nan or inf.
include(${CMAKE_CURRENT_LIST_DIR}/cli_run.cmake)
cli_fresh_work_dir()
cli_run_and_check(${ARGS})
cli_csv_lines()
