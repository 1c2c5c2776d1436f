#!/usr/bin/env bash
# Regenerates the PNG figures of docs/gavigan-reproduction.md,
# docs/wang-schaub-reproduction.md and docs/conjunction.md (the trade space, with a blackout
# and the in-track fixed-axis line) from fresh runs of the CLIs.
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
# The trade space of docs/conjunction.md section 4 (CARA 38771 vs 30802, CW as the figure's
# contours), with the blackout 8-12 h and the in-track axis plan over the same times.
cdm="$root/data/cdm/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm"
"$bin/cavoid-cdm" tradespace "$cdm" --from-h 24 --to-h 0.25 --step-s 300 --dv-points 61 --dv-max-mps 0.02 \
  --dynamics cw --out "$tmp/trade.csv"
"$bin/cavoid-cdm" plan "$cdm" --from-h 24 --to-h 0.25 --step-s 300 --dynamics cw --thrust-axis intrack \
  --blackout-h 8,12 --out "$tmp/axis.csv"
# Debian's interpreter, which has python3-matplotlib (a pyenv python3 on PATH would not).
/usr/bin/python3 "$root/docs/make_gavigan_figures.py" "$tmp/sweep.csv" "$root/docs/figures"
/usr/bin/python3 "$root/docs/make_wang_schaub_figures.py" "$tmp" "$root/docs/figures"
/usr/bin/python3 "$root/docs/make_conjunction_figures.py" "$tmp/trade.csv" "$root/docs/figures/conjunction_tradespace.png" \
  --blackout-h 8,12 --axis-plan "$tmp/axis.csv" --axis-label "in-track axis minimum dv" \
  --title "38771 vs 30802: trade space, blackout 8-12 h, in-track axis"
echo "figures written to docs/figures"
