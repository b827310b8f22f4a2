#!/usr/bin/env python3
"""Pixel statistics of an 8-bit RGBA PNG (as phonglab writes them), with nothing but the standard library.

usage: png_pixels.py FILE [R G B [X0 Y0 X1 Y1]]
prints: size=<W>x<H> covered=<alpha 255 pixels> mean_r=… mean_g=… mean_b=… (over the covered pixels)
        [matching=<pixels of R G B> cx=… cy=… (their centroid, pixels from the top left)]
        (X0 Y0 X1 Y1: only pixels with X0 <= x < X1, Y0 <= y < Y1 count as matching)
"""
import struct
import sys
import zlib


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_rgba(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if (depth, colour, interlace) != (8, 6, 0):
                sys.exit(f"{path}: expected 8-bit RGBA, not interlaced")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, bpp = zlib.decompress(idat), width * 4, 4
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        # The PNG filters (RFC 2083 §6): each byte was stored relative to its left, upper or both neighbours.
        if kind == 1:
            for i in range(bpp, stride):
                row[i] = (row[i] + row[i - bpp]) & 255
        elif kind == 2:
            row = bytearray((r + p) & 255 for r, p in zip(row, previous))
        elif kind == 3:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + (left + previous[i]) // 2) & 255
        elif kind == 4:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                upper_left = previous[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + paeth(left, previous[i], upper_left)) & 255
        rows.append(row)
        previous = row
    return width, height, b"".join(rows)


def read_pair(path_a, path_b):
    """Two images of one size, for a before/after check: (width, height, a's pixels, b's as a bytearray)."""
    w, h, a = read_rgba(path_a)
    w2, h2, b = read_rgba(path_b)
    if (w, h) != (w2, h2):
        sys.exit(f"sizes differ: {w}x{h} and {w2}x{h2}")
    return w, h, a, bytearray(b)


def main():
    width, height, pixels = read_rgba(sys.argv[1])
    target = tuple(int(v) for v in sys.argv[2:5]) if len(sys.argv) >= 5 else None
    x0, y0, x1, y1 = (int(v) for v in sys.argv[5:9]) if len(sys.argv) >= 9 else (0, 0, width, height)
    covered, sums, matching, at = 0, [0, 0, 0], 0, [0, 0]
    for i in range(0, len(pixels), 4):
        r, g, b, a = pixels[i:i + 4]
        x, y = (i // 4) % width, (i // 4) // width
        if a == 255:
            covered += 1
            sums[0] += r
            sums[1] += g
            sums[2] += b
        if target and (r, g, b) == target and x0 <= x < x1 and y0 <= y < y1:
            matching += 1
            at[0] += x + 0.5
            at[1] += y + 0.5
    means = [s / covered if covered else 0.0 for s in sums]
    line = f"size={width}x{height} covered={covered} mean_r={means[0]:.3f} mean_g={means[1]:.3f} mean_b={means[2]:.3f}"
    centroid = [c / matching if matching else -1.0 for c in at]
    print(line + (f" matching={matching} cx={centroid[0]:.2f} cy={centroid[1]:.2f}" if target else ""))


if __name__ == "__main__":
    main()
