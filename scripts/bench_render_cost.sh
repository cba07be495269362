#!/usr/bin/env bash
# What a whole 12 MP `render` costs against another build of vitrail, in one run (issue 11:
# at most 20% more than the build before the window's design changed, 265239c):
#   git worktree add /tmp/vitrail-old 265239c
#   cmake -S /tmp/vitrail-old -B /tmp/vitrail-old/build -DCMAKE_BUILD_TYPE=Release
#   cmake --build /tmp/vitrail-old/build -j2 --target vitrail
#   scripts/bench_render_cost.sh /tmp/vitrail-old/build/apps/vitrail [BUILD_DIR] [LIMIT]
# Both render the same 4000x3000 photo (coffee.png upscaled) at their defaults on the CPU,
# alternated by hyperfine; exits 1 when this build's mean passes LIMIT (default 1.2) times
# the other's.
set -euo pipefail
cd "$(dirname "$0")/.."
other=${1:?usage: bench_render_cost.sh OTHER_VITRAIL [BUILD_DIR] [LIMIT]}
build=${2:-${BUILD_DIR:-build}}
limit=${3:-1.2}
vitrail=$build/apps/vitrail
for tool in "$vitrail" "$other"; do [ -x "$tool" ] || { echo "bench: $tool not built" >&2; exit 1; }; done
for tool in hyperfine oiiotool; do command -v "$tool" >/dev/null || { echo "bench: $tool missing" >&2; exit 1; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
photo=$work/photo_4000x3000.jpg
oiiotool data/photos/coffee.png --resize 4000x3000 -o "$photo"
hyperfine --warmup 1 --runs 5 --export-json "$work/times.json" \
  -n "this build" "$vitrail render $photo -o $work/new.png --backend cpu --quiet" \
  -n "other build" "$other render $photo -o $work/old.png --backend cpu --quiet"
python3 - "$work/times.json" "$limit" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
new, old, limit = r["this build"]["mean"], r["other build"]["mean"], float(sys.argv[2])
print(f"12 MP render: this build {new:.2f} s, the other {old:.2f} s: {new/old:.2f}x (limit {limit}x)")
sys.exit(0 if new <= limit * old else 1)
PY
