#!/usr/bin/env python3
"""How many pixels two images differ in (RGB): of one size, or in a rectangle both hold (a window
with the panel's strip against a screenshot of its scene alone).

usage: png_diff.py A.png B.png [X0 Y0 X1 Y1]    prints: differing=<pixels>
"""
import sys

from png_pixels import read_pair, read_rgba

if len(sys.argv) >= 7:
    x0, y0, x1, y1 = (int(v) for v in sys.argv[3:7])
    (a_width, a_height, a), (b_width, b_height, b) = read_rgba(sys.argv[1]), read_rgba(sys.argv[2])
    if min(a_width, b_width) < x1 or min(a_height, b_height) < y1 or x0 < 0 or y0 < 0:
        sys.exit(f"png_diff: {a_width}x{a_height} and {b_width}x{b_height} do not both hold {x0},{y0} … {x1},{y1}")
else:
    a_width, a_height, a, b = read_pair(sys.argv[1], sys.argv[2])
    b_width = a_width
    x0, y0, x1, y1 = 0, 0, a_width, a_height
differing = 0
for y in range(y0, y1):
    for x in range(x0, x1):
        i, j = 4 * (y * a_width + x), 4 * (y * b_width + x)
        differing += a[i:i + 3] != b[j:j + 3]
print(f"differing={differing}")
