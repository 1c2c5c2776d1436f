#!/usr/bin/env bash
# Regenerates the PNG figures of docs/gavigan-reproduction.md from a fresh default sweep.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh" python3-matplotlib python3-numpy
bash "$root/scripts/build.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"${BUILD_DIR:-$root/build}/apps/cavoid-sweep" --method both --quiet --out "$tmp/sweep.csv"
# Debian's interpreter, which has python3-matplotlib (a pyenv python3 on PATH would not).
/usr/bin/python3 "$root/docs/make_gavigan_figures.py" "$tmp/sweep.csv" "$root/docs/figures"
echo "figures written to docs/figures"
