#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest's Bench_reportSmoke: the plots and the results page of scripts/bench.sh over the outputs the two
# quick smoke tests left in the build folder (Bench_quickSmoke, VtkBench_quickSmoke). Checks that every
# PNG and the page are written and not empty - never a speed.
#   report-smoke.sh BUILD_DIR
set -euo pipefail
build=$1
dir="$build/bench-report-smoke"
rm -rf "$dir"
mkdir -p "$dir"
ln -s "$build/bench-smoke" "$dir/engine"
ln -s "$build/vtk-bench-smoke" "$dir/vtk"
"$(dirname "$0")/../../scripts/bench.sh" --report-only "$dir"
test -s "$dir/results.md"
pngs=$(find "$dir/plots" -name '*.png' -size +1k | wc -l)
[ "$pngs" -ge 4 ] || { echo "report-smoke: only $pngs plots written" >&2; exit 1; }
grep -q '^## Targets' "$dir/results.md"
echo "report-smoke: $pngs plots and results.md written"
