#!/usr/bin/env bash
# Installs what vitrail needs from Debian's packages (only what is missing; quiet when all is
# there) and builds it in ./build (Release).  Idempotent: run it as often as you like.
#   scripts/setup.sh               install + configure + build everything (tests included)
#   scripts/setup.sh vitrail       ... but build only these targets (the demo needs only vitrail)
#   scripts/setup.sh --no-build    install only
#   BUILD_DIR=out scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

# clang + libclang-rt-14-dev: libFuzzer and clang's sanitizer runtimes (scripts/fuzz.sh);
# g++ brings its own ASan/UBSan runtimes (scripts/test_sanitizers.sh).
# colord-data: the CIE 1931 colour-matching functions and CIE illuminants that --model
# physical reads at run time (GPL data: installed, never copied into this repository).
# opencv-data: the Haar cascades with which segment finds faces to paint (read at run time).
# dpkg-dev: dpkg-shlibdeps, with which cpack finds the Debian package's dependencies.
# tzdata: the tz database that --tz names zones from (read at run time).
# libcairo2-dev, libpolyclipping-dev: the cartoon's PDF pages and its cut lines (--pattern);
# librsvg2-bin, poppler-utils: the tests read the SVG and the PDF back with rsvg-convert and pdfinfo.
# chromium: the browser test opens the interactive window (-o FILE.html) in headless Chromium
# (tests/web/browser_test.cpp); vitrail itself never needs it.
packages=(cmake g++ make pkg-config libcairo2-dev libpolyclipping-dev librsvg2-bin poppler-utils
  libopencv-dev libopencv-contrib-dev libopenimageio-dev openimageio-tools
  libcli11-dev libosmesa6-dev libegl-dev libgtest-dev libbenchmark-dev
  clang libclang-rt-14-dev colord-data opencv-data dpkg-dev tzdata chromium)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq >/dev/null
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
[ "${1:-}" = "--no-build" ] && exit 0

build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
# Quiet on success; the whole log on failure.
if ! cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}" >"$build_dir/build.log" 2>&1; then
  cat "$build_dir/build.log" >&2
  echo "setup: build failed (log: $build_dir/build.log)" >&2
  exit 1
fi
grep -E 'warning:' "$build_dir/build.log" >&2 || true
