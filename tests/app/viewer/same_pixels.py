#!/usr/bin/env python3
"""Whether two PNGs (8-bit RGBA, as phonglab and xwd_png.py write them) hold the same pixels in the
rectangle [0, W) × [0, H) at their top left, alpha aside; prints how many differ, exits 1 if any do.

usage: same_pixels.py A.png B.png W H
"""
import sys

from png_pixels import read_rgba

a_width, a_height, a = read_rgba(sys.argv[1])
b_width, b_height, b = read_rgba(sys.argv[2])
width, height = int(sys.argv[3]), int(sys.argv[4])
if min(a_width, b_width) < width or min(a_height, b_height) < height:
    sys.exit(f"same_pixels: {a_width}x{a_height} and {b_width}x{b_height} do not both hold {width}x{height}")
differing = 0
for y in range(height):
    for x in range(width):
        i, j = 4 * (y * a_width + x), 4 * (y * b_width + x)
        if a[i:i + 3] != b[j:j + 3]:
            differing += 1
print(f"{differing} of {width * height} pixels differ")
sys.exit(1 if differing else 0)
