#!/usr/bin/env bash
# The README's quick start: sets up (installs what is missing, builds) and runs the main job
# on a sample shipped in data/, leaving a PNG in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p out
build/apps/vitrail relight data/rose_window.exr -o out/rose_window.png "$@"
echo "open out/rose_window.png" >&2
