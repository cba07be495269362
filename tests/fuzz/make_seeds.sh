#!/usr/bin/env bash
# Regenerates the fuzzers' image seeds in tests/fuzz/seeds/map_source/ with oiiotool: tiny
# files (a few pixels) of every kind read_map_source meets, so that the fuzzer starts inside
# each decoder rather than at its magic number.  The params seeds are hand-written text files,
# committed as they are.  Run from anywhere; the output is committed (total well under 300 KB).
set -euo pipefail
cd "$(dirname "$0")/seeds/map_source"
rm -f ./*.png ./*.jpg ./*.tif ./*.exr ./*.webp ./*.hdr ./*.tga ./*.bmp ./*.ppm ./*.pgm ./*.gif ./*.psd ./*.dpx
fill="--pattern fill:topleft=0.9,0.1,0.1,1:topright=0.1,0.9,0.1,1:bottomleft=0.1,0.1,0.9,0.5:bottomright=0.02,0.02,0.02,0"
o() { oiiotool --nosoftwareattrib "$@"; }

# Painted maps: 8/16-bit sRGB, grey, grey + alpha, RGBA.
o $fill 4x3 3 --ch R,G,B -d uint8 -o painted_rgb8.png
o $fill 4x3 4 --attrib oiio:UnassociatedAlpha 1 -d uint16 -o painted_rgba16.png
o $fill 3x3 4 --ch R -d uint8 -o painted_grey8.png
o $fill 2x2 4 --ch R,A --attrib oiio:UnassociatedAlpha 1 -d uint8 -o painted_grey_alpha8.png
o $fill 4x4 3 --ch R,G,B -d uint8 --compression jpeg:80 -o painted.jpg
o $fill 3x2 4 -d uint16 -o painted16.tif
o $fill 3x2 3 --ch R,G,B -d float -o painted_float.tif
o $fill 4x4 4 -d uint8 -o painted.webp
o $fill 3x2 3 --ch R,G,B -o painted.hdr
o $fill 3x2 4 -d uint8 -o painted.tga
o $fill 3x2 3 --ch R,G,B -d uint8 -o painted.bmp
o $fill 3x2 3 --ch R,G,B -d uint8 -o painted.ppm
o $fill 1x5 3 --ch R -d uint16 -o painted_1x5.pgm
o $fill 3x2 3 --ch R,G,B -d uint8 -o painted.gif
o $fill 3x2 3 --ch R,G,B -d uint16 -o painted.dpx
# (No SGI: its reader does not recognise a file by its contents, and the fuzzer's file has
# no extension.)

# The canonical EXR map source: R G B A N.* half, thickness and tile float, header attributes.
canon="--chnames R,G,B,A,thickness,N.x,N.y,N.z,tile -d half -d thickness=float -d tile=float"
canon="$canon --attrib:type=float vitrail:ref_thickness_mm 3 --attrib:type=float vitrail:window_width_m 1.2"
canon="$canon --attrib vitrail:source seed"
o --pattern constant:color=0.8,0.5,0.2,1,3,0.1,0,0.99,7 4x3 9 $canon --compression rle -o canonical.exr
o --pattern constant:color=0.8,0.5,0.2,1,3,0.1,0,0.99,7 3x2 9 $canon --compression zip -o canonical_zip.exr
o --pattern constant:color=0.8,0.5,0.2,1,3,0.1,0,0.99,7 2x2 9 $canon --compression piz --tile 16 16 -o canonical_tiled.exr
# Without normals and tiles; a float linear painted map with alpha.
o --pattern constant:color=0.3,0.6,0.9,1,2 3x3 5 --chnames R,G,B,A,thickness -d float -o map_thickness.exr
o $fill 3x2 4 -d half --compression none -o painted_half.exr
ls -l | awk '{s+=$5} END {print "map_source seeds:", NR-1, "files,", s, "bytes"}'
