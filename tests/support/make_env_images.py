#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the environment-map test images of the env_* suite cases (no dependencies beyond
Python and OpenImageIO's oiiotool): every image encodes where each of its pixels is, so that
a flipped, mirrored or rotated lookup shows at once.

- sky_latlong.png (128x64): 16x8 cells, red = the column, green = the row from the top, blue
  alternating; a white bar near the top-left corner and a black dot right of the centre.
- sky_cylinder.png (128x64): the same scheme with 8x4 cells and a yellow mark on the left.
- cube_<face>.png (32x32): a tint per face, 4x4 cells coding the position inside the face, a
  white square in the face's top-left cell.
- cube_cross.png (128x96): the six faces in POV-Ray's cubic-warp cross, grey elsewhere.
- sky_hdr.exr / sky_hdr.hdr (64x32, float): a dim lat-long sky with a sun of value 12.

Usage: make_env_images.py OUTDIR
"""
import os
import subprocess
import sys
import tempfile

FACES = ["+x", "+y", "-z", "-x", "-y", "+z"]  # materials/model/environment.h, CubeFace order
TINT = {"+x": (1.0, 0.35, 0.3), "-x": (0.3, 1.0, 0.35), "+y": (0.35, 0.3, 1.0),
        "-y": (1.0, 1.0, 0.3), "+z": (1.0, 0.3, 1.0), "-z": (0.3, 1.0, 1.0)}
# Lower-left cell of each face in the 4x3 cross, (column, row from the bottom).
CELL = {"+x": (2, 1), "+y": (1, 2), "-z": (1, 1), "-x": (0, 1), "-y": (1, 0), "+z": (3, 1)}


def write(path, w, h, pixel):
    """pixel(x, y) -> (r, g, b) in [0, 1] (or above for HDR), y = 0 the top row."""
    ext = os.path.splitext(path)[1]
    with tempfile.TemporaryDirectory() as tmp:
        if ext in (".exr", ".hdr"):
            src = os.path.join(tmp, "img.pfm")  # PFM: float, rows bottom-up
            with open(src, "wb") as f:
                f.write(b"PF\n%d %d\n-1.0\n" % (w, h))
                import struct
                for y in range(h - 1, -1, -1):
                    for x in range(w):
                        f.write(struct.pack("<3f", *pixel(x, y)))
            fmt = ["-d", "half"] if ext == ".exr" else []
        else:
            src = os.path.join(tmp, "img.ppm")
            with open(src, "wb") as f:
                f.write(b"P6\n%d %d\n255\n" % (w, h))
                for y in range(h):
                    for x in range(w):
                        f.write(bytes(max(0, min(255, round(c * 255))) for c in pixel(x, y)))
            fmt = []
        subprocess.run(["oiiotool", src] + fmt + ["-o", path], check=True)


def cells(x, y, w, h, nx, ny):
    cx, cy = x * nx // w, y * ny // h
    return (0.1 + 0.8 * cx / (nx - 1), 0.1 + 0.8 * cy / (ny - 1),
            0.8 if (cx + cy) % 2 else 0.2)


def latlong(x, y):
    if 4 <= x < 20 and 3 <= y < 7:
        return (1.0, 1.0, 1.0)
    if (x - 80) ** 2 + (y - 32) ** 2 < 9:
        return (0.0, 0.0, 0.0)
    return cells(x, y, 128, 64, 16, 8)


def cylinder(x, y):
    if 2 <= x < 10 and 40 <= y < 60:
        return (1.0, 1.0, 0.0)
    return cells(x, y, 128, 64, 8, 4)


def face(name):
    tint = TINT[name]

    def px(x, y):
        if x < 8 and y < 8 and 2 <= x < 6 and 2 <= y < 6:
            return (1.0, 1.0, 1.0)
        c = cells(x, y, 32, 32, 4, 4)
        return tuple(0.5 * t + 0.5 * v for t, v in zip(tint, c))
    return px


def cross(x, y):
    col, row = x // 32, 2 - y // 32
    for name, cell in CELL.items():
        if cell == (col, row):
            return face(name)(x % 32, y % 32)
    return (0.5, 0.5, 0.5)


def hdr(x, y):
    if (x - 40) ** 2 + (y - 10) ** 2 < 6:
        return (12.0, 11.0, 9.0)
    r, g, b = cells(x, y, 64, 32, 8, 4)
    return (0.4 * r, 0.4 * g, 0.4 * b + 0.3 * (1 - y / 32))


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "sky_latlong.png"), 128, 64, latlong)
    write(os.path.join(out, "sky_cylinder.png"), 128, 64, cylinder)
    for name in FACES:
        tag = name.replace("+", "p").replace("-", "n")
        write(os.path.join(out, "cube_%s.png" % tag), 32, 32, face(name))
    write(os.path.join(out, "cube_cross.png"), 128, 96, cross)
    write(os.path.join(out, "sky_hdr.exr"), 64, 32, hdr)
    write(os.path.join(out, "sky_hdr.hdr"), 64, 32, hdr)


if __name__ == "__main__":
    main()
