#!/usr/bin/env bash
# Builds the Debian package as it is given to others and checks it.  The package is made from
# a portable build (-DVITRAIL_NATIVE=OFF, the default: code for any x86-64 CPU, the kernels in
# copies for each x86-64 level; issue 17, item 8): the tests' own build when it is one
# (scripts/test.sh gives it), else a build of its own in ./build-package.  It holds bin/vitrail, the man
# page and the bash completion; it depends on the libraries the program links and on
# colord-data, opencv-data and tzdata; the packaged program uses no instruction beyond the
# x86-64 baseline (no AVX register in its code); and it runs a real job: a photo rendered to
# a lit window, checked for its size and its report.
#   scripts/check_package.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-package}
mkdir -p "$build_dir"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  # A unity build (16 sources a unit, as the sanitized suite's): the headers (OpenCV, OIIO)
  # compiled once a batch, the same code, in about half the time on CI's 2 cores.
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DVITRAIL_NATIVE=OFF -DVITRAIL_BUILD_TESTS=OFF \
    -DVITRAIL_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 \
    >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
fi
grep -q '^VITRAIL_NATIVE:BOOL=OFF' "$build_dir/CMakeCache.txt" ||
  { echo "check_package: $build_dir is not configured with -DVITRAIL_NATIVE=OFF" >&2; exit 1; }
cmake --build "$build_dir" -j"$(nproc)" --target vitrail vitrail_docs >"$build_dir/build.log" 2>&1 ||
  { cat "$build_dir/build.log" >&2; echo "check_package: build failed" >&2; exit 1; }
(cd "$build_dir" && cpack -G DEB >cpack.log 2>&1) || { cat "$build_dir/cpack.log" >&2; exit 1; }
deb=$(ls -t "$build_dir"/vitrail_*.deb | head -n 1)
status=0
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/vitrail ./usr/share/man/man1/vitrail.1 ./usr/share/bash-completion/completions/vitrail; do
  grep -q " $f\$" <<<"$contents" || { echo "check_package: $deb lacks $f" >&2; status=1; }
done
depends=$(dpkg-deb -f "$deb" Depends)
for d in colord-data opencv-data tzdata libopenimageio libopencv-core libosmesa6 libc6; do
  grep -q "$d" <<<"$depends" || { echo "check_package: $deb does not depend on $d (Depends: $depends)" >&2; status=1; }
done
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$deb" "$scratch"
vitrail=$scratch/usr/bin/vitrail
# The x86-64 baseline has SSE2's xmm registers; AVX's ymm and AVX-512's zmm mean a CPU the
# package cannot assume, except in the kernels' copies for x86-64-v3 and v4, which the
# loader chooses only on a CPU that has them (lib/backend/cpu/kernel_targets.hpp).  Those
# copies must be there: without them the package's kernels are not vectorised at all.
# The package's program is stripped of its symbols: the instructions are read, by function,
# in the build's own program, after checking that its code is the package's byte for byte.
built=$build_dir/apps/vitrail
objcopy -O binary --only-section=.text "$built" "$scratch/built.text"
objcopy -O binary --only-section=.text "$vitrail" "$scratch/packaged.text"
cmp -s "$scratch/built.text" "$scratch/packaged.text" ||
  { echo "check_package: the packaged vitrail's code is not $built's" >&2; status=1; }
listing=$(objdump -d --no-show-raw-insn "$built")
wide=$(awk '/^[0-9a-f]+ <.*>:$/ { clone = ($2 ~ /\.arch_x86_64_v[34]>:$/) }
            /%[yz]mm[0-9]/ && !clone { n++ } END { print n + 0 }' <<<"$listing")
if [ "$wide" -ne 0 ]; then
  echo "check_package: the packaged vitrail has $wide instructions on AVX registers outside the kernels' AVX copies: not built for any x86-64" >&2
  status=1
fi
for kernel in paper_kernel_row physical_kernel_row encode_plane; do
  for level in v4 v3 v2; do
    grep -qE "^[0-9a-f]+ <_ZN.*${kernel}.*\.arch_x86_64_${level}>:\$" <<<"$listing" ||
      { echo "check_package: the packaged vitrail has no x86-64-$level copy of $kernel" >&2; status=1; }
  done
done
"$vitrail" --version >/dev/null || { echo "check_package: the packaged vitrail does not run" >&2; status=1; }
if ! report=$("$vitrail" render data/photos/chelsea.png -o "$scratch/lit.png" --backend cpu --json --quiet); then
  echo "check_package: the packaged vitrail failed to render data/photos/chelsea.png" >&2
  status=1
else
  size=$(oiiotool --info "$scratch/lit.png" 2>/dev/null | grep -oE '[0-9]+ x +[0-9]+' | tr -d ' ')
  [ "$size" = "451x300" ] || { echo "check_package: the packaged render wrote '$size', not 451x300" >&2; status=1; }
  grep -q '"backend":"cpu"' <<<"$report" || { echo "check_package: the render's report names no CPU back end: $report" >&2; status=1; }
fi
[ $status -eq 0 ] && echo "check_package: $deb ($(du -h "$deb" | cut -f1)), x86-64 baseline, renders: $depends" >&2
exit $status
