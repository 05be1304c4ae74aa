#!/usr/bin/env python3
"""Grades the chapters: builds and runs each graded suite, sums its points, writes the results.

Usage: grade.py [--build BUILD] [--chapter NN] [--submission DIR [--work DIR] [--keep]]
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

Without --submission the tree grade.py is in is graded as it is, in BUILD (what a student
runs: a chapter also loses the tests that run through an earlier chapter's unwritten code).

With --submission DIR, run from the reference (the solution tree, which an instructor or
an autograder has), the student's tree DIR is graded: each chapter on DIR's code for that
chapter and this tree's code for every other chapter's regions, with this tree's tests/
(solution_regions.compose). So a chapter's grade depends on that chapter's code alone. The
graded copies are written and built in a scratch folder outside DIR (--work, default
BUILD/grade/submission; removed afterwards unless --keep); a chapter whose graded files are
this tree's own (its code is the reference's) is graded in BUILD. Nothing is written into DIR.

Every failed test is summed up explanation first: the text the test streamed into its first
failed assertion (docs/grading.md, "Writing a graded test"), then the values it compared,
then the folder of its failure images. A chapter with stubs left (solution_regions.stubs)
lists them all, file:line and function, once at the top of its part of the summary.

It prints the table (tests passed/total, points earned/possible a chapter, the total) and
the failures, and writes into OUT (default BUILD/grade):
- results.json: the Gradescope autograder format (top-level score; tests[] with name,
  score, max_score, status, output, visibility);
- junit.xml: the same as JUnit XML (one testsuite a chapter), for CI;
- failures/chapter-NN/Suite.Test/: the rendered, expected and diff images of a failed image
  test, written there by the test itself (MOTOR_FAILURE_DIR, test_support.cpp), once.
Exits 1 when a graded test failed or a suite could not be run, else 0.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import textwrap
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import project_files  # noqa: E402
import solution_regions  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUTPUT_LIMIT = 6000  # characters of a failing test's output kept in results.json
SCRATCH_MARK = ".motor-grading-scratch"  # a --work folder grade.py made, and may remove


def launcher_of(build):
    """The compiler launcher (ccache) a build folder was configured with, or None."""
    try:
        for line in (build / "CMakeCache.txt").read_text().splitlines():
            if line.startswith("CMAKE_CXX_COMPILER_LAUNCHER:") and line.split("=", 1)[1]:
                return line.split("=", 1)[1]
    except OSError:
        pass
    return None


def build_chapters(source, build, chapters, jobs, launcher=None):
    """Configures `build` from `source` if needed and builds test-NN and chapter-NN of each
    chapter on its own; a chapter that does not build loses its stale test binary."""
    if not (build / "CMakeCache.txt").exists():
        build.mkdir(parents=True, exist_ok=True)
        command = ["cmake", "-S", str(source), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"]
        if launcher:
            command.append(f"-DCMAKE_CXX_COMPILER_LAUNCHER={launcher}")
        with open(build / "configure.log", "w") as out:
            done = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT)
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


def submission_of(requested):
    """The student's tree to grade with this tree's code for the other chapters, or None
    (grade this tree as it is)."""
    if requested is None:
        return None
    path = pathlib.Path(requested).resolve()
    if not path.is_dir() or not (path / "common").is_dir():
        sys.exit(f"grade: --submission {requested}: not a Motor tree (no common/ folder)")
    return None if path == ROOT else path


def inside(path, folder):
    """Whether `path` is `folder` or lies under it."""
    return path == folder or folder in path.parents


def graded_tree(theirs, chapter, own):
    """The files chapter `chapter` is graded on ({name: (bytes, mode)}): the submission's
    (`own`), with the reference's (`theirs`) tests/ and, in every marked file, the other
    chapters' regions from the reference. Also the files where that could not be done, with why."""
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


def graded_builds(chapters, submission, build, work, jobs, notes):
    """Yields (build folder, chapters graded in it), each built; grade them before the next.
    Without a submission that is BUILD, from this tree. With one, chapters whose graded files
    are this tree's (but for what a starter copy leaves out) are graded in BUILD, and the
    others in a graded copy in WORK/src built in WORK/build, one group of chapters with the
    same graded files after another (the copy rewritten, only what changed, so that each
    build recompiles only that)."""
    if submission is None:
        build_chapters(ROOT, build, chapters, jobs)
        yield build, chapters
        return
    own = project_files.read_tree(submission, project_files.project_files(submission))
    theirs = project_files.read_tree(ROOT, project_files.project_files(ROOT))
    # A starter copy lacks what make_starter.py leaves out; with every region the reference's
    # it is graded in the reference's own build (the graded suites use none of those files).
    from make_starter import left_out  # here: make_starter imports this module
    as_reference = {n: v for n, v in theirs.items() if n.startswith("tests/") or not left_out(n)}
    notes.append(f"graded {submission}: each chapter with the code of {ROOT} for every other chapter")
    groups = {}
    for chapter in chapters:
        files, problems = graded_tree(theirs, chapter, own)
        notes.extend(f"chapter {chapter}: {p}; that file is graded as it is" for p in problems)
        key = "reference" if files == as_reference else tuple(sorted((n, hash(v)) for n, v in files.items()))
        groups.setdefault(key, (files, []))[1].append(chapter)
    if "reference" in groups:
        build_chapters(ROOT, build, groups["reference"][1], jobs)
        yield build, groups["reference"][1]
    for key, (files, members) in groups.items():
        if key != "reference":
            project_files.sync_tree(work / "src", files)
            build_chapters(work / "src", work / "build", members, jobs, launcher_of(build))
            yield work / "build", members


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


def run_one(build, chapter, name, timeout, scratch, failure_dir):
    """Runs one test in a process of its own, its failure images going to `failure_dir`
    (test_support.cpp); (status, output, seconds, why, GoogleTest's failure texts)."""
    binary = build / "bin" / f"test-{chapter}"
    result = scratch / f"{chapter}.{name}.json"
    result.unlink(missing_ok=True)
    started = time.monotonic()
    # A session of its own, so that a hanging test is stopped with everything it started
    # (the program tests run the chapter programs).
    process = subprocess.Popen([str(binary), f"--gtest_filter={name}", f"--gtest_output=json:{result}"],
                               cwd=build, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               env=dict(os.environ, MOTOR_FAILURE_DIR=str(failure_dir)), start_new_session=True)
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
    return ("passed" if passed else "failed", text, seconds, why, [] if passed else failures_of(result))


def run_tests(build, tables, timeout, jobs, scratch, failures):
    """Runs every test of `tables` ({chapter: {name: points}}), `jobs` at a time, chapter
    NN's failure images going to failures/chapter-NN; {(chapter, name): run_one()'s answer}."""
    work = [(c, n) for c, table in tables.items() if table for n in table]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, build, c, n, timeout, scratch, failures / f"chapter-{c}"): (c, n)
                   for c, n in work}
        return {futures[f]: f.result() for f in concurrent.futures.as_completed(futures)}


# The first lines GoogleTest writes for each kind of assertion: what the assertion
# generated, before what the test streamed into it (`<< "..."`), which is the explanation.
# Each entry: a line that starts such a block, and the lines that continue it.
GENERATED = [
    (re.compile(r"^Failed$"), None),                                   # FAIL(), ADD_FAILURE()
    (re.compile(r"^Expected equality of these values:$"), re.compile(r"^( |With diff:|@@|[-+])")),
    (re.compile(r"^Expected: \(.*\) \S+ \(.*\), actual: "), None),     # EXPECT_LE, _NE, _GT, ...
    (re.compile(r"^The difference between .* where$"), re.compile(r" evaluates to ")),  # EXPECT_NEAR
    (re.compile(r"^Value of: "), re.compile(r"^(  Actual: |Expected: |  |Which is: )")),  # EXPECT_TRUE, _THAT
    (re.compile(r"^Expected: .* (throws|doesn't throw)"), re.compile(r"^  Actual: ")),  # EXPECT_THROW, _NO_THROW
    (re.compile(r"^Expected: .*\.$"), re.compile(r"^  Actual: ")),
    (re.compile(r".* evaluates to false, where$"), re.compile(r" evaluates to ")),  # EXPECT_PRED
]
EXCEPTION = re.compile(r'^C\+\+ exception with description "(.*)" thrown in the test body\.$', re.S)
NOT_WRITTEN = "is not implemented yet"  # what motor::NotImplemented says (common/course/src/error.cpp)


def split_failure(text):
    """One GoogleTest failure ("file:line" and its message, as the JSON output holds it) as
    (where, values, explanation): `values` the lines the assertion generated, `explanation`
    the lines the test streamed into it (empty when it streamed nothing)."""
    lines = text.rstrip("\n").split("\n")
    where = lines.pop(0) if lines and (re.match(r"^.*:\d+$", lines[0]) or lines[0] == "unknown file") else ""
    body = "\n".join(lines)
    thrown = EXCEPTION.match(body)
    if thrown:
        what = thrown.group(1)
        return where, [], [what if NOT_WRITTEN in what else f"the test stopped at an exception: {what}"]
    values = []
    for first, more in GENERATED:
        if lines and first.match(lines[0]):
            values.append(lines.pop(0))
            while more and lines and more.search(lines[0]):
                values.append(lines.pop(0))
            break
    explanation = [l for l in lines if l.strip()]
    # EXPECT_TRUE(check(...)) on a testing::AssertionResult: the check's own words are in
    # "Actual: false (...)".
    said = [m.group(1) for v in values for m in [re.match(r"^\s*Actual: false \((.+)\)$", v)] if m]
    # EXPECT_THROW, EXPECT_NO_THROW on a stub: "Actual: it throws motor::NotImplemented with
    # description "chapter 02 is not implemented yet: ..."".
    stub = [m.group(1) for v in values for m in [re.search(r'description "(.*' + NOT_WRITTEN + r'.*)"', v)] if m]
    return where, values, explanation or said or stub


def values_line(values):
    """The lines an assertion generated, on one line: "values: a = 1 vs b = 2" for an
    equality, else the lines joined."""
    if values and values[0] == "Expected equality of these values:":
        items = []
        for line in values[1:]:
            if line.startswith("    Which is: ") and items:
                items[-1] += " = " + line[len("    Which is: "):]
            elif line.startswith("  ") and not line.startswith("   "):
                items.append(line.strip())
        if items:
            return "values: " + " vs ".join(items)
    return "values: " + " ".join(v.strip() for v in values)


def is_bare(line):
    """Whether `line`, the first a summary shows for a failed test, is only what GoogleTest
    generated ("Failed", "Expected equality of these values:", the values line): no
    explanation."""
    return (not line.strip() or line.startswith(("values: ", "the test failed without a message"))
            or any(first.match(line) for first, _ in GENERATED))


def utf8_mended(text):
    """`text` with the UTF-8 GoogleTest's JSON output escapes byte by byte mended: it writes
    each byte of "·" as its own \\u00XX, which reads back as "Â·"; text that is not such a
    byte sequence is returned as it is."""
    try:
        return text.encode("latin-1").decode("utf-8")
    except (UnicodeEncodeError, UnicodeDecodeError):
        return text


def failures_of(result):
    """The failure texts of one test in GoogleTest's JSON output, or []."""
    try:
        test = json.loads(result.read_text())["testsuites"][0]["testsuite"][0]
        return [utf8_mended(f["failure"]) for f in test.get("failures", [])]
    except (OSError, ValueError, KeyError, IndexError):
        return []


def project_paths(text, roots):
    """`text` with the paths under `roots` (the graded copy, this tree) made relative, so
    that a message names tests/04_scan_conversion/test_depth.cpp:12, not a scratch folder."""
    for root in roots:
        text = text.replace(f"{root}/", "")
    return text


def explain(failures, output, why, roots=()):
    """A failed test as a student should read it: (headline, text). `headline` the lines to
    read first: the explanation the test streamed into its first failed assertion (or why the
    process failed), then the values it compared; `text` that, then every failure message,
    then the whole output (results.json). Paths under `roots` are made relative."""
    failures = [project_paths(f, roots) for f in failures]
    output = project_paths(output, roots)
    headline = [why] if why else []
    if failures:
        _, values, explanation = split_failure(failures[0])
        values = [v for v in values if v != "Failed"]  # FAIL()'s line says nothing more
        shown = values_line(values) if values else ""
        if explanation and explanation[0] in shown:  # the check's words already are the explanation
            shown = ""
        headline += explanation[:3] + ([shown] if shown else [])
        if len(failures) > 1:
            headline.append(f"(and {len(failures) - 1} more failed assertion{'s' if len(failures) > 2 else ''})")
    elif not why:
        headline.append("the test failed without a message (see its output)")
    text = "\n".join(headline)
    if failures:
        text += "\n--- GoogleTest's messages:\n" + "\n".join(failures)
    text += "\n--- the whole output:\n" + output.strip()
    if len(text) > OUTPUT_LIMIT:
        text = text[:OUTPUT_LIMIT // 2] + "\n[...]\n" + text[-OUTPUT_LIMIT // 2:]
    return headline, text


def stubs_left(tree_files, chapter):
    """["file:line function()"] of chapter `chapter`'s stubs in `tree_files` ({name: text}):
    the regions a starter copy stubbed and no one has written yet."""
    left = []
    for name, text in sorted(tree_files.items()):
        if solution_regions.is_marked(name):
            try:
                found = solution_regions.stubs(text, name)
            except solution_regions.MarkerError:
                continue
            left += [f"{name}:{line} {function or 'a function'}()" for c, line, function in found if c == chapter]
    return left


def images_of(failures, chapter, test_name):
    """The folder of the failure images a test wrote (test_support.cpp), or None."""
    folder = failures / f"chapter-{chapter}" / test_name
    return folder if folder.is_dir() and any(folder.glob("*.png")) else None


def prepare_work(work, submission, out_dir):
    """Makes the scratch folder of a graded submission (refusing one inside the submission,
    or a folder that is not a scratch folder of ours: it is removed afterwards)."""
    for what, path in (("--work", work), ("--out", out_dir)):
        if inside(path, submission):
            sys.exit(f"grade: {what} {path} is inside the submission {submission}: nothing is written there")
    if work.exists() and any(work.iterdir()) and not (work / SCRATCH_MARK).exists():
        sys.exit(f"grade: --work {work} holds files grade.py did not make; name an empty or new folder")
    work.mkdir(parents=True, exist_ok=True)
    (work / SCRATCH_MARK).write_text(f"a scratch copy of {submission} graded with {ROOT}; safe to remove\n")


def chapter_section(chapter, stubs, earlier_stubs, failed):
    """The summary lines of one chapter: its stubs left, once, then each failed test,
    explanation first. `failed` [(test entry, headline, images folder)]."""
    lines = []
    if stubs:
        lines.append(f"chapter {chapter}: {len(stubs)} function{'s' if len(stubs) > 1 else ''} not written yet "
                     "(each throws motor::NotImplemented until it is):")
        lines += [f"  {s}" for s in stubs]
    if earlier_stubs:
        lines.append(f"chapter {chapter} runs through the code of chapter{'s' if len(earlier_stubs) > 1 else ''} "
                     f"{', '.join(earlier_stubs)} too, which has stubs left: its tests fail there as well")
    at_stub = [entry["name"].split(" ", 1)[1] for entry, headline, _ in failed
               if headline and NOT_WRITTEN in headline[0]]
    if at_stub:
        lines += textwrap.wrap(f"{len(at_stub)} test{'s' if len(at_stub) > 1 else ''} stop at a stub "
                               f"({'listed above' if stubs else 'of an earlier chapter'}): {', '.join(at_stub)}",
                               width=110, initial_indent="  ", subsequent_indent="      ", break_on_hyphens=False)
    for entry, headline, images in failed:
        if headline and NOT_WRITTEN in headline[0]:
            continue
        first, *rest = (headline or ["(no message)"])
        lines.append(f"  failed: {entry['name']} ({entry['max_score']} points): {first[:200]}")
        lines += [f"          {l[:200]}" for l in rest]
        if images and not any(images in l for l in headline):
            lines.append(f"          images: {images}/")
    return lines


def grade(args):
    started = time.monotonic()
    build = pathlib.Path(args.build).resolve()
    out_dir = pathlib.Path(args.out).resolve() if args.out else build / "grade"
    chapters = [args.chapter.zfill(2)] if args.chapter else project_files.chapters(ROOT)
    submission = submission_of(args.submission)
    work = pathlib.Path(args.work).resolve() if args.work else build / "grade" / "submission"
    if submission and args.no_build:
        sys.exit("grade: --no-build grades BUILD's binaries, which are this tree's: not with --submission")
    if submission:
        prepare_work(work, submission, out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    scratch = out_dir / "raw"
    scratch.mkdir(exist_ok=True)
    # The images of an earlier run would be read as this run's.
    failures = out_dir / "failures"
    shutil.rmtree(failures, ignore_errors=True)

    notes, tables, results, built_in = [], {}, {}, {}
    groups = [(build, chapters)] if args.no_build else graded_builds(chapters, submission, build, work, args.jobs,
                                                                     notes)
    for where, members in groups:
        for c in members:
            tables[c], built_in[c] = points_table(where, c, args.timeout, scratch), where
        results.update(run_tests(where, {c: tables[c] for c in members if tables[c]}, args.timeout, args.jobs,
                                 scratch, failures))

    graded = submission or ROOT
    graded_texts = {n: d.decode(errors="replace") for n, (d, _) in project_files.read_tree(
        graded, [n for n in project_files.project_files(graded) if solution_regions.is_marked(n)]).items()}
    stubs = {c: stubs_left(graded_texts, c) for c in project_files.chapters(ROOT)}

    roots = ([work / "src"] if submission else []) + [ROOT]  # paths in messages are made relative to these
    tests, rows, sections, trouble = [], [], [], False
    for chapter in chapters:
        table = tables[chapter]
        earlier = [] if submission else [c for c in stubs if c < chapter and stubs[c]]
        if table is None:
            trouble = True
            tests.append({"name": f"chapter-{chapter} builds", "score": 0, "max_score": 100,
                          "status": "failed", "visibility": "visible",
                          "output": f"{built_in[chapter]}/bin/test-{chapter} is missing or does not start: the "
                                    f"chapter does not compile (errors in {built_in[chapter]}/build-{chapter}.log), "
                                    f"or the suite stops before its first test (a throw before main())"})
            rows.append((chapter, 0, 1, 0, 100))
            sections.append(chapter_section(chapter, stubs[chapter], earlier,
                                            [(tests[-1], [tests[-1]["output"]], None)]))
            continue
        passed = earned = possible = 0
        failed = []
        for name, points in sorted(table.items()):
            status, output, seconds, why, messages = results[(chapter, name)]
            entry = {"name": f"chapter-{chapter} {name}", "score": points if status == "passed" else 0,
                     "max_score": points, "status": status, "visibility": "visible",
                     "output": ""}
            if status != "passed":
                trouble = True
                headline, entry["output"] = explain(messages, output, why, roots)
                images = images_of(failures, chapter, name)
                images = images and project_paths(str(images), roots)
                if images and not any(images in l for l in headline):
                    entry["output"] = entry["output"].replace("\n--- ", f"\nimages: {images}/\n--- ", 1)
                failed.append((entry, headline, images))
            if points == 0:
                entry["output"] = "this test states no points (motor::test::points(N) missing)\n" + entry["output"]
            entry["extra_data"] = {"seconds": round(seconds, 3)}
            tests.append(entry)
            passed += status == "passed"
            earned += entry["score"]
            possible += points
        rows.append((chapter, passed, len(table), earned, possible))
        sections.append(chapter_section(chapter, stubs[chapter], earlier if failed else [], failed))

    total_earned = sum(r[3] for r in rows)
    total_possible = sum(r[4] for r in rows)
    summary = [f"{'chapter':<9}{'tests':>11}{'points':>13}"]
    for chapter, passed, count, earned, possible in rows:
        summary.append(f"{chapter:<9}{passed:>5} / {count:<4}{earned:>6} / {possible:<4}")
    summary.append(f"{'total':<9}{sum(r[1] for r in rows):>5} / {sum(r[2] for r in rows):<4}"
                   f"{total_earned:>6} / {total_possible:<4}")
    table_text = "\n".join([f"grade: {n}" for n in notes] + summary)
    details = [line for section in sections for line in section]
    text = "\n".join([table_text] + details)

    # Gradescope's keys only; what it has no key for goes into extra_data.
    results_json = {"score": total_earned, "output": text, "visibility": "visible",
                    "stdout_visibility": "visible",
                    "execution_time": round(time.monotonic() - started),
                    "extra_data": {"max_score": total_possible, "notes": notes,
                                   "built_in": {c: str(w) for c, w in built_in.items()},
                                   "chapters": {r[0]: {"passed": r[1], "tests": r[2], "score": r[3],
                                                       "max_score": r[4], "stubs": stubs[r[0]]} for r in rows}},
                    "tests": tests}
    tmp = out_dir / "results.json.tmp"
    tmp.write_text(json.dumps(results_json, indent=2) + "\n")
    tmp.replace(out_dir / "results.json")
    write_junit(out_dir / "junit.xml", tests)

    print(text if not args.quiet else table_text)
    for chapter, _, _, _, possible in rows:
        if possible != 100:
            print(f"  note: chapter {chapter}'s tests state {possible} points, not 100 (rebalance motor::test::points)")
    if not args.quiet:
        print(f"grade: details in {out_dir / 'results.json'} and {out_dir / 'junit.xml'}")
    if submission and not args.keep:
        shutil.rmtree(work, ignore_errors=True)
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
    parser.add_argument("--build", default="build", help="the CMake build folder of this tree (default build)")
    parser.add_argument("--chapter", help="grade this chapter only, e.g. 04")
    parser.add_argument("--timeout", type=int, default=int(os.environ.get("GRADE_TIMEOUT", 120)),
                        help="seconds a test may take (default 120, or GRADE_TIMEOUT)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="tests run at once")
    parser.add_argument("--out", help="where the results go (default BUILD/grade)")
    parser.add_argument("--submission", help="grade this student's tree, each chapter with this tree's code for "
                                             "the other chapters (run from the reference)")
    parser.add_argument("--work", help="the scratch folder of a graded submission (default BUILD/grade/submission)")
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder of a graded submission")
    parser.add_argument("--no-build", action="store_true", help="grade the binaries in BUILD as they are")
    parser.add_argument("--quiet", action="store_true", help="print the table only")
    return grade(parser.parse_args())


if __name__ == "__main__":
    sys.exit(main())
