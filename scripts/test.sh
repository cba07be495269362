#!/usr/bin/env bash
# Everything CI runs (.ci/run is this script), in three stages:
#   1. scripts/setup.sh (installs what is missing, builds ./build) and the whole test suite;
#   2. scripts/test_sanitizers.sh: the same suite built with ASan + UBSan (./build-asan);
#   3. scripts/fuzz.sh: each libFuzzer target for FUZZ_SECONDS (default 60; ./build-fuzz).
# Every stage runs even when an earlier one fails; the script fails if any did.
#   scripts/test.sh                  all three stages
#   scripts/test.sh -R Relight       extra arguments go to ctest (stages 1 and 2)
#   VITRAIL_TEST_QUICK=1 scripts/test.sh   stage 1 only (a quick local check; CI runs all)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
scripts/setup.sh
build_dir=${BUILD_DIR:-build}

failed=()
stage() {
  local name=$1 start=$SECONDS
  shift
  echo "test: $name" >&2
  if "$@"; then
    echo "test: $name passed ($((SECONDS - start)) s)" >&2
  else
    echo "test: $name FAILED ($((SECONDS - start)) s)" >&2
    failed+=("$name")
  fi
}
suite() { (cd "$root/$build_dir" && ctest --output-on-failure -j"$(nproc)" "$@"); }

stage "test suite" suite "$@"
if [ "${VITRAIL_TEST_QUICK:-0}" != 1 ]; then
  stage "test suite under ASan + UBSan" env -u BUILD_DIR scripts/test_sanitizers.sh "$@"
  stage "fuzzing" env -u BUILD_DIR scripts/fuzz.sh "${FUZZ_SECONDS:-60}"
fi
if ((${#failed[@]})); then
  echo "test: FAILED: $(IFS=,; echo "${failed[*]}")" >&2
  exit 1
fi
