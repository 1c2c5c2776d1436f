# Runs EXE with ARGS (a ;-list) in a fresh WORK_DIR after copying INPUT there as in.cdm, with a
# symlink link.cdm and a hard link hard.cdm to it; ARGS name them. Checks the exit code
# (EXPECT_EXIT) and EXPECT_TEXT, and that in.cdm is unchanged (the input was not replaced).
include(${CMAKE_CURRENT_LIST_DIR}/cli_run.cmake)
cli_fresh_work_dir()
file(COPY_FILE ${INPUT} ${WORK_DIR}/in.cdm)
file(CREATE_LINK in.cdm ${WORK_DIR}/link.cdm SYMBOLIC)
file(CREATE_LINK ${WORK_DIR}/in.cdm ${WORK_DIR}/hard.cdm)
cli_run_and_check(${ARGS})
file(SHA256 ${INPUT} want)
file(SHA256 ${WORK_DIR}/in.cdm got)
if(NOT want STREQUAL got)
  message(FATAL_ERROR "the input CDM was replaced by the output")
endif()
