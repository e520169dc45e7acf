"""Counts the pixels of a PNG that are not background in a rectangle.

usage: png_ink.py FILE X0 Y1.  Prints "WIDTH HEIGHT INK COLOURED": INK the
pixels at x >= X0, y < Y1 more than 40 away from white in some channel, COLOURED
those whose channels spread more than 40 (not grey).  8-bit RGB or RGBA,
non-interlaced, as Chromium writes screenshots."""
import struct
import sys
import zlib


def rows(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        sys.exit('png_ink: %s: not a PNG' % path)
    pos, idat = 8, b''
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, colour, _, _, interlace = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    if depth != 8 or colour not in (2, 6) or interlace:
        sys.exit('png_ink: %s: expected 8-bit RGB(A), not interlaced' % path)
    bpp = 3 if colour == 2 else 4
    raw, stride, prev = zlib.decompress(idat), w * bpp, bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        yield w, h, bpp, line


def main():
    x0, y1, ink, coloured, y = int(sys.argv[2]), int(sys.argv[3]), 0, 0, 0
    for w, h, bpp, line in rows(sys.argv[1]):
        y += 1
        for x in range(x0, w if y <= y1 else x0):
            r, g, b = line[bpp * x:bpp * x + 3]
            ink += min(r, g, b) < 215
            coloured += max(r, g, b) - min(r, g, b) > 40
    print(w, h, ink, coloured)


main()
