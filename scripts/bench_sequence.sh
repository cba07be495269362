#!/usr/bin/env bash
# Whole-process benchmark of a time-of-day sequence: a 96-frame day at 1920x1080 to PNG in
# one `vitrail sequence` process (on each back end), against 96 separate `vitrail relight`
# runs of the same frames (default back end), in the same run of this script (the machines are shared: only same-run ratios
# mean anything).  Target (issue 5): <= 20 s for the 96 frames.
#   scripts/bench_sequence.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
vitrail=$build/apps/vitrail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$build/apps/vitrail-make-window" -o "$work/rose1080.exr" --width 1920 --height 1080
day=(--lat 48.85 --lon 2.35 --date 2024-06-21 --utc-offset +02:00 --facing 120 --from 05:00 --to 20:50 --every 10m)

mkdir -p "$work/seq" "$work/cpu" "$work/one"
run_sequence() { # backend, folder
  echo "== vitrail sequence --backend $1: 96 frames, 1920x1080 PNG, one process"
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "   peak RSS %M KiB" "$vitrail" sequence "$work/rose1080.exr" -o "$work/$2/day_%04d.png" \
    "${day[@]}" --backend "$1" --json --quiet >"$work/$2.json"
  end=$(date +%s.%N)
  local frames wall
  frames=$(grep -c '"index"' "$work/$2.json")
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.2f", b-a}')
  echo "   $frames frames in $wall s wall, $(awk -v t="$wall" -v n="$frames" 'BEGIN{printf "%.0f", 1000*t/n}') ms per frame"
  eval "wall_$1=$wall"
}
run_sequence gl seq
run_sequence cpu cpu

echo "== 96 separate vitrail relight runs of the same frames"
# The light of each frame, as the sequence computed it (direction and sun colour).
grep '"index"' "$work/cpu.json" | sed -E 's/.*"index":([0-9]+).*"light_dir":\[([^]]*)\].*"sun_color":\[([^]]*)\].*/\1 \2 \3/' >"$work/lights"
start=$(date +%s.%N)
while read -r index dir colour; do
  "$vitrail" relight "$work/rose1080.exr" -o "$work/one/day_$(printf %04d "$index").png" \
    --light-dir="$dir" --light-color="$colour" --quiet
done <"$work/lights"
end=$(date +%s.%N)
separate=$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.2f", b-a}')
echo "   wall ${separate} s"
echo "== one sequence process vs 96 separate runs (${separate} s), target <= 20 s for the day:"
echo "   --backend gl (llvmpipe) ${wall_gl} s: $(awk -v a="$separate" -v b="$wall_gl" 'BEGIN{printf "%.1f", a/b}')x faster"
echo "   --backend cpu            ${wall_cpu} s: $(awk -v a="$separate" -v b="$wall_cpu" 'BEGIN{printf "%.1f", a/b}')x faster"
