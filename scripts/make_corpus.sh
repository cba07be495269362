#!/usr/bin/env bash
# scripts/make_corpus.sh DIR — writes the hostile-input corpus of issue 6 into DIR.
#
# Every case is generated here: a few images come from oiiotool and vitrail-make-window, the
# rest (hand-made headers, odd PNGs, EXR maps with bad channels, a CMYK JPEG, palette and
# TOML files) from the Python below, standard library only.  Nothing is downloaded and no
# binary is committed.  The expected outcome of each case lives in the test that drives the
# commands over it (tests/hardening/corpus_cases.cpp), not here.
#
#   photo cases   *.png *.jpg *.tif *.exr *.webp   zero-byte, garbage, truncated, huge headers,
#                                                  tiny, 16-bit, float, grey, alpha, palette, CMYK
#   map cases     map_*.exr                        NaN/Inf, missing/extra channels, thickness,
#                                                  normals, header attributes
#   palettes      palette_*.txt (and a folder)     for --palette
#   configs       config_*.toml (and a folder)     for --config
#   MANIFEST      one generated file name per line
#
# Idempotent: DIR may already hold an earlier corpus (marked by .vitrail-corpus); its files are
# replaced.  A DIR that holds anything else is refused, so that nothing of the user's is
# overwritten.  Takes about a second.
#
# Environment: VITRAIL_MAKE_WINDOW (default: build/apps/vitrail-make-window beside this script's
# project), OIIOTOOL (default: oiiotool), PYTHON (default: python3).
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 DIR" >&2
  exit 2
fi
out=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
make_window=${VITRAIL_MAKE_WINDOW:-$here/../build/apps/vitrail-make-window}
oiiotool=${OIIOTOOL:-oiiotool}
python=${PYTHON:-python3}

mkdir -p "$out"
if [[ -n "$(ls -A "$out")" && ! -e "$out/.vitrail-corpus" ]]; then
  echo "$0: '$out' is not empty and holds no corpus (.vitrail-corpus): refusing to write there" >&2
  exit 1
fi
# Replace an earlier corpus: only what it listed.
if [[ -e "$out/MANIFEST" ]]; then
  while IFS= read -r name; do
    [[ -n "$name" && "$name" != */* && "$name" != .* ]] && rm -rf -- "${out:?}/$name"
  done <"$out/MANIFEST"
fi
touch "$out/.vitrail-corpus"
rm -f "$out/MANIFEST"

# ---- images from oiiotool: a small photo with edges, in every format and sample type -------
# 96x72 holds a few pieces of glass at the default lead width (segment needs >= 16 px a side).
"$oiiotool" --nosoftwareattrib \
  --pattern checker:width=24:height=24:color1=0.85,0.25,0.1:color2=0.1,0.3,0.8 96x72 3 \
  --pattern fill:top=0,0,0:bottom=0.3,0.6,0.2 96x72 3 --add \
  --attrib DateTime "2000:01:01 00:00:00" \
  -d uint8 -o "$out/base.png" -o "$out/base.jpg" -o "$out/base.tif" -o "$out/base.webp" \
  -d uint16 -o "$out/rgb16.png" -o "$out/rgb16.tif" \
  -d float -o "$out/float.tif" -o "$out/float.exr" \
  -d half -o "$out/half.exr" \
  -d uint8 \
  --dup --ch R -o "$out/grey.png" -o "$out/grey.jpg" --pop \
  --dup --ch "Y=R,A=G" -o "$out/grey_alpha.png" --pop \
  --dup --ch "R,G,B,A=0.5" -o "$out/rgba.png" --pop \
  --dup --ch "C=R,M=G,Y=B,K=0.2" --attrib tiff:ColorSpace CMYK -o "$out/cmyk.tif" --pop

# A canonical map source, as `segment` writes them (all nine channels, header attributes).
"$make_window" -o "$out/map_rose.exr" --size 64 --seed 3 >/dev/null

# ---- everything else, crafted byte by byte ---------------------------------------------------
"$python" - "$out" <<'PY'
import math, os, random, struct, sys, zlib

out = sys.argv[1]
rng = random.Random(20240621)
made = []

def put(name, data):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
    made.append(name)

def read(name):
    with open(os.path.join(out, name), "rb") as f:
        return f.read()

# ---- PNG ----
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

def png(w, h, colour_type, depth, rows, plte=None, idat=None):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour_type, 0, 0, 0)
    body = b"".join(b"\0" + r for r in rows) if rows is not None else b""
    data = idat if idat is not None else zlib.compress(body, 9)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + (chunk(b"PLTE", plte) if plte else b"")
            + chunk(b"IDAT", data) + chunk(b"IEND", b""))

def rgb_rows(w, h):
    return [bytes(v for x in range(w) for v in ((x * 37 + y * 11) % 256, (x * 7) % 256, (y * 53) % 256))
            for y in range(h)]

put("px1x1.png", png(1, 1, 2, 8, rgb_rows(1, 1)))
put("px1xN.png", png(1, 64, 2, 8, rgb_rows(1, 64)))
put("pxNx1.png", png(64, 1, 2, 8, rgb_rows(64, 1)))
put("px3x3.png", png(3, 3, 2, 8, rgb_rows(3, 3)))
# Palette (indexed) PNG: 96x72, four colours in blocks.
plte = bytes([200, 30, 30, 30, 60, 200, 240, 200, 40, 20, 140, 60])
put("palette.png", png(96, 72, 3, 8, [bytes(((x // 24) + (y // 24)) % 4 for x in range(96)) for y in range(72)], plte=plte))
# Headers that claim more than the default --max-pixels (1e8): 100000x100000, no real data.
put("huge.png", png(100000, 100000, 2, 8, None, idat=zlib.compress(b"\0" * 64)))
# Within --max-pixels (25 MP), but the pixels are not there: must fail fast, not hang.
put("big_nodata.png", png(5000, 5000, 2, 8, None, idat=zlib.compress(b"\0" * 64)))
# Signature and header only.
put("trunc_header.png", png(96, 72, 2, 8, rgb_rows(96, 72))[:33])
# A PNG whose IDAT is not zlib.
put("bad_zlib.png", png(96, 72, 2, 8, None, idat=bytes(rng.randrange(256) for _ in range(500))))
# A CRC that does not match.
good = bytearray(png(96, 72, 2, 8, rgb_rows(96, 72)))
good[29] ^= 0xFF
put("bad_crc.png", bytes(good))

# ---- TIFF (little-endian, uncompressed, one strip) ----
def tiff(w, h, spp, bps, sample_format, photometric, data, extra=()):
    entries = [(256, 4, 1, w), (257, 4, 1, h), (258, 3, 1, bps), (259, 3, 1, 1), (262, 3, 1, photometric),
               (273, 4, 1, 0), (277, 3, 1, spp), (278, 4, 1, h), (279, 4, 1, len(data)), (284, 3, 1, 1),
               (339, 3, 1, sample_format)] + list(extra)
    entries.sort()
    ifd_offset = 8
    data_offset = ifd_offset + 2 + 12 * len(entries) + 4
    ifd = struct.pack("<H", len(entries))
    for tag, typ, count, value in entries:
        if tag == 273:
            value = data_offset
        ifd += struct.pack("<HHI", tag, typ, count) + (struct.pack("<HH", value, 0) if typ == 3 else struct.pack("<I", value))
    ifd += struct.pack("<I", 0)
    return b"II*\0" + struct.pack("<I", ifd_offset) + ifd + data

put("huge.tif", tiff(100000, 100000, 3, 8, 1, 2, bytes(300)))
# A float photo with NaN and Inf in it (a photo reader takes them as black; a map reader refuses).
vals = []
for y in range(72):
    for x in range(96):
        v = [((x // 24 + y // 24) % 2) * 0.8 + 0.1, 0.3, 0.5]
        if (x, y) == (10, 10): v[0] = float("nan")
        if (x, y) == (50, 40): v[1] = float("inf")
        if (x, y) == (70, 20): v[2] = float("-inf")
        vals += v
put("nan.tif", tiff(96, 72, 3, 32, 3, 2, struct.pack("<%df" % len(vals), *vals)))
# A strip that points past the end of the file.
t = bytearray(tiff(96, 72, 3, 8, 1, 2, bytes(96 * 72 * 3)))
put("trunc_strip.tif", bytes(t[: len(t) // 3]))

# ---- OpenEXR (uncompressed scanlines) ----
def exr(w, h, channels, pixel, attrs=(), x0=0, y0=0, data=True):
    """channels: list of (name, type) with type 'h' half, 'f' float, 'u' uint;
    pixel(x, y) -> dict name -> value."""
    channels = sorted(channels, key=lambda c: c[0].encode())
    kinds = {"u": 0, "h": 1, "f": 2}
    def attr(name, typ, value):
        return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(value)) + value
    chl = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", kinds[t], 0, 1, 1) for n, t in channels) + b"\0"
    box = struct.pack("<iiii", x0, y0, x0 + w - 1, y0 + h - 1)
    hdr = (attr("channels", "chlist", chl) + attr("compression", "compression", b"\0")
           + attr("dataWindow", "box2i", box) + attr("displayWindow", "box2i", box)
           + attr("lineOrder", "lineOrder", b"\0") + attr("pixelAspectRatio", "float", struct.pack("<f", 1))
           + attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0))
           + attr("screenWindowWidth", "float", struct.pack("<f", 1)))
    for name, value in attrs:
        hdr += attr(name, "float", struct.pack("<f", value))
    head = b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + hdr + b"\0"
    if not data:  # an offset table whose lines all point at one short block
        block = len(head) + 8 * h
        return head + struct.pack("<Q", block) * h + struct.pack("<ii", y0, 16) + bytes(16)
    fmt = {"u": "<I", "h": "<e", "f": "<f"}
    size = {"u": 4, "h": 2, "f": 4}
    line_bytes = w * sum(size[t] for _, t in channels)
    table_end = len(head) + 8 * h
    blocks, offsets = [], []
    pos = table_end
    for y in range(h):
        px = [pixel(x, y) for x in range(w)]
        body = b"".join(struct.pack(fmt[t], px[x][n]) for n, t in channels for x in range(w))
        offsets.append(pos)
        blocks.append(struct.pack("<ii", y0 + y, line_bytes) + body)
        pos += 8 + line_bytes
    return head + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(blocks)

canon = [("R", "h"), ("G", "h"), ("B", "h"), ("A", "h"), ("thickness", "f"), ("N.x", "h"), ("N.y", "h"),
         ("N.z", "h"), ("tile", "f")]
W, H = 32, 24
def glass(x, y):
    t = 1 + (x // 8) + 4 * (y // 8)
    lead = x % 8 == 0 or y % 8 == 0
    return {"R": 0.2 + 0.7 * ((t * 37) % 10) / 10, "G": 0.2 + 0.6 * ((t * 17) % 10) / 10,
            "B": 0.1 + 0.8 * ((t * 7) % 10) / 10, "A": 0.0 if lead else 1.0, "thickness": 2.5 + (t % 3),
            "N.x": 0.05 * ((t % 5) - 2), "N.y": 0.04 * ((t % 3) - 1), "N.z": 1.0, "tile": 0.0 if lead else float(t)}
def normalised(p):
    n = math.sqrt(p["N.x"] ** 2 + p["N.y"] ** 2 + p["N.z"] ** 2)
    p["N.x"], p["N.y"], p["N.z"] = p["N.x"] / n, p["N.y"] / n, p["N.z"] / n
    return p
def with_(changes, at=None):
    def f(x, y):
        p = normalised(glass(x, y))
        if at is None or (x, y) == at:
            p.update(changes(x, y, p) if callable(changes) else changes)
        return p
    return f
attrs = [("vitrail:ref_thickness_mm", 3.0), ("vitrail:window_width_m", 0.6)]

put("map_ok.exr", exr(W, H, canon, with_({}), attrs))
put("map_1x1.exr", exr(1, 1, canon, with_({}), attrs))
put("map_offset_window.exr", exr(W, H, canon, with_({}), attrs, x0=-7, y0=100))
put("map_nan.exr", exr(W, H, canon, with_({"R": float("nan")}, at=(5, 6)), attrs))
put("map_inf_thickness.exr", exr(W, H, canon, with_({"thickness": float("inf")}, at=(9, 3)), attrs))
put("map_nan_tile.exr", exr(W, H, canon, with_({"tile": float("nan")}, at=(1, 1)), attrs))
put("map_only_r.exr", exr(W, H, [("R", "f")], lambda x, y: {"R": 0.1 + 0.8 * (x % 8) / 8}))
put("map_rgb_only.exr", exr(W, H, [("R", "h"), ("G", "h"), ("B", "h")], with_({})))
put("map_extra_channels.exr", exr(W, H, canon + [("Z", "f"), ("velocity.x", "h"), ("foo", "u")],
                                  with_({"Z": 7.5, "velocity.x": -1.0, "foo": 42}), attrs))
put("map_uint_channels.exr", exr(W, H, [("R", "u"), ("G", "u"), ("B", "u")],
                                 lambda x, y: {"R": x * 100000000, "G": y * 100000000, "B": 4000000000}))
put("map_thickness_huge.exr", exr(W, H, canon, with_({"thickness": 1.0e6}, at=(3, 3)), attrs))
put("map_thickness_negative.exr", exr(W, H, canon, with_({"thickness": -2.0}, at=(3, 4)), attrs))
put("map_thickness_zero.exr", exr(W, H, canon, with_({"thickness": 0.0}), attrs))
put("map_normals_long.exr", exr(W, H, canon, with_(lambda x, y, p: {"N.x": p["N.x"] * 5, "N.y": p["N.y"] * 5, "N.z": 5.0}), attrs))
put("map_normals_zero.exr", exr(W, H, canon, with_({"N.x": 0.0, "N.y": 0.0, "N.z": 0.0}, at=(4, 5)), attrs))
put("map_normals_backwards.exr", exr(W, H, canon, with_({"N.x": 0.0, "N.y": 0.0, "N.z": -1.0}, at=(6, 7)), attrs))
put("map_normals_partial.exr", exr(W, H, [c for c in canon if c[0] != "N.z"], with_({}), attrs))
put("map_colour_range.exr", exr(W, H, canon, with_({"R": 7.0, "G": -3.0}), attrs))
put("map_all_lead.exr", exr(W, H, canon, with_({"A": 0.0, "tile": 0.0}), attrs))
put("map_bad_width_attr.exr", exr(W, H, canon, with_({}), [("vitrail:window_width_m", -1.0)]))
put("map_bad_ref_attr.exr", exr(W, H, canon, with_({}), [("vitrail:ref_thickness_mm", 0.0)]))
put("map_nan_attr.exr", exr(W, H, canon, with_({}), [("vitrail:window_width_m", float("nan"))]))
put("map_many_channels.exr", exr(4, 4, [("c%02d" % k, "h") for k in range(70)], lambda x, y: {("c%02d" % k): 0.5 for k in range(70)}))
put("map_huge.exr", exr(100000, 100000, canon, None, attrs, data=False))
put("map_no_lines.exr", exr(W, H, canon, None, attrs, data=False))
m = read("map_ok.exr")
put("map_trunc.exr", m[: len(m) * 2 // 3])
put("map_rose_trunc.exr", read("map_rose.exr")[: len(read("map_rose.exr")) // 2])

# ---- JPEG: a baseline CMYK file (Adobe APP14), DC coefficients only, and a huge header ----
def jpeg(w, h, comps, block_value, adobe=True):
    out = bytearray(b"\xff\xd8")
    if adobe:
        out += b"\xff\xee" + struct.pack(">H", 14) + b"Adobe" + struct.pack(">HHHB", 100, 0, 0, 0)
    out += b"\xff\xdb" + struct.pack(">HB", 67, 0) + bytes([1] * 64)
    out += b"\xff\xc0" + struct.pack(">HBHHB", 8 + 3 * comps, 8, h, w, comps)
    for c in range(comps):
        out += bytes([c + 1, 0x11, 0])
    dc_bits = [0, 0, 0, 12] + [0] * 12          # twelve 4-bit codes: categories 0..11
    out += b"\xff\xc4" + struct.pack(">HB", 3 + 16 + 12, 0x00) + bytes(dc_bits) + bytes(range(12))
    out += b"\xff\xc4" + struct.pack(">HB", 3 + 16 + 1, 0x10) + bytes([1] + [0] * 15) + b"\x00"  # EOB: '0'
    out += b"\xff\xda" + struct.pack(">HB", 6 + 2 * comps, comps)
    for c in range(comps):
        out += bytes([c + 1, 0x00])
    out += bytes([0, 63, 0])
    bits = []
    def emit(value, n):
        for k in range(n - 1, -1, -1):
            bits.append((value >> k) & 1)
    prev = [0] * comps
    for by in range((h + 7) // 8):
        for bx in range((w + 7) // 8):
            for c in range(comps):
                dc = 8 * (block_value(bx, by, c) - 128)
                diff = dc - prev[c]
                prev[c] = dc
                cat = 0 if diff == 0 else int(abs(diff)).bit_length()
                emit(cat, 4)
                if cat:
                    emit(diff if diff > 0 else diff + (1 << cat) - 1, cat)
                emit(0, 1)  # EOB
    while len(bits) % 8:
        bits.append(1)
    for k in range(0, len(bits), 8):
        b = int("".join(map(str, bits[k:k + 8])), 2)
        out.append(b)
        if b == 0xFF:
            out.append(0)
    out += b"\xff\xd9"
    return bytes(out)

put("cmyk.jpg", jpeg(96, 72, 4, lambda bx, by, c: [40, 200, 120, 230][(c + bx // 3 + by // 3) % 4]))
# Only the header matters: a small file whose frame header is then made to claim 65000x65000.
j = bytearray(jpeg(16, 16, 3, lambda bx, by, c: 128, adobe=False))
sof = j.index(b"\xff\xc0")
j[sof + 5:sof + 9] = struct.pack(">HH", 65000, 65000)
put("huge.jpg", bytes(j))

# ---- zero-byte, garbage, garbage after the right magic, truncated -------------------------
magic = {"png": b"\x89PNG\r\n\x1a\n", "jpg": b"\xff\xd8\xff\xe0", "tif": b"II*\0\x08\0\0\0",
         "exr": b"\x76\x2f\x31\x01\x02\0\0\0", "webp": b"RIFF\x00\x10\x00\x00WEBPVP8 "}
for ext, m in magic.items():
    put("zero." + ext, b"")
    put("garbage." + ext, bytes(rng.randrange(256) for _ in range(4096)))
    put("magic_garbage." + ext, m + bytes(rng.randrange(256) for _ in range(4096)))
    base = read("base." + ext) if ext != "exr" else read("float.exr")
    put("trunc." + ext, base[: len(base) // 2])
put("text.png", b"this is not an image\n" * 20)

# ---- palette files (lib/segment/palette.hpp) ----
pal = {
    "palette_ok.txt": b"# glass\n255 0 0 ruby\n#2040C0 cobalt ; deep\n0 128 0\n",
    "palette_crlf.txt": b"255 0 0 ruby\r\n#2040C0 cobalt\r\n\r\n",
    "palette_bom.txt": b"\xef\xbb\xbf#FF0000 red\n0 0 255 blue\n",
    "palette_empty.txt": b"",
    "palette_comments_only.txt": b"# nothing\n; here\n\n",
    "palette_bad_hex.txt": b"#GG0000 green?\n",
    "palette_short_hex.txt": b"#FFF\n",
    "palette_out_of_range.txt": b"255 256 0\n",
    "palette_negative.txt": b"-1 0 0\n",
    "palette_two_numbers.txt": b"12 34\n",
    "palette_words.txt": b"red green blue\n",
    "palette_float.txt": b"0.5 0.5 0.5\n",
    "palette_binary.txt": bytes(rng.randrange(256) for _ in range(2048)),
    "palette_nul.txt": b"255 0 0 red\n\0\0\0 12 12\n",
    "palette_long_line.txt": b"255 0 0 " + b"x" * 200000 + b"\n12 x 12 " + b"y" * 200000 + b"\n",
}
for name, data in pal.items():
    put(name, data)
os.makedirs(os.path.join(out, "palette_folder.txt"), exist_ok=True)
made.append("palette_folder.txt")

# ---- TOML config files (lib/params/config_file.hpp) ----
cfg = {
    "config_ok.toml": b"# fine\nquiet = true\n[relight]\nior = 1.45\nlight-dir = [0.3, 0.45, -1]\n[sun]\nfacing = 90\n",
    "config_empty.toml": b"",
    "config_bom_crlf.toml": b"\xef\xbb\xbfquiet = true\r\n[segment]\r\nseed = 3\r\n",
    "config_unknown_key.toml": b"iorr = 1.5\n",
    "config_out_of_range.toml": b"[relight]\nior = 0.5\n[sequence]\nior = 0.5\n[render]\nior = 0.5\n[segment]\nseed = -1\n[sun]\nlat = 91\n",
    "config_bad_syntax.toml": b"ior == 1.5\n",
    "config_no_value.toml": b"exposure =\n",
    "config_unterminated_string.toml": b"palette = \"heraldic\n",
    "config_unterminated_table.toml": b"[relight\nior = 1.5\n",
    "config_unknown_table.toml": b"[paint]\nior = 1.5\n",
    "config_array_table.toml": b"[[relight]]\nior = 1.5\n",
    "config_duplicate_key.toml": b"quiet = true\nquiet = true\n",
    "config_duplicate_table.toml": b"[sun]\n[sun]\n",
    "config_nan.toml": b"[relight]\nexposure = nan\n[sun]\nlat = nan\n[segment]\nseed = nan\n[render]\nexposure = nan\n[sequence]\nexposure = nan\n",
    "config_inf.toml": b"[relight]\nexposure = inf\n[sun]\nlat = -inf\n[segment]\nseed = inf\n[render]\nexposure = inf\n[sequence]\nexposure = inf\n",
    "config_short_vector.toml": b"light-color = [1, 2]\n[sun]\nlat = [1, 2]\n[segment]\nseed = [1]\n",
    "config_nested_array.toml": b"light-color = " + b"[" * 5000 + b"1" + b"]" * 5000 + b"\n",
    "config_bad_escape.toml": b"palette = \"\\uD800\\q\"\n",
    "config_huge_number.toml": b"exposure = 1e999999\nseed = 99999999999999999999999999\nlat = 1e999999\n",
    "config_multiline_string.toml": b"palette = \"\"\"\nheraldic\n\"\"\"\n",
    "config_binary.toml": bytes(rng.randrange(256) for _ in range(4096)),
    "config_nul.toml": b"quiet = true\0\nior = 1.5\n",
    "config_long_line.toml": b"palette = \"" + b"z" * 300000 + b"\n",
    "config_too_big.toml": b"# padding\n" * 120000,
}
for name, data in cfg.items():
    put(name, data)
os.makedirs(os.path.join(out, "config_folder.toml"), exist_ok=True)
made.append("config_folder.toml")

with open(os.path.join(out, "MANIFEST.py"), "w") as f:
    f.write("\n".join(made) + "\n")
PY

# The manifest: every generated file (the oiiotool ones, then Python's).
{
  for f in base.png base.jpg base.tif base.webp rgb16.png rgb16.tif float.tif float.exr half.exr \
           grey.png grey.jpg grey_alpha.png rgba.png cmyk.tif map_rose.exr; do
    echo "$f"
  done
  cat "$out/MANIFEST.py"
} >"$out/MANIFEST"
rm -f "$out/MANIFEST.py"
