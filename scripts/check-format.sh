#!/usr/bin/env bash
# Fails, listing the files, when any tracked C++ file differs from .clang-format's style.
# Installs Debian's clang-format if it is missing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh" clang-format
cd "$root"
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run -Werror
echo "check-format: $(git ls-files '*.cpp' '*.hpp' | wc -l) files formatted as .clang-format says"
