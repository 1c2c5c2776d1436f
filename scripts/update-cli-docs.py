#!/usr/bin/env python3
"""Rewrites the verbatim `--help` blocks of docs/cli.md from the built CLIs, or with --check
fails when one differs (the ctest docs.cli_help_in_sync).

A block is a marker line followed by a fenced block:

    <!-- cli-help: cavoid-cdm plan -->
    ```text
    ...the output of `build/apps/cavoid-cdm plan --help`...
    ```

Trailing blanks are stripped from every line (on both sides of the comparison), so an editor
that trims them does not break the check. With --check, every subcommand listed under
"Subcommands:" in a CLI's own --help must have its block too.

Usage (from anywhere, after `cmake --build build --target cavoid-sweep cavoid-charge cavoid-cdm`):
    python3 scripts/update-cli-docs.py            # rewrite docs/cli.md
    python3 scripts/update-cli-docs.py --check    # exit 1 and a diff when it is stale
Options: --build-dir DIR (default build/, the CLIs are DIR/apps/NAME), --exe NAME=PATH (one
CLI's path, overriding --build-dir), --doc FILE (default docs/cli.md), --no-coverage.
"""

import argparse
import difflib
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- cli-help: ([A-Za-z0-9_ -]+?) -->\n```text\n(.*?)^```\n", re.M | re.S)
REGENERATE = "python3 scripts/update-cli-docs.py"


def normalise(text):
    return "".join(line.rstrip() + "\n" for line in text.rstrip("\n").split("\n"))


def run_help(exes, command):
    words = command.split()
    exe = exes.get(words[0])
    if exe is None or not pathlib.Path(exe).exists():
        sys.exit(f"update-cli-docs: {words[0]} not found at {exe}; build it first "
                 f"(cmake --build build --target {words[0]}) or pass --exe {words[0]}=PATH")
    done = subprocess.run([exe, *words[1:], "--help"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"update-cli-docs: `{command} --help` exited {done.returncode}:\n{done.stderr}")
    return normalise(done.stdout)


def subcommands(help_text):
    """Names listed under 'Subcommands:' in a CLI's top-level --help (CLI11's layout)."""
    names, inside = [], False
    for line in help_text.split("\n"):
        if line.startswith("Subcommands:"):
            inside = True
        elif inside:
            match = re.match(r"^  ([A-Za-z][\w-]*)(\s|$)", line)
            if match:
                names.append(match.group(1))
            elif line and not line.startswith(" "):
                inside = False
    return names


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--build-dir", default=str(ROOT / "build"))
    parser.add_argument("--exe", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--doc", default=str(ROOT / "docs" / "cli.md"))
    parser.add_argument("--no-coverage", action="store_true")
    args = parser.parse_args()

    exes = {name: str(pathlib.Path(args.build_dir) / "apps" / name)
            for name in ("cavoid-sweep", "cavoid-charge", "cavoid-cdm")}
    for item in args.exe:
        name, _, path = item.partition("=")
        exes[name] = path

    doc = pathlib.Path(args.doc)
    text = doc.read_text()
    blocks = list(MARKER.finditer(text))
    if not blocks:
        sys.exit(f"update-cli-docs: no '<!-- cli-help: ... -->' blocks in {doc}")

    stale, pieces, last = [], [], 0
    for block in blocks:
        command = block.group(1).strip()
        actual = run_help(exes, command)
        if normalise(block.group(2)) != actual:
            stale.append(command)
            diff = difflib.unified_diff(normalise(block.group(2)).splitlines(keepends=True),
                                        actual.splitlines(keepends=True),
                                        f"{doc.name}: {command} --help", f"actual: {command} --help")
            if args.check:
                sys.stdout.writelines(diff)
        pieces += [text[last:block.start(2)], actual]
        last = block.end(2)
    pieces.append(text[last:])

    documented = {block.group(1).strip() for block in blocks}
    missing = []
    if not args.no_coverage:
        for name in exes:
            if name not in documented:
                missing.append(name)
            for sub in subcommands(run_help(exes, name)):
                if f"{name} {sub}" not in documented:
                    missing.append(f"{name} {sub}")
    if missing:
        print(f"update-cli-docs: {doc} has no --help block for: {', '.join(missing)}; add a "
              f"'<!-- cli-help: NAME SUBCOMMAND -->' line and an empty ```text block for each, "
              f"then run {REGENERATE}", file=sys.stderr)

    if args.check:
        if stale:
            print(f"\nupdate-cli-docs: the --help blocks of {doc} for {', '.join(stale)} differ from "
                  f"the CLIs' --help (diff above). Regenerate them with: {REGENERATE} "
                  f"(after building the CLIs), then review and commit {doc.name}.", file=sys.stderr)
        if stale or missing:
            return 1
        print(f"update-cli-docs: {len(blocks)} --help blocks of {doc} match the CLIs")
        return 0
    if stale:
        doc.write_text("".join(pieces))
        print(f"update-cli-docs: rewrote {len(stale)} block(s) of {doc}: {', '.join(stale)}")
    else:
        print(f"update-cli-docs: {doc} is up to date ({len(blocks)} blocks)")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
