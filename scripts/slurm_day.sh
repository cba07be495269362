#!/usr/bin/env bash
# One day of frames spread over a Slurm job array: each array task renders every N-th frame
# (vitrail sequence --shard K/N); --resume makes a re-submitted task skip finished frames.
# When all tasks are done, the same command with --contact-sheet/--video (and --resume)
# builds the summary from the frames on disk without rendering anything again.
#
#   MAP=window.exr OUT='frames/day_%04d.png' LAT=48.85 LON=2.35 DATE=2024-06-21 \
#     TZ_NAME=Europe/Paris FACING=120 sbatch --array=0-7 scripts/slurm_day.sh
#
# The local times need a zone: TZ_NAME (an IANA name, daylight saving included) or
# UTC_OFFSET (+HH:MM); vitrail refuses to guess one.
#
# Outside Slurm it runs as shard 0 of 1 (the whole day), which is also how it is tested.
#SBATCH --job-name=vitrail-day
#SBATCH --cpus-per-task=2
#SBATCH --output=vitrail-day-%A_%a.log
set -euo pipefail
: "${MAP:?set MAP to a map source or photo}" "${OUT:?set OUT to a frame template like frames/day_%04d.png}"
: "${LAT:?}" "${LON:?}" "${DATE:?}"
if [ -n "${TZ_NAME:-}" ]; then zone=(--tz "$TZ_NAME")
elif [ -n "${UTC_OFFSET:-}" ]; then zone=(--utc-offset "$UTC_OFFSET")
else echo "slurm_day.sh: set TZ_NAME (e.g. Europe/Paris) or UTC_OFFSET (e.g. +02:00)" >&2; exit 2
fi
vitrail=${VITRAIL:-$(dirname "$0")/../build/apps/vitrail}
k=${SLURM_ARRAY_TASK_ID:-0}
n=${SLURM_ARRAY_TASK_COUNT:-1}
mkdir -p "$(dirname "$OUT")"
exec "$vitrail" sequence "$MAP" -o "$OUT" --lat "$LAT" --lon "$LON" --date "$DATE" \
  "${zone[@]}" --facing "${FACING:-180}" \
  --from "${FROM:-06:00}" --to "${TO:-21:00}" --every "${EVERY:-10m}" \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --shard "$k/$n" --resume --json ${EXTRA:-}
