#!/usr/bin/env python3
"""No measured figure is copied by hand into the docs: a timing (ns, µs, ms, seconds), a
throughput (MB/s, GiB/s, ...), a speed-up (1.6×, 5x faster, 5 % slower) or a memory peak (a
size on a line that speaks of a peak, RSS or a measurement) belongs in a results file that a
script writes (tools/bench/*-results.md, tools/bench/results/, tools/determinism-results.md,
tests/fuzz/campaign-results.md), which the docs link. Checked: every tracked Markdown file,
the public headers (*/include/) and the benchmark programs and scripts (tools/bench/).

Not figures, so never flagged: a goal or a limit (the number follows ≤, ≥, "at most", "at
least" or "goal" shortly before it), a product of sizes (8192 × 8192, with spaces), and the contract sentences of
figures_allowed.txt (a size computed from a layout, an animation's time, a message's text), each
`PATH: TEXT` with TEXT a piece of the flagged line.

usage: check_no_hand_figures.py ROOT [FILE...]   (FILEs: check those instead of `git ls-files`)
Prints FILE:LINE: error: ... for each figure; exit 1 if any."""
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_files import files_to_check  # noqa: E402

NUMBER = r"(?<![\w.^%-])\d+(?:[.,]\d+)*"
FIGURES = [
    ("a timing", re.compile(NUMBER + r"\s?(?:ns|µs|us|ms)\b")),
    ("a timing", re.compile(NUMBER + r"\s?s\b(?![-'’])")),
    ("a throughput", re.compile(NUMBER + r"\s?(?:[kKMGT]i?B|B)/s\b")),
    ("a speed-up", re.compile(NUMBER + r"×(?!\s?\d)")),  # 1.6×, not a product: 64×64, 3 × 48
    ("a speed-up", re.compile(NUMBER + r"\s?x (?:faster|slower|as fast)\b")),
    ("a speed-up", re.compile(NUMBER + r"\s?% (?:faster|slower|less|more|off)\b")),
]
MEMORY = re.compile(NUMBER + r"\s?(?:KiB|MiB|GiB|TiB|kB|KB|MB|GB)\b(?!/s)")
MEASURED = re.compile(r"\bpeak|\bRSS\b|\bresident\b|\bmeasured\b", re.IGNORECASE)
GOAL = re.compile(r"≤|≥|at most|at least|goal", re.IGNORECASE)
RESULTS = re.compile(r"(?:^|/)[\w.-]*-results\.md$|^tools/bench/results/")
CHECKED = re.compile(r"\.md$|/include/|^tools/bench/")
ALLOWED_FILE = pathlib.Path(__file__).resolve().parent / "figures_allowed.txt"


def allowed_pieces():
    """path -> the pieces of lines that are contract sentences, not measurements."""
    pieces = {}
    for line in ALLOWED_FILE.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            path, _, text = line.partition(": ")
            pieces.setdefault(path.strip(), []).append(text.strip())
    return pieces


def figures(line):
    """(kind, text) of each measured-looking figure on the line."""
    found = []
    for kind, pattern in FIGURES:
        found += [(kind, m) for m in pattern.finditer(line)]
    if MEASURED.search(line):
        found += [("a memory peak", m) for m in MEMORY.finditer(line)]
    return [(kind, m.group(0)) for kind, m in found if not GOAL.search(line[:m.start()][-40:])]


def main(argv):
    root = argv[1]
    allowed = allowed_pieces()
    bad = 0
    for name, text in files_to_check(root, argv[2:]):
        if RESULTS.search(name) or name.startswith("golden/assets/") or not (argv[2:] or CHECKED.search(name)):
            continue
        pieces = allowed.get(name, [])
        for number, line in enumerate(text.splitlines(), 1):
            if any(piece in line for piece in pieces):
                continue
            for kind, figure in figures(line):
                print(f"{name}:{number}: error: {kind}, '{figure}', copied by hand: link the results "
                      f"file the benchmark script writes instead (or, for a contract sentence, "
                      f"tests/docs/figures_allowed.txt) [hand-copied-figure]")
                bad += 1
    print(f"{bad} hand-copied figure(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
