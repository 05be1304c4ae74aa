#!/usr/bin/env python3
"""Each chapter README's option table says what the program's --help says.

    test_option_tables.py SOURCE_DIR CHAPTER_PROGRAM...

For each program chapter-NN it runs `chapter-NN --help` (exit status 0 expected) and reads
chapters/NN_*/README.md: the rows of a table whose first cell begins with `--name`. The
option names must be the same both ways (a row for an option the program lacks fails, and
so does an option without a row), and each row's default (its last cell, backticks
dropped) must be the one --help states, or begin with it followed by " (" (a row may add a
word: "the scene's (Phong)"); an option whose --help states no default has "—" there.
Before the READMEs it checks itself on a made-up help and table (a row too many, one
missing, a wrong default), so that a comparison that always agrees cannot pass.
"""
import pathlib
import re
import subprocess
import sys

NO_DEFAULT = {"—", "-", ""}
HELP_LINE = re.compile(r"^\s+(?:-h,\s*)?--([a-z0-9-]+)")
HELP_DEFAULT = re.compile(r"default: (.*)\)$")
UNESCAPED_BAR = re.compile(r"(?<!\\)\|")


def options_in_help(text):
    """{name: default or None} of the options --help lists (not --help itself)."""
    options = {}
    for line in text.splitlines():
        match = HELP_LINE.match(line)
        if match and match.group(1) != "help":
            default = HELP_DEFAULT.search(line.rstrip())
            options[match.group(1)] = default.group(1) if default else None
    return options


def options_in_readme(text):
    """{name: default cell} of the README's option rows: a first cell that begins with `--."""
    options = {}
    for line in text.splitlines():
        if not line.startswith("| `--"):
            continue
        cells = [c.strip() for c in UNESCAPED_BAR.split(line.strip().strip("|"))]
        name = re.match(r"`--([a-z0-9-]+)", cells[0]).group(1)
        options[name] = cells[-1].replace("`", "").strip()
    return options


def differences(help_options, readme_options):
    """What the README says that --help does not, one sentence each."""
    problems = []
    for name in sorted(readme_options.keys() - help_options.keys()):
        problems.append(f"the README lists --{name}, which the program does not have")
    for name in sorted(help_options.keys() - readme_options.keys()):
        problems.append(f"the program has --{name}, which the README's table misses")
    for name in sorted(help_options.keys() & readme_options.keys()):
        said, shown = readme_options[name], help_options[name]
        agrees = said in NO_DEFAULT if shown is None else said == shown or said.startswith(shown + " (")
        if not agrees:
            problems.append(f"--{name}: the README's default is '{said}', --help says "
                            f"'{shown if shown is not None else 'none'}'")
    return problems


def check_the_checker():
    made_up_help = """About.
Options:
  -h,--help      print this list and exit
  --size WxH     the image (each side 1 to 16384; default: 400x400)
  --mesh FILE    the OBJ (default: meshes/bunny.obj)
  --window       open the window
"""
    table = """| option | meaning | default |
|---|---|---|
| `--size WxH` | the image | `400x400` |
| `--mesh FILE` | the OBJ | `meshes/bunny.obj` |
| `--window` | the window | — |
"""
    assert differences(options_in_help(made_up_help), options_in_readme(table)) == []
    extra = table + "| `--frames N` | frames | 15 |\n"
    assert differences(options_in_help(made_up_help), options_in_readme(extra)) == [
        "the README lists --frames, which the program does not have"]
    missing = table.replace("| `--window` | the window | — |\n", "")
    assert differences(options_in_help(made_up_help), options_in_readme(missing)) == [
        "the program has --window, which the README's table misses"]
    wrong = table.replace("`400x400`", "`800x600`")
    assert len(differences(options_in_help(made_up_help), options_in_readme(wrong))) == 1
    longer = table.replace("`400x400`", "`400x4000`")
    assert len(differences(options_in_help(made_up_help), options_in_readme(longer))) == 1


def main():
    source, programs = pathlib.Path(sys.argv[1]), sys.argv[2:]
    check_the_checker()
    failures = []
    for program in programs:
        number = re.search(r"chapter-(\d\d)", program).group(1)
        (readme,) = source.glob(f"chapters/{number}_*/README.md")
        run = subprocess.run([program, "--help"], capture_output=True, text=True, timeout=60)
        if run.returncode != 0:
            failures.append(f"{program} --help: exit status {run.returncode}: {run.stderr.strip()}")
            continue
        help_options = options_in_help(run.stdout)
        readme_options = options_in_readme(readme.read_text(encoding="utf-8"))
        if not help_options:
            failures.append(f"{program} --help lists no options:\n{run.stdout}")
        for problem in differences(help_options, readme_options):
            failures.append(f"{readme.relative_to(source)}: {problem}")
        print(f"chapter-{number}: {len(help_options)} options, README table in step"
              if not differences(help_options, readme_options) else f"chapter-{number}: differs")
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
