#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer in ./build-asan
# (g++, the production compiler) and runs the whole test suite against it.  The CLI tests
# spawn the vitrail executable of the same build, so the program is checked too, not only
# the library.  Any report fails the run: UB is not recoverable, ASan and LSan halt, and the
# sanitizers exit with 86, a status no vitrail command uses (a report cannot pass for an
# expected "exit 1").
#   scripts/test_sanitizers.sh               configure if needed, build, run every test, as
#                                            shards: a share of a binary's tests per process
#   scripts/test_sanitizers.sh -R Config     extra arguments go to ctest (one process a test)
#   BUILD_DIR=out scripts/test_sanitizers.sh
# Suppressions (third-party allocations only, each justified): tests/sanitizers/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build_dir=${BUILD_DIR:-build-asan}
mkdir -p "$build_dir"

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  # -O1 keeps the sanitized suite quick to build and run; -g1 gives file:line in reports.
  # The CLI and the tests, whose speed matters little, are built at -O0 (half the build time);
  # they are still instrumented.
  # A unity build (16 sources a unit) compiles the headers (OpenCV, OIIO, GoogleTest) once per
  # batch instead of once per file: a third less time for the library, as much again for the
  # tests.  The ordinary build stays one object per source (check_kernels_inline.sh reads
  # the kernels' objects by name).
  # Asserts stay on (no NDEBUG): this is a checking build.  It is portable, as the default
  # build is: the kernels' copies for each x86-64 level are the code that ships.  No benchmarks: they time, not test.
  # -Wno-maybe-uninitialized: GCC warns falsely inside libstdc++ (<regex>) under ASan; GCC's
  # manual: "sanitizers tend to increase the rate of false positive warnings, most notably
  # those around -Wmaybe-uninitialized".  The normal build keeps the warning.
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1 $sanitize -Wno-maybe-uninitialized" \
    -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="$sanitize" \
    -DCMAKE_SHARED_LINKER_FLAGS_SANITIZE="$sanitize" \
    -DVITRAIL_OUTER_COMPILE_OPTIONS=-O0 \
    -DVITRAIL_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 -DVITRAIL_TEST_SHARDS=ON \
    >"$build_dir/configure.log" 2>&1 ||
    { cat "$build_dir/configure.log" >&2; exit 1; }
elif ! grep -q '^VITRAIL_TEST_SHARDS:BOOL=ON' "$build_dir/CMakeCache.txt"; then
  cmake -DVITRAIL_TEST_SHARDS=ON "$build_dir" >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
fi
if ! cmake --build "$build_dir" -j"$(nproc)" >"$build_dir/build.log" 2>&1; then
  cat "$build_dir/build.log" >&2
  echo "test_sanitizers: build failed (log: $build_dir/build.log)" >&2
  exit 1
fi
if grep -E 'warning:' "$build_dir/build.log" >&2; then
  echo "test_sanitizers: the sanitized build has warnings (log: $build_dir/build.log)" >&2
  exit 1
fi

# Inherited by every test and by every vitrail process the tests start.
# The fast unwinder (the default) for allocation stacks: see tests/sanitizers/lsan.supp.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:exitcode=86:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0:print_summary=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:report_error_type=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
# The GL tests and the CLI's GL back end must not write a shader cache under $HOME.
export MESA_SHADER_CACHE_DISABLE=true

# What runs here is what ASan and UBSan can find something in: every library test, every
# hostile input of the corpus through every command, the faults, the CLI's contracts.  Left
# out, by name (they run in the ordinary suite):
#  - the two tests of resident memory (flat over 200 frames / repeated loads), which ASan
#    makes meaningless: its quarantine keeps freed blocks and its allocator and shadow grow;
#  - the option sweeps (Options.*): every option's text at and beyond its range, i.e. the
#    parameter parser, which scripts/fuzz.sh's params target drives under the same two
#    sanitizers with far more inputs;
#  - the determinism tests (Determinism.*, and the segment tests of the same kind:
#    SegmentCli.ByteIdenticalAtAnyThreadCount, GlassCharacter.ReproducibleAtAnyThread...,
#    Segment.SameMapAtAnyThreadCount...): the same runs repeated and compared byte for byte,
#    which under ASan repeat the paths that other tests already run once;
#  - the window-quality measures (DefaultRender.*, DefaultPaint.*, their Shipped/ photos, and
#    Segment.MeetsTheContractOnSyntheticPhotos, Segment/ShippedPhoto.*, Models/LitAppearance.*,
#    PieceSize.*, FullSizeLead.*, SegmentCli.AWindowOfAPhysicalSizeIsBuildableAtItsDefaults,
#    GlassFor.*, Paint.ZeroPaintsNothingAndTwoPaintsDarker, and the photos fetched from Debian,
#    SamplePhotos.Fetch and TuningSet/SamplePhoto.*): default segment and render runs, the
#    corpus's own paths (faces and paint included), repeated on more photos and settings to
#    grade how the window looks (about 100 s of the sanitized suite's 675, 2026-12-22);
#  - the large-photo tests (LargePhoto.*): memory measured and limited with ulimit -v, which
#    a sanitizer's shadow memory would make meaningless;
#  - the browser tests (Browser.*): what they check is the page in Chromium; the vitrail runs
#    that write the page are WindowPageCli.*'s, which run here.
# The whole suite runs as shards (tests/CMakeLists.txt, VITRAIL_TEST_SHARDS): each a share of
# one binary's tests in one process, the left-out tests named in GoogleTest's filter.  Extra
# arguments select tests by name, as in the ordinary suite: those run one process a test.
exclude='GlFrames.MemoryIsFlatOver200Frames:GlFrames.MemoryIsFlatOverRepeatedLoads:Options.*:Determinism.*'
exclude+=':DefaultRender.*:DefaultPaint.*:Shipped/DefaultRender.*:Shipped/DefaultPaint.*'
exclude+=':Segment.MeetsTheContractOnSyntheticPhotos:TuningSet/SamplePhoto.*:PieceSize.*:FullSizeLead.*:LargePhoto.*:Browser.*'
exclude+=':Segment/ShippedPhoto.*:Models/LitAppearance.*:SegmentCli.AWindowOfAPhysicalSizeIsBuildableAtItsDefaults'
exclude+=':GlassFor.*:Paint.ZeroPaintsNothingAndTwoPaintsDarker'
exclude+=':SegmentCli.ByteIdenticalAtAnyThreadCount:GlassCharacter.ReproducibleAtAnyThreadCountAndChangedByTheSeed'
exclude+=':Segment.SameMapAtAnyThreadCountAndSeedChangesOnlyTheGlass'
cd "$build_dir"
if (($# == 0)); then
  GTEST_FILTER="-$exclude" ctest --output-on-failure -j"$(nproc)" -L '^shard$' \
    -E '^(SamplePhotos\.Fetch|vitrail_sample_tests/.*)$'
else
  regex="^($(sed -e 's/\./\\./g' -e 's/\*/.*/g' -e 's/:/|/g' <<<"$exclude")|SamplePhotos\.Fetch)\$"
  ctest --output-on-failure -j"$(nproc)" -LE '^shard$' -E "$regex" "$@"
fi
