#!/usr/bin/env bash
# scripts/bench_large_photo.sh [BUILD_DIR] — issue 13's bound on large photos: a 100 MP photo
# must segment in at most 3 GB peak RSS.
#
# Upscales data/photos/coffee.png to 12000x8333 (100 MP, just under the default --max-pixels)
# as a PNG, then runs `vitrail segment` on it under /usr/bin/time -v: by default, with
# --preview, and with --json (whose statistics hold the whole map, so only reported).  Prints
# wall time and peak RSS of each; exits 1 when the default or the --preview run passes 3 GB.
# Needs about 8 GB of disk in $TMPDIR and a few minutes on 2 cores.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build}
vitrail=$build/apps/vitrail
[[ -x "$vitrail" ]] || { echo "$0: no $vitrail (build first, or pass the build folder)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "$0: /usr/bin/time is needed (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/vitrail-bench-large-XXXXXX")
trap 'rm -rf "$work"' EXIT

photo=$work/photo100.png
oiiotool "$root/data/photos/coffee.png" --resize 12000x8333 -o "$photo"
limit_kb=$((3 * 1024 * 1024))
status=0
printf '%-28s %10s %10s\n' run "wall s" "peak MB"
run() {
  local name=$1 check=$2
  shift 2
  local log=$work/time.txt
  /usr/bin/time -v "$vitrail" segment "$photo" -o "$work/map.exr" --quiet "$@" >/dev/null 2>"$log"
  local kb secs
  kb=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$log")
  secs=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + t[i]; print s }' "$log")
  printf '%-28s %10s %10.0f\n' "$name" "$secs" "$(awk -v kb="$kb" 'BEGIN { print kb / 1024 }')"
  if [[ $check == yes ]] && ((kb > limit_kb)); then echo "  FAIL: over 3 GB" >&2; status=1; fi
}
run "segment" yes
run "segment --preview" yes --preview "$work/flat.jpg"
run "segment --json (reported)" no --json
exit $status
