#!/usr/bin/env bash
# scripts/bench_memory.sh [BUILD_DIR] — peak memory of `vitrail render` against photo size.
#
# Upscales data/photos/coffee.png (oiiotool, Lanczos) to 1, 3, 6 and 12 megapixels (4:3), runs
# `vitrail render PHOTO -o OUT.png` with the default back end and with --backend cpu under
# /usr/bin/time -v, and prints the peak resident set size in MB and MB per megapixel.  Then it
# fits RSS = a + b * MP by least squares for each back end and checks (exit 1 otherwise):
#   - the 4000x3000 (12 MP) render stays under 1500 MB;
#   - growth is no worse than linear: the log-log slope between the two largest sizes is at
#     most 1.1, and no point lies more than 10 % above the fitted line.
# Takes a few minutes on 2 cores.  Work files go to a temporary folder, removed at the end.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build}
vitrail=$build/apps/vitrail
[[ -x "$vitrail" ]] || { echo "$0: no $vitrail (build first, or pass the build folder)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "$0: /usr/bin/time is needed (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/vitrail-bench-memory-XXXXXX")
trap 'rm -rf "$work"' EXIT

sizes=("1155x866" "2000x1500" "2828x2121" "4000x3000")
results=$work/results.txt
: >"$results"
printf '%-10s %-8s %8s %10s %10s %8s\n' backend size MP "peak MB" "MB/MP" "seconds"
for size in "${sizes[@]}"; do
  photo=$work/photo_$size.png
  oiiotool "$root/data/photos/coffee.png" --resize:filter=lanczos3 "$size" -o "$photo"
  w=${size%x*} h=${size#*x}
  mp=$(awk -v w="$w" -v h="$h" 'BEGIN { printf "%.4f", w * h / 1e6 }')
  for backend in auto cpu; do
    log=$work/time_${backend}_$size.txt
    /usr/bin/time -v "$vitrail" render "$photo" -o "$work/out.png" --backend "$backend" --quiet 2>"$log"
    kb=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$log")
    secs=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + t[i]; print s }' "$log")
    mb=$(awk -v kb="$kb" 'BEGIN { printf "%.1f", kb / 1024 }')
    per=$(awk -v mb="$mb" -v mp="$mp" 'BEGIN { printf "%.1f", mb / mp }')
    printf '%-10s %-8s %8s %10s %10s %8s\n' "$backend" "$size" "$mp" "$mb" "$per" "$secs"
    echo "$backend $mp $mb" >>"$results"
  done
done

echo
awk '
  { n[$1]++; x[$1, n[$1]] = $2; y[$1, n[$1]] = $3 }
  END {
    status = 0
    for (b in n) {
      sx = sy = sxx = sxy = 0
      for (i = 1; i <= n[b]; ++i) { sx += x[b, i]; sy += y[b, i]; sxx += x[b, i] ^ 2; sxy += x[b, i] * y[b, i] }
      slope = (n[b] * sxy - sx * sy) / (n[b] * sxx - sx * sx)
      icept = (sy - slope * sx) / n[b]
      worst = 0
      for (i = 1; i <= n[b]; ++i) { r = y[b, i] / (icept + slope * x[b, i]) - 1; if (r > worst) worst = r }
      k = n[b]
      loglog = log(y[b, k] / y[b, k - 1]) / log(x[b, k] / x[b, k - 1])
      printf "%-5s fit: RSS = %.0f MB + %.1f MB/MP * MP; largest point above the line by %.1f %%; log-log slope (6 -> 12 MP) %.2f; 12 MP: %.0f MB\n", b, icept, slope, 100 * worst, loglog, y[b, k]
      if (y[b, k] >= 1500) { print "  FAIL: 4000x3000 needs 1500 MB or more"; status = 1 }
      if (loglog > 1.1 || worst > 0.10) { print "  FAIL: growth is worse than linear"; status = 1 }
    }
    exit status
  }' "$results"
