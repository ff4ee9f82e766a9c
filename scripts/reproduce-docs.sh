#!/usr/bin/env bash
# Regenerates the results and figures quoted in docs/validation.md (needs a release build).
set -euo pipefail
cd "$(dirname "$0")/.."
B=./build/release/app/propwave
out=out/docs
mkdir -p docs/figures
$B selfprop examples/kcs_kp505/paper.toml --format csv > docs/results/selfprop_paper.csv
$B run examples/kcs_kp505/paper.toml --out $out/quasi_steady --jobs 0 -q --format csv > docs/results/summary_quasi_steady.csv
for f in openwater kt_vs_lambda kt_vs_steepness timeseries amplitudes motions; do
  cp $out/quasi_steady/figures/$f.png docs/figures/qs_$f.png
done
for v in "pivot=cg" "phase_sign=printed"; do
  name=${v//=/_}
  $B run examples/kcs_kp505/paper.toml --out $out/qs_$name --jobs 0 -q --no-figures \
     --set motions.$v --format csv > docs/results/summary_quasi_steady_$name.csv
done
echo "docs/results and docs/figures updated"
