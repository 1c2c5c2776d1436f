#!/usr/bin/env bash
# Regenerates the PNG figures of docs/gavigan-reproduction.md and
# docs/wang-schaub-reproduction.md from fresh runs of the CLIs.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh" python3-matplotlib python3-numpy
bash "$root/scripts/build.sh"
bin="${BUILD_DIR:-$root/build}/apps"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bin/cavoid-sweep" --method both --quiet --out "$tmp/sweep.csv"
"$bin/cavoid-charge" sweep --kind d --points 120 --out "$tmp/fig8.csv"
"$bin/cavoid-charge" sweep --kind mu-I --points 400 --out "$tmp/fig10.csv"
"$bin/cavoid-charge" simulate --sample-s 5 --out "$tmp/sim_periapsis.csv"
"$bin/cavoid-charge" simulate --branch apoapsis --sample-s 5 --out "$tmp/sim_apoapsis.csv"
"$bin/cavoid-charge" simulate --debye-m 50 --sample-s 5 --out "$tmp/sim_debye.csv"
"$bin/cavoid-charge" simulate --debye-m 50 --compensate-debye --sample-s 5 --out "$tmp/sim_compensated.csv"
# Debian's interpreter, which has python3-matplotlib (a pyenv python3 on PATH would not).
/usr/bin/python3 "$root/docs/make_gavigan_figures.py" "$tmp/sweep.csv" "$root/docs/figures"
/usr/bin/python3 "$root/docs/make_wang_schaub_figures.py" "$tmp" "$root/docs/figures"
echo "figures written to docs/figures"
