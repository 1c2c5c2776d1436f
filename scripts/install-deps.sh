#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever cavoid needs to build and test that is
# missing. Extra package names may be passed as arguments (e.g. python3-matplotlib).
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev libnlopt-cxx-dev libsundials-dev catch2 libcli11-dev libpugixml-dev python3 "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
