#!/usr/bin/env bash
# The README's quick start: sets up (installs what is missing, builds the program alone, not
# the tests) and runs the main job, `vitrail render`, on a photo shipped in data/, leaving
# PNGs in out/: the lit window and the flat, unlit one.  Extra arguments go to vitrail render
# (e.g. --model physical).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh vitrail
mkdir -p out
build/apps/vitrail render data/photos/coffee.png -o out/coffee.png --preview out/coffee_flat.png "$@"
echo "open out/coffee.png (lit) and out/coffee_flat.png (flat)" >&2
