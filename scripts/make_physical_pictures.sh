#!/usr/bin/env bash
# Makes the README's pictures of issue 7 in docs/images/:
#   paper_vs_physical.png  the rose window under the paper model and the physical model
#   thickness_hue.png      the same glass 1x, 2x and 4x as thick: paper (top), physical (bottom)
#   glass_character.png    plain glass and seedy/streaky/hammered glass under a raking light
#   day_light_pools.png    an afternoon in the room behind a south-west rose window (--scene)
#   scripts/make_physical_pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-${BUILD_DIR:-build}}
vitrail=$build/apps/vitrail
[ -x "$vitrail" ] || { echo "pictures: $vitrail not built" >&2; exit 1; }
mkdir -p docs/images
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rose=data/rose_window.exr
light=(--light-dir 0.3,0.45,-1 --backend cpu --quiet)

# Paper and physical model, same map, same light.
"$vitrail" relight "$rose" -o "$work/paper.png" "${light[@]}"
"$vitrail" relight "$rose" -o "$work/physical.png" --model physical "${light[@]}"
oiiotool "$work/paper.png" "$work/physical.png" --mosaic 2x1 --resize 960x0 -d uint8 -o docs/images/paper_vs_physical.png
echo docs/images/paper_vs_physical.png

# Thickness: the map's glass is 3 mm; a reference thickness of 3, 1.5 and 0.75 mm makes it
# 1, 2 and 4 times as thick as the glass that transmits the map's colour.
row=()
for model in paper physical; do
  for ref in 3 1.5 0.75; do
    "$vitrail" relight "$rose" -o "$work/t_${model}_$ref.png" --model "$model" --ref-thickness "$ref" "${light[@]}"
    row+=("$work/t_${model}_$ref.png")
  done
done
oiiotool "${row[@]}" --mosaic 3x2 --resize 960x0 -d uint8 -o docs/images/thickness_hue.png
echo docs/images/thickness_hue.png

# Glass character: a photo at twice its size (the texture is sized to the lead, so it shows
# as it would in a large print), plain and with every effect, a raking light from the right.
oiiotool data/photos/astronaut.png -ch R,G,B --resize 200% -o "$work/astronaut2x.png"
graze=(--light-dir 0.9,0.3,-0.3 --backend cpu --quiet --exposure 0.5)
"$vitrail" render "$work/astronaut2x.png" -o "$work/plain.png" "${graze[@]}"
"$vitrail" render "$work/astronaut2x.png" -o "$work/character.png" "${graze[@]}" \
  --bubbles 4 --streaks 0.6 --surface hammered --blown 0.5
oiiotool "$work/plain.png" --cut 640x480+420+260 "$work/character.png" --cut 640x480+420+260 --mosaic 2x1 \
  --resize 960x0 -d uint8 -o docs/images/glass_character.png
echo docs/images/glass_character.png

# An afternoon in the room: 21 June in Paris, a 1.6 m rose window facing south-west (225
# degrees) 1.6 m above the floor, 14:00 to 19:00 every hour, the sun's spectrum per frame.
"$vitrail" sequence "$rose" -o "$work/w_%02d.png" --scene "$work/s_%02d.png" --lat 48.85 --lon 2.35 \
  --date 2026-06-21 --from 14:00 --to 19:00 --every 60m --utc-offset +02:00 --facing 225 --model physical \
  --window-width 1.6 --sill-height 1.6 --room 5,8,4 --sky 0.25,0.35,0.55 --tonemap aces --exposure 3 \
  --scene-width 640 --scene-height 420 --backend cpu --quiet
oiiotool "$work"/s_0[0-5].png --mosaic 3x2 --resize 960x0 -d uint8 -o docs/images/day_light_pools.png
echo docs/images/day_light_pools.png
