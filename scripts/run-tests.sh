#!/usr/bin/env bash
# Set-up plus the whole test suite: installs what is missing, builds with warnings as
# errors, runs ctest. With --sanitize: a separate build with address+undefined sanitizers.
set -euo pipefail
ctest_args=()
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
if [ "${1:-}" = "--sanitize" ]; then
  export BUILD_DIR="${BUILD_DIR:-$root/build-sanitize}"
  bash "$root/scripts/build.sh" -DCAVOID_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAVOID_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # Five long numeric validations (Nc3D over 22 conjunctions and the 000048901 Nc3D burns) run
  # in the release suite above; under the sanitizers they take 4-8 min each. Their code paths
  # stay covered here by the shorter Nc3D tests (Nc2D equals Nc3D, the Nc3D-sized burn, ...).
  ctest_args=(-E "Pc3D_Hall on 22 conjunctions|GEO passages of Alfano|^000048901: a burn sized on Nc3D|plan_pc_method_nc3d_48901|Nc3D of 000048901 changes smoothly")
else
  export BUILD_DIR="${BUILD_DIR:-$root/build}"
  bash "$root/scripts/build.sh"
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "${ctest_args[@]}"
