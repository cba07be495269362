#!/usr/bin/env bash
# Whole-process benchmark of `vitrail segment` and `vitrail render` on a 4000x3000 photo
# (a shipped photo upscaled with oiiotool), against G'MIC's fx_stained_glass on the same
# photo in the same run; peak memory from /usr/bin/time -v; quality of both windows scored by
# the same metrics (vitrail-measure-window).
#   scripts/bench_segment.sh [BUILD_DIR]      (default build; needs gmic, hyperfine, oiiotool)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-${BUILD_DIR:-build}}
vitrail=$build/apps/vitrail
measure=$build/tests/vitrail-measure-window
for tool in "$vitrail" "$measure"; do [ -x "$tool" ] || { echo "bench: $tool not built" >&2; exit 1; }; done
for tool in gmic hyperfine oiiotool /usr/bin/time; do command -v "$tool" >/dev/null || { echo "bench: $tool missing" >&2; exit 1; }; done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
photo=$work/photo_4000x3000.jpg
oiiotool data/photos/coffee.png --resize 4000x3000 -o "$photo"
echo "photo: $photo (coffee.png upscaled to 4000x3000, JPEG)"
echo "cores: $(nproc)"

seg=("$vitrail" segment "$photo" -o "$work/map.exr" --quiet)
ren=("$vitrail" render "$photo" -o "$work/window.png" --backend cpu --quiet)
ren_auto=("$vitrail" render "$photo" -o "$work/window_auto.png" --quiet) # the default back end (auto)
gm=(gmic -input "$photo" fx_stained_glass 40,0.1,0,1,1,0,0,0 -output "$work/gmic.png")

hyperfine --warmup 1 --runs 3 --export-json "$work/times.json" \
  -n "vitrail segment" "${seg[*]}" \
  -n "vitrail render (cpu)" "${ren[*]}" \
  -n "vitrail render (auto)" "${ren_auto[*]}" \
  -n "gmic fx_stained_glass" "${gm[*]} >/dev/null 2>&1"

peak() { /usr/bin/time -v "$@" 2>&1 >/dev/null | awk -F: '/Maximum resident/ {gsub(/ /,"",$2); printf "%.0f MB", $2/1024}'; }
echo "peak RSS: segment $(peak "${seg[@]}"), render (cpu) $(peak "${ren[@]}"), render (auto) $(peak "${ren_auto[@]}"), gmic $(peak "${gm[@]}")"

python3 - "$work/times.json" <<'PY'
import json, sys
r = {x["command"]: x["mean"] for x in json.load(open(sys.argv[1]))["results"]}
s, rd, ra, g = r["vitrail segment"], r["vitrail render (cpu)"], r["vitrail render (auto)"], r["gmic fx_stained_glass"]
print(f"mean: segment {s:.2f} s (limit 3), render {rd:.2f} s cpu / {ra:.2f} s auto (limit 4), gmic {g:.2f} s")
print(f"gmic / vitrail segment = {g/s:.1f}x, gmic / vitrail render = {g/rd:.1f}x (want >= 3x)")
PY

echo "quality (same metrics, same photo):"
echo -n "  vitrail: "; "$measure" "$photo" "$work/map.exr"
echo -n "  gmic:    "; "$measure" "$photo" "$work/gmic.png"
