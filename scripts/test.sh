#!/usr/bin/env bash
# The README's test command.  Every stage is timed, every stage runs even when an earlier one
# failed, and the script fails if any did.
#   scripts/test.sh            install what is missing, build (./build, Release), run the
#                              test suite: about 6 minutes from a clean clone on 2 cores (.ci/run, --all: 14; 2026-12-22)
#   scripts/test.sh --all      also: the Debian package, the suite built with AddressSanitizer
#                              and UndefinedBehaviorSanitizer (./build-asan), and each libFuzzer
#                              target for FUZZ_SECONDS (default 20; ./build-fuzz).  CI runs
#                              this (.ci/run).
#   scripts/test.sh [--all] -R Relight     extra arguments go to ctest (suite stages)
set -euo pipefail
cd "$(dirname "$0")/.."
all=0
if [ "${1:-}" = "--all" ]; then
  all=1
  shift
fi
build_dir=${BUILD_DIR:-build}

failed=()
report=()
stage() {
  local name=$1 start=$SECONDS
  shift
  echo "test: $name" >&2
  if "$@"; then
    echo "test: $name passed ($((SECONDS - start)) s)" >&2
    report+=("$(printf '%-34s %5d s  passed' "$name" $((SECONDS - start)))")
  else
    echo "test: $name FAILED ($((SECONDS - start)) s)" >&2
    report+=("$(printf '%-34s %5d s  FAILED' "$name" $((SECONDS - start)))")
    failed+=("$name")
  fi
}
# A failed test is run once more, and the log shows both runs; a test that fails twice fails
# the stage.  The one flaky test there was, Corpus.StandardInput (once in about twenty runs,
# 2026-12-16 to 12-21, once under ASan where no rerun is made), was not the machines: standard
# input's buffer had a random name, and OpenImageIO gave one whose tail ended in "Qt" to its
# film reader.  Inputs are now opened by their content (lib/core/image_input.hpp).
# The speed guards (label `speed`) are never rerun: a rerun is a second chance for a
# regression to pass; they take the median of several rounds in one process instead.
suite() {
  local failed=0
  (cd "$build_dir" && ctest --output-on-failure -j"$(nproc)" --repeat until-pass:2 -LE speed "$@") || failed=1
  (cd "$build_dir" && ctest --output-on-failure -L speed "$@") || failed=1
  return $failed
}

stage "install missing packages" scripts/setup.sh --no-build
stage "build" scripts/setup.sh
if ((${#failed[@]} == 0)); then
  stage "test suite" suite "$@"
  if ((all)); then
    # The package from the suite's own build when that is portable (the default), as it is
    # tested; from a portable build of its own when it is not.
    package_build=()
    grep -q '^VITRAIL_NATIVE:BOOL=OFF' "$build_dir/CMakeCache.txt" 2>/dev/null && package_build=("$build_dir")
    stage "Debian package" scripts/check_package.sh "${package_build[@]}"
    stage "test suite under ASan + UBSan" env -u BUILD_DIR scripts/test_sanitizers.sh "$@"
    stage "fuzzing" env -u BUILD_DIR scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
  fi
fi
echo "test: stages (total $SECONDS s):" >&2
printf 'test:   %s\n' "${report[@]}" >&2
if ((${#failed[@]})); then
  echo "test: FAILED: $(IFS=,; echo "${failed[*]}")" >&2
  exit 1
fi
