#!/usr/bin/env bash
# Configures and builds cavoid (Release, warnings as errors) in BUILD_DIR (default build/).
# Extra arguments go to the CMake configure step. CAVOID_TARGETS (space-separated target
# names, e.g. "cavoid-cdm cavoid-sweep") builds only those; unset, everything is built.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCAVOID_WARNINGS_AS_ERRORS=ON "$@" >/dev/null
targets=()
for t in ${CAVOID_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j "$(nproc)" "${targets[@]}"
