#!/usr/bin/env python3
"""The help overlay left the scene's colours alone: every pixel that differs between a screenshot
without the help (OFF) and one with it (ON) must be a letter (white) or its outline (black) in ON.

usage: overlay_check.py OFF.png ON.png [--dim]
  --dim: first darken ON to 40 % over its top-left quarter (what a translucent box does), to show
         that the check fails on a dimmed image.
prints: object=<pixels of OFF that are not the background> text=<pixels that became letters or outline>
        object_under_text=<object pixels among them> other_changed=<pixels changed to anything else>
        object_max_difference=<largest channel difference over the object pixels outside the text>
exit status: 0 when other_changed is 0, 1 otherwise.
"""
import sys

from png_pixels import read_pair


def main():
    w, h, off, on = read_pair(sys.argv[1], sys.argv[2])
    if "--dim" in sys.argv:
        for y in range(h // 2):
            for x in range(w // 2):
                i = 4 * (y * w + x)
                for c in range(3):
                    on[i + c] = on[i + c] * 2 // 5
    background = tuple(off[0:3])  # the top-left corner: the background in the scenes tested
    obj = text = under = other = max_diff = 0
    for i in range(0, len(off), 4):
        a, b = tuple(off[i:i + 3]), tuple(on[i:i + 3])
        is_object = a != background
        obj += is_object
        if a == b:
            continue
        if b in ((255, 255, 255), (0, 0, 0)):
            text += 1
            under += is_object
        else:
            other += 1
            if is_object:
                max_diff = max(max_diff, max(abs(p - q) for p, q in zip(a, b)))
    print(f"object={obj} text={text} object_under_text={under} other_changed={other} "
          f"object_max_difference={max_diff}")
    sys.exit(0 if other == 0 else 1)


if __name__ == "__main__":
    main()
