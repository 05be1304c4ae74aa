#!/usr/bin/env python3
"""The Gradescope side of a chapter's autograder (make autograder CHAPTER=NN builds the zip).

Gradescope unpacks the zip into ROOT/source and runs setup.sh once, when it builds the image,
then run_autograder for each submission. ROOT is /autograder there; AUTOGRADER_ROOT (or
--root) moves it, so that a test can run the whole thing in a folder of its own. Under ROOT:

  source/autograder.json   which chapter this autograder grades, and the files a student submits
  source/reference/        the solution tree the zip was made from (its build: reference/build)
  submission/              the student's upload, as Gradescope puts it there
  results/results.json     what Gradescope reads back: the score, one entry a test
  work/                    this script's: tree/ the student's tree, grading/ and grade/ grade.py's

Usage:
  autograder.py setup [--root DIR]   setup.sh: builds the reference and grades it (every test of
                                     the chapter must pass), then grades an empty submission (the
                                     starter copy), which leaves a built scratch tree behind, so
                                     that a submission recompiles only what it changes
  autograder.py grade [--root DIR]   run_autograder: grades the submission, writes results.json

What a student submits: the files that hold the chapter's regions (autograder.json's "files",
e.g. common/course/src/raster.cpp for chapter 04), uploaded one by one, or their whole tree
(a repository, or a zip with or without one top folder). Only those files are taken; every
other file is the starter copy's, and the other chapters' code the reference's
(tools/grade.py --submission). A file that is missing is the starter's, with its stubs.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time
import zipfile

sys.dont_write_bytecode = True  # the reference tree stays as the zip had it
TOOLS = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(TOOLS))
from make_starter import copy_project  # noqa: E402
from solution_regions import is_marked, regions  # noqa: E402
import project_files  # noqa: E402

# A container may see the host's cores but be given one or two: compiling on all of them
# would run it out of memory. AUTOGRADER_JOBS says otherwise.
JOBS = int(os.environ.get("AUTOGRADER_JOBS", min(4, len(os.sched_getaffinity(0)))))
MAX_FILE_BYTES = 1 << 20  # a source file of the course is a few kB; anything larger is not one
CMAKE_NEEDED = (3, 25)    # CMakeLists.txt's cmake_minimum_required


def chapter_files(reference, chapter):
    """The files of `reference` that hold a region of `chapter`: what the student submits."""
    found = []
    for name in project_files.project_files(reference):
        if is_marked(name):
            text = (pathlib.Path(reference) / name).read_text(encoding="utf-8")
            if any(c == chapter for c, _, _, _ in regions(text, name)):
                found.append(name)
    return found


class Layout:
    """The folders under ROOT (the module's docstring)."""

    def __init__(self, root):
        self.root = pathlib.Path(root).resolve()
        self.source = self.root / "source"
        self.reference = self.source / "reference"
        self.build = self.reference / "build"
        self.submission = self.root / "submission"
        self.results = self.root / "results"
        self.work = self.root / "work"
        config = json.loads((self.source / "autograder.json").read_text())
        self.chapter, self.title = config["chapter"], config["title"]
        self.files = chapter_files(self.reference, self.chapter)


def uploaded(submission, unpacked):
    """{relative path: file} of everything the student uploaded; a zip among them is unpacked
    into `unpacked` and its files listed as name.zip/path."""
    found = {}
    if not submission.is_dir():
        return found
    shutil.rmtree(unpacked, ignore_errors=True)
    for path in sorted(submission.rglob("*")):
        name = str(path.relative_to(submission))
        if not path.is_file() or ignored(name):
            continue
        if path.suffix.lower() == ".zip":
            target = unpacked / path.stem
            try:
                with zipfile.ZipFile(path) as archive:
                    for member in archive.infolist():
                        inside = pathlib.PurePosixPath(member.filename)
                        if member.is_dir() or inside.is_absolute() or ".." in inside.parts or ignored(str(inside)):
                            continue
                        (target / inside).parent.mkdir(parents=True, exist_ok=True)
                        (target / inside).write_bytes(archive.read(member))
                        found[f"{name}/{inside}"] = target / inside
            except zipfile.BadZipFile:
                continue
        else:
            found[name] = path
    return found


def ignored(name):
    """What an upload holds that is never a source file: a build, git's folder, macOS's extras."""
    parts = name.split("/")
    return any(p.startswith(("build", ".")) or p in ("__MACOSX", "out") for p in parts[:-1]) or \
        parts[-1].startswith("._") or parts[-1] == ".DS_Store"


def locate(wanted, files):
    """The uploaded file that is `wanted` (a project path), and how it was found: the same
    path, the same path under top folders (the fewest), or the same file name (one file
    uploaded on its own); (None, why) when there is none or more than one."""
    if wanted in files:
        return wanted, ""
    under = sorted((n for n in files if n.endswith("/" + wanted)), key=lambda n: n.count("/"))
    if under:
        return under[0], ""
    base = wanted.rsplit("/", 1)[-1]
    same = [n for n in files if n.rsplit("/", 1)[-1] == base]
    if len(same) == 1:
        return same[0], ""
    if not same:
        return None, "not in your submission"
    # Several files of that name (main.cpp): the one whose folders match the most of the path.
    def matching(n):
        a, b = n.split("/")[::-1], wanted.split("/")[::-1]
        return next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    best = sorted(same, key=matching, reverse=True)
    if matching(best[0]) > matching(best[1]):
        return best[0], ""
    return None, f"{len(same)} files named {base} in your submission ({', '.join(sorted(same)[:4])}): " \
                 f"put it at {wanted}"


def assemble(layout, files):
    """Writes the student's tree into work/tree: the starter copy of the chapter with the
    student's files for it. Returns the lines that say where each file came from."""
    tree = layout.work / "tree"
    copy_project(layout.reference, tree, [layout.chapter])  # rewrites only what changed
    lines = []
    width = max(len(f) for f in layout.files)
    for wanted in layout.files:
        name, why = locate(wanted, files)
        data = files[name].read_bytes() if name else b""
        if name and len(data) > MAX_FILE_BYTES:
            name, why = None, f"{len(data)} bytes: not a source file"
        if name:
            try:
                data.decode("utf-8")
            except UnicodeDecodeError:
                name, why = None, "not a text file (UTF-8)"
        if name:
            project_files.write_if_changed(tree / wanted, data.replace(b"\r\n", b"\n"))
            lines.append(f"  {wanted:<{width}}  yours" + (f" ({name})" if name != wanted else ""))
        else:
            lines.append(f"  {wanted:<{width}}  the starter's, with its stubs: {why}")
    return tree, lines


def run_grade(layout, tree, out, keep=True):
    """tools/grade.py on chapter NN of `tree`, with the reference's code for every other
    chapter, into `out`; (its results.json or None, what it printed)."""
    command = [sys.executable, str(layout.reference / "tools" / "grade.py"), "--build", str(layout.build),
               "--chapter", layout.chapter, "--submission", str(tree), "--work", str(layout.work / "grading"),
               "--out", str(out), "--jobs", str(JOBS)] + (["--keep"] if keep else [])
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    (out / "results.json").unlink(missing_ok=True)
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    printed = done.stdout + done.stderr
    try:
        return json.loads((out / "results.json").read_text()), printed
    except (OSError, ValueError):
        return None, printed


def results_for_student(layout, graded, printed, origin, seconds):
    """Gradescope's results.json: grade.py's, its summary headed by where each file came
    from, and the autograder's own folders named as what they are."""
    head = [f"Chapter {layout.chapter} ({layout.title}), graded on these files:"] + origin + [
        "Every other file is the starter copy's, and the other chapters' code the reference's.", ""]
    if graded is None:
        return {"score": 0, "execution_time": round(seconds), "visibility": "visible",
                "stdout_visibility": "visible",
                "output": "\n".join(head + ["The autograder could not grade this submission:", printed[-4000:]]),
                "tests": [{"name": f"chapter-{layout.chapter} is graded", "score": 0, "max_score": 100,
                           "status": "failed", "output": printed[-4000:], "visibility": "visible"}]}
    names = {str(layout.work / "tree"): "your submission", str(layout.reference): "the reference",
             str(layout.work / "grading" / "src"): "your submission", str(layout.root): "the autograder"}

    def plain(text):
        for path, what in sorted(names.items(), key=lambda p: -len(p[0])):
            text = text.replace(path + "/", "").replace(path, what)
        return text
    graded["output"] = plain("\n".join(head) + graded["output"])
    for test in graded["tests"]:
        if test["name"] == f"chapter-{layout.chapter} builds":  # the student cannot open the log it names
            folder = pathlib.Path(graded["extra_data"]["built_in"].get(layout.chapter, layout.build))
            test["output"] += "\n--- the compiler's errors:\n" + compile_errors(folder / f"build-{layout.chapter}.log")
        test["output"] = plain(test["output"])
    graded["execution_time"] = round(seconds)
    return graded


def compile_errors(log, limit=4000):
    """The lines of a build log from each compiler error on (a few lines of context each)."""
    try:
        lines = log.read_text(errors="replace").splitlines()
    except OSError:
        return f"(no build log at {log})"
    keep = set()
    for i, line in enumerate(lines):
        if "error" in line:
            keep.update(range(i, min(i + 4, len(lines))))
    text = "\n".join(lines[i] for i in sorted(keep)) or "\n".join(lines[-30:])
    return text[:limit]


def cmake_version():
    try:
        out = subprocess.run(["cmake", "--version"], capture_output=True, text=True).stdout.split()
        return tuple(int(x) for x in out[2].split(".")[:2])
    except (OSError, IndexError, ValueError):
        return None


def cmd_setup(layout):
    started = time.monotonic()
    version = cmake_version()
    if version is None or version < CMAKE_NEEDED:
        sys.exit(f"autograder setup: CMake {'.'.join(map(str, CMAKE_NEEDED))} or later is needed, this image has "
                 f"{'none' if version is None else '.'.join(map(str, version))}: choose a newer base image")
    layout.work.mkdir(parents=True, exist_ok=True)
    if not (layout.build / "CMakeCache.txt").exists():
        log = layout.work / "configure.log"
        with open(log, "w") as out:
            done = subprocess.run(["cmake", "--preset", "release"], cwd=layout.reference, stdout=out,
                                  stderr=subprocess.STDOUT)
        if done.returncode != 0:
            print(log.read_text()[-4000:])
            sys.exit("autograder setup: the reference does not configure (above)")
    print(f"autograder setup: grading the reference's chapter {layout.chapter} (it builds it)")
    out = layout.work / "reference-grade"
    out.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, str(layout.reference / "tools" / "grade.py"), "--build", str(layout.build),
               "--chapter", layout.chapter, "--out", str(out), "--quiet", "--jobs", str(JOBS)]
    done = subprocess.run(command, capture_output=True, text=True, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    try:
        graded = json.loads((out / "results.json").read_text())
    except (OSError, ValueError):
        graded = None
    if graded is None or graded["score"] != graded["extra_data"]["max_score"]:
        print(done.stdout + done.stderr)
        sys.exit(f"autograder setup: the reference does not pass its own chapter {layout.chapter} (above)")
    print(f"autograder setup: the reference scores {graded['score']} / {graded['extra_data']['max_score']}")
    # The starter copy, graded as an empty submission, builds the scratch tree each submission reuses.
    tree, _ = assemble(layout, {})
    starter, printed = run_grade(layout, tree, layout.work / "grade-empty")
    if starter is None or starter["score"] >= starter["extra_data"]["max_score"]:
        print(printed)
        sys.exit("autograder setup: the starter copy (an empty submission) cannot be graded, or scores full marks")
    print(f"autograder setup: an empty submission (the starter copy) scores {starter['score']} / "
          f"{starter['extra_data']['max_score']}; ready in {time.monotonic() - started:.0f} s")


def cmd_grade(layout):
    started = time.monotonic()
    layout.work.mkdir(parents=True, exist_ok=True)
    tree, origin = assemble(layout, uploaded(layout.submission, layout.work / "unpacked"))
    out = layout.work / "grade"
    out.mkdir(parents=True, exist_ok=True)
    graded, printed = run_grade(layout, tree, out)
    print(printed)
    results = results_for_student(layout, graded, printed, origin, time.monotonic() - started)
    layout.results.mkdir(parents=True, exist_ok=True)
    tmp = layout.results / "results.json.tmp"
    tmp.write_text(json.dumps(results, indent=2) + "\n")
    tmp.replace(layout.results / "results.json")
    print(f"autograder: chapter {layout.chapter}: {results['score']} points, "
          f"{layout.results / 'results.json'} ({time.monotonic() - started:.0f} s)")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=["setup", "grade"])
    parser.add_argument("--root", default=os.environ.get("AUTOGRADER_ROOT", "/autograder"),
                        help="Gradescope's root (default AUTOGRADER_ROOT, else /autograder)")
    args = parser.parse_args()
    layout = Layout(args.root)
    return cmd_setup(layout) if args.command == "setup" else cmd_grade(layout)


if __name__ == "__main__":
    sys.exit(main())
