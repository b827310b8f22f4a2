#!/usr/bin/env python3
"""docs/term-views.png: the default scene's egg in full colour and as each term view (render --term),
side by side, each labelled with the scale phonglab printed for it.

The GPU renders the default scene at 512x512 with the light markers off; each panel is the egg's
part of that image, pixel for pixel. The labels are drawn by gnuplot, as scripts/antialiasing_crop.py
draws its own.

usage: scripts/term_views.py [PHONGLAB [OUT.png]]
       (defaults: build/release/src/phonglab, docs/term-views.png)
"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "app", "viewer"))
import antialiasing_crop as crop  # noqa: E402  (its gnuplot RGB reader and its PNG writer)
import png_pixels  # noqa: E402

SIZE = 512
X0, Y0, W, H = 176, 150, 160, 214  # the egg at 512x512, rows down from the top
TERMS = [None, "ambient", "diffuse", "specular", "attenuation", "n-dot-l"]
GAP, SIDE, LABELS, BOTTOM = 16, 12, 40, 12
WHITE = b"\xff\xff\xff"


def render(phonglab, work, term):
    scene = os.path.join(work, "scene.json")
    with open(scene, "w") as f:
        f.write('{"overlays": {"light_markers": false}}')
    out = os.path.join(work, f"{term or 'colour'}.png")
    command = [phonglab, "render", "--scene", scene, "--size", f"{SIZE}x{SIZE}", "-o", out]
    if term:
        command += ["--term", term]
    printed = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    scale = re.search(r"term view: .*, x (\S+)", printed)
    label = f"{term}, x {scale.group(1)}" if term else "colour"
    return label, png_pixels.read_rgba(out)


def labels(work, width, names):
    out = os.path.join(work, "labels.png")
    script = [f"set terminal png truecolor size {width},{LABELS} background rgb 'white' font ',11'",
              f"set output '{out}'", "unset key; unset tics; unset border",
              "set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0", "set xrange [0:1]; set yrange [0:1]"]
    for k, name in enumerate(names):
        centre = SIDE + k * (W + GAP) + W / 2
        script.append(f"set label {k + 1} '{name}' at screen {centre / width}, 0.5 center")
    script.append("plot -1 notitle")
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    return crop.read_rgb(out)[2]


def main():
    phonglab = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/release/src/phonglab")
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/term-views.png"
    width = 2 * SIDE + len(TERMS) * W + (len(TERMS) - 1) * GAP
    with tempfile.TemporaryDirectory(prefix="phonglab-terms.") as work:
        panels = [render(phonglab, work, term) for term in TERMS]
        rows = labels(work, width, [label for label, _ in panels])
    for r in range(H):
        row = WHITE * SIDE
        for k, (_, (w, _, rgba)) in enumerate(panels):
            for c in range(W):
                i = ((Y0 + r) * w + X0 + c) * 4
                row += rgba[i:i + 3]
            row += WHITE * (GAP if k + 1 < len(panels) else SIDE)
        rows.append(row)
    rows += [WHITE * width] * BOTTOM
    crop.write_png(out, width, rows)
    print(f"wrote {out}: " + "; ".join(label for label, _ in panels))


if __name__ == "__main__":
    main()
