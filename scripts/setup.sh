#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Prepares a Debian 12 (bookworm) machine for Tessera and builds it. Safe to run again: a second run
# installs nothing, downloads nothing and only lets the build tool confirm that the build is current.
#
#   1. installs the Debian packages of scripts/debian-packages.txt that are missing (root or sudo)
#   2. fetches the sample CT head into data-cache/ct-head/ (scripts/fetch-sample-data.sh)
#   3. configures the build folder once, then builds it
#
# Environment:
#   TESSERA_BUILD_DIR  build folder, absolute or relative to the repository root (default: build)
#   TESSERA_JOBS       parallel build jobs (default: the number of processors)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${TESSERA_BUILD_DIR:-build}
[[ $build_dir == /* ]] || build_dir=$root/$build_dir
jobs=${TESSERA_JOBS:-$(nproc)}
package_list=$root/scripts/debian-packages.txt

current_step="start-up"
step() {
  current_step=$1
  printf '\n==> %s\n' "$1"
}
die() {
  printf 'setup.sh: error: %s\n' "$*" >&2
  exit 1
}
on_exit() {
  local rc=$?
  if ((rc != 0)); then
    printf '\nsetup.sh: FAILED (exit status %d) in step: %s\n' "$rc" "$current_step" >&2
  fi
}
trap on_exit EXIT
# shellcheck source=scripts/as-root.sh
source "$(dirname "${BASH_SOURCE[0]}")/as-root.sh"

# Prints the packages of the list that dpkg does not report as installed, one per line.
missing_packages() {
  local pkg
  for pkg in "${packages[@]}"; do
    if [[ $(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true) != "install ok installed" ]]; then
      printf '%s\n' "$pkg"
    fi
  done
}

step "1/3 Debian packages (from scripts/debian-packages.txt)"
if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  die "dpkg-query or apt-get not found: this script supports Debian 12 (bookworm) only"
fi
if [[ -r /etc/os-release ]]; then
  # shellcheck source=/dev/null
  os_id=$(. /etc/os-release && printf '%s %s' "${ID:-?}" "${VERSION_ID:-?}")
  [[ $os_id == "debian 12" ]] ||
    printf 'warning: this is %s, not Debian 12; package names may differ\n' "$os_id" >&2
fi
[[ -r $package_list ]] || die "cannot read $package_list"
mapfile -t packages < <(awk '{ sub(/#.*/, ""); for (i = 1; i <= NF; i++) print $i }' "$package_list")
((${#packages[@]} > 0)) || die "$package_list lists no packages"

mapfile -t missing < <(missing_packages)
if ((${#missing[@]} == 0)); then
  echo "all ${#packages[@]} packages are installed"
else
  echo "missing: ${missing[*]}"
  # A desktop may be running unattended-upgrades: wait for dpkg's lock instead of failing at once.
  apt_lock=(-o DPkg::Lock::Timeout=300)
  as_root apt-get "${apt_lock[@]}" update -q || die "apt-get update failed (is a Debian mirror reachable?)"
  as_root env DEBIAN_FRONTEND=noninteractive \
    apt-get "${apt_lock[@]}" install -y -q --no-install-recommends "${missing[@]}" ||
    die "apt-get install failed for: ${missing[*]}"
  mapfile -t still_missing < <(missing_packages)
  ((${#still_missing[@]} == 0)) || die "still not installed after apt-get install: ${still_missing[*]}"
  echo "installed: ${missing[*]}"
fi

step "2/3 Sample data (scripts/fetch-sample-data.sh)"
bash "$root/scripts/fetch-sample-data.sh" || die "fetching the sample CT head failed (see the messages above)"

step "3/3 Configure and build (${build_dir})"
if [[ -f $build_dir/CMakeCache.txt && (-f $build_dir/build.ninja || -f $build_dir/Makefile) ]]; then
  echo "already configured; the build re-runs CMake itself when a CMakeLists.txt changed"
else
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ||
    die "CMake could not configure $build_dir (see CMake's messages above)"
fi
cmake --build "$build_dir" --parallel "$jobs" || die "the build failed (see the compiler messages above)"

current_step="done"
printf '\nsetup.sh: ready in %d s (build folder: %s)\n' "$SECONDS" "$build_dir"
