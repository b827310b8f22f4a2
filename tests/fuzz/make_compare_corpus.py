#!/usr/bin/env python3
# Makes tests/fuzz/compare-corpus from render's own files, run in a folder holding them:
#   phonglab render --backend reference --size 64x64 --scene long.json -o R.png  (long.json: an egg of N = 8
#   with normal lines of length 4), the same with the gl backend on softpipe -o G.png, and
#   phonglab render --backend reference --samples 4 --size 48x48 --scene scenes/four-lights.json -o E-four-lights.png
# then: make_compare_corpus.py OUT. Each file is one of those, or one broken as its name says.
import struct, zlib, shutil, sys
out = sys.argv[1]
def chunks(b):
    i = 8; r = []
    while i < len(b):
        n = struct.unpack('>I', b[i:i+4])[0]; r.append((b[i+4:i+8], b[i+8:i+8+n])); i += 12 + n
    return r
def build(cs):
    o = b'\x89PNG\r\n\x1a\n'
    for t, d in cs: o += struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    return o
def put(name, data): open(f'{out}/{name}', 'wb').write(data)
def text(cs, key):
    for t, d in cs:
        if t == b'tEXt' and d.startswith(key + b'\0'): return d
def replace_text(cs, key, new):
    return [(t, (key + b'\0' + new) if t == b'tEXt' and d.startswith(key + b'\0') else d) for t, d in cs]
R = open('R.png', 'rb').read(); C = open('R.conformant.png', 'rb').read(); G = open('G.png', 'rb').read()
T = open('E-four-lights.ties.png', 'rb').read(); TE = open('E-four-lights.png', 'rb').read()
put('valid-reference.png', R); put('valid-gpu-softpipe.png', G)
put('valid-exact-ties.png', T); put('valid-exact-ties-image.png', TE)
put('valid-conformant-ties-with-lines.png', C)
put('truncated-image.png', R[:len(R) // 2]); put('truncated-conformant.png', C[:len(C) - 40])
put('truncated-signature.png', R[:5]); put('empty.png', b'')
cs = chunks(R)
ihdr = cs[0][1]; huge = struct.pack('>II', 100000, 100000) + ihdr[8:]
put('huge-dimensions.png', build([(b'IHDR', huge)] + cs[1:]))
huge2 = struct.pack('>II', 16384, 16384) + ihdr[8:]
put('huge-within-stb-limits.png', build([(b'IHDR', huge2)] + cs[1:]))
# A text chunk forged (its CRC left as it was after the text changed), and one whose length runs past the end.
d = text(cs, b'phonglab-drawn-by'); i = R.index(d); forged = bytearray(R); forged[i + len(b'phonglab-drawn-by') + 9] ^= 1
put('forged-drawn-by-crc.png', bytes(forged))
j = R.index(b'tEXt') - 4; broken = bytearray(R); broken[j:j+4] = struct.pack('>I', 0x7ffffff0); put('broken-text-length.png', bytes(broken))
put('drawn-by-control-characters.png', build(replace_text(cs, b'phonglab-drawn-by', b'backend=gl samples=1 subpixel-bits=4 renderer=\x1b[31mred\n')))
cc = chunks(C)
put('conformant-forged-fingerprint.png', build(replace_text(cc, b'phonglab-ties', text(cc, b'phonglab-ties')[14:].replace(b'fnv1a64=', b'fnv1a64=0'))))
put('ties-record-control-characters.png', build(replace_text(cc, b'phonglab-ties', b'of=40x40\x1b[2J fnv1a64=1 marked=1')))
put('level-record-bad-layers.png', build(replace_text(cc, b'phonglab-level', b'conformant subpixel-bits=4 layers=7')))
put('level-record-garbage.png', build(replace_text(cc, b'phonglab-level', b'conformant subpixel-bits=2 layers=x')))
lines = text(cc, b'phonglab-lines')[15:]
rows = lines.split(b'\n')
put('lines-promise-more.png', build(replace_text(cc, b'phonglab-lines', rows[0].replace(b'lines=', b'lines=9') + b'\n' + b'\n'.join(rows[1:]))))
put('lines-outside-image.png', build(replace_text(cc, b'phonglab-lines', rows[0][:rows[0].index(b'lines=')] + b'lines=1\n0 x 60 3 33ff66ff ++++++++ 111111111111 0 0\n')))
put('lines-bad-clear.png', build(replace_text(cc, b'phonglab-lines', rows[0][:rows[0].index(b'lines=')] + b'lines=1\n0 y 3 3 33ff66ff ++ 1x1 0 0\n')))
put('lines-other-image.png', build(replace_text(cc, b'phonglab-lines', b'of=40x40 fnv1a64=0123456789abcdef lines=0\n')))
put('lines-header-garbage.png', build(replace_text(cc, b'phonglab-lines', b'of=-1x99999999999 fnv1a64=zz lines=-3')))
put('lines-in-plain-image.png', build(cs[:-1] + [(b'tEXt', b'phonglab-lines\0' + lines)] + cs[-1:]))
