#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sets the machine up and builds (scripts/setup.sh), then runs the whole test suite with CTest and exits
# with CTest's status. A build folder without any test counts as a failure, not as a pass.
#
# Environment: TESSERA_BUILD_DIR as for scripts/setup.sh.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${TESSERA_BUILD_DIR:-build}
[[ $build_dir == /* ]] || build_dir=$root/$build_dir

if ! bash scripts/setup.sh; then
  printf 'test.sh: error: set-up failed (see the messages above); no test was run\n' >&2
  exit 1
fi

printf '\n==> Tests (ctest in %s)\n' "$build_dir"
exec ctest --test-dir "$build_dir" --output-on-failure -j2 --no-tests=error
