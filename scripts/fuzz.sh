#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fuzzes every parser of untrusted input (docs/fuzzing.md): builds the libFuzzer targets of tests/fuzz
# with clang, ASan and UBSan in their own build folder, assembles each target's seed corpus from the
# shared test data, the repository's scenes and tessera-fuzz-seeds, and runs each target for a while
# (first on tests/fuzz/regressions/<target>/, the reproducers of bugs found before).
# Exits 1 when a target finds anything (crash, sanitizer report, hang, huge allocation, broken
# property), printing the reproducer's path; 2 when it cannot run (no clang, no shared data, bad usage).
#
#   scripts/fuzz.sh                              every target for 20 s (the CI run)
#   scripts/fuzz.sh --seconds 3600 --target nrrd one target for an hour
#   scripts/fuzz.sh --target scene -- -use_value_profile=1   options after -- go to libFuzzer
#
# Options:
#   --seconds N     fuzzing time per target (default 20)
#   --target NAME   only this target (repeatable; default all; --list shows them)
#   --fork N        N fuzzing processes per target (libFuzzer's -fork; default 1)
#   --keep-going    do not stop at the first finding: fork mode, every crash, hang and huge allocation
#                   kept in <build>/artifacts/<target>/ (for long runs that collect what there is)
#   --build-only    configure and build, assemble the corpora, run nothing
#   --list          print the targets and exit
# Environment:
#   TESSERA_FUZZ_BUILD_DIR   build folder (default build-fuzz)
#   TESSERA_SHARED_DATA_DIR  the shared test data (default ../shared/data beside the repository)
#   TESSERA_JOBS             parallel build jobs (default: the number of processors)
#
# Idempotent: the folder is configured once and then only rebuilt; the corpora in
# <build>/corpus/<target>/ keep what earlier runs found (a long run continues where the last one
# stopped). Nothing is copied into the repository.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${TESSERA_FUZZ_BUILD_DIR:-build-fuzz}
[[ $build_dir == /* ]] || build_dir=$root/$build_dir
data_dir=${TESSERA_SHARED_DATA_DIR:-$root/../shared/data}
jobs=${TESSERA_JOBS:-$(nproc)}
seconds=20
fork=1
build_only=0
keep_going=0
list_only=0
selected=()
libfuzzer_extra=()
# Per input: longer than this is a hang. Per allocation: a 64 KiB input holds at most 64 MiB of
# voxels even when deflated (1032:1), so a parser asking for more has believed a header it should not.
per_input_timeout=10
malloc_limit_mb=256

die() {
  printf 'fuzz.sh: error: %s\n' "$*" >&2
  exit 2
}
usage() {
  awk 'NR > 2 && /^#/ { sub(/^# ?/, ""); print; next } NR > 2 { exit }' "${BASH_SOURCE[0]}"
}

while (($# > 0)); do
  case $1 in
    --seconds) [[ ${2:-} =~ ^[0-9]+$ ]] || die "--seconds needs a whole number"; seconds=$2; shift 2 ;;
    --target) [[ -n ${2:-} ]] || die "--target needs a name"; selected+=("$2"); shift 2 ;;
    --fork) [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || die "--fork needs a positive number"; fork=$2; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --keep-going) keep_going=1; shift ;;
    --list) list_only=1; shift ;;
    -h | --help) usage; exit 0 ;;
    --) shift; libfuzzer_extra=("$@"); break ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done

# Prerequisites, each with what to do about it.
for tool in cmake ninja; do
  command -v "$tool" >/dev/null 2>&1 || die "$tool is missing (run scripts/setup.sh first)"
done
if ! command -v clang >/dev/null 2>&1 || ! command -v clang++ >/dev/null 2>&1; then
  die "clang is missing: the fuzz targets need clang and libFuzzer (Debian 12: apt-get install clang libclang-rt-14-dev)"
fi
probe_dir=$(mktemp -d)
trap 'rm -rf "$probe_dir"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' >"$probe_dir/probe.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe_dir/probe.cpp" -o "$probe_dir/probe" 2>"$probe_dir/log"; then
  cat "$probe_dir/log" >&2
  die "clang cannot link a libFuzzer program (Debian 12: apt-get install libclang-rt-14-dev)"
fi
[[ -d $data_dir ]] ||
  die "the shared test data are missing: $data_dir (the seeds come from there; see its README.md, or set TESSERA_SHARED_DATA_DIR)"

# Scratch files of the targets (their inputs as files): in memory where possible, removed at the end.
scratch_parent=/dev/shm
[[ -d $scratch_parent && -w $scratch_parent ]] || scratch_parent=${TMPDIR:-/tmp}
export TESSERA_FUZZ_TMPDIR
TESSERA_FUZZ_TMPDIR=$(mktemp -d "$scratch_parent/tessera-fuzz.XXXXXX")
trap 'rm -rf "$probe_dir" "$TESSERA_FUZZ_TMPDIR"' EXIT

# Leaks inside third-party libraries that are not Tessera's to fix (each one explained in the file).
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

if ((list_only)) && [[ -f $build_dir/fuzzers.tsv ]]; then
  cut -f1 "$build_dir/fuzzers.tsv"
  exit 0
fi

printf '==> Build (%s)\n' "${build_dir#"$root"/}"
build_start=$SECONDS
if [[ ! -f $build_dir/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S "$root/tests/fuzz" -B "$build_dir" -G Ninja \
    -DTESSERA_SHARED_DATA_DIR="$data_dir" >"$probe_dir/configure.log" 2>&1 ||
    { cat "$probe_dir/configure.log" >&2; die "configuring $build_dir failed (messages above)"; }
fi
if ! nice -n 10 ninja -C "$build_dir" -j "$jobs" >"$probe_dir/build.log" 2>&1; then
  tail -n 60 "$probe_dir/build.log" >&2
  die "the build failed (messages above; the whole log: ninja -C $build_dir)"
fi
printf 'build: %d s\n' $((SECONDS - build_start))

manifest=$build_dir/fuzzers.tsv
[[ -f $manifest ]] || die "$manifest is missing (the configure writes it)"
declare -A known=()
while IFS=$'\t' read -r name _; do known[$name]=1; done <"$manifest"
if ((list_only)); then
  cut -f1 "$manifest"
  exit 0
fi
for name in "${selected[@]}"; do
  [[ -n ${known[$name]:-} ]] || die "unknown target '$name' (targets: $(cut -f1 "$manifest" | tr '\n' ' '))"
done
wanted() {
  ((${#selected[@]} == 0)) && return 0
  local s
  for s in "${selected[@]}"; do [[ $s == "$1" ]] && return 0; done
  return 1
}

printf '\n==> Seed corpora (%s)\n' "${build_dir#"$root"/}/corpus"
generated=$build_dir/seeds
rm -rf "$generated"
"$build_dir/tessera-fuzz-seeds" "$generated" || die "tessera-fuzz-seeds failed (messages above)"
shopt -s nullglob
while IFS=$'\t' read -r name binary max_len dict seed_globs; do
  wanted "$name" || continue
  corpus=$build_dir/corpus/$name
  mkdir -p "$corpus"
  count=0
  for f in "$generated/$name"/*; do
    cp "$f" "$corpus/seed-$(basename "$f")"
    count=$((count + 1))
  done
  if [[ $seed_globs != - ]]; then
    IFS=';' read -r -a globs <<<"$seed_globs"
    for glob in "${globs[@]}"; do
      # shellcheck disable=SC2206  # the glob is meant to expand here
      matches=($glob)
      ((${#matches[@]} > 0)) || die "no seed file matches $glob (is the shared data complete?)"
      for f in "${matches[@]}"; do
        # Only the first max_len bytes: libFuzzer would cut them anyway; a header is what matters.
        head -c "$max_len" "$f" >"$corpus/seed-$(basename "$f")"
        count=$((count + 1))
      done
    done
  fi
  printf '%-10s %3d seeds, %d inputs in the corpus\n' "$name" "$count" "$(find "$corpus" -type f | wc -l)"
done <"$manifest"
shopt -u nullglob
((build_only)) && exit 0

printf '\n==> Fuzzing, %d s per target\n' "$seconds"
mkdir -p "$build_dir/logs"
failed=()
summary=()
while IFS=$'\t' read -r name binary max_len dict seed_globs; do
  wanted "$name" || continue
  artifacts=$build_dir/artifacts/$name
  log=$build_dir/logs/$name.log
  mkdir -p "$artifacts"
  args=(-max_total_time="$seconds" -max_len="$max_len" -timeout="$per_input_timeout"
        -malloc_limit_mb="$malloc_limit_mb" -artifact_prefix="$artifacts/" -print_final_stats=1)
  [[ $dict != - ]] && args+=(-dict="$dict")
  if ((keep_going)); then
    args+=(-fork="$fork" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  elif ((fork > 1)); then
    args+=(-fork="$fork")
  fi
  before=$(find "$artifacts" -type f | wc -l)
  start=$SECONDS
  set +e
  # In the logs folder: whatever libFuzzer writes beside its artifacts (fork logs) stays in the build.
  # The corpus first (libFuzzer adds what it finds there), then the repository's reproducers of fixed
  # bugs, which are run once at the start of every run.
  dirs=("$build_dir/corpus/$name")
  [[ -d $root/tests/fuzz/regressions/$name ]] && dirs+=("$root/tests/fuzz/regressions/$name")
  (cd "$build_dir/logs" && nice -n 10 "$binary" "${args[@]}" "${libfuzzer_extra[@]}" "${dirs[@]}") \
    </dev/null >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [[ -z $execs ]]; then  # fork mode: the parent's last "#N: ... time: Ts" line
    execs=$(sed -n 's/^#\([0-9]*\): .*/\1/p' "$log" | tail -1)
    secs=$(sed -n 's/^#[0-9]*: .* time: \([0-9]*\)s.*/\1/p' "$log" | tail -1)
    [[ -n $execs && ${secs:-0} -gt 0 ]] && rate=$((execs / secs))
  fi
  line=$(printf '%-10s %5d s  %10s execs  %7s exec/s  corpus %5d' "$name" $((SECONDS - start)) "${execs:-?}" \
    "${rate:-?}" "$(find "$build_dir/corpus/$name" -type f | wc -l)")
  found=$(($(find "$artifacts" -type f | wc -l) - before))
  if ((rc == 0 && found == 0)); then
    summary+=("$line  ok")
    printf '%s  ok\n' "$line"
  else
    reproducer=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    # Artifacts are named by content: one found again replaces its old file, so count the log's lines.
    written=$(grep -c 'Test unit written to' "$log" || true)
    ((written > found)) && found=$written
    summary+=("$line  FOUND ($found in ${artifacts#"$root"/}, exit $rc)")
    failed+=("$name")
    printf '%s  FOUND (%d in %s, exit %d)\n' "$line" "$found" "${artifacts#"$root"/}" "$rc"
    { grep -E '^tessera fuzz finding|runtime error:|^==[0-9]+== ?ERROR|^SUMMARY' "$log" ||
      true; } | head -n 5 | sed 's/^/    /'
    printf '    log: %s\n' "$log"
    if [[ -n $reproducer ]]; then
      printf '    reproducer: %s\n    reproduce:  %s %s\n' "$reproducer" "$binary" "$reproducer"
    fi
  fi
done <"$manifest"

printf '\n==> Summary\n'
printf '%s\n' "${summary[@]}"
if ((${#failed[@]} > 0)); then
  printf '\nfuzz.sh: %d target(s) found problems: %s (reproducers above; docs/fuzzing.md says how to debug them)\n' \
    "${#failed[@]}" "${failed[*]}" >&2
  exit 1
fi
