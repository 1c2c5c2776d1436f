# Fails with MESSAGE (a check that cannot run is a failure, not a skip).
message(FATAL_ERROR "${MESSAGE}")
