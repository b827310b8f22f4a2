#!/usr/bin/env python3
"""What an X window shows, as an opaque 8-bit RGBA PNG like the viewer's screenshots.

The viewer's P draws the frame anew before it saves it; this reads the window as it was left by the
last frame, so a test can see what the window showed without a redraw. Standard library and libX11
(which the viewer's GLFW needs anyway) through ctypes.

usage: window_grab.py WINDOW_ID OUT.png
"""
import ctypes
import struct
import sys
import zlib


class XImage(ctypes.Structure):  # the leading fields of Xlib's XImage, up to the colour masks
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.POINTER(ctypes.c_ubyte)),
                ("byte_order", ctypes.c_int), ("bitmap_unit", ctypes.c_int),
                ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int), ("depth", ctypes.c_int),
                ("bytes_per_line", ctypes.c_int), ("bits_per_pixel", ctypes.c_int),
                ("red_mask", ctypes.c_ulong), ("green_mask", ctypes.c_ulong), ("blue_mask", ctypes.c_ulong)]


def grab(window):
    x11 = ctypes.CDLL("libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XGetImage.restype = ctypes.POINTER(XImage)
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                              ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    x11.XGetGeometry.argtypes = [ctypes.c_void_p, ctypes.c_ulong] + [ctypes.c_void_p] * 7
    display = x11.XOpenDisplay(None)
    if not display:
        sys.exit("window_grab: cannot open the display")
    root, x, y = ctypes.c_ulong(), ctypes.c_int(), ctypes.c_int()
    width, height, border, depth = ctypes.c_uint(), ctypes.c_uint(), ctypes.c_uint(), ctypes.c_uint()
    if not x11.XGetGeometry(display, window, *(ctypes.byref(v) for v in (root, x, y, width, height, border, depth))):
        sys.exit(f"window_grab: no window {window}")
    z_pixmap, all_planes = 2, (1 << 64) - 1
    image = x11.XGetImage(display, window, 0, 0, width.value, height.value, all_planes, z_pixmap)
    if not image:
        sys.exit("window_grab: XGetImage failed")
    im = image.contents
    if im.bits_per_pixel != 32 or im.red_mask != 0xFF0000 or im.blue_mask != 0xFF:
        sys.exit(f"window_grab: a {im.bits_per_pixel}-bit visual with red mask {im.red_mask:#x} is not read here")
    data = ctypes.string_at(im.data, im.bytes_per_line * im.height)
    rows = []
    for row in range(im.height):
        bgrx = data[row * im.bytes_per_line:row * im.bytes_per_line + 4 * im.width]
        rgba = bytearray(4 * im.width)
        rgba[0::4], rgba[1::4], rgba[2::4], rgba[3::4] = bgrx[2::4], bgrx[1::4], bgrx[0::4], b"\xff" * im.width
        rows.append(b"\x00" + bytes(rgba))
    return im.width, im.height, b"".join(rows)


def write_png(path, width, height, raw):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) +
                  chunk(b"IEND", b""))


if __name__ == "__main__":
    write_png(sys.argv[2], *grab(int(sys.argv[1], 0)))
