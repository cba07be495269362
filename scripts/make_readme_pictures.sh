#!/usr/bin/env bash
# Makes the README's pictures: for each shipped photo, the photo, the flat window (segment
# --preview) and the relit window (render), all at vitrail's defaults, beside G'MIC's
# fx_stained_glass at its defaults, 1280 pixels wide, in docs/images/<photo>.png.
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
  "$vitrail" render "$photo" -o "$work/lit.png" --preview "$work/flat.png" --quiet
  # fx_stained_glass takes its arguments explicitly: these are its G'MIC plug-in defaults.
  gmic -input "$photo" fx_stained_glass 40,0.1,0,1,1,0,0,0 -output "$work/gmic.png" >/dev/null 2>&1
  oiiotool "$photo" -ch R,G,B "$work/gmic.png" -ch R,G,B "$work/flat.png" "$work/lit.png" --mosaic 4x1 \
    --resize 1280x0 -d uint8 -o "docs/images/$name.png"
  echo "docs/images/$name.png"
done
# The cartoon beside the lit window (issue 12): a 0.6 m window, its SVG drawn by librsvg.
"$vitrail" render data/photos/coffee.png -o "$work/lit.png" --window-width 0.6 --pattern "$work/cartoon.svg" --quiet
width=$(oiiotool --info "$work/lit.png" | sed -E 's/.*: *([0-9]+) x.*/\1/')
rsvg-convert -w "$width" -b white "$work/cartoon.svg" -o "$work/cartoon.png"
oiiotool "$work/lit.png" -ch R,G,B "$work/cartoon.png" -ch R,G,B --mosaic 2x1 --resize 1280x0 -d uint8 \
  -o docs/images/cartoon_coffee.png
echo docs/images/cartoon_coffee.png
