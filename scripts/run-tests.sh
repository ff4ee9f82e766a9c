#!/usr/bin/env bash
# Install, build (warnings are errors) and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --with-openfoam
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j "$(nproc)"
