#!/usr/bin/env bash
# Runs a command on a private Xvfb display (race-free: Xvfb picks a free display and reports it),
# so that render-window tests run the same on a desktop, a headless machine and CI.
set -euo pipefail
command -v Xvfb >/dev/null || { echo "with-xvfb: Xvfb not found (scripts/setup.sh installs xvfb)" >&2; exit 2; }
dir=$(mktemp -d)
mkfifo "$dir/display"
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp -noreset 3>"$dir/display" 2>"$dir/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true; wait $xvfb 2>/dev/null || true; rm -rf "$dir"' EXIT
read -r -t 30 number <"$dir/display" || { echo "with-xvfb: Xvfb did not start:" >&2; cat "$dir/xvfb.log" >&2; exit 2; }
DISPLAY=":$number" "$@"
