#!/usr/bin/env python3
"""The figures and trace listings of docs/walkthrough.md, drawn by mmm itself.

usage: docs_figures.py --mmm MMM [--repo DIR] (--write | --check BUILD_DIR [--figures DIR])
  --write         renders every figure into docs/figures/ and rewrites the generated blocks
                  of docs/walkthrough.md (what `cmake --build build/release --target
                  docs-figures` runs)
  --check DIR     renders them into DIR and compares them byte for byte with docs/figures/ and
                  the blocks of docs/walkthrough.md; exit 1 naming each that differs (the CTest
                  test docs.figures; --figures compares with another folder instead, which
                  docs.figures_catch_a_stale_one uses)

Every picture is one or more `mmm render` outputs; this script only cuts, magnifies and places
them side by side, and writes PNG with Python's zlib (no filter, level 9), so the bytes depend
on mmm's pixels alone. Every listing is `mmm trace` output, cut to the lines the text discusses
(a block `<!-- generated: NAME -->` ... `<!-- end: NAME -->` in the Markdown)."""
import argparse
import pathlib
import re
import struct
import os
import subprocess
import sys
import tempfile
import zlib

REGENERATE = "cmake --build build/release --target docs-figures"


# ---- PNG, 8-bit RGBA in and RGB out: enough for mmm's own files -----------------------------

def read_png(path):
    """(width, height, rows of RGBA bytes) of an 8-bit RGBA, non-interlaced PNG (what mmm writes)."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert (depth, colour, interlace) == (8, 6, 0), f"{path}: not 8-bit RGBA"
    raw, stride, rows, prev = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return Picture(width, height, [[tuple(r[x * 4:x * 4 + 3]) for x in range(width)] for r in rows])


class Picture:
    """RGB pixels, pixels[y][x], row 0 at the top."""

    def __init__(self, width, height, pixels):
        self.width, self.height, self.pixels = width, height, pixels

    @staticmethod
    def filled(width, height, colour):
        return Picture(width, height, [[colour] * width for _ in range(height)])

    def crop(self, x, y, width, height):
        return Picture(width, height, [row[x:x + width] for row in self.pixels[y:y + height]])

    def magnified(self, factor, grid=None):
        """Each pixel as a factor × factor square; `grid` draws the pixel borders in that colour."""
        rows = []
        for row in self.pixels:
            wide = [p for p in row for _ in range(factor)]
            for k in range(factor):
                rows.append([grid if grid and (k == 0 or i % factor == 0) else p for i, p in enumerate(wide)])
        return Picture(self.width * factor, self.height * factor, rows)

    def paste(self, other, x, y):
        for j, row in enumerate(other.pixels):
            self.pixels[y + j][x:x + other.width] = row

    def frame(self, x, y, width, height, colour):
        """A one-pixel rectangle outline."""
        for i in range(x, x + width):
            self.pixels[y][i] = self.pixels[y + height - 1][i] = colour
        for j in range(y, y + height):
            self.pixels[j][x] = self.pixels[j][x + width - 1] = colour

    def png(self):
        def chunk(kind, body):
            return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
        raw = b"".join(b"\0" + bytes(c for p in row for c in p) for row in self.pixels)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.width, self.height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def side_by_side(pictures, gap=4, columns=None, background=(255, 255, 255)):
    columns = columns or len(pictures)
    rows = (len(pictures) + columns - 1) // columns
    cell_w, cell_h = max(p.width for p in pictures), max(p.height for p in pictures)
    sheet = Picture.filled(columns * cell_w + (columns - 1) * gap, rows * cell_h + (rows - 1) * gap, background)
    for i, p in enumerate(pictures):
        sheet.paste(p, (i % columns) * (cell_w + gap), (i // columns) * (cell_h + gap))
    return sheet


# ---- what mmm draws --------------------------------------------------------------------------

class Mmm:
    def __init__(self, program, repo, work):
        self.program, self.repo, self.work, self.count = program, repo, work, 0

    def run(self, *args, cwd=None):
        done = subprocess.run([self.program, *map(str, args)], cwd=cwd or self.repo, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"docs_figures.py: mmm {' '.join(map(str, args))} failed:\n{done.stderr}")
        return done.stdout

    def render(self, *args):
        self.count += 1
        out = self.work / f"render{self.count}.png"
        self.run("render", *args, "-o", out, "--threads", 1)
        return read_png(out)

    def trace(self, *args):
        """`mmm trace`, its paths given relative to the folder it runs in (the scratch folder for
        the demo's files, else the repository), so the files it names read the same everywhere."""
        folder = self.work if any(str(a).startswith(str(self.work)) for a in args) else self.repo
        relative = [os.path.relpath(a, folder) if isinstance(a, pathlib.Path) else a for a in args]
        return self.run("trace", *relative, cwd=folder)


def trace_part(text, first, last=None, keep=None):
    """The lines of a trace from the one starting with `first` up to (not including) the one
    starting with `last`; `keep`, if given, filters them."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(first))
    end = next((i for i, line in enumerate(lines) if last and i > start and line.startswith(last)), len(lines))
    part = lines[start:end]
    return "\n".join(line for line in part if keep is None or keep(line)).rstrip() + "\n"


def only_corner_0(text):
    """The input triangle section, its first corner whole and the other two cut to a line."""
    out, corner = [], None
    for line in text.splitlines():
        m = re.match(r"  corner (\d)", line)
        if m:
            corner = int(m.group(1))
            out.append(line if corner == 0 else line + "  (as above, its own values: see the full trace)")
        elif corner in (None, 0) or not line.startswith("    "):
            out.append(line)
    return "\n".join(out) + "\n"


RED, GRID = (230, 40, 40), (60, 60, 60)
DEMO_PIXEL = (300, 330)


def make_all(mmm, demo):
    """name -> bytes of every figure and listing."""
    files, blocks = {}, {}
    scene = demo / "scene.json"
    x, y = DEMO_PIXEL

    # 1. The demo and the one pixel followed.
    picture = mmm.render("--scene", scene)
    zoom = picture.crop(x - 16, y - 16, 32, 32).magnified(16, GRID)  # the pixel at (16, 16)
    zoom.frame(256, 256, 17, 17, RED)
    zoom.frame(255, 255, 19, 19, RED)
    zoom.frame(254, 254, 21, 21, RED)
    marked = picture.crop(0, 0, picture.width, picture.height)
    marked.frame(x - 16, y - 16, 33, 33, RED)  # the zoomed square
    marked.frame(x - 17, y - 17, 35, 35, RED)
    files["demo_pixel.png"] = side_by_side([marked, zoom], gap=8).png()
    trace = mmm.trace("--scene", scene, "--pixel", f"{x},{y}")
    files["demo_pixel_trace.txt"] = trace.encode()
    blocks["candidates"] = trace_part(trace, "pixel (", "input triangle")
    blocks["corner"] = only_corner_0(trace_part(trace, "input triangle", "as rasterized"))
    blocks["rasterized"] = trace_part(trace, "as rasterized", "coverage at")
    blocks["coverage"] = trace_part(trace, "coverage at", "shading")
    blocks["shading"] = trace_part(trace, "shading", "framebuffer")
    blocks["framebuffer"] = trace_part(trace, "framebuffer")

    # 2. The debug views of the same frame.
    views = ["none", "depth", "normals", "uv", "coverage", "overdraw", "wireframe", "triangle_id"]
    files["debug_views.png"] = side_by_side(
        [mmm.render("--scene", scene, "--size", "192x192", "--debug-view", v) for v in views], columns=4).png()

    # 3. The morph from t = 0 to 1 (the blend follows t).
    files["morph_strip.png"] = side_by_side(
        [mmm.render("--scene", scene, "--size", "160x160", "--t", t) for t in ("0", "0.25", "0.5", "0.75", "1")]).png()

    # 4. Keyframes at 10 FPS shown at 60: display frames 0 to 6 are key 0, five in-betweens, key 1.
    md2 = "golden/sydney_10to60_frame3_md2/scene.json"
    frames = [mmm.render("--scene", md2, "--size", "256x256", "--background", "0.55,0.6,0.65", "--frame", f)
              for f in range(7)]
    files["keyframes_10to60.png"] = side_by_side([f.crop(72, 28, 112, 204) for f in frames]).png()

    # 5. The fill rule: 240 triangles meet at the pixel corner in the image's centre.
    fan = "golden/fill_rule_fan/scene.json"
    ids = mmm.render("--scene", fan, "--debug-view", "triangle_id").crop(118, 118, 20, 20)
    overdraw = mmm.render("--scene", fan, "--debug-view", "overdraw").crop(118, 118, 20, 20)
    files["fill_rule.png"] = side_by_side([ids.magnified(12, GRID), overdraw.magnified(12, GRID)], gap=8).png()
    blocks["fill_rule"] = trace_part(mmm.trace("--scene", fan, "--pixel", "128,128"), "pixel (", "input triangle",
                                     keep=lambda line: not line.startswith("  [") or "-> covered" in line
                                     or line.startswith("  [0]"))

    # 6. Near-plane clipping: the corridor as the golden has it (near 0.5), then with the near
    # plane moved to 2, which cuts the walls and the floor in front of the camera.
    corridor = "golden/near_plane_corridor/scene.json"
    files["near_plane.png"] = side_by_side([mmm.render("--scene", corridor),
                                            mmm.render("--scene", corridor, "--near", 2),
                                            mmm.render("--scene", corridor, "--near", 2, "--debug-view", "wireframe")],
                                           gap=8).png()
    clipped = mmm.trace("--scene", corridor, "--near", 2, "--pixel", "128,205")
    blocks["near_plane_corners"] = trace_part(
        clipped, "input triangle", "as rasterized",
        keep=lambda line: line.startswith(("input", "  corner", "    position", "    clip ", "    outside", "    snapped")))
    blocks["near_plane_rasterized"] = trace_part(clipped, "as rasterized", "coverage at")

    # 7. Mip levels: the floor with bilinear filtering (level 0 only), trilinear, and its uv.
    floor = "golden/tex_floor_trilinear/scene.json"
    files["mip_levels.png"] = side_by_side([mmm.render("--scene", floor, "--filter", "bilinear"),
                                            mmm.render("--scene", floor),
                                            mmm.render("--scene", floor, "--debug-view", "uv")], gap=8).png()
    for name, y in (("mip_near", 160), ("mip_mid", 140), ("mip_far", 120)):
        blocks[name] = trace_part(mmm.trace("--scene", floor, "--pixel", f"128,{y}"), "  uv", "  texture unit 1")
    return files, blocks


def fill_blocks(markdown, blocks):
    """The Markdown with every generated block replaced by its listing."""
    def replace(m):
        name = m.group(1)
        if name not in blocks:
            sys.exit(f"docs_figures.py: walkthrough.md has a block '{name}' this script does not make")
        return f"<!-- generated: {name} -->\n```text\n{blocks[name]}```\n<!-- end: {name} -->"
    return re.sub(r"<!-- generated: (\w+) -->.*?<!-- end: \1 -->", replace, markdown, flags=re.S)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mmm", required=True)
    p.add_argument("--repo", default=str(pathlib.Path(__file__).resolve().parents[1]))
    mode = p.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true")
    mode.add_argument("--check", metavar="BUILD_DIR")
    p.add_argument("--figures", help="with --check: the checked-in figures to compare with (default docs/figures)")
    a = p.parse_args(argv[1:])
    repo = pathlib.Path(a.repo)
    figures, walkthrough = repo / "docs" / "figures", repo / "docs" / "walkthrough.md"
    if a.figures:
        figures = pathlib.Path(a.figures)
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        mmm = Mmm(a.mmm, repo, work)
        mmm.run("demo", "--assets", work / "demo", "-o", work / "demo" / "demo.png", "-q")
        files, blocks = make_all(mmm, work / "demo")
    markdown = walkthrough.read_text(encoding="utf-8")
    filled = fill_blocks(markdown, blocks)
    if a.write:
        figures.mkdir(exist_ok=True)
        for stale in set(f.name for f in figures.iterdir()) - set(files):
            (figures / stale).unlink()
        for name, data in files.items():
            (figures / name).write_bytes(data)
        walkthrough.write_text(filled, encoding="utf-8")
        print(f"wrote {len(files)} files into docs/figures and {len(blocks)} listings into docs/walkthrough.md")
        return 0
    out = pathlib.Path(a.check)
    out.mkdir(parents=True, exist_ok=True)
    differ = []
    for name, data in files.items():
        (out / name).write_bytes(data)
        checked_in = figures / name
        if not checked_in.exists() or checked_in.read_bytes() != data:
            differ.append(f"docs/figures/{name}")
    for extra in sorted(set(f.name for f in figures.iterdir()) - set(files)) if figures.exists() else []:
        differ.append(f"docs/figures/{extra} (no longer made)")
    (out / "walkthrough.md").write_text(filled, encoding="utf-8")
    if filled != markdown:
        differ.append("docs/walkthrough.md (its trace listings)")
    for name in differ:
        print(f"{name}: error: differs from what mmm draws now (the new one is in {out}); "
              f"regenerate with `{REGENERATE}` and look at the pictures [figure-stale]")
    print(f"{len(files)} figures and {len(blocks)} listings: {len(differ)} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
