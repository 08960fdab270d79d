#!/usr/bin/env python3
"""Checks that each file named is a valid 8-bit RGB PNG: the signature, every chunk's CRC, an
IHDR first and an IEND last, and IDAT data that inflates to exactly one filter byte and
3·width bytes per row. Prints one line per file; exits non-zero on the first that is not.
The standard library only (zlib), so that CI needs nothing installed for it."""
import struct
import sys
import zlib


def check(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("no PNG signature")
    pos, chunks, idat = 8, [], b""
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        if zlib.crc32(kind + body) != crc:
            raise ValueError(f"bad CRC in chunk {kind!r}")
        chunks.append(kind)
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
        if kind == b"IDAT":
            idat += body
        pos += 12 + length
    if chunks[0] != b"IHDR" or chunks[-1] != b"IEND":
        raise ValueError(f"chunks {chunks}")
    if (depth, colour) != (8, 2):
        raise ValueError(f"bit depth {depth}, colour type {colour}: not 8-bit RGB")
    raw = zlib.decompress(idat)
    if len(raw) != height * (1 + 3 * width):
        raise ValueError(f"{len(raw)} bytes of image data for {width}x{height}")
    return width, height


for path in sys.argv[1:]:
    try:
        w, h = check(path)
    except (ValueError, OSError, struct.error, zlib.error, UnboundLocalError) as e:
        print(f"{path}: not a valid PNG: {e}", file=sys.stderr)
        sys.exit(1)
    print(f"{path}: valid PNG, {w}x{h}")
