#!/usr/bin/env python3
"""The repository speaks to its readers: no tracker numbers (an issue, an item or a `#` followed
by its number), no words of the work sessions that wrote it (a session named by its number, or
as this, the next or the last one), no paths of one machine (below the work or home folders, or
a named file in the temporary folder). Another project's tracker stays citable: a number that
follows the project's name (a library's issue, a compiler's bug; the fixture has one of each).

usage: check_no_machine_words.py ROOT [FILE...]   (FILEs: check those instead of `git ls-files`)
       check_no_machine_words.py --write-fixture FILE
Prints FILE:LINE: error: ... for each; exit 1 if any. --write-fixture writes the text its
fixture test must catch, built from parts at test time so that the tree itself holds none of
those words."""
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_files import files_to_check  # noqa: E402

RULES = [
    (re.compile(r"\b(?:issues?|items?) #?\d+\b", re.IGNORECASE), "a tracker number"),
    (re.compile(r"\b(?:see|in|from|fix(?:es|ed)?|per|after|closes)\s+#\d+\b|\(#\d+\)", re.IGNORECASE),
     "a tracker number"),
    (re.compile(r"\b(?:this|that|next|previous|last|earlier|later) session\b|\bsessions? \d+\b",
                re.IGNORECASE), "a work-session word"),
    (re.compile(r"\bthe issue(?:'s)?\b", re.IGNORECASE), "a tracker reference"),
    (re.compile(r"(?<![\w.])/(?:work|home)/\S*|(?<![\w.])/tmp/[A-Za-z0-9_$][\w.$-]*"),
     "a path of one machine"),
]
# Another project's tracker, named right before the number.
THIRD_PARTY = re.compile(r"(?:tinyobjloader(?:'s)?(?: own)?|GCC|gcc|LLVM|Mesa|glm|CMake|github|"
                         r"assimp|cgltf|tinygltf|OpenImageIO|libpng|Debian)\s*(?:issue|bug|PR)?\s*$",
                         re.IGNORECASE)


def problems(text):
    for number, line in enumerate(text.splitlines(), 1):
        for rule, what in RULES:
            for match in rule.finditer(line):
                if what == "a tracker number" and THIRD_PARTY.search(line[: match.start()]):
                    continue
                yield number, f"{what}: '{match.group(0)}' (state the contract or the reason instead)"


def write_fixture(path):
    """A file with five mistakes on line 3, one of each kind the rules know, and a clean line 5."""
    tracker, item, session, folder = "iss" + "ue", "it" + "em", "ses" + "sion", "/" + "work"
    pathlib.Path(path).write_text(
        "A deliberately wrong fixture for docs.no_machine_words_catch_them.\n\n"
        f"Fixed in {tracker} 5, {item} 8, during {session} 8 (see #{24}); "
        f"the models live in {folder}/shared/models.\n\n"
        f"tinyobjloader {tracker} {46} and GCC bug {105651} are other projects' trackers.\n",
        encoding="utf-8")


def main(argv):
    if len(argv) == 3 and argv[1] == "--write-fixture":
        write_fixture(argv[2])
        return 0
    bad = 0
    for name, text in files_to_check(argv[1], argv[2:]):
        for number, message in problems(text):
            print(f"{name}:{number}: error: {message} [machine-words]")
            bad += 1
    print(f"{bad} line(s) speak of a tracker, a session or one machine")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
