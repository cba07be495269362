#!/usr/bin/env bash
# Whole-process benchmark of a time-of-day sequence: a 96-frame day at 1920x1080 to PNG in
# one `vitrail sequence` process, against 96 separate `vitrail relight` runs of the same
# frames, in the same run of this script (the machines are shared: only same-run ratios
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

mkdir -p "$work/seq" "$work/one"
echo "== vitrail sequence: 96 frames, 1920x1080 PNG, one process"
/usr/bin/time -f "   wall %e s, peak RSS %M KiB" "$vitrail" sequence "$work/rose1080.exr" -o "$work/seq/day_%04d.png" \
  "${day[@]}" --json --quiet >"$work/seq.json"
frames=$(grep -c '"index"' "$work/seq.json")
total_ms=$(tail -n 1 "$work/seq.json" | sed -E 's/.*"total_ms":([0-9.]+).*/\1/')
echo "   $frames frames; in-process total ${total_ms} ms, $(awk -v t="$total_ms" -v n="$frames" 'BEGIN{printf "%.1f", t/n}') ms per frame"

echo "== 96 separate vitrail relight runs of the same frames"
# The light of each frame, as the sequence computed it (direction and sun colour).
grep '"index"' "$work/seq.json" | sed -E 's/.*"index":([0-9]+).*"light_dir":\[([^]]*)\].*"sun_color":\[([^]]*)\].*/\1 \2 \3/' >"$work/lights"
start=$(date +%s.%N)
while read -r index dir colour; do
  "$vitrail" relight "$work/rose1080.exr" -o "$work/one/day_$(printf %04d "$index").png" \
    --light-dir="$dir" --light-color="$colour" --quiet
done <"$work/lights"
end=$(date +%s.%N)
separate=$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.2f", b-a}')
seq_s=$(awk -v t="$total_ms" 'BEGIN{printf "%.2f", t/1000}')
echo "   wall ${separate} s"
echo "== sequence ${seq_s} s vs separate runs ${separate} s: $(awk -v a="$separate" -v b="$seq_s" 'BEGIN{printf "%.1f", a/b}')x faster (target <= 20 s)"
