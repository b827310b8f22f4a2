#!/usr/bin/env python3
"""How many pixels two images of one size differ in (RGB), optionally only in a rectangle.

usage: png_diff.py A.png B.png [X0 Y0 X1 Y1]    prints: differing=<pixels>
"""
import sys

from png_pixels import read_pair

width, height, a, b = read_pair(sys.argv[1], sys.argv[2])
x0, y0, x1, y1 = (int(v) for v in sys.argv[3:7]) if len(sys.argv) >= 7 else (0, 0, width, height)
differing = 0
for y in range(max(0, y0), min(height, y1)):
    row = y * width * 4
    for x in range(max(0, x0), min(width, x1)):
        i = row + 4 * x
        differing += a[i:i + 3] != b[i:i + 3]
print(f"differing={differing}")
