#!/usr/bin/env bash
# Convergence of the vortex lattice (docs/validation.md section 6): KT and KQ of the
# KP505-equivalent at J = 0.5 and 0.7 (n = 13.38 rev/s) against the lattice size (steady mode),
# the time step and the kept wake length (time-domain mode, 12 revolutions, last one averaged).
# Writes docs/results/vlm_convergence_{panels,timestep,wake}.csv. Needs a release build.
set -euo pipefail
cd "$(dirname "$0")/.."
B=./build/release/app/propwave
P=examples/propellers/kp505_equivalent.toml
R=docs/results
mkdir -p $R
ow() { $B openwater $P --J 0.5,0.7 --n 13.38 --format csv "$@"; }
tag() {  # prefix each data row with the label, keep one header
  local label=$1 header=$2; shift 2
  local out; out=$(ow "$@")
  if [ "$header" = yes ]; then echo "setting,$(echo "$out" | head -1)"; fi
  echo "$out" | tail -n +2 | sed "s/^/$label,/"
}
{
  first=yes
  for p in 8x4 12x6 16x8 24x12 32x16; do
    tag "$p" $first --solver vlm --setting radial_panels=${p%x*} --setting chordwise_panels=${p#*x}; first=no
  done
} > $R/vlm_convergence_panels.csv
{
  first=yes
  for d in 12 6 3; do tag "${d}deg" $first --solver vlm-time --degrees-per-step $d; first=no; done
} > $R/vlm_convergence_timestep.csv
{
  first=yes
  for w in 2 4 8 12; do tag "${w}rev" $first --solver vlm-time --setting wake_revolutions=$w; first=no; done
} > $R/vlm_convergence_wake.csv
echo "wrote $R/vlm_convergence_{panels,timestep,wake}.csv"
