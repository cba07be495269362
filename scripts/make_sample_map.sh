#!/usr/bin/env bash
# Regenerates the sample map source shipped in data/ (a rose window, see
# apps/tools/make_window.cpp).  The test suite checks that data/rose_window.exr is exactly
# what this script makes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/apps/vitrail-make-window -o data/rose_window.exr --size 512 --seed 7
echo "wrote data/rose_window.exr" >&2
