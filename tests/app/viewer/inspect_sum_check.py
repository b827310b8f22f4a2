#!/usr/bin/env python3
"""Checks one inspected pixel's breakdown as the viewer's I prints it (the console, from 'pixel X,Y'
to 'exact surface:'), read from stdin: the base plus every light's contribution is the sum, the sum
clamped to [0, 1] is the clamped colour (per vertex: the vertex colours blended by their weights
are, since a vertex colour clamped before the blend breaks the other), the colour in 1/255 is the
clamped one rounded, and the GPU's value is there and within 2/255 of the reference's. Prints what
it found; exit 1 on the first mismatch, naming it."""
import re
import sys

TRIPLE = r"\((-?[0-9.]+), (-?[0-9.]+), (-?[0-9.]+)\)"
BYTES = r"\(([0-9]+), ([0-9]+), ([0-9]+)\)/255"
# Each figure is printed to 4 decimals: a sum of k of them is off by at most k · 0.00005.
ROUNDING = 0.00005


def triple(match, start=1):
    return [float(match.group(start + i)) for i in range(3)]


def fail(message):
    print("inspect check: " + message)
    sys.exit(1)


def main():
    lines = sys.stdin.read().splitlines()
    adds, weighted, vertices = [], [], []
    base, total, clamped, colour, gpu = None, None, None, None, None
    for line in lines:
        if m := re.match(r"^  adds .*= " + TRIPLE + "$", line):
            adds.append(triple(m))
        elif m := re.match(r"^light [0-9]+ adds at the pixel \(weighted\): " + TRIPLE + "$", line):
            weighted.append(triple(m))
        elif m := re.match(r"^  vertex [0-2] at .*: weight ([0-9.]+), colour " + TRIPLE + "$", line):
            vertices.append((float(m.group(1)), triple(m, 2)))
        elif m := re.match(r"^base .*: " + TRIPLE + "$", line):
            base = triple(m)
        elif m := re.match(r"^sum: " + TRIPLE + ", clamped: " + TRIPLE + "$", line):
            total, clamped = triple(m), triple(m, 4)
        elif m := re.match(r"^colour \(reference\): " + TRIPLE + " = " + BYTES + "$", line):
            colour = [int(m.group(4 + i)) for i in range(3)]
        elif m := re.match(r"^GPU drew: +" + BYTES + r", ([0-9.]+)/255 from the reference", line):
            gpu = ([int(m.group(1 + i)) for i in range(3)], float(m.group(4)))
    for name, value in (("base", base), ("sum", total), ("colour", colour), ("GPU value", gpu)):
        if value is None:
            fail("no " + name + " line")
    per_vertex = bool(vertices)
    if per_vertex:
        adds = weighted  # the per-vertex "adds" lines are each vertex's; these are the pixel's
    if not adds:
        fail("no light's contribution")
    tolerance = (len(adds) + 2) * ROUNDING
    for c in range(3):
        added = base[c] + sum(a[c] for a in adds)
        if abs(added - total[c]) > tolerance:
            fail("channel %d: base + contributions = %.4f, the sum says %.4f" % (c, added, total[c]))
        if per_vertex:
            blended = sum(w * v[c] for w, v in vertices)
            if abs(blended - clamped[c]) > 4 * ROUNDING:
                fail("channel %d: the vertex colours blend to %.4f, the colour is %.4f" % (c, blended, clamped[c]))
        elif abs(min(max(total[c], 0.0), 1.0) - clamped[c]) > ROUNDING:
            fail("channel %d: the sum %.4f clamps to %.4f, not %.4f" % (c, total[c], min(max(total[c], 0.0), 1.0), clamped[c]))
        if abs(clamped[c] * 255.0 - colour[c]) > 0.5 + 255.0 * ROUNDING:
            fail("channel %d: %.4f is not %d/255" % (c, clamped[c], colour[c]))
        if abs(gpu[0][c] - colour[c]) > 2:
            fail("channel %d: the GPU drew %d/255, the reference %d/255" % (c, gpu[0][c], colour[c]))
    print("inspect check: %s, base + %d contributions = sum within %.5f, colour %s = %s/255, GPU %s/255"
          % ("per vertex" if per_vertex else "per fragment", len(adds), tolerance, clamped, colour, gpu[0]))


main()
