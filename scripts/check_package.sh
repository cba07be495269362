#!/usr/bin/env bash
# Builds the Debian package as it is given to others and checks it.  The package's build is
# its own (./build-package): Release with -DVITRAIL_NATIVE=OFF, code for any x86-64 CPU, not
# the -march=native build the tests run (issue 17, item 8).  It holds bin/vitrail, the man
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
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DVITRAIL_NATIVE=OFF -DVITRAIL_BUILD_TESTS=OFF \
    -DVITRAIL_BUILD_BENCH=OFF >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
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
# package cannot assume.
wide=$(objdump -d --no-show-raw-insn "$vitrail" | grep -cE '%[yz]mm[0-9]' || true)
if [ "$wide" -ne 0 ]; then
  echo "check_package: the packaged vitrail has $wide instructions on AVX registers: not built for any x86-64" >&2
  status=1
fi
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
