#!/usr/bin/env python3
"""Multisampling changed the outline and nothing else: between a screenshot at 1 sample per pixel
(ONE) and one at more (MORE), of a scene without overlays, every pixel that differs by more than
2/255 must lie on the object's outline in ONE (its 3x3 neighbourhood holds both the background and
the object), and at least a quarter of the outline pixels must differ (they now blend the object's
colour with the background's). Inside, a pixel that two of the mesh's triangles share may change by
a unit or two: each triangle is shaded once at the pixel centre and the samples are averaged.

usage: antialias_check.py ONE.png MORE.png [--smear]
  --smear: first change MORE's pixel colours inside the object too (what shading per sample, or a
           blur, would do), to show that the check fails on such an image.
prints: outline=<outline pixels of ONE> outline_changed=<of those, changed in MORE>
        inside_changed=<changed pixels off the outline> inside_max_difference=<their largest channel change>
exit status: 0 when inside_max_difference is at most 2 and at least a quarter of the outline changed,
1 otherwise. (The outline counts the pixels on both sides of the edge; about one in each row or
column crossing it is partly covered. At 800x800, 4 samples, the default egg: 766 of 2010.)
"""
import sys

from png_pixels import read_pair


def main():
    w, h, one, more = read_pair(sys.argv[1], sys.argv[2])
    background = tuple(one[0:3])  # the top-left corner: the background in the scenes tested
    if "--smear" in sys.argv:
        for i in range(0, len(more), 4):
            if tuple(one[i:i + 3]) != background:
                for c in range(3):
                    more[i + c] = min(255, more[i + c] + 8)

    def is_background(image, x, y):
        i = 4 * (y * w + x)
        return tuple(image[i:i + 3]) == background

    outline = outline_changed = inside_changed = inside_max = 0
    for y in range(h):
        for x in range(w):
            i = 4 * (y * w + x)
            changed = one[i:i + 3] != more[i:i + 3]
            near = [is_background(one, u, v) for v in range(max(0, y - 1), min(h, y + 2))
                    for u in range(max(0, x - 1), min(w, x + 2))]
            on_outline = any(near) and not all(near)
            if not on_outline:
                inside_changed += changed
                inside_max = max(inside_max, max(abs(a - b) for a, b in zip(one[i:i + 3], more[i:i + 3])))
                continue
            outline += 1
            outline_changed += changed
    print(f"outline={outline} outline_changed={outline_changed} "
          f"inside_changed={inside_changed} inside_max_difference={inside_max}")
    sys.exit(0 if inside_max <= 2 and outline > 0 and 4 * outline_changed >= outline else 1)


if __name__ == "__main__":
    main()
