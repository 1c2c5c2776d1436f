#!/usr/bin/env python3
"""Runs every `build/apps/...` command line of the ```sh blocks of the given Markdown files,
as written, from the repository root, and fails unless each exits 0 (the ctest
docs.shell_examples). `build/apps/NAME` is replaced by the path given with --exe NAME=PATH
(the build being tested), and `--out FILE` (FILE not '-') by `--out TMP/FILE`, so nothing is
written into the repository; a command without --out writes to standard output, which is
discarded. The command runs in bash (globs such as data/cdm/cara-pc/*.cdm expand there).
A trailing backslash continues a command on the next line.

Usage: run_shell_examples.py --root DIR --tmp DIR [--exe NAME=PATH ...] FILE.md ...
"""

import argparse
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

FENCE = re.compile(r"^```sh\n(.*?)^```", re.M | re.S)


def commands(markdown):
    for block in FENCE.finditer(markdown):
        pending = ""
        for line in block.group(1).split("\n"):
            line = pending + line
            if line.endswith("\\"):
                pending = line[:-1] + " "
                continue
            pending = ""
            code = line.split(" #", 1)[0].strip()
            if code.startswith("build/apps/"):
                yield code


def rewrite(command, exes, tmp):
    words = shlex.split(command)
    name = words[0][len("build/apps/"):]
    if name in exes:
        words[0] = exes[name]
    for i, word in enumerate(words[:-1]):
        if word == "--out" and words[i + 1] != "-":
            words[i + 1] = str(tmp / pathlib.Path(words[i + 1]).name)
    # Re-quote, leaving glob characters of unquoted words to the shell.
    original = command.split()
    return " ".join(w if any(c in w for c in "*?[") and w in original else shlex.quote(w) for w in words)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    parser.add_argument("--tmp", required=True)
    parser.add_argument("--exe", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    root = pathlib.Path(args.root).resolve()
    tmp = pathlib.Path(args.tmp).resolve()
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    exes = dict(item.partition("=")[::2] for item in args.exe)
    before = sorted(p.name for p in root.iterdir())

    failures, count = [], 0
    for md in args.files:
        for command in commands((root / md).read_text()):
            count += 1
            run = rewrite(command, exes, tmp)
            done = subprocess.run(["bash", "-c", run], cwd=root, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, text=True)
            verdict = "ok" if done.returncode == 0 else f"FAILED (exit {done.returncode})"
            print(f"{md}: {command}\n  -> {verdict}")
            if done.returncode != 0:
                failures.append(f"{md}: `{command}` exited {done.returncode}:\n{done.stderr}")
    after = sorted(p.name for p in root.iterdir())
    if after != before:
        failures.append(f"the examples wrote into the repository root: {sorted(set(after) - set(before))}")
    if count == 0:
        failures.append(f"no build/apps/ command in a ```sh block of {args.files}")
    if failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    print(f"{count} shell examples ran from {root} with exit 0")
    return 0


if __name__ == "__main__":
    sys.exit(main())
