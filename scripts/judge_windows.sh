#!/usr/bin/env bash
# Renders each photo given at vitrail's defaults and judges the window against the photo
# (tests/segment/judge_window.cpp): block ΔE of the preview and of the lit window, mean
# lightness, clipped glass.  Leaves the pictures in OUT (default out/judge).
#   scripts/judge_windows.sh PHOTO... [-- extra render options]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
out=${OUT:-out/judge}
mkdir -p "$out"
photos=()
while (($#)) && [ "$1" != "--" ]; do photos+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
for p in "${photos[@]}"; do
  stem=$(basename "${p%.*}")
  "$build/apps/vitrail" render "$p" -o "$out/$stem.png" --preview "$out/${stem}_flat.png" \
    --save-map "$out/$stem.exr" --quiet "$@"
  printf '%-24s %s\n' "$stem" "$("$build/tests/vitrail-judge-window" "$p" "$out/$stem.exr" "$out/${stem}_flat.png" "$out/$stem.png")"
done
