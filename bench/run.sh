#!/usr/bin/env bash
# The benchmark against scipy and heyoka (issue 4): builds cavoid in Release, installs the
# peers from PyPI into a local virtual environment (build/bench-venv), runs every case
# alternately and writes docs/performance.md. Options go to bench/compare.py
# (--reps N, --quick). Takes several minutes: the scipy sweep alone is ~2 minutes.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh" python3-venv
bash "$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
venv="$build/bench-venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q scipy numpy heyoka
"$venv/bin/python" "$root/bench/compare.py" "$build" "$root/docs/performance.md" "$@"
