#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz.cmake: clang, ASan + UBSan) in ./build-fuzz and
# runs each for SECONDS (default 60), side by side where there are cores for them.  Fails (exit 1) on any crash,
# leak, undefined behaviour, broken invariant (tests/fuzz/fuzz_checks.hpp), timeout or
# out-of-memory; the input that caused it is saved in the crash folder (printed, default
# build-fuzz/crashes/<target>/, emptied when that target's run starts).  Keep it as a regression case:
#   cp build-fuzz/crashes/<target>/crash-* tests/fuzz/regressions/<target>/
# and tests/unit/fuzz_regressions_test.cpp replays it in the ordinary suite.
#   scripts/fuzz.sh            60 s per target
#   scripts/fuzz.sh 600        longer
#   FUZZ_CRASH_DIR=/tmp/c FUZZ_TARGETS=params scripts/fuzz.sh 30
# Each run starts from the committed seeds (tests/fuzz/seeds/<target>/) and the regression
# cases; what it learns goes to build-fuzz/corpus/<target>/ and is reused by later runs there.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-60}
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS]" >&2; exit 2; }
build_dir=${BUILD_DIR:-build-fuzz}
crash_root=${FUZZ_CRASH_DIR:-$build_dir/crashes}
targets=(${FUZZ_TARGETS:-map_source params})
cxx=${FUZZ_CXX:-$(command -v clang++ || command -v clang++-14 || true)}
[ -n "$cxx" ] || { echo "fuzz: clang++ not found (scripts/setup.sh installs clang)" >&2; exit 1; }

mkdir -p "$build_dir"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
    -DVITRAIL_FUZZ=ON -DVITRAIL_BUILD_BENCH=OFF -DVITRAIL_NATIVE=OFF \
    >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
fi
if ! cmake --build "$build_dir" --target vitrail_fuzzers -j"$(nproc)" >"$build_dir/build.log" 2>&1; then
  cat "$build_dir/build.log" >&2
  echo "fuzz: build failed (log: $build_dir/build.log)" >&2
  exit 1
fi
if grep -E 'warning:' "$build_dir/build.log" >&2; then
  echo "fuzz: the fuzz build has warnings (log: $build_dir/build.log)" >&2
  exit 1
fi

# The fast unwinder (the default) for allocation stacks: see tests/sanitizers/lsan.supp.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
# Third-party leaks only, each justified there (the same file as the sanitized test suite).
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"

# One target: its run, its verdict in $build_dir/fuzz-<target>.status ("ok" or "FAILED").
fuzz_target() {
  local t=$1 exe corpus crashes log status=ok
  exe=$build_dir/tests/${t}_fuzzer
  [ -x "$exe" ] || exe=$build_dir/${t}_fuzzer
  [ -x "$exe" ] || { echo "fuzz: no fuzzer '$t'" >&2; echo FAILED >"$build_dir/fuzz-$t.status"; return; }
  corpus=$build_dir/corpus/$t
  crashes=$crash_root/$t
  # This run's findings only: a fixed finding, kept as a regression case, must not fail it.
  rm -rf "$crashes"
  mkdir -p "$corpus" "$crashes"
  local inputs=("$corpus" "$root/tests/fuzz/seeds/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && inputs+=("$root/tests/fuzz/regressions/$t")
  local args=(-max_total_time="$seconds" -timeout=30 -rss_limit_mb=2560 -print_final_stats=1
        -artifact_prefix="$crashes/")
  case $t in
    map_source) args+=(-max_len=65536) ;;
    params) args+=(-max_len=4096 -dict="$root/tests/fuzz/params.dict") ;;
  esac
  echo "fuzz: $t for ${seconds}s (crash inputs go to $crashes/)" >&2
  log=$build_dir/fuzz-$t.log
  # TMPDIR: the fuzzers' scratch file lives in the build folder, never in the source tree,
  # one folder a target (they run side by side).
  mkdir -p "$build_dir/tmp/$t"
  if TMPDIR=$root/$build_dir/tmp/$t "$exe" "${args[@]}" "${inputs[@]}" >"$log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::(number_of_executed_units|new_units_added)' "$log" | tr '\n' ' ')" >&2 || true
  else
    # What the fuzzer printed about the failure (the report is at the end, after the
    # progress lines: those are left out so that it shows).
    grep -vE '^#[0-9]+' "$log" | tail -n 60 >&2
    echo "fuzz: $t FAILED (log: $log; inputs: $crashes/)" >&2
    status=FAILED
  fi
  if compgen -G "$crashes/*" >/dev/null; then
    echo "fuzz: $t: inputs in $crashes/: $(ls "$crashes" | tr '\n' ' ')" >&2
    status=FAILED
  fi
  echo $status >"$build_dir/fuzz-$t.status"
}

# The targets side by side, one core each (each fuzzer is one process of one thread).
failed=()
pids=()
for t in "${targets[@]}"; do
  rm -f "$build_dir/fuzz-$t.status"
  fuzz_target "$t" &
  pids+=($!)
  (($(nproc) >= ${#pids[@]} + 1)) || { wait "${pids[@]}"; pids=(); }
done
((${#pids[@]} == 0)) || wait "${pids[@]}"
for t in "${targets[@]}"; do
  [ "$(cat "$build_dir/fuzz-$t.status" 2>/dev/null)" = ok ] || failed+=("$t")
done
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${targets[*]}: clean (${seconds}s each)" >&2
