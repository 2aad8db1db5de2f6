#!/usr/bin/env python3
"""Writes the texture files of tests/loaders/texture_formats_test.cpp (this folder).

Run it from anywhere: `python3 tests/data/textures/make_textures.py`. The outputs are checked in
beside it; the script says how each one was made. Softimage PIC, TGA, BMP and PNG are encoded
here by hand from their format descriptions (standard library only); JPEG and EXR are made by
`oiiotool` (OpenImageIO's command line, which writes both) from a PNG this script wrote, with
the exact command lines below (`OIIOTOOL_COMMANDS`).

Every file except the flat JPEG holds the same 15 x 8 "marker" image (`marker(x, y)`, row 0 on
top): each background texel has its own (R, G) pair (R grows with x, G with y, so a flip, a
mirror or an R/G swap changes the values), a yellow "F" glyph (asymmetric under every flip and
turn) in the upper left, B = 160 left of column 8 and 60 from there, and alpha 255 except in the
four right-hand columns, where every texel has its own alpha. The width is odd so BMP rows need
padding and RLE packets end mid-pattern; the glyph and the alpha give the RLE coders real runs.

Softimage PIC (the classic `map_Kd FACE.pic`), all big-endian, as OpenImageIO's reader
(src/softimage.imageio/softimageinput.cpp, softimage_pvt.h) parses it:

    header, 104 bytes:  u32 magic 0x5380F634, f32 version, 80-byte comment, "PICT",
                        u16 width, u16 height, f32 pixel ratio, u16 fields (3 = full frame),
                        u16 padding
    channel packets:    4 bytes each, until one has chained = 0:
                        u8 chained, u8 bits per channel (8), u8 encoding, u8 channel bits
                        (R 0x80, G 0x40, B 0x20, A 0x10; a packet's channels are stored in that order)
                        encoding 0 uncompressed, 1 pure run length, 2 mixed run length
    pixels:             scanline by scanline, the FIRST scanline is the TOP row; within one
                        scanline, each packet's data in packet order (here RGB, then A)

    uncompressed:       every pixel's channels, width times
    pure run length:    u8 count (1..255), then one pixel; repeated until the scanline is full
    mixed run length:   u8 n < 128:  n + 1 literal pixels follow (1..128)
                        u8 n > 128:  one pixel repeated n - 127 times (2..128)
                        u8 n = 128:  u16 count (big-endian), then one pixel repeated count times

A run never crosses a scanline. (DevIL's reader takes the u16 long count as little-endian;
OpenImageIO's, which mmm uses, as big-endian like the rest of the file: `long_run.pic` has
counts 300 and 299 so that a wrong byte order cannot go unnoticed.)
"""
import os
import struct
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

W, H = 15, 8
YELLOW = (250, 220, 20)
# The "F": top bar, stem, middle bar (x, y with y = 0 the top row).
F_GLYPH = {(x, 1) for x in range(2, 8)} | {(2, y) for y in range(1, 7)} | {(x, 4) for x in range(2, 6)}


def marker(x, y):
    """The reference image: (r, g, b, a) bytes of texel (x, y), row 0 on top."""
    a = 255 if x < 11 else 10 + 30 * y + 5 * (x - 11)
    if (x, y) in F_GLYPH:
        return YELLOW + (255,)
    return (8 + 15 * x, 12 + 29 * y, 160 if x < 8 else 60, a)


def rows(width, height, pixel):
    return [[tuple(pixel(x, y)) for x in range(width)] for y in range(height)]


def save(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


# ---- Softimage PIC --------------------------------------------------------------------------

PIC_MAGIC = 0x5380F634
RED, GREEN, BLUE, ALPHA = 0x80, 0x40, 0x20, 0x10
UNCOMPRESSED, PURE_RUN_LENGTH, MIXED_RUN_LENGTH = 0, 1, 2


def pic_runs(values):
    """Splits a list into (value, count) runs of equal neighbours."""
    runs = []
    for v in values:
        if runs and runs[-1][0] == v:
            runs[-1][1] += 1
        else:
            runs.append([v, 1])
    return runs


def pic_pure_run_length(values, enc):
    out = bytearray()
    for v, n in pic_runs(values):
        while n > 0:
            k = min(n, 255)
            out += bytes([k]) + enc(v)
            n -= k
    return out


def pic_mixed_run_length(values, enc):
    """Runs of 2 or more become run packets (short up to 128, long above); single pixels are
    gathered into literal packets of up to 128. `enc(pixel)` gives a pixel's bytes."""
    out = bytearray()
    literal = []

    def flush():
        while literal:
            chunk = literal[:128]
            del literal[:128]
            out.extend(bytes([len(chunk) - 1]) + b"".join(enc(v) for v in chunk))

    for v, n in pic_runs(values):
        if n == 1:
            literal.append(v)
            continue
        flush()
        if n <= 128:
            out += bytes([127 + n]) + enc(v)
        else:
            assert n <= 0xFFFF
            out += bytes([128]) + struct.pack(">H", n) + enc(v)
    flush()
    return out


def pic(width, height, pixel, encoding, comment=b"mmm test texture", alpha=True, bits=8):
    """A PIC file with an RGB packet and (if `alpha`) an A packet, both in `encoding`, with
    `bits` (8 or 16, big-endian) per channel."""
    header = struct.pack(">If80s4sHHfHH", PIC_MAGIC, 3.71, comment, b"PICT", width, height, 1.0, 3, 0)
    packets = [(RED | GREEN | BLUE, (0, 1, 2))] + ([(ALPHA, (3,))] if alpha else [])
    data = bytearray(header)
    for i, (channel_bits, _) in enumerate(packets):
        data += struct.pack("BBBB", 1 if i + 1 < len(packets) else 0, bits, encoding, channel_bits)

    def enc(v):
        return struct.pack((">%dB" if bits == 8 else ">%dH") % len(v), *v)

    encode = {UNCOMPRESSED: lambda vs, enc: b"".join(enc(v) for v in vs),
              PURE_RUN_LENGTH: pic_pure_run_length, MIXED_RUN_LENGTH: pic_mixed_run_length}[encoding]
    for row in rows(width, height, pixel):  # first scanline = top row
        for _, channels in packets:
            data += encode([tuple(p[c] for c in channels) for p in row], enc)
    return bytes(data)


def long_run(x, y):
    """300 x 2, mixed RLE: row 0 is one red texel (a literal packet) then 299 grey ones (long
    count 299); row 1 is 300 texels of one colour (long count 300). Alpha is 200 everywhere, so
    the A packet is one long run of 300 per row."""
    rgb = (255, 0, 0) if (x, y) == (0, 0) else ((90, 91, 92) if y == 0 else (7, 130, 250))
    return rgb + (200,)


# ---- TGA (Truevision TGA 2.0 spec: 18-byte header, little-endian, BGR(A)) -------------------

def tga(width, height, pixel, rle, top_down, alpha=True):
    bpp = 32 if alpha else 24
    descriptor = (8 if alpha else 0) | (0x20 if top_down else 0)  # bits 0-3 alpha bits, bit 5 top origin
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, 10 if rle else 2, 0, 0, 0, 0, 0, width, height, bpp, descriptor)
    image = rows(width, height, pixel)
    if not top_down:
        image = image[::-1]  # bottom-up: the first stored row is the bottom one
    def bgra(p):
        return bytes((p[2], p[1], p[0]) + ((p[3],) if alpha else ()))
    data = bytearray(header)
    for row in image:  # RLE packets never cross a row (the spec recommends it)
        if not rle:
            data += b"".join(bgra(p) for p in row)
            continue
        literal = []
        def flush():
            while literal:
                chunk = literal[:128]
                del literal[:128]
                data.extend(bytes([len(chunk) - 1]) + b"".join(bgra(p) for p in chunk))
        for v, n in pic_runs(row):
            if n == 1:
                literal.append(v)
                continue
            flush()
            while n > 0:
                k = min(n, 128)
                data.extend(bytes([0x80 | (k - 1)]) + bgra(v))
                n -= k
        flush()
    return bytes(data)


# ---- BMP (BITMAPFILEHEADER + BITMAPINFOHEADER, BI_RGB, BGR(A), rows padded to 4 bytes) -------

def bmp(width, height, pixel, bits, top_down=False):
    image = rows(width, height, pixel)
    if not top_down:
        image = image[::-1]  # positive height: bottom-up
    stride = (width * bits // 8 + 3) // 4 * 4
    pixels = bytearray()
    for row in image:
        line = b"".join(bytes((p[2], p[1], p[0]) + ((p[3],) if bits == 32 else ())) for p in row)
        pixels += line + bytes(stride - len(line))
    info = struct.pack("<IiiHHIIiiII", 40, width, -height if top_down else height, 1, bits, 0, len(pixels), 2835, 2835, 0, 0)
    file_header = struct.pack("<2sIHHI", b"BM", 14 + len(info) + len(pixels), 0, 0, 14 + len(info))
    return file_header + info + bytes(pixels)


# ---- PNG (ISO/IEC 15948: signature, IHDR, IDAT = zlib of filter byte 0 + samples, IEND) ------

def png(width, height, samples, bit_depth, colour_type, extra_chunks=()):
    """samples(x, y) -> tuple of sample values (1, 2, 3 or 4 of them, 8 or 16 bits)."""
    raw = bytearray()
    fmt = ">%dH" if bit_depth == 16 else ">%dB"
    for y in range(height):
        raw.append(0)
        for x in range(width):
            s = samples(x, y)
            raw += struct.pack(fmt % len(s), *s)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    body = b"".join(chunk(k, d) for k, d in extra_chunks)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + body + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")


def marker16(x, y):
    """16-bit marker: the 8-bit value in the high byte, a low byte of its own per texel and
    channel, so a reader that keeps only 8 bits is caught."""
    return tuple(v * 256 + (x * 16 + y * 2 + c) % 256 for c, v in enumerate(marker(x, y)))


def grey(x, y):
    """Grey marker: the red channel of `marker`."""
    return (marker(x, y)[0],)


def grey_alpha(x, y):
    r, _, _, a = marker(x, y)
    return (r, a)


FLAT = (200, 100, 50)

# JPEG and EXR come from OpenImageIO's writer. The JPEG is a flat 16 x 16 colour, written at
# quality 100 (so only the colour conversion RGB -> YCbCr -> RGB can change a value). The EXR is
# marker.png's RGB scaled by 255/64 = 3.984375 and stored as half: each value is then v/64 for
# the PNG byte v, exact in half (8 significant bits), and some are above 1 (float formats are
# not clamped). Two OpenImageIO habits are switched off: it premultiplies a PNG's colour by its
# alpha on read (oiio:UnassociatedAlpha 1 keeps the stored values, as mmm's loader does), and the
# EXR writer stamps the current time unless DateTime is given (fixed, so the file is reproducible).
OIIOTOOL_COMMANDS = [
    ["oiiotool", "--nosoftwareattrib", "flat.png", "--compression", "jpeg:100", "-o", "flat.jpg"],
    ["oiiotool", "--nosoftwareattrib", "--iconfig", "oiio:UnassociatedAlpha", "1", "marker.png", "--ch", "R,G,B", "--mulc", "3.984375",
     "-d", "half", "--compression", "zip", "--attrib", "DateTime", "2026:12:13 00:00:00", "-o", "marker_rgb_half.exr"],
]


def main():
    save("marker_uncompressed.pic", pic(W, H, marker, UNCOMPRESSED))
    save("marker_mixed_rle.pic", pic(W, H, marker, MIXED_RUN_LENGTH))
    save("marker_pure_rle.pic", pic(W, H, marker, PURE_RUN_LENGTH))
    save("marker_rgb_mixed_rle.pic", pic(W, H, marker, MIXED_RUN_LENGTH, alpha=False))
    save("long_run.pic", pic(300, 2, long_run, MIXED_RUN_LENGTH))
    save("marker16_uncompressed.pic", pic(W, H, marker16, UNCOMPRESSED, bits=16))
    save("marker16_mixed_rle.pic", pic(W, H, marker16, MIXED_RUN_LENGTH, bits=16))
    save("marker.png", png(W, H, marker, 8, 6))
    save("marker_rgba16.png", png(W, H, marker16, 16, 6))
    # gAMA 1/2.2 and sRGB chunks: a reader that converted colour spaces would change the values.
    gamma_chunks = ((b"gAMA", struct.pack(">I", 45455)), (b"sRGB", b"\x00"))
    save("marker_grey.png", png(W, H, grey, 8, 0, gamma_chunks))
    save("marker_grey_alpha.png", png(W, H, grey_alpha, 8, 4))
    save("marker_raw_bottom_up.tga", tga(W, H, marker, rle=False, top_down=False))
    save("marker_raw_top_down.tga", tga(W, H, marker, rle=False, top_down=True))
    save("marker_rle_bottom_up.tga", tga(W, H, marker, rle=True, top_down=False))
    save("marker_rle_top_down.tga", tga(W, H, marker, rle=True, top_down=True))
    save("marker_rgb24.tga", tga(W, H, marker, rle=True, top_down=False, alpha=False))
    save("marker_24.bmp", bmp(W, H, marker, 24))
    save("marker_24_top_down.bmp", bmp(W, H, marker, 24, top_down=True))
    save("marker_32.bmp", bmp(W, H, marker, 32))
    save("flat.png", png(16, 16, lambda x, y: FLAT, 8, 2))
    for command in OIIOTOOL_COMMANDS:
        print(" ".join(command))
        subprocess.run(command, cwd=HERE, check=True)


if __name__ == "__main__":
    sys.exit(main())
