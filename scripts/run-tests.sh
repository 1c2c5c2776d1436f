#!/usr/bin/env bash
# Set-up plus the whole test suite: installs what is missing, builds with warnings as
# errors, runs ctest. With --sanitize: a separate build with address+undefined sanitizers.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
if [ "${1:-}" = "--sanitize" ]; then
  export BUILD_DIR="${BUILD_DIR:-$root/build-sanitize}"
  bash "$root/scripts/build.sh" -DCAVOID_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAVOID_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  export BUILD_DIR="${BUILD_DIR:-$root/build}"
  bash "$root/scripts/build.sh"
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
