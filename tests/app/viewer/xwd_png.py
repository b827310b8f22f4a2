"""Converts an X window dump (xwd -silent -id W, 24-bit TrueColor, as Xvfb makes it) read from stdin
into an opaque 8-bit RGBA PNG, as png_pixels.py reads them, so that a test or a docs screenshot sees
the whole window: the scene, the text over it and the panel, as the X server shows them. Python's
standard library only.

usage: xwd -silent -id WINDOW | python3 xwd_png.py OUT.png
"""
import struct
import sys
import zlib


def read_xwd(data):
    header_size = struct.unpack(">I", data[:4])[0]
    fields = struct.unpack(">25I", data[:100])
    width, height = fields[4], fields[5]
    bits_per_pixel, bytes_per_line = fields[11], fields[12]
    byte_order = fields[7]  # 0: LSBFirst
    colours = fields[19]
    if bits_per_pixel != 32:
        sys.exit(f"xwd_png: {bits_per_pixel} bits per pixel; only 32 (Xvfb's 24-bit depth) is read")
    start = header_size + colours * 12
    rows = []
    for y in range(height):
        line = data[start + y * bytes_per_line: start + y * bytes_per_line + width * 4]
        row = bytearray()
        for x in range(width):
            b0, b1, b2, b3 = line[4 * x: 4 * x + 4]
            row += bytes((b2, b1, b0, 255)) if byte_order == 0 else bytes((b1, b2, b3, 255))
        rows.append(bytes(row))
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    raw = b"".join(b"\0" + row for row in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
    with open(path, "wb") as out:
        out.write(png)


if __name__ == "__main__":
    write_png(sys.argv[1], *read_xwd(sys.stdin.buffer.read()))
