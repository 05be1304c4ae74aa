#!/usr/bin/env python3
"""Starter code: a copy of Motor with chosen chapters' solutions replaced by stubs.

The reference implementation marks each chapter's solution regions:

    glm::mat4 world_to_camera(const CameraFrame& frame) {
        // BEGIN SOLUTION chapter-02
        ... the body ...
        // END SOLUTION
    }

A region inside a function becomes `throw motor::NotImplemented("02");` (the signature
stays outside the region, so the stub compiles and says which function to write). A region
whose BEGIN line ends in "helpers" holds whole helper functions and is removed.

Usage:
  make_starter.py copy --dest DIR (--chapter NN | --from NN)
      DIR gets the project (git's files, no build folders) with chapter NN's regions
      stripped, or with --from NN those of NN and every later chapter.
  make_starter.py list
      the regions of each chapter (file, line, lines of code).
  make_starter.py check [--work DIR] [--jobs N] [--chapters 01,04] [--all-chapters]
      the starter check (make starter-check): one copy in DIR (default build/starter-check)
      and one build folder, reused; for each chapter in turn: strip it (and put the previous
      chapter's solution back), build what is graded (incrementally: what changed), run its
      program (it must fail with one line naming the missing function), and grade it and
      every earlier chapter (it must score below 30 of 100, the earlier ones 100). Last,
      with every solution back, every chapter must score 100 again. --all-chapters also
      grades the later chapters at each step (slower) to show how far a stripped chapter
      reaches.
"""
import argparse
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = re.compile(r"^(\s*)// BEGIN SOLUTION chapter-(\d\d)( helpers)?\s*$")
END = re.compile(r"^\s*// END SOLUTION\s*$")
# Where solution regions may be: the library and the chapter programs.
MARKED_TREES = ("common", "chapters")
SUFFIXES = (".cpp", ".hpp", ".h")
PRAGMAS = [
    "// Starter code: until its stubs are written, parameters and helpers go unused.",
    '#pragma GCC diagnostic ignored "-Wunused-parameter"',
    '#pragma GCC diagnostic ignored "-Wunused-function"',
    '#pragma GCC diagnostic ignored "-Wunused-variable"',
    '#pragma GCC diagnostic ignored "-Wunused-but-set-variable"',
]
PASS_MARK = 30  # a stripped chapter must score below this
FULL_MARK = 100


class MarkerError(Exception):
    pass


def regions(text, name):
    """[(chapter, helpers, begin_index, end_index)] of a file's lines; checks the nesting."""
    found, open_at = [], None
    for i, line in enumerate(text.split("\n")):
        m = BEGIN.match(line)
        if m:
            if open_at is not None:
                raise MarkerError(f"{name}:{i + 1}: BEGIN SOLUTION inside the region opened on line {open_at[2] + 1}")
            open_at = (m.group(2), bool(m.group(3)), i)
        elif END.match(line):
            if open_at is None:
                raise MarkerError(f"{name}:{i + 1}: END SOLUTION without a BEGIN")
            found.append(open_at + (i,))
            open_at = None
        elif "BEGIN SOLUTION" in line or "END SOLUTION" in line:
            raise MarkerError(f"{name}:{i + 1}: malformed marker (write // BEGIN SOLUTION chapter-NN)")
    if open_at is not None:
        raise MarkerError(f"{name}:{open_at[2] + 1}: BEGIN SOLUTION never ends")
    return found


def strip(text, chapters, name):
    """The text with the regions of `chapters` replaced by stubs; and how many there were."""
    lines = text.split("\n")
    found = [r for r in regions(text, name) if r[0] in chapters]
    for chapter, helpers, begin, end in reversed(found):
        indent = BEGIN.match(lines[begin]).group(1)
        if helpers:
            stub = [f"{indent}// Chapter {chapter}: helper functions of your own can go here."]
        else:
            stub = [f'{indent}throw motor::NotImplemented("{chapter}");  // chapter {chapter}: write this']
        lines[begin:end + 1] = stub
    if found:
        last_include = max((i for i, l in enumerate(lines) if l.startswith("#include")), default=-1)
        extra = [] if any('#include "motor/error.hpp"' in l for l in lines) else ['#include "motor/error.hpp"']
        lines[last_include + 1:last_include + 1] = extra + [""] + PRAGMAS
    return "\n".join(lines), len(found)


def marked_files(root):
    for tree in MARKED_TREES:
        for path in sorted((root / tree).rglob("*")):
            if path.suffix in SUFFIXES and path.is_file():
                yield path


def project_files(source):
    """The files of the project: git's (tracked, and new ones not ignored), else a walk."""
    try:
        out = subprocess.run(["git", "-C", str(source), "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], capture_output=True, check=True).stdout
        names = sorted(set(n for n in out.decode().split("\0") if n))
    except (subprocess.CalledProcessError, FileNotFoundError):
        names = [str(p.relative_to(source)) for p in source.rglob("*")
                 if p.is_file() and not any(part.startswith(("build", ".git", "out"))
                                            for part in p.relative_to(source).parts)]
    return [n for n in names if (source / n).is_file()]


def write_if_changed(path, data):
    """Writes only a file whose bytes change, so that an incremental build stays small."""
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".starter-tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    return True


def chapters_of(root):
    return sorted(d.name[:2] for d in (root / "chapters").iterdir() if d.is_dir() and re.match(r"\d\d_", d.name))


def copy_project(source, dest, chapters):
    """Writes the project into `dest`, `chapters` stripped. Returns {file: regions stripped}."""
    dest.mkdir(parents=True, exist_ok=True)
    stripped = {}
    for name in project_files(source):
        src = source / name
        data = src.read_bytes()
        if src.suffix in SUFFIXES and name.split("/")[0] in MARKED_TREES:
            text, count = strip(data.decode(), chapters, name)
            if count:
                stripped[name] = count
                data = text.encode()
        target = dest / name
        write_if_changed(target, data)
        shutil.copymode(src, target)
    return stripped


def set_stripped(source, tree, chapters):
    """Rewrites the marked files of `tree` from `source` with `chapters` stripped (others
    restored). Returns the files that changed."""
    changed = []
    for src in marked_files(source):
        name = str(src.relative_to(source))
        text, _ = strip(src.read_text(), chapters, name)
        if write_if_changed(tree / name, text.encode()):
            changed.append(name)
    return changed


def cmd_copy(args):
    all_chapters = chapters_of(ROOT)
    first = (args.from_ or args.chapter).zfill(2)
    if first not in all_chapters:
        sys.exit(f"make_starter: no chapter {first} (chapters: {' '.join(all_chapters)})")
    chapters = [c for c in all_chapters if c >= first] if args.from_ else [first]
    dest = pathlib.Path(args.dest).resolve()
    if dest == ROOT or ROOT in dest.parents and not dest.name.startswith("build"):
        sys.exit("make_starter: DEST must be outside the project (or a build* folder in it)")
    stripped = copy_project(ROOT, dest, chapters)
    count = sum(stripped.values())
    if not count:
        sys.exit(f"make_starter: chapter(s) {', '.join(chapters)} have no solution regions")
    print(f"starter: {dest} with chapter(s) {', '.join(chapters)} stripped ({count} regions):")
    for name, n in sorted(stripped.items()):
        print(f"  {name}: {n}")
    print(f"starter: build it with  make -C {dest} test  or  make -C {dest} grade CHAPTER={chapters[0]}")


def cmd_list(_args):
    per_chapter = {}
    for path in marked_files(ROOT):
        name = str(path.relative_to(ROOT))
        for chapter, helpers, begin, end in regions(path.read_text(), name):
            per_chapter.setdefault(chapter, []).append(
                f"{name}:{begin + 1} ({end - begin - 1} lines{', helpers' if helpers else ''})")
    for chapter in chapters_of(ROOT):
        places = per_chapter.get(chapter, [])
        print(f"chapter {chapter}: {len(places)} regions")
        for p in places:
            print(f"  {p}")


def run(cmd, **kw):
    return subprocess.run(cmd, **kw)


def grade(build, chapters, jobs, out):
    """{chapter: (score, max)} from tools/grade.py over `chapters`."""
    scores = {}
    for chapter in chapters:
        run([sys.executable, str(ROOT / "tools" / "grade.py"), "--build", str(build), "--chapter", chapter,
             "--jobs", str(jobs), "--out", str(out / chapter), "--quiet", "--timeout", "120"],
            stdout=subprocess.DEVNULL)
        try:
            result = json.loads((out / chapter / "results.json").read_text())
            scores[chapter] = (result["score"], result["extra_data"]["max_score"])
        except (OSError, ValueError, KeyError):
            scores[chapter] = (0, FULL_MARK)
    return scores


def build_targets(build, chapters, jobs):
    targets = [t for c in chapters for t in (f"test-{c}", f"chapter-{c}")]
    started = time.monotonic()
    for target in targets:  # one at a time, so that one broken target does not hide the rest
        done = run(["cmake", "--build", str(build), "-j", str(jobs), "--target", target],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if done.returncode != 0:
            print(done.stdout[-4000:])
            print(f"starter-check: {target} does not build")
            (build / "bin" / target).unlink(missing_ok=True)
    return time.monotonic() - started


def cmd_check(args):
    jobs = args.jobs
    work = pathlib.Path(args.work).resolve()
    tree, build, out = work / "src", work / "build", work / "grade"
    all_chapters = chapters_of(ROOT)
    chapters = [c.zfill(2) for c in args.chapters.split(",")] if args.chapters else all_chapters
    clock = time.monotonic()
    copy_project(ROOT, tree, [])
    if not (build / "CMakeCache.txt").exists():
        run(["cmake", "-S", str(tree), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"],
            stdout=subprocess.DEVNULL, check=True)
    print(f"starter-check: copy in {tree}, built in {build}")
    failures, table = [], []
    for chapter in chapters:
        step = time.monotonic()
        set_stripped(ROOT, tree, [chapter])
        graded = [c for c in all_chapters if c <= chapter or args.all_chapters]
        # Only what is graded is built: the first step builds the library and the first
        # suites, every later one what changed and one more suite.
        build_s = build_targets(build, graded, jobs)
        scores = grade(build, graded, jobs, out / f"strip-{chapter}")
        program = run([str(build / "bin" / f"chapter-{chapter}"), "--out", str(work / "program-out")],
                      capture_output=True, text=True, timeout=300)
        err = program.stderr.strip().splitlines()
        one_line = (program.returncode == 1 and len(err) == 1 and "not implemented yet" in err[0])
        score = scores[chapter][0]
        if score >= PASS_MARK:
            failures.append(f"chapter {chapter} stripped still scores {score} (must be < {PASS_MARK})")
        for c in graded:
            if c < chapter and scores[c][0] != FULL_MARK:
                failures.append(f"stripping chapter {chapter} changes chapter {c}: {scores[c][0]}/{scores[c][1]}")
        if not one_line:
            failures.append(f"chapter-{chapter} stripped: exit {program.returncode}, stderr {err[:3]}")
        table.append((chapter, scores, err[0] if err else "", time.monotonic() - step, build_s))
        later = " ".join(f"{c}:{scores[c][0]}" for c in graded if c > chapter)
        print(f"starter-check: chapter {chapter} stripped: {score}/{scores[chapter][1]}; earlier "
              f"{'all 100' if all(scores[c][0] == FULL_MARK for c in graded if c < chapter) else 'CHANGED'}"
              f"{'; later ' + later if later else ''}; program: "
              f"{err[0] if err else '(no message)'} [{time.monotonic() - step:.0f} s, build {build_s:.0f} s]")
        sys.stdout.flush()
    set_stripped(ROOT, tree, [])
    build_targets(build, all_chapters, jobs)
    restored = grade(build, all_chapters, jobs, out / "restored")
    for c, (score, possible) in restored.items():
        if score != FULL_MARK or possible != FULL_MARK:
            failures.append(f"with every solution back chapter {c} scores {score}/{possible}")
    print("starter-check: every solution back: " + " ".join(f"{c}:{s}" for c, (s, _) in restored.items()))
    summary = {"chapters": {c: {"stripped": {k: v[0] for k, v in s.items()}, "message": m,
                                "seconds": round(t), "build_seconds": round(b)}
                            for c, s, m, t, b in table},
               "restored": {c: s for c, (s, _) in restored.items()},
               "seconds": round(time.monotonic() - clock), "failures": failures}
    (work / "starter-check.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"starter-check: {time.monotonic() - clock:.0f} s in all; {work / 'starter-check.json'}")
    for f in failures:
        print(f"starter-check: FAILED: {f}")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("copy", help="write a starter copy")
    p.add_argument("--dest", required=True)
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("--chapter")
    which.add_argument("--from", dest="from_")
    sub.add_parser("list", help="list the solution regions")
    p = sub.add_parser("check", help="the starter check")
    p.add_argument("--work", default=str(ROOT / "build" / "starter-check"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    p.add_argument("--chapters", help="only these, e.g. 01,04")
    p.add_argument("--all-chapters", action="store_true", help="grade later chapters too")
    args = parser.parse_args()
    try:
        return {"copy": cmd_copy, "list": cmd_list, "check": cmd_check}[args.command](args) or 0
    except MarkerError as e:
        sys.exit(f"make_starter: {e}")


if __name__ == "__main__":
    sys.exit(main())
