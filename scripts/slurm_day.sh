#!/usr/bin/env bash
# One day of frames spread over a Slurm job array: each array task renders every N-th frame
# (vitrail sequence --shard K/N); --resume makes a re-submitted task skip finished frames.
# When all tasks are done, the same command with --contact-sheet/--video (and --resume)
# builds the summary from the frames on disk without rendering anything again.
#
#   MAP=window.exr OUT='frames/day_%04d.png' LAT=48.85 LON=2.35 DATE=2024-06-21 \
#     UTC_OFFSET=+02:00 FACING=120 sbatch --array=0-7 scripts/slurm_day.sh
#
# Outside Slurm it runs as shard 0 of 1 (the whole day), which is also how it is tested.
#SBATCH --job-name=vitrail-day
#SBATCH --cpus-per-task=2
#SBATCH --output=vitrail-day-%A_%a.log
set -euo pipefail
: "${MAP:?set MAP to a map source or photo}" "${OUT:?set OUT to a frame template like frames/day_%04d.png}"
: "${LAT:?}" "${LON:?}" "${DATE:?}"
vitrail=${VITRAIL:-$(dirname "$0")/../build/apps/vitrail}
k=${SLURM_ARRAY_TASK_ID:-0}
n=${SLURM_ARRAY_TASK_COUNT:-1}
mkdir -p "$(dirname "$OUT")"
exec "$vitrail" sequence "$MAP" -o "$OUT" --lat "$LAT" --lon "$LON" --date "$DATE" \
  --utc-offset "${UTC_OFFSET:-+00:00}" --facing "${FACING:-180}" \
  --from "${FROM:-06:00}" --to "${TO:-21:00}" --every "${EVERY:-10m}" \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --shard "$k/$n" --resume --json ${EXTRA:-}
