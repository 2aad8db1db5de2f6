"""The CI examples of docs/ci/ are what they claim: each parses as YAML, runs a matrix over
`mmm golden check --shard K/N` with N the matrix's size, has a job that merges the N shards,
keeps the merged report as an artifact, and every mmm command it runs exists with every flag
it passes (`mmm ... --help` lists them).

Usage: check_ci_examples.py MMM ROOT"""
import os
import re
import shlex
import subprocess
import sys

import yaml

MMM, ROOT = sys.argv[1], sys.argv[2]


def fail(file, message):
    print("%s: error: %s" % (file, message))
    sys.exit(1)


def substituted(command):
    """The command as one matrix job runs it (shard 1)."""
    return command.replace("${{ matrix.shard }}", "1").replace("$SHARD", "1")


def check_mmm_command(file, words):
    sub = []
    for word in words[1:]:
        if word.startswith("-"):
            break
        sub.append(word)
    sub = sub[:2] if sub[:1] == ["golden"] else sub[:1]
    help_run = subprocess.run([MMM, *sub, "--help"], capture_output=True, text=True)
    if help_run.returncode != 0:
        fail(file, "mmm %s: no such command (--help exited %d)" % (" ".join(sub), help_run.returncode))
    for word in words:
        flag = word.split("=")[0]
        if flag.startswith("--") and flag not in help_run.stdout:
            fail(file, "mmm %s has no flag %s" % (" ".join(sub), flag))
    return sub


def commands_of(file, text):
    """Every mmm command line in the file (its shell lines split at && and ;), as words."""
    found = []
    for line in text:
        for part in re.split(r"&&|;", substituted(line)):
            words = shlex.split(part)
            if words and os.path.basename(words[0]) == "mmm":
                found.append(words)
            if words[:1] == ["bash"] and not os.path.isfile(os.path.join(ROOT, words[1])):
                fail(file, "runs %s, which the repository does not have" % words[1])
    return found


def github(file, doc):
    jobs = doc["jobs"]
    shards = next(j["strategy"]["matrix"]["shard"] for j in jobs.values() if "strategy" in j)
    lines = [s["run"] for j in jobs.values() for s in j["steps"] if "run" in s]
    uploads = [s["with"]["path"] for j in jobs.values() for s in j["steps"] if "upload-artifact" in s.get("uses", "")]
    return shards, lines, uploads


def gitlab(file, doc):
    jobs = {k: v for k, v in doc.items() if isinstance(v, dict) and "script" in v}
    shards = next(j["parallel"]["matrix"][0]["SHARD"] for j in jobs.values() if "parallel" in j)
    lines = list(doc.get("default", {}).get("before_script", []))
    lines += [line for j in jobs.values() for line in j["script"]]
    uploads = [p for j in jobs.values() for p in j.get("artifacts", {}).get("paths", [])]
    return shards, lines, uploads


def main():
    checked = 0
    for name, reader in (("github-actions.yml", github), ("gitlab-ci.yml", gitlab)):
        file = os.path.join(ROOT, "docs", "ci", name)
        with open(file, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
        shards, lines, uploads = reader(file, doc)
        commands = commands_of(file, lines)
        subs = [check_mmm_command(file, words) for words in commands]
        checks = [w for w, s in zip(commands, subs) if s == ["golden", "check"]]
        merges = [w for w, s in zip(commands, subs) if s == ["golden", "merge"]]
        if not checks or not merges:
            fail(file, "needs a golden check job and a golden merge job")
        shard = checks[0][checks[0].index("--shard") + 1]
        if shard != "1/%d" % len(shards):
            fail(file, "--shard %s in a matrix of %d" % (shard, len(shards)))
        merged = merges[0]
        inputs = [w for w in merged[3:merged.index("-o")]]
        if len(inputs) != len(shards):
            fail(file, "merges %d folders of %d shards" % (len(inputs), len(shards)))
        out = merged[merged.index("-o") + 1]
        if not any(u.rstrip("/") == out for u in uploads):
            fail(file, "the merged report %s is not kept as an artifact" % out)
        checked += len(commands)
    print("docs.ci_examples: 2 workflow files parse, %d mmm commands exist with their flags" % checked)


main()
