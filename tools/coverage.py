#!/usr/bin/env python3
"""Line coverage of the sources under FOLDER by what ran in a coverage build (make coverage).

Usage: coverage.py BUILD FOLDER   e.g. coverage.py build-coverage common/course

Reads every object's notes (.gcno) under BUILD with its counts (.gcda; none: nothing of it
ran) through gcov's JSON (gcov --json-format --stdout) and merges, for each source file under FOLDER, its lines over every object that compiled it: a
header's line counts as run when any object ran it. Prints a line a file (lines run of the
lines that hold code), then the total. Exits 1 when BUILD holds no counts (nothing ran).
"""
import collections
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def gcov_documents(notes, cwd):
    """gcov's JSON documents for the objects of `notes` (.gcno files; it prints one after another)."""
    out = subprocess.run(["gcov", "--json-format", "--stdout", *map(str, notes)], cwd=cwd,
                         capture_output=True, text=True).stdout
    decoder, at = json.JSONDecoder(), 0
    while True:
        while at < len(out) and out[at].isspace():
            at += 1
        if at >= len(out):
            return
        document, at = decoder.raw_decode(out, at)
        yield document


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: coverage.py BUILD FOLDER")
    build, folder = pathlib.Path(sys.argv[1]).resolve(), (ROOT / sys.argv[2]).resolve()
    counts = collections.defaultdict(dict)  # file: {line: highest count}
    notes, ran = sorted(build.rglob("*.gcno")), list(build.rglob("*.gcda"))
    if not ran:
        sys.exit(f"coverage: no .gcda file under {build}: build it with the coverage preset and run the suites")
    for start in range(0, len(notes), 50):  # a few calls, not one a file
        for document in gcov_documents(notes[start:start + 50], build):
            for entry in document["files"]:
                path = pathlib.Path(entry["file"])
                path = path if path.is_absolute() else (build / path).resolve()
                if folder not in path.parents:
                    continue
                lines = counts[path.relative_to(ROOT)]
                for line in entry["lines"]:
                    lines[line["line_number"]] = max(lines.get(line["line_number"], 0), line["count"])
    total_run = total = 0
    width = max((len(str(n)) for n in counts), default=10)
    for name, lines in sorted(counts.items()):
        if not lines:
            continue
        run = sum(1 for c in lines.values() if c > 0)
        total_run, total = total_run + run, total + len(lines)
        print(f"{str(name):<{width}}  {run:>5} / {len(lines):<5} {100 * run / max(1, len(lines)):5.1f} %")
    print(f"{'total':<{width}}  {total_run:>5} / {total:<5} {100 * total_run / max(1, total):5.1f} %  "
          f"(lines of {sys.argv[2]} run, {len(ran)} of {len(notes)} objects ran)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
