#!/usr/bin/env bash
# Set-up plus the main job: installs what is missing, builds, and runs cavoid-sweep on
# the memo's defaults (LEO and GEO, 72 h to 3 min before TCA, closed form + NLopt),
# writing cavoid-sweep.csv in the current directory. Arguments go to cavoid-sweep.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
"${BUILD_DIR:-$root/build}/apps/cavoid-sweep" "$@"
