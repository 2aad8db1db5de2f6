#!/usr/bin/env python3
"""Writes the starting inputs of tests/fuzz/corpus/png and corpus/exr (run from the repository root):
the texture test files, PNG variants libpng's transforms expand (palette, tRNS, low-bit grey,
16-bit, Adam7), and truncations. The EXR seeds are the texture test file and a render written by
`mmm` (path in $MMM, default build/release/bin/mmm), whole and cut."""
import os, shutil, struct, subprocess, tempfile, zlib

PNG, EXR = "tests/fuzz/corpus/png", "tests/fuzz/corpus/exr"
TEXTURES = "tests/data/textures"


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def png(w, h, depth, colour, scanlines, extra=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra + chunk(b"IDAT", zlib.compress(scanlines))
            + chunk(b"IEND", b""))


def adam7(w, h, pixel):
    """Scanlines (filter byte 0) of the seven Adam7 passes, each pass's rows in order."""
    out = b""
    for x0, y0, dx, dy in [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]:
        for y in range(y0, h, dy):
            row = b"".join(pixel(x, y) for x in range(x0, w, dx))
            if row:
                out += b"\x00" + row
    return out


def write(folder, name, data):
    with open(os.path.join(folder, "seed-" + name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(PNG, exist_ok=True)
    os.makedirs(EXR, exist_ok=True)
    for name in ["marker.png", "marker_grey.png", "marker_grey_alpha.png", "marker_rgba16.png", "flat.png"]:
        shutil.copy(os.path.join(TEXTURES, name), os.path.join(PNG, "seed-" + name))
    plte = chunk(b"PLTE", bytes(range(10, 130, 10)))
    write(PNG, "palette2.png", png(2, 2, 2, 3, b"\x00\x10\x00\xb0", plte))
    write(PNG, "palette2_trns.png", png(2, 2, 2, 3, b"\x00\x10\x00\xb0", plte + chunk(b"tRNS", b"\x00\x80")))
    write(PNG, "grey1_trns.png", png(3, 1, 1, 0, b"\x00\xa0", chunk(b"tRNS", b"\x00\x00")))
    write(PNG, "grey16.png", png(2, 1, 16, 0, b"\x00\x12\x34\xff\xff"))
    write(PNG, "rgb_adam7.png", png(3, 5, 8, 2, adam7(3, 5, lambda x, y: bytes(((x * 40 + y * 7 + c * 90) % 256
                                                                                   for c in range(3)))), interlace=1))
    marker = open(os.path.join(TEXTURES, "marker.png"), "rb").read()
    write(PNG, "marker_cut_idat.png", marker[:200])
    write(PNG, "marker_cut_header.png", marker[:30])
    shutil.copy(os.path.join(TEXTURES, "marker_rgb_half.exr"), os.path.join(EXR, "seed-marker_rgb_half.exr"))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "r.exr")
        subprocess.run([os.environ.get("MMM", "build/release/bin/mmm"), "render", "-q", "--size", "6x5", "-o", out,
                        "golden/assets/generated/cube.obj"], check=True)
        render = open(out, "rb").read()
    write(EXR, "render_float_z.exr", render)
    write(EXR, "render_cut.exr", render[: len(render) * 2 // 3])
    write(EXR, "marker_cut.exr", open(os.path.join(EXR, "seed-marker_rgb_half.exr"), "rb").read()[:300])


if __name__ == "__main__":
    main()
