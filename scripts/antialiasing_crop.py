#!/usr/bin/env python3
"""docs/antialiasing-crop.png: a piece of the egg's outline enlarged 8x, pixel for pixel (nearest
neighbour), as the GPU draws it at 1 and at 4 samples per pixel and as the area-sampled truth (the
exact renderer, 64 rays per pixel) has it, side by side and labelled.

The default scene's object at 512x512 (light markers off: they are no part of the exact image), its
RGB as a person sees it over the scene's black background (a partly covered pixel's RGB is already
its blend with the background). The labels are drawn by gnuplot (as the bench's plots are), the
pixels copied here, so that every 8x8 block is exactly one pixel of the render.

usage: scripts/antialiasing_crop.py [PHONGLAB [OUT.png]]
       (defaults: build/release/src/phonglab, docs/antialiasing-crop.png)
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "app", "viewer"))
import png_pixels  # noqa: E402  (the tests' PNG reader: 8-bit RGBA as phonglab writes it)

SIZE = 512
# The crop: the upper right shoulder, where the outline runs at about 45 degrees and the yellow light
# shows it against the background; window pixels, x right, rows down from the top.
X0, Y0, W, H, ZOOM = 288, 186, 40, 28, 8
PANELS = [("gl", 1, "GPU, 1 sample per pixel"), ("gl", 4, "GPU, 4 samples per pixel"),
          ("exact", 64, "area-sampled truth (64 rays)")]
GAP, SIDE, LABELS, BOTTOM = 24, 12, 40, 12
WHITE = b"\xff\xff\xff"


def render(phonglab, work, backend, samples):
    scene = os.path.join(work, "scene.json")
    with open(scene, "w") as f:
        f.write('{"overlays": {"light_markers": false}}')
    out = os.path.join(work, f"{backend}-{samples}.png")
    subprocess.run([phonglab, "render", "--scene", scene, "--backend", backend, "--samples", str(samples),
                    "--size", f"{SIZE}x{SIZE}", "-o", out], check=True, stdout=subprocess.DEVNULL)
    return png_pixels.read_rgba(out)


def read_rgb(path):
    """An 8-bit RGB PNG (gnuplot's truecolor png terminal): its rows of bytes."""
    data = open(path, "rb").read()
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour != 2 or interlace:
                sys.exit(f"{path}: expected 8-bit RGB, not interlaced")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows = zlib.decompress(idat), width * 3, []
    previous, i = bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - 3] if x >= 3 else 0
            b = previous[x]
            c = previous[x - 3] if x >= 3 else 0
            line[x] = (line[x] + (0, a, b, (a + b) // 2, png_pixels.paeth(a, b, c))[kind]) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, rows


def labels(work, width):
    """The strip of labels above the panels, drawn by gnuplot."""
    out = os.path.join(work, "labels.png")
    script = [f"set terminal png truecolor size {width},{LABELS} background rgb 'white' font ',12'",
              f"set output '{out}'", "unset key; unset tics; unset border",
              "set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0", "set xrange [0:1]; set yrange [0:1]"]
    for k, (_, _, name) in enumerate(PANELS):
        centre = SIDE + k * (W * ZOOM + GAP) + W * ZOOM / 2
        script.append(f"set label {k + 1} '{name}' at screen {centre / width}, 0.5 center")
    script.append("plot -1 notitle")
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    return read_rgb(out)[2]


def write_png(path, width, rows):
    body = b"".join(b"\x00" + row for row in rows)
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data +
                                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, len(rows), 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(body, 9)) + chunk(b"IEND", b""))
    partial = path + ".partial"  # renamed over the old file once complete: never a torn PNG
    with open(partial, "wb") as f:
        f.write(png)
    os.replace(partial, path)


def main():
    phonglab = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/release/src/phonglab")
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/antialiasing-crop.png"
    width = 2 * SIDE + len(PANELS) * W * ZOOM + (len(PANELS) - 1) * GAP
    with tempfile.TemporaryDirectory(prefix="phonglab-crop.") as work:
        images = [render(phonglab, work, backend, samples) for backend, samples, _ in PANELS]
        rows = labels(work, width)
    for r in range(H):
        row = WHITE * SIDE
        for k, (w, _, rgba) in enumerate(images):
            for c in range(W):
                i = ((Y0 + r) * w + X0 + c) * 4
                row += rgba[i:i + 3] * ZOOM
            row += WHITE * (GAP if k + 1 < len(images) else SIDE)
        rows += [row] * ZOOM
    rows += [WHITE * width] * BOTTOM
    write_png(out, width, rows)
    print(f"wrote {out}: pixels ({X0}, {Y0}) to ({X0 + W}, {Y0 + H}) of {SIZE}x{SIZE}, {ZOOM}x, "
          f"GPU at 1 and 4 samples, exact at 64 rays")


if __name__ == "__main__":
    main()
