#!/usr/bin/env python3
"""Grades the chapters: runs each graded suite, sums its points, writes the results.

Usage: grade.py [--build BUILD] [--chapter NN] [--timeout S] [--jobs N] [--out DIR] [--quiet]

Every test of a graded suite states its worth with motor::test::points(N), which calls
RecordProperty("points", N). Grading has two passes over each suite test-NN:

1. The points table: the suite runs once with MOTOR_POINTS_ONLY=1, where points() records
   the points and stops the test at once, so the table is complete even for a test that
   later crashes or hangs.
2. The run: every test runs in a process of its own (--gtest_filter), JOBS at a time,
   under a time limit, so a crash or a hang costs that test its points and nothing else.
   (Not through CTest: CTest lists the tests of every suite first, and one suite that
   cannot even list its tests would stop all of them.)

It prints one line a chapter (tests passed/total, points earned/possible) and the total,
and writes into OUT (default BUILD/grade):
- results.json: the Gradescope autograder format (top-level score; tests[] with name,
  score, max_score, status, output, visibility);
- junit.xml: the same as JUnit XML (one testsuite a chapter), for CI;
and the failing image tests write their rendered, expected and diff images into
BUILD/grade/failures/Suite.Test/ (test_support.cpp), named in the test's output.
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
import time
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUTPUT_LIMIT = 6000  # characters of a failing test's output kept in results.json


def chapters_in_tree():
    """The chapter numbers, from the chapters/NN_name folders."""
    return sorted(d.name[:2] for d in (ROOT / "chapters").iterdir()
                  if d.is_dir() and re.match(r"\d\d_", d.name))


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


def images_of(build, test_name):
    """The failure images a test wrote (expect_matches_golden: build/grade/failures/)."""
    folder = build / "grade" / "failures" / test_name
    if not folder.is_dir():
        return []
    return sorted(str(p) for p in folder.glob("*.png"))


def grade(args):
    started = time.monotonic()
    build = pathlib.Path(args.build).resolve()
    out_dir = pathlib.Path(args.out).resolve() if args.out else build / "grade"
    chapters = [args.chapter.zfill(2)] if args.chapter else chapters_in_tree()
    out_dir.mkdir(parents=True, exist_ok=True)
    # The images of an earlier run would be read as this run's.
    shutil.rmtree(build / "grade" / "failures", ignore_errors=True)
    scratch = out_dir / "raw"
    scratch.mkdir(exist_ok=True)

    tables = {c: points_table(build, c, args.timeout, scratch) for c in chapters}
    results = run_tests(build, {c: t for c, t in tables.items() if t}, args.timeout, args.jobs, scratch)

    tests, rows, trouble = [], [], False
    for chapter in chapters:
        table = tables[chapter]
        if table is None:
            trouble = True
            tests.append({"name": f"chapter-{chapter} builds", "score": 0, "max_score": 100,
                          "status": "failed", "visibility": "visible",
                          "output": f"{build}/bin/test-{chapter} is missing or does not start: the chapter "
                                    f"does not compile (see cmake --build {build} --target test-{chapter}), "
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
                images = images_of(build, name)
                if images:
                    entry["output"] = "images: " + ", ".join(images) + "\n" + entry["output"]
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
    text = "\n".join(summary)

    # Gradescope's keys only; what it has no key for goes into extra_data.
    results_json = {"score": total_earned, "output": text, "visibility": "visible",
                    "stdout_visibility": "visible",
                    "execution_time": round(time.monotonic() - started),
                    "extra_data": {"max_score": total_possible,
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
    parser.add_argument("--quiet", action="store_true", help="print the table only")
    return grade(parser.parse_args())


if __name__ == "__main__":
    sys.exit(main())
