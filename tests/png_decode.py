"""PNG decoded by the specification (IHDR, PLTE, IDAT, the five filters)
with zlib alone, not by the code that wrote it: the tests' own reader of
jamscope's and cairo's PNGs (grey, palette and RGB, RGBA; 1 to 8 bits)."""
import struct
import zlib


def png_pixels(path):
    """(width, height, rows of (r, g, b))."""
    with open(path, 'rb') as f:
        data = f.read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError('not a PNG')
    pos, idat, plte = 8, b'', None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        elif kind == b'PLTE':
            plte = [tuple(body[i:i + 3]) for i in range(0, n, 3)]
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    chans = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    bpp = max(1, chans * depth // 8)
    stride = (w * chans * depth + 7) // 8
    prev, rows, at = bytearray(stride), [], 0
    for _ in range(h):
        ftype, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        row = []
        for x in range(w):
            if depth == 8:
                v = line[x * chans:(x + 1) * chans]
            else:
                bit = x * depth
                v = [(line[bit // 8] >> (8 - depth - bit % 8)) & ((1 << depth) - 1)]
            if ctype == 3:
                row.append(plte[v[0]])
            elif ctype in (0, 4):
                g = v[0] * 255 // ((1 << depth) - 1)
                row.append((g, g, g))
            else:
                row.append(tuple(v[:3]))
        rows.append(row)
    return w, h, rows


def gif_delays(path):
    """The delay (1/100 s) of each image of a GIF, by its block structure."""
    d = open(path, "rb").read()
    assert d[:6] in (b"GIF87a", b"GIF89a")
    flags = d[10]
    pos = 13 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)
    delays, pending = [], 0
    while pos < len(d):
        b = d[pos]
        if b == 0x3B:
            break
        if b == 0x21:
            label = d[pos + 1]
            pos += 2
            if label == 0xF9:
                pending = d[pos + 2] | d[pos + 3] << 8
            while d[pos]:
                pos += 1 + d[pos]
            pos += 1
        elif b == 0x2C:
            f = d[pos + 9]
            pos += 10 + (3 * 2 ** ((f & 7) + 1) if f & 0x80 else 0)
            pos += 1  # LZW minimum code size
            while d[pos]:
                pos += 1 + d[pos]
            pos += 1
            delays.append(pending)
        else:
            raise ValueError(f"block {b:#x} at {pos}")
    return delays
