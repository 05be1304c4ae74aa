#!/usr/bin/env python3
"""Grades the chapters: builds and runs each graded suite, sums its points, writes the results.

Usage: grade.py [--build BUILD] [--chapter NN] [--reference DIR|none] [--reference-build DIR]
                [--timeout S] [--jobs N] [--out DIR] [--no-build] [--quiet]

Every test of a graded suite states its worth with motor::test::points(N), which calls
RecordProperty("points", N). For each chapter NN, test-NN and chapter-NN are built on their
own (a chapter that does not compile scores 0, the others still count; a stale binary is
removed rather than graded). Then grading has two passes over each suite:

1. The points table: the suite runs once with MOTOR_POINTS_ONLY=1, where points() records
   the points and stops the test at once, so the table is complete even for a test that
   later crashes or hangs.
2. The run: every test runs in a process of its own (--gtest_filter), JOBS at a time,
   under a time limit, so a crash or a hang costs that test its points and nothing else.
   (Not through CTest: CTest lists the tests of every suite first, and one suite that
   cannot even list its tests would stop all of them.)

With a reference (--reference DIR, or the path a starter copy keeps in .motor-reference),
each chapter is graded on this tree's code for that chapter and the reference's code for
every other chapter, with the reference's tests/: the solution regions of the other
chapters are put back from the reference (solution_regions.compose) in a graded copy under
BUILD/grade/with-reference/. So a chapter's grade depends on that chapter's code alone, not
on whether the chapters it builds on are written yet. A chapter whose graded copy is this
tree itself is graded in BUILD; one whose graded copy is the reference itself (a starter
copy's other chapters), in --reference-build when that is given (the starter check
passes the reference's own build, so that it does not build the reference again).

It prints one line a chapter (tests passed/total, points earned/possible) and the total,
and writes into OUT (default BUILD/grade):
- results.json: the Gradescope autograder format (top-level score; tests[] with name,
  score, max_score, status, output, visibility);
- junit.xml: the same as JUnit XML (one testsuite a chapter), for CI;
and the failing image tests write their rendered, expected and diff images into
<build>/grade/failures/Suite.Test/ (test_support.cpp), named in the test's output.
Exits 1 when a graded test failed or a suite could not be run, else 0.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import project_files  # noqa: E402
import solution_regions  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
REFERENCE_FILE = ".motor-reference"  # a starter copy's note of where its solutions are
OUTPUT_LIMIT = 6000  # characters of a failing test's output kept in results.json


def build_chapters(source, build, chapters, jobs):
    """Configures `build` from `source` if needed and builds test-NN and chapter-NN of each
    chapter on its own; a chapter that does not build loses its stale test binary."""
    if not (build / "CMakeCache.txt").exists():
        build.mkdir(parents=True, exist_ok=True)
        with open(build / "configure.log", "w") as out:
            done = subprocess.run(["cmake", "-S", str(source), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"],
                                  stdout=out, stderr=subprocess.STDOUT)
        if done.returncode != 0:
            print(f"grade: cmake cannot configure {source} (errors in {build / 'configure.log'})")
            (build / "CMakeCache.txt").unlink(missing_ok=True)
            return
    for chapter in chapters:
        log = build / f"build-{chapter}.log"
        with open(log, "w") as out:
            done = subprocess.run(["cmake", "--build", str(build), "-j", str(jobs), "--target",
                                   f"test-{chapter}", f"chapter-{chapter}"], stdout=out, stderr=subprocess.STDOUT)
        if done.returncode != 0:
            errors = [l for l in log.read_text(errors="replace").splitlines() if "error" in l][:5]
            print(f"grade: test-{chapter} does not build (errors in {log})", *errors, sep="\n  ")
            (build / "bin" / f"test-{chapter}").unlink(missing_ok=True)


def reference_of(requested):
    """The reference tree to grade against, or None: --reference DIR ('none': none), else
    the one a starter copy names in .motor-reference; never this tree itself."""
    if requested == "none":
        return None
    if requested is None:
        note = ROOT / REFERENCE_FILE
        if not note.exists():
            return None
        path = pathlib.Path(note.read_text().strip())
        if not (path / "tools" / "solution_regions.py").exists():
            print(f"grade: the reference named in {note} ({path}) is not there: grading this tree as it is, "
                  "so a chapter also loses the tests that run through an earlier chapter's unwritten code")
            return None
    else:
        path = pathlib.Path(requested)
        if not (path / "tools" / "solution_regions.py").exists() or not (path / "chapters").is_dir():
            sys.exit(f"grade: --reference {requested}: not a Motor tree (no tools/solution_regions.py)")
    path = path.resolve()
    return None if path == ROOT else path


def reference_build_of(build):
    """The source folder a CMake build folder was configured from, or None (not configured)."""
    try:
        for line in (build / "CMakeCache.txt").read_text().splitlines():
            if line.startswith("CMAKE_HOME_DIRECTORY:"):
                return pathlib.Path(line.split("=", 1)[1]).resolve()
    except OSError:
        pass
    return None


def graded_tree(theirs, chapter, own):
    """The files chapter `chapter` is graded on ({name: (bytes, mode)}): this tree's (`own`),
    with the reference's (`theirs`) tests/ and, in every marked file, the other chapters'
    regions from the reference. Also the files where that could not be done, with why."""
    files = {n: v for n, v in own.items() if not n.startswith("tests/")}
    files.update({n: v for n, v in theirs.items() if n.startswith("tests/")})
    problems = []
    for name, (data, mode) in own.items():
        if not solution_regions.is_marked(name) or name not in theirs:
            continue
        try:
            text = solution_regions.compose(data.decode(), theirs[name][0].decode(), chapter, name)
            files[name] = (text.encode(), mode)
        except (solution_regions.MarkerError, UnicodeDecodeError) as e:
            problems.append(str(e))
    return files, problems


def graded_builds(chapters, reference, reference_build, build, jobs, notes):
    """Yields (build folder, chapters graded in it), each built; grade them before the next.
    Chapters whose graded files are the same share one build. Without a reference that is
    BUILD; with one, BUILD too for the chapters whose graded files are this tree's,
    `reference_build` (if given) for those whose graded files are the reference's, and a
    graded copy in BUILD/grade/with-reference for the others, rewritten for each group
    (only what changed, so that each build recompiles only that)."""
    if reference is None:
        build_chapters(ROOT, build, chapters, jobs)
        yield build, chapters
        return
    # .motor-reference only says where the reference is: no part of what is graded.
    own = project_files.read_tree(ROOT, [n for n in project_files.project_files(ROOT) if n != REFERENCE_FILE])
    theirs = project_files.read_tree(reference, project_files.project_files(reference))
    notes.append(f"graded with the reference's code for every other chapter: {reference}")
    groups = {}
    for chapter in chapters:
        files, problems = graded_tree(theirs, chapter, own)
        notes.extend(f"chapter {chapter}: {p}; that file is graded as it is" for p in problems)
        if files == own:
            key = "own"
        elif reference_build and files == theirs:
            key = "reference"
        else:
            key = tuple(sorted((n, hash(v)) for n, v in files.items()))
        groups.setdefault(key, (files, []))[1].append(chapter)
    if "own" in groups:
        build_chapters(ROOT, build, groups["own"][1], jobs)
        yield build, groups["own"][1]
    if "reference" in groups:
        build_chapters(reference, reference_build, groups["reference"][1], jobs)
        yield reference_build, groups["reference"][1]
    copy = build / "grade" / "with-reference"
    for key, (files, members) in groups.items():
        if key not in ("own", "reference"):
            project_files.sync_tree(copy / "src", files)
            build_chapters(copy / "src", copy / "build", members, jobs)
            yield copy / "build", members


def points_table(build, chapter, timeout, scratch):
    """{'Suite.Test': points} of test-NN, from a run with MOTOR_POINTS_ONLY=1, or None."""
    binary = build / "bin" / f"test-{chapter}"
    if not binary.exists():
        return None
    out = scratch / f"points-{chapter}.json"
    out.unlink(missing_ok=True)
    env = dict(os.environ, MOTOR_POINTS_ONLY="1")
    try:
        subprocess.run([str(binary), f"--gtest_output=json:{out}"], env=env, cwd=build,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if not out.exists():
        return None
    table = {}
    for suite in json.loads(out.read_text())["testsuites"]:
        for test in suite["testsuite"]:
            table[f"{suite['name']}.{test['name']}"] = int(test.get("points", 0))
    return table


def run_one(build, chapter, name, timeout, scratch):
    """Runs one test in a process of its own; (status, output, seconds, why)."""
    binary = build / "bin" / f"test-{chapter}"
    result = scratch / f"{chapter}.{name}.json"
    result.unlink(missing_ok=True)
    started = time.monotonic()
    # A session of its own, so that a hanging test is stopped with everything it started
    # (the program tests run the chapter programs).
    process = subprocess.Popen([str(binary), f"--gtest_filter={name}", f"--gtest_output=json:{result}"],
                               cwd=build, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               start_new_session=True)
    try:
        out, _ = process.communicate(timeout=timeout)
        why = ""
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, _ = process.communicate()
        why = f"timed out after {timeout} s (the test was stopped; look for an endless loop)"
    seconds = time.monotonic() - started
    text = out.decode("utf-8", "replace")
    passed = False
    if not why and result.exists():
        try:
            test = json.loads(result.read_text())["testsuites"][0]["testsuite"][0]
            passed = process.returncode == 0 and not test.get("failures") and test.get("result") == "COMPLETED"
            if test.get("result") == "SKIPPED":
                why = "the test was skipped (GTEST_SKIP): a skipped test earns nothing"
        except (ValueError, KeyError, IndexError):
            pass
    if not passed and not why:
        if process.returncode < 0:
            why = (f"the test process was killed by signal {-process.returncode} ({signal.Signals(-process.returncode).name}): "
                   "a crash (an index out of range, a null pointer, an abort)")
        elif not result.exists():
            why = "the test process ended without a verdict (a crash, or an exception before the test ran)"
    return ("passed" if passed else "failed", text, seconds, why)


def run_tests(build, tables, timeout, jobs, scratch):
    """Runs every test of `tables` ({chapter: {name: points}}), `jobs` at a time;
    {(chapter, name): (status, output, seconds, why)}."""
    work = [(c, n) for c, table in tables.items() if table for n in table]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, build, c, n, timeout, scratch): (c, n) for c, n in work}
        return {futures[f]: f.result() for f in concurrent.futures.as_completed(futures)}


def failure_messages(output):
    """GoogleTest's failure messages: the lines after each "file:line: Failure"."""
    messages, block = [], None
    for line in output.splitlines():
        if line.endswith(": Failure") or "thrown in the test body" in line:
            block = [] if line.endswith(": Failure") else [line]
            messages.append(block)
        elif block is not None:
            if line.startswith("[") or not line.strip():
                block = None
            else:
                block.append(line)
    return ["\n".join(b) for b in messages if b]


def why_it_failed(output, why):
    """A failing test's output, what a student should read first at the top."""
    text = output.strip()
    messages = failure_messages(text)
    if messages:
        text = "\n".join(messages) + "\n--- the whole output:\n" + text
    if why:
        text = why + "\n" + text
    if "is not implemented yet" in text:
        line = next(l for l in text.splitlines() if "is not implemented yet" in l)
        text = line.strip() + "\n" + text
    if len(text) > OUTPUT_LIMIT:
        text = text[:OUTPUT_LIMIT // 2] + "\n[...]\n" + text[-OUTPUT_LIMIT // 2:]
    return text


def images_of(build, test_name, failures):
    """The failure images a test wrote (expect_matches_golden: <build>/grade/failures/),
    moved into `failures` when they were written in another build."""
    folder = build / "grade" / "failures" / test_name
    if not folder.is_dir():
        return []
    if folder != failures / test_name:
        shutil.rmtree(failures / test_name, ignore_errors=True)
        shutil.copytree(folder, failures / test_name)
        folder = failures / test_name
    return sorted(str(p) for p in folder.glob("*.png"))


def grade(args):
    started = time.monotonic()
    build = pathlib.Path(args.build).resolve()
    out_dir = pathlib.Path(args.out).resolve() if args.out else build / "grade"
    chapters = [args.chapter.zfill(2)] if args.chapter else project_files.chapters(ROOT)
    out_dir.mkdir(parents=True, exist_ok=True)
    scratch = out_dir / "raw"
    scratch.mkdir(exist_ok=True)
    # The images of an earlier run would be read as this run's.
    failures = build / "grade" / "failures"
    shutil.rmtree(failures, ignore_errors=True)

    notes, tables, results, images, built_in = [], {}, {}, {}, {}
    reference = reference_of(args.reference)
    if args.no_build:
        groups = [(build, chapters)]
    else:
        reference_build = pathlib.Path(args.reference_build).resolve() if args.reference_build else None
        if reference_build and reference_build_of(reference_build) not in (None, reference):
            sys.exit(f"grade: --reference-build {args.reference_build} is a build of "
                     f"{reference_build_of(reference_build)}, not of the reference {reference}")
        groups = graded_builds(chapters, reference, reference_build, build, args.jobs, notes)
    for where, members in groups:
        if where != build:
            shutil.rmtree(where / "grade" / "failures", ignore_errors=True)
        for c in members:
            tables[c], built_in[c] = points_table(where, c, args.timeout, scratch), where
        results.update(run_tests(where, {c: tables[c] for c in members if tables[c]}, args.timeout, args.jobs,
                                 scratch))
        for c in members:
            for name in tables[c] or {}:
                images[(c, name)] = images_of(where, name, failures)

    tests, rows, trouble = [], [], False
    for chapter in chapters:
        table = tables[chapter]
        if table is None:
            trouble = True
            tests.append({"name": f"chapter-{chapter} builds", "score": 0, "max_score": 100,
                          "status": "failed", "visibility": "visible",
                          "output": f"{built_in[chapter]}/bin/test-{chapter} is missing or does not start: the "
                                    f"chapter does not compile (errors in {built_in[chapter]}/build-{chapter}.log), "
                                    f"or the suite stops before its first test (a throw before main())"})
            rows.append((chapter, 0, 1, 0, 100))
            continue
        passed = earned = possible = 0
        for name, points in sorted(table.items()):
            status, output, seconds, why = results[(chapter, name)]
            entry = {"name": f"chapter-{chapter} {name}", "score": points if status == "passed" else 0,
                     "max_score": points, "status": status, "visibility": "visible",
                     "output": ""}
            if status != "passed":
                trouble = True
                entry["output"] = why_it_failed(output, why)
                if images[(chapter, name)]:
                    entry["output"] = "images: " + ", ".join(images[(chapter, name)]) + "\n" + entry["output"]
            if points == 0:
                entry["output"] = "this test states no points (motor::test::points(N) missing)\n" + entry["output"]
            entry["extra_data"] = {"seconds": round(seconds, 3)}
            tests.append(entry)
            passed += status == "passed"
            earned += entry["score"]
            possible += points
        rows.append((chapter, passed, len(table), earned, possible))

    total_earned = sum(r[3] for r in rows)
    total_possible = sum(r[4] for r in rows)
    summary = [f"{'chapter':<9}{'tests':>11}{'points':>13}"]
    for chapter, passed, count, earned, possible in rows:
        summary.append(f"{chapter:<9}{passed:>5} / {count:<4}{earned:>6} / {possible:<4}")
    summary.append(f"{'total':<9}{sum(r[1] for r in rows):>5} / {sum(r[2] for r in rows):<4}"
                   f"{total_earned:>6} / {total_possible:<4}")
    text = "\n".join([f"grade: {n}" for n in notes] + summary)

    # Gradescope's keys only; what it has no key for goes into extra_data.
    results_json = {"score": total_earned, "output": text, "visibility": "visible",
                    "stdout_visibility": "visible",
                    "execution_time": round(time.monotonic() - started),
                    "extra_data": {"max_score": total_possible, "notes": notes,
                                   "built_in": {c: str(w) for c, w in built_in.items()},
                                   "chapters": {r[0]: {"passed": r[1], "tests": r[2], "score": r[3],
                                                       "max_score": r[4]} for r in rows}},
                    "tests": tests}
    tmp = out_dir / "results.json.tmp"
    tmp.write_text(json.dumps(results_json, indent=2) + "\n")
    tmp.replace(out_dir / "results.json")
    write_junit(out_dir / "junit.xml", tests)

    print(text)
    for chapter, _, _, _, possible in rows:
        if possible != 100:
            print(f"  note: chapter {chapter}'s tests state {possible} points, not 100 (rebalance motor::test::points)")
    if not args.quiet:
        for t in tests:
            if t["status"] != "passed":
                first = t["output"].strip().splitlines()[0] if t["output"].strip() else ""
                print(f"  failed: {t['name']} ({t['max_score']} points): {first[:160]}")
        print(f"grade: details in {out_dir / 'results.json'} and {out_dir / 'junit.xml'}")
    return 1 if trouble else 0


def write_junit(path, tests):
    """The results as JUnit XML, one testsuite a chapter."""
    root = ET.Element("testsuites")
    suites = {}
    for t in tests:
        chapter, _, name = t["name"].partition(" ")
        suite = suites.get(chapter)
        if suite is None:
            suite = suites[chapter] = ET.SubElement(root, "testsuite", name=chapter)
        classname, _, test = name.rpartition(".")
        case = ET.SubElement(suite, "testcase", classname=f"{chapter}.{classname}" if classname else chapter,
                             name=test or name, time=str(t.get("extra_data", {}).get("seconds", 0)))
        props = ET.SubElement(case, "properties")
        ET.SubElement(props, "property", name="points", value=str(t["max_score"]))
        if t["status"] != "passed":
            failure = ET.SubElement(case, "failure", message=(t["output"].splitlines() or ["failed"])[0][:200])
            failure.text = t["output"]
    for suite in suites.values():
        cases = suite.findall("testcase")
        suite.set("tests", str(len(cases)))
        suite.set("failures", str(sum(c.find("failure") is not None for c in cases)))
    tmp = path.with_suffix(".xml.tmp")
    ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
    tmp.replace(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build", help="the CMake build folder (default build)")
    parser.add_argument("--chapter", help="grade this chapter only, e.g. 04")
    parser.add_argument("--timeout", type=int, default=int(os.environ.get("GRADE_TIMEOUT", 120)),
                        help="seconds a test may take (default 120, or GRADE_TIMEOUT)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="tests run at once")
    parser.add_argument("--out", help="where the results go (default BUILD/grade)")
    parser.add_argument("--reference", help="grade each chapter with this tree's code for the other chapters "
                                            "('none': grade the tree as it is; default: .motor-reference)")
    parser.add_argument("--reference-build", help="a build folder of the reference: a chapter whose graded "
                                                  "code is the reference's is graded there (make starter-check)")
    parser.add_argument("--no-build", action="store_true", help="grade the binaries in BUILD as they are")
    parser.add_argument("--quiet", action="store_true", help="print the table only")
    return grade(parser.parse_args())


if __name__ == "__main__":
    sys.exit(main())
