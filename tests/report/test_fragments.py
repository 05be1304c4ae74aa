#!/usr/bin/env python3
"""Program output in the report's texts is captured by the build, never pasted by hand.

  test_fragments.py pasted
      No chapter text (chapters/*/README.md) and no page of docs/ holds a code block (```,
      ~~~, \\code, \\verbatim) whose lines look like what the programs print: a stage line
      ("  load   12.345 ms  ..."), "wrote FILE", a line ending in a time in ms, a
      "chapter-NN: " line, "frames=N median_ms=...", a matrix row, a "file:line: message"
      error; nor a Markdown table with a time (12.3 ms) in a cell. Such output belongs in a
      fragment that tools/report_outputs.sh writes. The
      heuristic is checked first on samples that it must flag and blocks it must let pass.
  test_fragments.py fragments BUILD_DIR
      Runs tools/report_outputs.sh (with BUILD_DIR's chapter programs) and
      tools/report_results.sh into a temporary folder, as `make report` does into
      BUILD_DIR/report/include, then checks that every \\verbinclude and \\htmlinclude of
      the texts names a fragment they wrote, that every fragment they wrote is included
      somewhere, that each .txt fragment starts with the command that produced it ("$ "),
      and that each timing names the machine it was measured on. Exit 77 (skipped) when
      the chapter programs are not built.
"""
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SKIP = 77

# Lines that look like the programs' output.
OUTPUT_LINE = [
    re.compile(r"^\s+\S.*\s\d+\.\d+ ms\b"),                       # a stage line
    re.compile(r"^\s*wrote\s+\S"),                                 # a written file
    re.compile(r"\d\s*ms\s*$"),                                    # a line ending in a time
    re.compile(r"^\s*chapter-\d\d: "),                             # a program's own line or error
    re.compile(r"\bmedian_ms="),                                   # --frames
    re.compile(r"^\s*\[\s*-?\d+\.\d+(\s+-?\d+\.\d+)+\s*\]\s*$"),   # a matrix row
    re.compile(r"^\S+\.(obj|bin|json|png|mtl):\d+: \S"),           # a loader's file:line: message
]
# A Markdown table cell that is a time: a table of measurements typed by hand.
TIME_CELL = re.compile(r"\|\s*(about |≈ ?)?\d[\d,]*(\.\d+)?\s*ms( wall clock)?\s*(?=\|)")
OPEN = re.compile(r"^\s*(```|~~~)|^\s*\\(code|verbatim)\b")
INCLUDE = re.compile(r"\\(verbinclude|htmlinclude)\s+(\S+)")


def code_blocks(text):
    """(first line number, lines) of each fenced, \\code or \\verbatim block."""
    blocks, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        m = OPEN.match(lines[i])
        if not m:
            i += 1
            continue
        if m.group(1):
            fence = m.group(1)
            close = re.compile(r"^\s*" + re.escape(fence) + r"\s*$")
        else:
            close = re.compile(r"^\s*\\end" + m.group(2) + r"\b")
        start, body = i + 1, []
        i += 1
        while i < len(lines) and not close.match(lines[i]):
            body.append(lines[i])
            i += 1
        blocks.append((start, body))
        i += 1
    return blocks


def pasted_lines(text):
    """(line number, line) of each code-block line that looks like program output, and of
    each table row with a time in a cell of its own."""
    found = []
    for start, body in code_blocks(text):
        for k, line in enumerate(body):
            if any(p.search(line) for p in OUTPUT_LINE):
                found.append((start + 1 + k, line))
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("|") and TIME_CELL.search(line):
            found.append((number, line))
    return sorted(set(found))


# Pasted output the heuristic must flag (each once as the only line of a block), and blocks
# the texts hold on purpose (commands to type) that it must let pass.
MUST_FLAG = [
    "  load                       14.135 ms  1839 vertices, 3674 triangles",
    "wrote out/chapter-01/bunny_points.png",
    "  scan conversion             0.988 ms  median of 101 frames (min 0.653, max 13.038 ms); 51282 fragments",
    "the Phong frame took 5.4 ms",
    "chapter-01: error: assets/meshes/bad/nan_vertex.obj:2: coordinate 'nan' is not a finite number",
    "assets/meshes/bad/garbage.bin:1: control byte 0x0E: binary data, not an OBJ text file",
    "frames=20 median_ms=5.715 min_ms=5.505 max_ms=7.285",
    "      [   0.8660   0.0000   0.5000   0.0000 ]",
]
# Table rows of times typed by hand, which it must flag too.
MUST_FLAG_ROWS = [
    "| the same, Gouraud | `--shading gouraud --renderer plain --frames 20` | 2.7 ms |",
    "| `load` stage of the program, median of 11 runs | 28 ms wall clock |",
    "| fast-2t | about 1,234 ms | 3 |",
]
MUST_PASS = [
    "```\nmake chapter-01                                   # the bunny, writes out/chapter-01/\n"
    "make chapter-01 ARGS=\"--mesh meshes/cube.obj\"      # any OBJ file\n```\n",
    "```sh\ntmp=$(mktemp -d)\n(cd \"$tmp\" && npm pack bunny@1.0.1)\nrm -rf \"$tmp\"\n```\n",
    "```\nmake chapter-06 ARGS=\"--camera 2 --repeat 21\"      # camera 2, 21 timed renders per picture\n```\n",
]


def self_check():
    problems = []
    for line in MUST_FLAG:
        for wrap in ("```\n{}\n```\n", "\\code\n{}\n\\endcode\n", "\\verbatim\n{}\n\\endverbatim\n"):
            if not pasted_lines(wrap.format(line)):
                problems.append(f"heuristic: does not flag {line!r} in {wrap.split(chr(10))[0]}")
        if pasted_lines(line + "\n"):  # outside a block it is prose
            problems.append(f"heuristic: flags {line!r} outside a code block")
    for row in MUST_FLAG_ROWS:
        if not pasted_lines("| a | b |\n|---|---|\n" + row + "\n"):
            problems.append(f"heuristic: does not flag the table row {row!r}")
    for block in MUST_PASS + ["| `--frames N` | print `frames=N median_ms=… min_ms=…` | — |\n"]:
        if pasted_lines(block):
            problems.append(f"heuristic: flags a block of commands: {block.splitlines()[1]!r}")
    return problems


def texts():
    """The pages of the report that are written by hand."""
    pages = sorted(ROOT.glob("chapters/*/README.md")) + sorted(ROOT.glob("docs/**/*.md"))
    pages += [ROOT / "assets/README.md", ROOT / "assets/scenes/README.md"]
    return [p for p in pages if p.is_file()]


def check_pasted():
    problems = self_check()
    pages = [p for p in texts() if p.parent.parent.name == "chapters" or p.parts[-2] == "docs"]
    for page in pages:
        for number, line in pasted_lines(page.read_text(encoding="utf-8")):
            problems.append(f"{page.relative_to(ROOT)}:{number}: program output pasted into the text "
                            f"(capture it in tools/report_outputs.sh and \\verbinclude it): {line.strip()}")
    for p in problems:
        print("test_fragments: " + p)
    print(f"test_fragments: {len(pages)} pages searched for pasted program output, "
          f"{len(MUST_FLAG) + len(MUST_FLAG_ROWS)} + {len(MUST_PASS) + 1} samples; {len(problems)} problems")
    return 1 if problems else 0


def check_fragments(build):
    if not (build / "bin" / "chapter-08").is_file():
        print(f"test_fragments: skipped, the chapter programs are not built in {build}")
        return SKIP
    problems = []
    with tempfile.TemporaryDirectory(prefix="motor-fragments-") as tmp:
        include = pathlib.Path(tmp) / "include"
        for command in ([str(ROOT / "tools/report_outputs.sh"), str(build), str(include), str(pathlib.Path(tmp) / "out")],
                        [str(ROOT / "tools/report_results.sh"), str(ROOT / "docs/results"), str(include)]):
            result = subprocess.run(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if result.returncode != 0:
                problems.append(f"{pathlib.Path(command[0]).name} failed ({result.returncode}): {result.stdout.strip()}")
        written = {p.name: p for p in include.iterdir() if p.is_file() and not p.name.startswith(".")} \
            if include.is_dir() else {}
        included = {}
        for page in texts():
            for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
                for m in INCLUDE.finditer(line):
                    included.setdefault(m.group(2), f"{page.relative_to(ROOT)}:{number}")
        for name, where in sorted(included.items()):
            if name not in written:
                problems.append(f"{where}: \\{'verbinclude' if name.endswith('.txt') else 'htmlinclude'} "
                                f"{name}: no such fragment is written by make report")
        for name, path in sorted(written.items()):
            if name not in included:
                problems.append(f"{name}: written by make report, but no text includes it")
            text = path.read_text(encoding="utf-8")
            if not text.strip():
                problems.append(f"{name}: empty")
            if name.endswith(".txt") and not text.startswith("$ "):
                problems.append(f"{name}: does not start with the command that produced it ('$ ...')")
            if name.startswith("chapter") and re.search(r"\bmedian\b", text) and "measured by make report" not in text:
                problems.append(f"{name}: a timing that does not say which machine measured it")
    for p in problems:
        print("test_fragments: " + p)
    print(f"test_fragments: {len(included)} fragments included by the texts, {len(written)} written; "
          f"{len(problems)} problems")
    return 1 if problems else 0


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "pasted":
        return check_pasted()
    if len(sys.argv) == 3 and sys.argv[1] == "fragments":
        return check_fragments(pathlib.Path(sys.argv[2]).resolve())
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
