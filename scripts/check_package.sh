#!/usr/bin/env bash
# Builds the Debian package (cpack, from an existing build) and checks it: it holds
# bin/vitrail, the man page and the bash completion; it depends on the libraries the program
# links and on colord-data, opencv-data and tzdata; and the packaged program runs.
#   scripts/check_package.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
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
"$scratch/usr/bin/vitrail" --version >/dev/null || { echo "check_package: the packaged vitrail does not run" >&2; status=1; }
[ $status -eq 0 ] && echo "check_package: $deb ($(du -h "$deb" | cut -f1)): $depends" >&2
exit $status
