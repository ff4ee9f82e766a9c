#!/usr/bin/env bash
# Installs the Debian 12 packages propwave needs to build, test and draw figures.
# Runs apt-get only when something is missing. Needs root (uses sudo when not root).
# Usage: scripts/install-deps.sh [--with-openfoam]
set -euo pipefail
packages=(cmake ninja-build g++ git pkg-config
          libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
          libgtest-dev libgmock-dev libbenchmark-dev
          python3 python3-numpy python3-matplotlib)
if [[ "${1:-}" == "--with-openfoam" ]]; then
  packages+=(openfoam openmpi-bin)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
