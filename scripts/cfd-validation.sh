#!/usr/bin/env bash
# The recorded OpenFOAM validation runs of docs/cfd.md (needs a release build and openfoam).
#   scripts/cfd-validation.sh openwater   KP505-equivalent open water at J = 0.7, coarse and medium
#   scripts/cfd-validation.sh motion      reference case 1.15 / 1/60, coarse, none and heave+pitch
# The two cases of each stage run at once, one core each. Results: out/cfd/<case>/propwave/,
# costs: out/cfd/<case>/propwave/runs.json; the tables of docs/cfd.md come from these files.
set -euo pipefail
cd "$(dirname "$0")/.."
B=./build/release/app/propwave
CASE=examples/kcs_kp505/vlm.toml
OUT=${PROPWAVE_CFD_OUT:-out/cfd}
DEG=${PROPWAVE_CFD_DEG:-4}
mkdir -p "$OUT"
one() {  # name, setup options...
  local name=$1; shift
  local dir=$OUT/$name
  [ -f "$dir/propwave_case.json" ] || $B cfd setup $CASE --case "$dir" --degrees-per-step "$DEG" "$@"
  $B cfd run --case "$dir" -q > "$OUT/$name.log" 2>&1
  $B cfd post --case "$dir" --format csv > "$OUT/$name.summary.csv"
}
case "${1:-}" in
  openwater)
    one ow_J0.70_coarse --open-water 0.7 --mesh coarse --revolutions 6 &
    one ow_J0.70_medium --open-water 0.7 --mesh medium --revolutions 6 &
    wait ;;
  motion)
    # startup 1 encounter period, then 2 analysed (58 revolutions in all)
    one lam1.15_H1-60_none_coarse --lambda 1.15 --steepness 1/60 --motion none --mesh coarse --set time.encounter_periods=2 &
    one lam1.15_H1-60_heave_pitch_coarse --lambda 1.15 --steepness 1/60 --motion heave+pitch --mesh coarse --set time.encounter_periods=2 &
    wait ;;
  *) echo "usage: $0 openwater|motion" >&2; exit 2 ;;
esac
echo "results in $OUT"
