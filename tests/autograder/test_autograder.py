#!/usr/bin/env python3
"""The Gradescope autograder of a chapter, end to end (CTest label autograder; minutes).

Makes the zip (tools/autograder/make_zip.py, as make autograder does), unpacks it into a
Gradescope root of its own (AUTOGRADER_ROOT) as Gradescope would, runs setup.sh, then
grades two submissions with run_autograder and reads results/results.json:
- the chapter's starter copy, its whole tree zipped under one top folder: it must score
  below the starter's pass mark, every stub named, each failed test explained;
- the solution's files for the chapter, uploaded one by one (no folders), a student's line
  added on top of each .cpp (so they are graded in the scratch tree, not as the reference):
  every test must pass, 100 points.
The root is WORK/root, the same path from run to run, so that ccache finds the previous
run's objects; it is removed when every check passes, and kept for a look when one fails.

Usage: test_autograder.py [--chapter 04] --work DIR
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

sys.dont_write_bytecode = True
ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
sys.path.insert(0, str(ROOT / "tools"))
from make_starter import PASS_MARK  # noqa: E402

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {what}")
    return condition


def unpack(archive, dest):
    """Extracts the zip into dest with each entry's permission bits (zipfile drops them)."""
    with zipfile.ZipFile(archive) as z:
        for entry in z.infolist():
            path = pathlib.Path(z.extract(entry, dest))
            mode = (entry.external_attr >> 16) & 0o777
            if mode:
                path.chmod(mode)


def run(command, env, what):
    started = time.monotonic()
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    seconds = time.monotonic() - started
    print(f"{what}: exit {done.returncode}, {seconds:.0f} s")
    if done.returncode != 0:
        print(done.stdout[-6000:], done.stderr[-3000:], sep="\n")
    return done, seconds


def results(gradescope):
    try:
        return json.loads((gradescope / "results" / "results.json").read_text())
    except (OSError, ValueError) as e:
        check(False, f"results/results.json unreadable: {e}")
        return None


def check_format(graded, chapter, gradescope, label):
    """What Gradescope needs of results.json, and what the student must not be shown."""
    tests = graded.get("tests", [])
    check(tests and all(t["name"].startswith(f"chapter-{chapter} ") for t in tests),
          f"{label}: every test named chapter-{chapter} Suite.Test")
    check(all({"name", "score", "max_score", "output", "status"} <= t.keys() for t in tests),
          f"{label}: every test has name, score, max_score, output and status")
    check(sum(t["max_score"] for t in tests) == 100, f"{label}: the tests are worth 100 points")
    check(graded["score"] == sum(t["score"] for t in tests), f"{label}: the score is the tests' sum")
    shown = graded["output"] + "".join(t["output"] for t in tests)
    check(str(gradescope) not in shown, f"{label}: results.json names the autograder's folders")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--chapter", default="04")
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    chapter = args.chapter.zfill(2)
    work = pathlib.Path(args.work).resolve()
    gradescope = work / "root"
    started = time.monotonic()
    shutil.rmtree(gradescope, ignore_errors=True)  # a new root: only ccache remembers the last run
    env = dict(os.environ, AUTOGRADER_ROOT=str(gradescope), PYTHONDONTWRITEBYTECODE="1")

    archive = work / f"chapter-{chapter}.zip"
    done, _ = run([sys.executable, str(ROOT / "tools" / "autograder" / "make_zip.py"), "--chapter", chapter,
                   "--out", str(archive)], env, "make_zip")
    if not check(done.returncode == 0, "make_zip.py makes the zip"):
        return 1
    with zipfile.ZipFile(archive) as z:
        names = set(z.namelist())
    check({"setup.sh", "run_autograder"} <= names, "setup.sh and run_autograder at the zip's root")
    check("reference/tools/grade.py" in names and "reference/common/fast/src/fast_render.cpp" in names,
          "the reference tree travels in the zip")
    unpack(archive, gradescope / "source")
    shutil.copy2(gradescope / "source" / "run_autograder", gradescope / "run_autograder")  # as Gradescope does
    files = json.loads((gradescope / "source" / "autograder.json").read_text())["files"]

    done, setup_seconds = run(["bash", str(gradescope / "source" / "setup.sh")], env, "setup.sh")
    if not check(done.returncode == 0, "setup.sh builds and checks the reference"):
        return 1

    # 1. The starter copy, the whole tree in a zip with one top folder.
    (gradescope / "submission").mkdir(parents=True)
    with tempfile.TemporaryDirectory() as starter:  # make_starter.py writes no copy inside the project
        subprocess.run([sys.executable, str(ROOT / "tools" / "make_starter.py"), "copy", "--dest", starter,
                        "--chapter", chapter], check=True, capture_output=True)
        with zipfile.ZipFile(gradescope / "submission" / "motor.zip", "w") as z:
            for path in sorted(pathlib.Path(starter).rglob("*")):
                if path.is_file():
                    z.write(path, f"motor-starter/{path.relative_to(starter)}")
    done, starter_seconds = run([str(gradescope / "run_autograder")], env, "run_autograder, the starter copy")
    graded = results(gradescope)
    if graded:
        check_format(graded, chapter, gradescope, "starter")
        check(graded["score"] < PASS_MARK, f"starter: {graded['score']} points, must be below {PASS_MARK}")
        stubs = graded["extra_data"]["chapters"][chapter]["stubs"]
        check(stubs and all(s.split()[0] in graded["output"] for s in stubs), "starter: the output names every stub")
        failed = [t for t in graded["tests"] if t["status"] != "passed"]
        check(failed and all(t["output"].strip() for t in failed), "starter: each failed test says why")
        check(any("is not implemented yet" in t["output"] for t in failed), "starter: a test names its stub")
        check(all(f"motor-starter/{n}" in graded["output"] for n in files),
              "starter: the output says each file was found in the zip's top folder")
        print(f"starter: {graded['score']} / 100, {len(failed)} of {len(graded['tests'])} tests failed")

    # 2. The solution's files, uploaded one by one, each .cpp with a line of the student's.
    shutil.rmtree(gradescope / "submission")
    (gradescope / "submission").mkdir()
    for name in files:
        data = (ROOT / name).read_bytes()
        if name.endswith(".cpp"):
            data = b"// my solution of chapter " + chapter.encode() + b"\n" + data
        (gradescope / "submission" / pathlib.Path(name).name).write_bytes(data)
    done, solution_seconds = run([str(gradescope / "run_autograder")], env, "run_autograder, the solution")
    graded = results(gradescope)
    if graded:
        check_format(graded, chapter, gradescope, "solution")
        check(graded["score"] == 100, f"solution: {graded['score']} points, must be 100")
        check(all(t["status"] == "passed" for t in graded["tests"]), "solution: every test passes")
        origin = {l.split()[0]: l for l in graded["output"].splitlines() if l.startswith("  ") and l.split()}
        check(all(n in origin and " yours (" in origin[n] for n in files), "solution: each file taken from the upload")
        built = graded["extra_data"]["built_in"][chapter]
        check("grading" in built, f"solution: graded in the scratch tree, not the reference's build ({built})")

    total = time.monotonic() - started
    print(f"autograder test: setup {setup_seconds:.0f} s, starter {starter_seconds:.0f} s, "
          f"solution {solution_seconds:.0f} s, {total:.0f} s in all")
    if failures:
        print(f"autograder test: {len(failures)} checks failed; the root is kept: {gradescope}")
        return 1
    shutil.rmtree(gradescope, ignore_errors=True)
    print("autograder test: every check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
