#!/usr/bin/env bash
# The benchmark against scipy and heyoka, and against Orekit's 2-D Pc methods:
# builds cavoid in Release, installs the peers from PyPI into a local virtual
# environment (build/bench-venv), runs every case alternately and writes docs/performance.md.
# Options go to bench/compare.py (--reps N, --quick). Takes several minutes: the scipy sweep
# alone is ~2-5 minutes. Orekit (orekit-jpype, needs a Java runtime) is optional: without it
# the Orekit columns say why they are missing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh" python3-venv
# Orekit's Java runtime and javac (for its in-JVM timing loop); optional.
bash "$root/scripts/install-deps.sh" openjdk-17-jdk-headless || echo "run.sh: no JDK: Orekit is skipped" >&2
bash "$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
venv="$build/bench-venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q scipy numpy heyoka
"$venv/bin/pip" install -q orekit-jpype || echo "run.sh: orekit-jpype not installed: Orekit is skipped" >&2
"$venv/bin/python" "$root/bench/compare.py" "$build" "$root/docs/performance.md" "$@"
