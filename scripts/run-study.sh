#!/usr/bin/env bash
# The main job: install, build, and run the KCS/KP505 reference study with its report.
# Output: out/kcs_kp505/ (summary.csv, summary.json, report.md, figures/, timeseries/).
# Extra arguments are passed to 'propwave run' (e.g. --resume).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/app/propwave run examples/kcs_kp505/paper.toml --out out/kcs_kp505 --jobs 0 "$@"
echo "report: out/kcs_kp505/report.md"
