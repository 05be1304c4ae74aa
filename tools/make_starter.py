#!/usr/bin/env python3
"""Starter code: a copy of Motor with chosen chapters' solutions replaced by stubs.

The solution regions and what becomes of them: solution_regions.py. In the copy a region
inside a function becomes `throw motor::NotImplemented("NN");` between "YOUR CODE" markers
(the signature stays outside the region, so the stub compiles and says which function to
write); a region marked "helpers" is left empty for the student's own helpers.

Usage:
  make_starter.py copy --dest DIR (--chapter NN | --from NN)
      DIR gets the project (git's files, no build folders) with chapter NN's regions
      stripped, or with --from NN those of NN and every later chapter, and without the
      files of LEFT_OUT (the fast and the reference renderer, the mutants and their suites),
      which would show the answers. The copy names no path of this tree: `make
      grade` in it grades it as it is, and `make grade SUBMISSION=DIR` here grades it with
      this tree's code for the other chapters (tools/grade.py --submission).
  make_starter.py list
      the regions of each chapter (file, line, lines of code).
  make_starter.py answers [--chapters 01,04]
      searches each chapter's starter copy (made in memory) for that chapter's answers: the
      statements of its solution regions anywhere outside tests/ and the student's regions
      (answer_search.py); exits 1 when one is found.
  make_starter.py check [--work DIR] [--jobs N] [--chapters 01,04] [--build DIR]
      the starter check (make starter-check), the student's side of each chapter: one copy
      in DIR/src (default build/starter-check) and the grading's scratch folder DIR/grading,
      both reused. For each chapter in turn: rewrite the copy with that chapter stripped
      (only the files that change, so the previous chapter's solution is back); grade it
      from this tree, as an instructor or an autograder does (grade.py --submission: the
      stripped chapter is built in DIR/grading, the others, whose code is then this tree's,
      in this tree's build folder --build, default build/); run the chapter's program; and
      search the copy for the chapter's answers (as `answers`). The stripped chapter must
      score below 30 of 100 and every other chapter 100; the summary must name every stub
      of the chapter (file:line) and give each failed test an explanation, not a bare
      GoogleTest line ("Failed", "Expected equality of these values:"); the program must
      fail with one line naming a missing function; no answer may be found; and the copy
      must name no path of this tree. Last, with every solution back, the copy's own
      `make grade` (its tools/grade.py, the tree as it is) must give every chapter 100; it
      runs in the grading's copy, synced to the copy byte for byte, to reuse its build.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from project_files import chapters as chapter_numbers, project_files, read_tree, sync_tree, write_if_changed  # noqa: E402
from solution_regions import MARKED_TREES, SUFFIXES, MarkerError, is_marked, regions, strip  # noqa: E402
from answer_search import answers_in  # noqa: E402
import grade as grading  # noqa: E402
from progress import Progress  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
PASS_MARK = 30  # a stripped chapter must score below this
FULL_MARK = 100
# What a starter copy leaves out, and why: the two renderers and the tool that would show a
# student the answers, and the suites built on them. The programs then draw with the plain
# renderer (chapter 08's frame_renderer.hpp), and the CMake files build what is there.
LEFT_OUT = {
    "common/fast/": "the fast renderer evaluates every chapter's formulas in its own loops",
    "common/measure/src/reference.cpp": "the reference renderer: every stage again, in double",
    "common/measure/include/motor/reference.hpp": "the reference renderer's header",
    "tools/mutants.py": "makes each classic mistake in the solution (make mutants)",
    "tests/mutants/": "the classic mistakes as patches on the solution's code",
    "tests/fast/": "the fast renderer's suite",
    "tests/bench/": "the benchmark of the fast and the reference renderer",
    "tests/stress/": "the stress suites, held against the reference renderer",
    "tests/gl/": "the OpenGL agreement test, held against the reference renderer",
    "tests/gui/": "the window's tests, which expect the fast renderer's re-shading",
    "tests/report/": "the report's tests: the report names the fast and the reference renderer",
}


def left_out(name):
    """Whether a starter copy leaves the file `name` out (LEFT_OUT)."""
    return any(name == p or (p.endswith("/") and name.startswith(p)) for p in LEFT_OUT)


def starter_texts(source, chapters):
    """The text files of a starter copy of `source` with `chapters` stripped, {name: text},
    without writing them; and the reference's, {name: text}."""
    reference, starter = {}, {}
    for name in project_files(source):
        try:
            text = (source / name).read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue
        reference[name] = text
        if left_out(name):
            continue
        starter[name] = strip(text, chapters, name)[0] if is_marked(name) else text
    return starter, reference


def marked_files(root):
    for tree in MARKED_TREES:
        for path in sorted((root / tree).rglob("*")):
            if path.suffix in SUFFIXES and path.is_file():
                yield path


def copy_project(source, dest, chapters):
    """Writes the project into `dest`, `chapters` stripped. Returns {file: regions stripped}."""
    dest.mkdir(parents=True, exist_ok=True)
    # Copies made before starter copies stopped naming their reference tree had this note.
    (dest / ".motor-reference").unlink(missing_ok=True)
    stripped = {}
    for pattern in LEFT_OUT:  # a copy made before a file was left out loses it now
        gone = dest / pattern
        if gone.is_dir():
            shutil.rmtree(gone)
        elif gone.exists():
            gone.unlink()
    for name in project_files(source):
        if left_out(name):
            continue
        src = source / name
        data = src.read_bytes()
        if is_marked(name):
            text, count = strip(data.decode(), chapters, name)
            if count:
                stripped[name] = count
                data = text.encode()
        target = dest / name
        write_if_changed(target, data)
        shutil.copymode(src, target)
    return stripped


def cmd_copy(args):
    all_chapters = chapter_numbers(ROOT)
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
    print("starter: left out (the renderers and the tool that would show the answers, and their suites: "
          "LEFT_OUT in tools/make_starter.py): " + ", ".join(sorted(LEFT_OUT)))
    print(f"starter: the student grades it as it is with  make -C {dest} grade CHAPTER={chapters[0]}")
    print(f"starter: graded from here, each chapter with this tree's code for the others:  "
          f"make grade SUBMISSION={dest} CHAPTER={chapters[0]}")


def cmd_answers(args):
    """Searches the starter copy of each chapter for that chapter's answers."""
    chapters = [c.zfill(2) for c in args.chapters.split(",")] if args.chapters else chapter_numbers(ROOT)
    found = 0
    for chapter in chapters:
        starter, reference = starter_texts(ROOT, [chapter])
        hits = answers_in(starter, reference, chapter)
        found += len(hits)
        print(f"starter answers: chapter {chapter}: {len(hits)} of its statements found in its starter copy"
              f" ({len(starter)} files searched, {len(LEFT_OUT)} paths left out)")
        for h in hits:
            print(f"  {h}")
    return 1 if found else 0


def cmd_list(_args):
    per_chapter = {}
    for path in marked_files(ROOT):
        name = str(path.relative_to(ROOT))
        for chapter, helpers, begin, end in regions(path.read_text(), name):
            per_chapter.setdefault(chapter, []).append(
                f"{name}:{begin + 1} ({end - begin - 1} lines{', helpers' if helpers else ''})")
    for chapter in chapter_numbers(ROOT):
        places = per_chapter.get(chapter, [])
        print(f"chapter {chapter}: {len(places)} regions")
        for p in places:
            print(f"  {p}")


def run_grade(command, chapters, out):
    """Runs a grade.py command writing into `out`; (its summary, {chapter: (score, max)},
    {chapter: the build it was graded in}, results.json's tests)."""
    done = subprocess.run(command + ["--out", str(out), "--timeout", "120"], capture_output=True, text=True)
    try:
        result = json.loads((out / "results.json").read_text())
        found, built_in = result["extra_data"]["chapters"], result["extra_data"]["built_in"]
        return (done.stdout, {c: (found[c]["score"], found[c]["max_score"]) if c in found else (0, FULL_MARK)
                              for c in chapters},
                {c: pathlib.Path(p) for c, p in built_in.items()}, result["tests"])
    except (OSError, ValueError, KeyError):
        return done.stdout + done.stderr, {c: (0, FULL_MARK) for c in chapters}, {}, []


def summary_problems(chapter, summary, tests, stubs):
    """What the grade summary of a copy with `chapter` stripped fails to tell a student:
    a stub it does not name (file:line), a failed test of the chapter whose first line is a
    bare GoogleTest line, a failed test the summary does not mention."""
    problems = [f"the summary does not name the stub {s}" for s in stubs if f"  {s}" not in summary]
    for t in tests:
        if not t["name"].startswith(f"chapter-{chapter} ") or t["status"] == "passed":
            continue
        first = (t["output"].splitlines() or [""])[0]
        name = t["name"].split(" ", 1)[1]
        if grading.is_bare(first):
            problems.append(f"{t['name']} fails with no explanation, only GoogleTest's \"{first[:80]}\"")
        elif name not in summary:
            problems.append(f"the summary does not mention the failed test {t['name']}")
    return problems


def names_reference(tree):
    """The files of `tree` that name this tree's path (a starter copy must name none)."""
    found = []
    for name in project_files(tree):
        try:
            if str(ROOT) in (tree / name).read_text(encoding="utf-8"):
                found.append(name)
        except (UnicodeDecodeError, OSError):
            continue
    return found


def cmd_check(args):
    jobs = args.jobs
    work = pathlib.Path(args.work).resolve()
    tree, scratch, out = work / "src", work / "grading", work / "grade"
    reference_build = pathlib.Path(args.build).resolve()
    all_chapters = chapter_numbers(ROOT)
    chapters = [c.zfill(2) for c in args.chapters.split(",")] if args.chapters else all_chapters
    clock = time.monotonic()
    print(f"starter-check: the copy in {tree}; graded from this tree (built in {reference_build} and {scratch}), "
          "and with every solution back by its own make grade")
    failures, table = [], []
    progress = Progress(len(chapters) + 1)  # each chapter stripped, then every solution back
    for chapter in chapters:
        progress.start(f"starter-check: chapter {chapter} stripped, grading it and every other chapter")
        step = time.monotonic()
        copy_project(ROOT, tree, [chapter])  # only what changed is written
        summary, scores, built_in, tests = run_grade(
            [sys.executable, str(ROOT / "tools" / "grade.py"), "--build", str(reference_build), "--submission",
             str(tree), "--work", str(scratch), "--keep", "--jobs", str(jobs)], all_chapters, out / f"strip-{chapter}")
        binary = built_in.get(chapter, scratch / "build") / "bin" / f"chapter-{chapter}"
        (work / "program-out").mkdir(exist_ok=True)  # --out takes a .png name or a folder that exists
        program = subprocess.run([str(binary), "--out", str(work / "program-out")],
                                 capture_output=True, text=True, timeout=300) if binary.exists() else None
        err = program.stderr.strip().splitlines() if program else [f"{binary} was not built"]
        one_line = program and program.returncode == 1 and len(err) == 1 and "not implemented yet" in err[0]
        score = scores[chapter][0]
        if score >= PASS_MARK:
            failures.append(f"chapter {chapter} stripped still scores {score} (must be < {PASS_MARK})")
        changed = [f"{c}:{scores[c][0]}" for c in all_chapters if c != chapter and scores[c][0] != FULL_MARK]
        failures += [f"stripping chapter {chapter} changes chapter {c}" for c in changed]
        if not one_line:
            failures.append(f"chapter-{chapter} stripped: exit {program.returncode if program else '-'}, stderr {err[:3]}")
        texts = {n: (tree / n).read_text() for n in project_files(tree) if is_marked(n)}
        stubs = grading.stubs_left(texts, chapter)
        unexplained = summary_problems(chapter, summary, tests, stubs)
        failures += [f"chapter {chapter} stripped: {u}" for u in unexplained]
        failures += [f"chapter {chapter}'s starter copy names this tree's path in {n}" for n in names_reference(tree)]
        starter, reference = starter_texts(ROOT, [chapter])
        answers = answers_in(starter, reference, chapter)
        failures += [f"chapter {chapter}'s starter copy holds its answer: {a}" for a in answers]
        table.append((chapter, scores, err[0] if err else "", len(stubs), len(unexplained), time.monotonic() - step))
        progress.done(f"starter-check: chapter {chapter} stripped: {score}/{scores[chapter][1]}; every other chapter "
                      f"{'100' if not changed else 'CHANGED: ' + ' '.join(changed)}; program: "
                      f"{err[0] if err else '(no message)'}; stubs named: {len(stubs)}; failed tests without an "
                      f"explanation: {len(unexplained)}; answers elsewhere in the copy: {len(answers)} "
                      f"[{time.monotonic() - step:.0f} s]")
    progress.start("starter-check: every solution back, the copy's own make grade")
    copy_project(ROOT, tree, [])
    step = time.monotonic()
    # The copy's own make grade, run in the grading's copy of it (byte for byte the same tree
    # once synced), so that it reuses that build instead of building the project once more.
    student = scratch / "src"
    sync_tree(student, read_tree(tree, project_files(tree)))
    _, restored, _, _ = run_grade([sys.executable, str(student / "tools" / "grade.py"), "--build",
                                   str(scratch / "build"), "--jobs", str(jobs), "--quiet"], all_chapters,
                                  out / "restored")
    for c, (score, possible) in restored.items():
        if score != FULL_MARK or possible != FULL_MARK:
            failures.append(f"with every solution back chapter {c} scores {score}/{possible}")
    progress.done("starter-check: every solution back, the copy's own make grade: "
                  + " ".join(f"{c}:{s}" for c, (s, _) in restored.items()) + f" [{time.monotonic() - step:.0f} s]")
    summary = {"chapters": {c: {"stripped": {k: v[0] for k, v in s.items()}, "message": m, "stubs": n,
                                "unexplained": u, "seconds": round(t)} for c, s, m, n, u, t in table},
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
    p = sub.add_parser("answers", help="search each chapter's starter copy for that chapter's answers")
    p.add_argument("--chapters", help="only these, e.g. 01,04")
    p = sub.add_parser("check", help="the starter check")
    p.add_argument("--work", default=str(ROOT / "build" / "starter-check"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    p.add_argument("--chapters", help="only these, e.g. 01,04")
    p.add_argument("--build", default=str(ROOT / "build"),
                   help="this tree's build folder: the chapters whose graded code is this tree's are graded there")
    args = parser.parse_args()
    try:
        return {"copy": cmd_copy, "list": cmd_list, "answers": cmd_answers,
                "check": cmd_check}[args.command](args) or 0
    except MarkerError as e:
        sys.exit(f"make_starter: {e}")


if __name__ == "__main__":
    sys.exit(main())
