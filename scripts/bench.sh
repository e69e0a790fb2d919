#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The benchmark suite (issue 6): builds tessera-bench and tessera-vtk-bench, runs both in one go (the VTK
# mappers in real windows on a private Xvfb display), writes every CSV file into one results folder, makes
# the PNG plots (tests/bench/plots.py, Debian's python3-matplotlib) and the results page
# (tests/bench/results_page.py).
#
#   scripts/bench.sh [--quick | --full] [--publish] [--build DIR] [--no-build] [--report-only DIR]
#
#   --quick        a few scenes and views (a few minutes; CI runs the programs' quick modes)
#   (default)      tessera-bench's default mode, tessera-vtk-bench's default scenes, and zoom 0.5 and 2 on
#                  head and big (~30-40 min on 2 cores)
#   --full         tessera-bench --full (every scene, 4 orbit segments, both projections), the default VTK
#                  run, the long orbits (tessera-vtk-bench --full: 104 views, both projections, the 1 GiB
#                  chest) and zoom 0.5 / 2 on the head (~70-80 min on 2 cores)
#   --publish      results into docs/bench-results/<date>-<commit>-<mode>/ and the page into
#                  docs/benchmark-results.md (else build/bench-suite/<mode>/ and results.md inside it)
#   --build DIR    the build folder (default build/, configured by scripts/setup.sh or here)
#   --no-build     use the programs as built
#   --report-only DIR   only plots and page over DIR (holding engine/ and vtk/); the page names the mode
#                  given with it (--quick, --full; else default)
# Run it on a quiet machine: every number is wall-clock time. The page records the load.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=default publish=0 build="$root/build" do_build=1 report_only=
python=${PYTHON:-/usr/bin/python3}  # Debian's, with python3-matplotlib (not a pyenv shim's)
command_line="scripts/bench.sh $*"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) mode=quick ;;
    --full) mode=full ;;
    --publish) publish=1 ;;
    --build) build=$(realpath -m "$2"); shift ;;
    --no-build) do_build=0 ;;
    --report-only) report_only=$(realpath "$2"); shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done

report() {  # report RESULTS PAGE LOAD
  "$python" "$root/tests/bench/plots.py" "$1"
  "$python" "$root/tests/bench/results_page.py" "$1" --page "$2" --command "$command_line" --mode "$mode" \
    --load "$3"
}

if [ -n "$report_only" ]; then
  report "$report_only" "$report_only/results.md" "not recorded (report only)"
  exit 0
fi

if [ "$do_build" = 1 ]; then
  [ -f "$build/build.ninja" ] || cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
  ninja -C "$build" -j "${BENCH_BUILD_JOBS:-1}" tessera-bench tessera-vtk-bench
fi
engine="$build/tests/bench/tessera-bench"
vtk="$build/tests/bench/vtk/tessera-vtk-bench"
xvfb="$root/tests/plugins/with-xvfb.sh"

commit=$(git -C "$root" rev-parse --short HEAD)
if [ "$publish" = 1 ]; then
  out="$root/docs/bench-results/$(date -u +%F)-$commit-$mode"
  page="$root/docs/benchmark-results.md"
else
  out="$build/bench-suite/$mode"
  page="$out/results.md"
fi
rm -rf "$out"
mkdir -p "$out"
load="at the start: $(uptime | sed 's/^ *//'); $(pgrep -c 'ninja|ctest' || true) ninja / ctest processes running"
start=$(date +%s)
# The machine's in-cache limit, written apart from the engine, in the same run (issue 15's yardstick).
roofline="$root/../shared/tools/roofline/run.sh"
if [ -x "$roofline" ] || [ -f "$roofline" ]; then
  bash "$roofline" >"$out/machine-roofline.txt" 2>&1 || echo "roofline/run.sh failed" >>"$out/machine-roofline.txt"
fi

case "$mode" in
  quick)
    "$engine" --quick --out "$out/engine" --check-output >"$out/engine.log" 2>&1
    "$xvfb" "$vtk" --quick --out "$out/vtk" --check-output >"$out/vtk.log" 2>&1 ;;
  default)
    "$engine" --out "$out/engine" --check-output >"$out/engine.log" 2>&1
    "$xvfb" "$vtk" --out "$out/vtk" --check-output >"$out/vtk.log" 2>&1
    # Zoom 0.5 and 2 (the gradient cache's case, seed 000 fig. 13) on the two head scenes.
    for z in 0.5 2; do
      "$xvfb" "$vtk" --zoom "$z" --scene head,big --mapper tessera,tessera-step2,fixed-point \
        --out "$out/vtk-zoom$z" --check-output >"$out/vtk-zoom$z.log" 2>&1
    done ;;
  full)
    # tessera-bench over every scene and both projections; the default VTK run (every scene, preset and
    # mapper, 12 views); the long orbits (104 views, both projections, Tessera and fixed point, up to the
    # 1 GiB chest); zoom 0.5 and 2 on the head.
    "$engine" --full --out "$out/engine" --check-output >"$out/engine.log" 2>&1
    "$xvfb" "$vtk" --out "$out/vtk" --check-output >"$out/vtk.log" 2>&1
    "$xvfb" "$vtk" --full --out "$out/vtk-orbit" --check-output >"$out/vtk-orbit.log" 2>&1
    for z in 0.5 2; do
      "$xvfb" "$vtk" --zoom "$z" --scene head --mapper tessera,tessera-step2,fixed-point \
        --out "$out/vtk-zoom$z" --check-output >"$out/vtk-zoom$z.log" 2>&1
    done ;;
esac
# The captures (PPM) stay in the build folder only: the CSV files hold every number.
if [ "$publish" = 1 ]; then
  find "$out" -name '*.ppm' -delete
fi
load="$load; at the end: $(uptime | sed 's/^ *//'); $(( $(date +%s) - start )) s for the programs"
report "$out" "$page" "$load"
echo "bench.sh: results in $out, page $page"
