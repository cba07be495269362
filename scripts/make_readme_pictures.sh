#!/usr/bin/env bash
# Makes the README's pictures: for each shipped photo, the photo, the flat window (segment
# --preview) and the relit window (render, low afternoon sun from the upper left) side by
# side, 960 pixels wide, in docs/images/<photo>.png.
#   scripts/make_readme_pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-${BUILD_DIR:-build}}
vitrail=$build/apps/vitrail
[ -x "$vitrail" ] || { echo "pictures: $vitrail not built" >&2; exit 1; }
mkdir -p docs/images
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for photo in data/photos/*.png data/photos/*.jpg; do
  name=$(basename "${photo%.*}")
  "$vitrail" render "$photo" -o "$work/lit.png" --preview "$work/flat.png" --backend cpu \
    --light-dir -0.35,0.4,-1 --exposure 1.2 --tonemap reinhard --quiet
  oiiotool "$photo" -ch R,G,B "$work/flat.png" "$work/lit.png" --mosaic 3x1 \
    --resize 960x0 -d uint8 -o "docs/images/$name.png"
  echo "docs/images/$name.png"
done
