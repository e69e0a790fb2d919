#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sets the machine up (scripts/setup.sh), then opens the sample CT head with the bone preset
# (resources/scenes/ct-head-bone.json) in the application when a display is present; without one it
# renders the scene to out/ct-head-bone.png and prints the PNG's absolute path as the last line.
#
# Environment: TESSERA_BUILD_DIR as for scripts/setup.sh.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${TESSERA_BUILD_DIR:-build}
[[ $build_dir == /* ]] || build_dir=$root/$build_dir

die() {
  printf 'main.sh: error: %s\n' "$*" >&2
  exit 1
}

bash scripts/setup.sh || die "set-up failed (see the messages above)"

scene=$root/resources/scenes/ct-head-bone.json
renderer=$build_dir/app/cli/tessera-render
image=$root/out/ct-head-bone.png

render_headless() {
  printf '\n==> Rendering %s\n' "${scene#"$root"/}"
  [[ -x $renderer ]] || die "$renderer was not built (the target tessera-render lives in app/cli)"
  mkdir -p "$(dirname "$image")"
  rm -f "$image"
  "$renderer" "$scene" -o "$image" || die "tessera-render failed on $scene"
  [[ -s $image ]] || die "tessera-render reported success but wrote no $image"
  printf '\n==> Rendered image:\n%s\n' "$image"
}

# With a display: the application on the same scene (the CT head, bone preset, anterior view).
gui=$build_dir/app/gui/tessera
if [[ -n ${DISPLAY:-} || -n ${WAYLAND_DISPLAY:-} ]] && [[ -x $gui ]]; then
  printf '\n==> Opening %s in Tessera\n' "${scene#"$root"/}"
  exec "$gui" "$scene"
else
  render_headless
fi
