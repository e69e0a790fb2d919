#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs the test suite under sanitizers (issue 7), each in its own build folder:
#   address   AddressSanitizer + UndefinedBehaviorSanitizer (leaks included): the engine's and the
#             app layer's unit tests (tessera_core_tests, tessera_app_tests), all but the 9 GB one;
#   thread    ThreadSanitizer: the tests that run the engine's worker threads (thread pool, thread
#             counts, random scenes on 1-2 threads, abort, the large and camera tests).
# Any sanitizer report aborts the test program, so the run fails. The GUI's and the VTK module's tests
# are not run here: they drive Mesa's and Qt's GL stacks, whose own leaks and races are not ours.
#
#   scripts/sanitize.sh                  both builds, both runs (the CI run)
#   scripts/sanitize.sh address          one of them
#   scripts/sanitize.sh address -- --gtest_filter='EdgeCases.*'   arguments after -- go to the tests
#
# Environment: TESSERA_JOBS (parallel build jobs, default: the processors); build folders
# build-asan and build-tsan beside build/, configured once and then only rebuilt.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${TESSERA_JOBS:-$(nproc)}
kinds=()
test_args=()
while (($# > 0)); do
  case $1 in
    address | thread) kinds+=("$1"); shift ;;
    --) shift; test_args=("$@"); break ;;
    -h | --help) awk 'NR > 2 && /^#/ { sub(/^# ?/, ""); print; next } NR > 2 { exit }' "$0"; exit 0 ;;
    *) printf 'sanitize.sh: error: unknown argument %s (address, thread, --)\n' "$1" >&2; exit 2 ;;
  esac
done
((${#kinds[@]} > 0)) || kinds=(address thread)

# The tests that exercise the engine's threads (TSan slows a program 5-15x: the rest adds nothing).
thread_filter='ThreadPool*:*Exactness.ThreadCounts*:RandomScenes*:RaycasterView.Abort*:EdgeCases.CameraInside*'
thread_filter+=':CameraExtremes*:SplitVolume*:Reclassification*'

configure() {  # folder, sanitizers
  local dir=$1 flags=$2
  if [[ -f $dir/CMakeCache.txt && -f $dir/build.ninja ]]; then
    return
  fi
  # -O1 -g1: fast to build and run, with file:line in every report; asserts on.
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    "-DTESSERA_SANITIZE=$flags" -DTESSERA_BUILD_GUI=OFF -DTESSERA_WRAP_PYTHON=OFF -DTESSERA_BUILD_BENCH=OFF
}

status=0
for kind in "${kinds[@]}"; do
  case $kind in
    address)
      dir=$root/build-asan
      printf '\n==> AddressSanitizer + UndefinedBehaviorSanitizer (%s)\n' "$dir"
      configure "$dir" address,undefined
      cmake --build "$dir" --parallel "$jobs" --target tessera_core_tests tessera_app_tests
      export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
      export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
      export LSAN_OPTIONS=suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0
      # All tests but the 9 GB one (more than 2^32 voxels: a minute under ASan, and its point - indices
      # beyond 32 bits - is an arithmetic property the plain run already checks).
      args=("${test_args[@]}")
      ((${#args[@]} > 0)) || args=("--gtest_filter=-EdgeCases.MoreThanTwoToThe32Voxels")
      for exe in "$dir/tests/tessera_core_tests" "$dir/app/tessera_app_tests"; do
        printf '\n--> %s\n' "${exe#"$root"/}"
        (cd "$dir" && "$exe" --gtest_brief=1 "${args[@]}") || status=1
      done
      unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
      ;;
    thread)
      dir=$root/build-tsan
      printf '\n==> ThreadSanitizer (%s)\n' "$dir"
      configure "$dir" thread
      cmake --build "$dir" --parallel "$jobs" --target tessera_core_tests
      args=("${test_args[@]}")
      ((${#args[@]} > 0)) || args=("--gtest_filter=$thread_filter")
      # 100 random scenes instead of 300: each frame runs 5-15x slower under TSan.
      (cd "$dir" && TESSERA_RANDOM_SCENES=${TESSERA_RANDOM_SCENES:-100} TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
        "$dir/tests/tessera_core_tests" --gtest_brief=1 "${args[@]}") || status=1
      ;;
  esac
done
if ((status != 0)); then
  printf '\nsanitize.sh: FAILED (a test failed or a sanitizer reported; see above)\n' >&2
fi
exit "$status"
