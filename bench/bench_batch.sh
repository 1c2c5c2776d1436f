#!/usr/bin/env bash
# Throughput of `cavoid-cdm pc` on a directory of CDMs: the bundled CDMs whose 2-D
# usage checks do not call for Nc3D (the flagged ones spend 0.3 to 36 s each in Nc3D, which
# would measure Nc3D, not the batch) copied N times into a temporary directory, then the whole
# process timed with --jobs 1 and --jobs 2; prints us per CDM (wall clock) and the speed-up.
# Usage: bench/bench_batch.sh [N_FILES (default 100000)] [cavoid-cdm (default build/apps/cavoid-cdm)]
# A benchmark, not a test: the numbers depend on the machine and its load (docs/performance.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
n="${1:-100000}"
exe="${2:-$root/build/apps/cavoid-cdm}"
fast=(cara-pc/000027424_conj_000031201_20230823_165542_20230819_215513.cdm
      cara-pc/000028654_conj_000042397_20230830_144301_20230828_004035.cdm
      cara-pc/000032060_conj_000053480_20220918_094157_20220916_064125.cdm
      cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm
      cara-pc/000044628_conj_000027127_20220313_181420_20220311_225243.cdm
      alfano-2009/AlfanoTestCase03.cdm
      alfano-2009/AlfanoTestCase05.cdm)
dir="$(mktemp -d "${TMPDIR:-/tmp}/cavoid-bench-batch.XXXXXX")"
trap 'rm -rf "$dir"' EXIT
# One python3 process writes the files (a cp per file forks 100 000 times).
python3 - "$root/data/cdm" "$dir" "$n" "${fast[@]}" <<'PY'
import os, sys
src, dst, n, names = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
texts = [open(os.path.join(src, name), "rb").read() for name in names]
for i in range(n):
    sub = os.path.join(dst, str(i // 1000))
    if i % 1000 == 0:
        os.makedirs(sub, exist_ok=True)
    with open(os.path.join(sub, f"f{i}.cdm"), "wb") as f:
        f.write(texts[i % len(texts)])
PY
find "$dir" -name '*.cdm' -exec cat {} + > /dev/null  # page cache warm for both runs
declare -A us
TIMEFORMAT='%R %U %S'
# awk, not bc (not installed on a minimal Debian): x * 1e6 / n.
per_file_us() { awk -v x="$1" -v n="$2" 'BEGIN { printf "%.6f", x * 1000000 / n }'; }
for jobs in 1 2; do
  t=$({ time "$exe" pc "$dir" --jobs "$jobs" --out /dev/null 2>/dev/null; } 2>&1)
  read -r real user sys <<<"$t"
  us[$jobs]=$(per_file_us "$real" "$n")
  printf 'cavoid-cdm pc, %d files, --jobs %d: %.1f us per CDM wall clock, %.1f us per CDM of CPU (user+sys), load average %s\n' \
    "$n" "$jobs" "${us[$jobs]}" "$(awk -v u="$user" -v s="$sys" -v n="$n" 'BEGIN { printf "%.6f", (u + s) * 1000000 / n }')" "$(cut -d' ' -f1 /proc/loadavg)"
done
printf 'speed-up --jobs 2 / --jobs 1 (wall clock): %.2f\n' "$(awk -v a="${us[1]}" -v b="${us[2]}" 'BEGIN { printf "%.6f", a / b }')"
