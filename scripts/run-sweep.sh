#!/usr/bin/env bash
# The memo's sweep alone: installs what is missing, builds cavoid-sweep (only), and runs it on
# the memo's defaults (LEO and GEO, 72 h to 3 min before TCA, closed form + NLopt), writing
# cavoid-sweep.csv in the current directory. Arguments go to cavoid-sweep.
# scripts/run-main.sh runs this after the CDM example.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
CAVOID_TARGETS="${CAVOID_TARGETS:-cavoid-sweep}" bash "$root/scripts/build.sh"
"${BUILD_DIR:-$root/build}/apps/cavoid-sweep" "$@"
