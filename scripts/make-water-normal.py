#!/usr/bin/env python3
"""Writes a tileable tangent-space normal map of water ripples as an 8-bit RGB PNG.

The surface height is a sum of sine waves whose frequencies are whole numbers of cycles across
the tile, so that the map repeats exactly. Its normal is (-dh/du, -dh/dy_up, 1), normalised,
encoded as (n + 1) / 2 in glTF's convention (glTF 2.0 §3.9.3): +X right, +Y up the image, +Z
out of the surface. Only the standard library (zlib for the PNG's compressed data).

    scripts/make-water-normal.py [output.png] [--size 256]
"""
import argparse
import math
import struct
import zlib

# (cycles across u, cycles across v, amplitude in tile widths, phase). Directions spread over
# the circle and a falloff of amplitude with frequency, as a wind-driven spectrum has; slopes
# peak around 0.35 (about 20 degrees).
WAVES = [
    (2, 1, 0.0120, 0.0),
    (-1, 3, 0.0080, 1.3),
    (3, -2, 0.0055, 2.1),
    (5, 2, 0.0030, 0.7),
    (-4, 5, 0.0024, 4.0),
    (7, -6, 0.0013, 5.2),
    (-9, -4, 0.0011, 3.3),
    (11, 8, 0.0007, 1.9),
]


def normal_at(u, v):
    # h(u, v) = sum A sin(2 pi (ku u + kv v) + phase); u right, v down the image.
    dh_du = dh_dv = 0.0
    for ku, kv, amplitude, phase in WAVES:
        c = amplitude * 2.0 * math.pi * math.cos(2.0 * math.pi * (ku * u + kv * v) + phase)
        dh_du += c * ku
        dh_dv += c * kv
    # Up the image is -v, so dh/d(up) = -dh/dv.
    n = (-dh_du, dh_dv, 1.0)
    length = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
    return tuple(c / length for c in n)


def png_chunk(kind, data):
    chunk = kind + data
    return struct.pack(">I", len(data)) + chunk + struct.pack(">I", zlib.crc32(chunk) & 0xFFFFFFFF)


def write_png(path, size, rows):
    header = struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)  # 8-bit RGB, no interlace
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(png_chunk(b"IHDR", header))
        f.write(png_chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(png_chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default="scenes/textures/water_normal.png")
    parser.add_argument("--size", type=int, default=256)
    args = parser.parse_args()
    rows = []
    for y in range(args.size):
        row = bytearray()
        for x in range(args.size):
            # Texel centres, so that the last column meets the first as the waves do.
            n = normal_at((x + 0.5) / args.size, (y + 0.5) / args.size)
            row += bytes(max(0, min(255, round((c * 0.5 + 0.5) * 255.0))) for c in n)
        rows.append(bytes(row))
    write_png(args.output, args.size, rows)


if __name__ == "__main__":
    main()
