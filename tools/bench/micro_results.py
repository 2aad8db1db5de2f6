#!/usr/bin/env python3
"""Writes a results page from one Google Benchmark JSON file (tools/bench/micro.sh runs it).

usage: micro_results.py KIND BENCH.json OUT.md --commit C --cpu MODEL --cores N
                        --load-before L --load-after L --command CMD
KIND is raster, morph, loaders, mesa or floats: it picks the columns and the peer each row is compared with
(Mesa for the raster and the mesa page, memcpy of the same bytes for the morph, tinyobjloader on the same input
for the loader). Every figure is a median of the repetitions (or the single run when there was
one); nothing here is measured, it only formats what the benchmark wrote."""
import argparse
import json
import re
import sys

TIME_SCALE = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}  # to milliseconds


def medians(benchmarks):
    """run name -> the median aggregate (or the single run) of each benchmark."""
    rows = {}
    for b in benchmarks:
        name = re.sub(r"(?:/(?:real|process|manual)_time)+$", "", b.get("run_name", b["name"]))
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                rows[name] = b
        elif name not in rows:
            rows[name] = b
    return rows


def ms(b, key):
    return b[key] * TIME_SCALE[b.get("time_unit", "ns")]


def fmt(value, digits=3):
    """Three significant figures, no exponent."""
    if value == 0:
        return "0"
    text = f"{value:.{digits}g}"
    return f"{float(text):f}".rstrip("0").rstrip(".") if "e" in text else text


RASTER_NAME = re.compile(r"BM_(Render|Mesa)/(\d)/(\d)(?:/(\d))?")
TRIANGLES = {"0": "10k", "1": "100k", "2": "1M"}
SIZES = {"0": "1024²", "1": "1920×1080"}


def raster_table(rows):
    lines = ["| triangles | size | renderer | threads | real time per frame | process CPU time per frame | Mesa's real time over mmm's |",
             "|---|---|---|---:|---:|---:|---:|"]
    mesa = {}
    for name, b in rows.items():
        m = RASTER_NAME.match(name)
        if m and m.group(1) == "Mesa":
            mesa[(m.group(2), m.group(3))] = (ms(b, "real_time"), b.get("label", "Mesa"))
    for name, b in rows.items():
        m = RASTER_NAME.match(name)
        if not m:
            continue
        key = (m.group(2), m.group(3))
        real = ms(b, "real_time")
        if m.group(1) == "Render":
            peer = mesa.get(key)
            ratio = f"{peer[0] / real:.2f}×" if peer and m.group(4) == "2" else ""
            lines.append(f"| {TRIANGLES[key[0]]} | {SIZES[key[1]]} | mmm | {m.group(4)} | {fmt(real)} ms | "
                         f"{fmt(ms(b, 'cpu_time'))} ms | {ratio} |")
        else:
            lines.append(f"| {TRIANGLES[key[0]]} | {SIZES[key[1]]} | {b.get('label') or 'Mesa'} | | {fmt(real)} ms | | |")
    if not mesa:
        lines.append("")
        lines.append("Mesa was not linked into this bench_raster (no OSMesa in the build), so no peer column.")
    return lines


def morph_table(rows):
    lines = ["| benchmark | GB/s | memcpy GB/s (same vertex count, same threads) | ratio |", "|---|---:|---:|---:|"]
    rates = {name: b["GB/s"] for name, b in rows.items() if "GB/s" in b}
    for name, rate in rates.items():
        if name.startswith("BM_Memcpy"):
            continue
        vertices = re.search(r"/(?:vertices:)?(\d+)", name).group(1)
        two = "threads:2" in name
        peer = rates.get(("BM_Memcpy2Threads/" if two else "BM_Memcpy/") + vertices)
        peer_text = f"{fmt(peer)}" if peer else ""
        ratio = f"{rate / peer:.2f}" if peer else ""
        lines.append(f"| `{name}` | {fmt(rate)} | {peer_text} | {ratio} |")
    for name, rate in rates.items():
        if name.startswith("BM_Memcpy"):
            lines.append(f"| `{name}` (the peer) | {fmt(rate)} | | |")
    return lines


def loaders_table(rows):
    lines = ["| benchmark | real time per parse | CPU time per parse | MiB/s (of CPU time) | page faults per parse | tinyobjloader MiB/s (same input) | mmm over tinyobjloader |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    peers = {"grid": rows.get("BM_tinyobjloader_grid"), "real": rows.get("BM_tinyobjloader_real")}
    for name, b in rows.items():
        rate = b.get("bytes_per_second", 0) / 2**20
        faults = b.get("faults")
        faults_text = f"{faults:.0f}" if faults is not None else ""
        peer_text = ratio = ""
        if name.startswith("BM_mmm_"):
            peer = peers["grid" if "grid" in name else "real"]
            if peer and peer.get("bytes_per_second"):
                peer_rate = peer["bytes_per_second"] / 2**20
                peer_text, ratio = fmt(peer_rate), f"{rate / peer_rate:.2f}×"
        lines.append(f"| `{name}` | {fmt(ms(b, 'real_time'))} ms | {fmt(ms(b, 'cpu_time'))} ms | {fmt(rate)} | "
                     f"{faults_text} | {peer_text} | {ratio} |")
    return lines


def mesa_table(rows):
    lines = ["| scene | mmm, all threads | mmm, 1 thread | softpipe | llvmpipe | llvmpipe's first frame |",
             "|---|---:|---:|---:|---:|---:|"]
    scenes = {}
    for name, b in rows.items():
        scene, _, who = name.rpartition("/")
        scenes.setdefault(scene, {})[who] = b
    for scene, runs in scenes.items():
        def cell(who):
            b = runs.get(who)
            return f"{fmt(ms(b, 'real_time'))} ms" if b else ""
        first = runs.get("llvmpipe", {}).get("first_frame_s")
        first_text = f"{fmt(first * 1e3)} ms" if first is not None else ""
        lines.append(f"| {scene} | {cell('mmm_all_threads')} | {cell('mmm_1_thread')} | {cell('softpipe')} | "
                     f"{cell('llvmpipe')} | {first_text} |")
    return lines


def floats_table(rows):
    lines = ["| benchmark | ns per number | accepted by the fast path |", "|---|---:|---:|"]
    for name, b in rows.items():
        per = b.get("sec_per_number")
        accepted = b.get("accepted")
        lines.append(f"| `{name}` | {fmt(per * 1e9) if per is not None else ''} | "
                     f"{f'{accepted:.2f}' if accepted is not None else ''} |")
    return lines


TABLES = {"floats": floats_table, "raster": raster_table, "morph": morph_table, "loaders": loaders_table, "mesa": mesa_table}
TITLES = {"raster": "mmm::raster::render per frame (bench_raster)",
          "morph": "the morph kernel against memcpy (bench_morph)",
          "loaders": "the OBJ reader against tinyobjloader (bench_loaders)",
          "floats": "the OBJ reader's float fast path against std::from_chars (bench_floats)",
          "mesa": "mmm against Mesa's softpipe and llvmpipe per frame, every conformance and golden scene (bench_mesa_peer)"}


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument("kind", choices=sorted(TABLES))
    p.add_argument("json")
    p.add_argument("out")
    p.add_argument("--save-json", help="also write the benchmark's JSON here, without the machine's name and paths")
    for flag in ("commit", "cpu", "cores", "load_before", "load_after", "command", "date"):
        p.add_argument("--" + flag.replace("_", "-"), required=True)
    a = p.parse_args(argv[1:])
    with open(a.json, encoding="utf-8") as f:
        data = json.load(f)
    if a.save_json:
        for key in ("executable", "host_name"):
            data.get("context", {}).pop(key, None)
        with open(a.save_json, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1)
            f.write("\n")
    rows = medians(data["benchmarks"])
    repetitions = max((b.get("repetitions", 1) for b in data["benchmarks"]), default=1)
    loaded = float(a.load_before.split()[0]) > 0.5 * int(a.cores) or float(a.load_after.split()[0]) > 0.5 * int(a.cores)
    text = [f"# Results: {TITLES[a.kind]}", "",
            f"Written by `tools/bench/micro.sh` on {a.date}, commit {a.commit}, {a.cpu}, {a.cores} cores;",
            f"load average {a.load_before} before and {a.load_after} after the run"
            + (" (a loaded, shared machine: other jobs ran at the same time, so these are slower and noisier"
               " than on an idle one)." if loaded else "."),
            (f"Medians of {repetitions} repetitions" if repetitions > 1 else "One run of each benchmark")
            + f": `{a.command}`; the raw output is `tools/bench/results/micro-{a.kind}.json`.",
            "The programs are the `release` preset's (CMake's Release flags, `-O3 -DNDEBUG`); Google Benchmark's"
            " warning that its library was built as debug is about Debian's libbenchmark package, not the code measured.",
            "Do not copy these figures elsewhere; link this file (the script rewrites it).", ""]
    text += TABLES[a.kind](rows)
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(text) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
