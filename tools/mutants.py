#!/usr/bin/env python3
"""The mutants: classic student mistakes applied one at a time to the solution, each of which
a graded suite must catch.

Usage: mutants.py check                 the catalogue applies and covers every region (no build)
       mutants.py run [--chapter NN] [--only NAME] [--pictures] [--work DIR] [--jobs N] [--timeout S]
       mutants.py pictures                make mistakes: the mutants' pictures, unless out/ has this tree's
       mutants.py list [--chapter NN]

The catalogue is tests/mutants/chapter-NN.toml, one [[mutant]] table a mistake:

    [[mutant]]
    name = "walk-edge-from-the-bottom"           # unique in the catalogue
    says = "walk_edge starts from the lower vertex"  # what a student would recognise
    file = "common/course/src/raster.cpp"
    find = '''if (b.y < a.y) std::swap(a, b);'''    # exactly once in the file, inside a
    replace = '''if (b.y > a.y) std::swap(a, b);'''  #   solution region of chapter NN
    fails = ["EdgeBuffer.KnownTriangleMatchesHandComputedRows"]  # must fail (at least one)
    # equivalent = "why no output the course observes changes"  (then it does not count)
    # picture = { name = "walk_from_the_bottom", image = "bunny_flat.png" }  (optional;
    #   also program = "NN", the chapter program that draws it, and args = [...])

`run` copies the project into a scratch tree (WORK/src, only what changed since the last
run, so that its build WORK/build stays incremental), checks that every chapter's suite
passes there, then for each mutant: writes the mutated file, builds test-NN and chapter-NN,
runs the tests it names (and, unless they all fail, the whole of test-NN, to say what did),
and writes the file back. A mutant is caught when every test it names fails and the suite
loses points by it in make grade's terms (a test worth points fails, crashes or hangs). One
line a mutant, then `mutants: caught X of Y`. Exits 1 when a mutant survives, a named test
passes, a mutant does not compile, or the catalogue does not apply.

A mutant with a picture is what the student would see: its chapter program (or `program`),
built with the mistake, is run with `args` and `--out`, and out/chapter-NN/mistake_NAME.png
puts its `image` beside the same program's image without the mistake. A run that draws every
picture records the tree it drew them from (out/mistakes.stamp), so that `pictures` (make
mistakes, make report) redraws nothing while the tree is unchanged.
"""
import argparse
import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import project_files  # noqa: E402
import solution_regions  # noqa: E402
from progress import Progress  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
CATALOGUE = ROOT / "tests" / "mutants"
KEYS = {"name", "says", "file", "find", "replace", "fails", "equivalent", "picture"}
PICTURE_KEYS = {"name", "program", "args", "image"}
MINIMUM = 80  # the catalogue's promised size (docs/grading.md)


class CatalogueError(Exception):
    pass


def load(chapter=None):
    """The mutants, in catalogue order: dicts with the keys above and `chapter`."""
    mutants, names = [], set()
    for path in sorted(CATALOGUE.glob("chapter-*.toml")):
        ch = path.stem.split("-")[1]
        if chapter and ch != chapter:
            continue
        try:
            tables = tomllib.loads(path.read_text()).get("mutant", [])
        except tomllib.TOMLDecodeError as e:
            raise CatalogueError(f"{path.relative_to(ROOT)}: {e}")
        for i, m in enumerate(tables):
            where = f"{path.relative_to(ROOT)}: mutant {i + 1}"
            missing = {"name", "says", "file", "find", "replace"} - m.keys()
            if missing:
                raise CatalogueError(f"{where}: missing {', '.join(sorted(missing))}")
            if m.keys() - KEYS:
                raise CatalogueError(f"{where}: unknown key {', '.join(sorted(m.keys() - KEYS))}")
            if m["name"] in names:
                raise CatalogueError(f"{where}: the name {m['name']} is taken")
            if not m.get("fails") and "equivalent" not in m:
                raise CatalogueError(f"{where} ({m['name']}): name the tests that must fail (fails = [...])")
            if "picture" in m and (not isinstance(m["picture"], dict) or {"name", "image"} - m["picture"].keys()
                                   or m["picture"].keys() - PICTURE_KEYS):
                raise CatalogueError(f"{where} ({m['name']}): picture = {{ name = ..., image = ... }}, "
                                     "optionally program = \"NN\" and args = [...]")
            names.add(m["name"])
            mutants.append(dict(m, chapter=ch, fails=m.get("fails", [])))
    return mutants


def region_lines(name, text):
    """[(chapter, first body line, last body line)] of a file's solution regions (0-based)."""
    return [(ch, b + 1, e - 1) for ch, _, b, e in solution_regions.regions(text, name)]


def locate(m, text):
    """The first body line (0-based) of the region that holds the mutant's `find` in `text`;
    raises when the find is not there once, or not inside a region of its chapter."""
    at = text.find(m["find"])
    if at < 0:
        raise CatalogueError(f"{m['name']}: {m['file']} does not contain its find text")
    if text.find(m["find"], at + 1) >= 0:
        raise CatalogueError(f"{m['name']}: its find text is in {m['file']} more than once (make it longer)")
    if m["find"] == m["replace"]:
        raise CatalogueError(f"{m['name']}: find and replace are the same")
    first = text.count("\n", 0, at)
    last = first + m["find"].count("\n")
    for ch, b, e in region_lines(m["file"], text):
        if ch == m["chapter"] and b <= first and last <= e:
            return b
    raise CatalogueError(f"{m['name']}: {m['file']}:{first + 1} is not inside a chapter-{m['chapter']} solution region")


def declared_tests(chapter):
    """The 'Suite.Name' of every TEST/TEST_F in tests/NN_*/ (parameterised ones as Suite.Name)."""
    names = set()
    for folder in (ROOT / "tests").glob(f"{chapter}_*"):
        for path in folder.glob("*.cpp"):
            for suite, name in re.findall(r"^TEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\)", path.read_text(), re.M):
                names.add(f"{suite}.{name}")
    return names


def check(mutants):
    """Problems of the catalogue as a whole: each mutant applies where it should and names
    tests that exist, and every solution region has a mutant."""
    problems, covered = [], set()
    tests = {}
    for m in mutants:
        try:
            covered.add((m["file"], locate(m, (ROOT / m["file"]).read_text())))
        except (CatalogueError, OSError) as e:
            problems.append(str(e))
        known = tests.setdefault(m["chapter"], declared_tests(m["chapter"]))
        for t in m["fails"]:
            if t not in known:
                problems.append(f"{m['name']}: no test {t} in tests/{m['chapter']}_*/")
    for name in project_files.project_files(ROOT):
        if not solution_regions.is_marked(name):
            continue
        text = (ROOT / name).read_text()
        for ch, b, _ in region_lines(name, text):
            if (name, b) not in covered:
                problems.append(f"{name}:{b}: the chapter-{ch} region here has no mutant")
    counted = sum(1 for m in mutants if "equivalent" not in m)
    if counted < MINIMUM:
        problems.append(f"the catalogue has {counted} mutants that count; it promises at least {MINIMUM}")
    return problems


def run(cmd, log, cwd=None, timeout=None, env=None):
    """Runs `cmd` with its output in the file `log`; its exit code."""
    with open(log, "w") as out:
        return subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=cwd, timeout=timeout,
                              env=env).returncode


# Left out of the scratch tree, as a starter copy leaves it out: the fast renderer, whose
# big source every mutant in a course header would recompile. The chapters' suites test the
# course, and grade a student's copy without it too.
SCRATCH_LEAVES_OUT = ("common/fast/",)


def prepare(work):
    """The scratch tree WORK/src (this tree's files but SCRATCH_LEAVES_OUT) and its build,
    configured."""
    src, build = work / "src", work / "build"
    names = [n for n in project_files.project_files(ROOT) if not n.startswith(SCRATCH_LEAVES_OUT)]
    project_files.sync_tree(src, project_files.read_tree(ROOT, names))
    if not (build / "CMakeCache.txt").exists():
        build.mkdir(parents=True, exist_ok=True)
        # Release as make grade builds it, but -O1: a mutant in a header recompiles a score
        # of files, and -O1 compiles them in two thirds of the time (the sanitizer build
        # shows the suites pass at -O1).
        cmd = ["cmake", "-S", str(src), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
               "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"]
        if shutil.which("ccache"):  # a mutant's file written back compiles from the cache
            cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        if run(cmd, work / "configure.log") != 0:
            sys.exit(f"mutants: cmake cannot configure the scratch tree (see {work / 'configure.log'})")
    return src, build


def build_chapter(build, chapter, jobs, log, also=()):
    """Builds test-NN and chapter-NN (and the programs `also` names); whether it built."""
    # Paths relative to the scratch folder in ccache's keys, so that a new clone (CI's) finds
    # what the last one compiled.
    env = dict(os.environ, CCACHE_BASEDIR=str(build.parent))
    targets = [f"test-{chapter}", f"chapter-{chapter}", *(f"chapter-{c}" for c in also if c != chapter)]
    return run(["cmake", "--build", str(build), "-j", str(jobs), "--target", *targets], log, env=env) == 0


def suite_result(build, chapter, timeout, work, only=None):
    """Runs test-NN once: ({'Suite.Test': points} of the tests that failed, how it ended).
    None for the failures when the run crashed or hung (no complete result file)."""
    out = work / f"result-{chapter}.json"
    out.unlink(missing_ok=True)
    cmd = [str(build / "bin" / f"test-{chapter}"), f"--gtest_output=json:{out}"]
    if only:
        cmd.append("--gtest_filter=" + ":".join(only))
    try:
        code = run(cmd, work / f"run-{chapter}.log", cwd=build, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "hangs"
    if not out.exists():
        return None, "crashes" if code != 0 else "writes no result"
    failed = {}
    for suite in json.loads(out.read_text())["testsuites"]:
        for test in suite["testsuite"]:
            if test.get("failures"):
                failed[f"{suite['name']}.{test['name']}"] = int(test.get("points", 0))
    return failed, "exit code %d" % code


def points_table(build, chapter, work):
    """{'Suite.Test': points} of test-NN (MOTOR_POINTS_ONLY=1 stops each test at its points)."""
    out = work / f"points-{chapter}.json"
    out.unlink(missing_ok=True)
    env = dict(os.environ, MOTOR_POINTS_ONLY="1")
    subprocess.run([str(build / "bin" / f"test-{chapter}"), f"--gtest_output=json:{out}"], env=env, cwd=build,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
    return {f"{s['name']}.{t['name']}": int(t.get("points", 0))
            for s in json.loads(out.read_text())["testsuites"] for t in s["testsuite"]}


def is_test(full, name):
    """Whether gtest's full name ('Suite.Test', or 'Prefix/Suite.Test/3' for a parameterised
    test) is the catalogue's 'Suite.Test'."""
    return re.fullmatch(r"(\w+/)?" + re.escape(name) + r"(/\w+)?", full) is not None


def named_failures(build, chapter, names, timeout, work):
    """Which of `names` fail (or crash, or hang) when each runs in a process of its own."""
    failing = set()
    for name in names:
        failed, _ = suite_result(build, chapter, timeout, work, only=named_filter([name]))
        if failed is None or failed:
            failing.add(name)
    return failing


def picture_spec(m):
    """The mutant's picture: {name, program (chapter NN), args, image}."""
    spec = dict(m["picture"])
    spec.setdefault("program", m["chapter"])
    spec.setdefault("args", [])
    return spec


def run_program(build, spec, out):
    """Runs chapter-NN with the picture's arguments into the folder `out`; the path of the
    image it wrote, or None."""
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    cmd = [str(build / "bin" / f"chapter-{spec['program']}"), *spec["args"], "--out", str(out)]
    try:
        code = run(cmd, out.parent / "program.log", cwd=build, timeout=120)
    except subprocess.TimeoutExpired:
        return None
    image = out / spec["image"]
    return image if code == 0 and image.exists() else None


def draw_picture(m, build, work, right_way):
    """Writes out/chapter-NN/mistake_NAME.png: the chapter program's picture without the
    mistake (left) and with it (right), 8 grey pixels apart. None, or why it could not."""
    spec = picture_spec(m)
    right = right_way[(spec["program"], tuple(spec["args"]), spec["image"])]
    mistaken = run_program(build, spec, work / "pictures" / "mistaken")
    if mistaken is None:
        log = (work / "pictures" / "program.log").read_text(errors="replace").strip().splitlines()
        return f"chapter-{spec['program']} with this mistake writes no {spec['image']}: {log[-1] if log else 'no output'}"
    dest = ROOT / "out" / f"chapter-{m['chapter']}" / f"mistake_{spec['name']}.png"
    dest.parent.mkdir(parents=True, exist_ok=True)
    # Each picture gets 8 grey columns on its left; the first picture's are cut off again.
    done = subprocess.run(["convert", str(right), str(mistaken), "-background", "#404040", "-splice", "8x0",
                           "+append", "-chop", "8x0", str(dest)], capture_output=True, text=True)
    if done.returncode != 0:
        return f"ImageMagick cannot put the pictures side by side: {done.stderr.strip()[:200]}"
    return None


def named_filter(names):
    """A gtest filter for the catalogue's 'Suite.Test' names, parameterised ones included."""
    return [p for n in names for p in (n, f"*/{n}/*", f"{n}/*")]


def verdict(m, build, timeout, work, points):
    """(caught, what happened) for a built mutant. Its named tests run first, on their own:
    when they all fail, that is the verdict (a second or two, where the whole suite takes
    several). Otherwise, and for a mutant marked equivalent, the whole suite runs, and the
    line names what failed."""
    if m["fails"]:
        failed, how = suite_result(build, m["chapter"], timeout, work, only=named_filter(m["fails"]))
        fails = (named_failures(build, m["chapter"], m["fails"], timeout, work) if failed is None
                 else {n for n in m["fails"] if any(is_test(t, n) for t in failed)})
        lost = sum(points.get(n, 0) for n in fails)
        if len(fails) == len(m["fails"]) and lost > 0:
            crash = "" if failed is not None else f" (the suite {how})"
            return True, f"{', '.join(m['fails'])} fail{crash}, -{lost} points"
    failed, how = suite_result(build, m["chapter"], timeout, work)
    if failed is None:  # a crash or a hang: the suite loses points, but not by the named tests
        return not m["fails"], f"the suite {how}" + (f", but {', '.join(m['fails'])} pass on their own" if m["fails"] else "")
    lost = sum(failed.values())
    missed = [n for n in m["fails"] if not any(is_test(t, n) for t in failed)]
    summary = f"{len(failed)} tests fail, -{lost} points"
    if missed:
        summary += f"; but {', '.join(missed)} passed"
    if failed:
        shown = sorted(failed)[:6]
        summary += " (" + ", ".join(shown) + (", ..." if len(failed) > 6 else "") + ")"
    return lost > 0 and not missed, summary


def try_mutant(m, src, build, jobs, timeout, work, points, right_way):
    """(caught, line) for one mutant, the scratch tree left as it was; `points` is the
    chapter's points table (what a crash or hang costs the tests it takes down); draws the
    mutant's picture when it has one."""
    path = src / m["file"]
    original = path.read_bytes()
    mutated = original.decode().replace(m["find"], m["replace"], 1)
    path.write_text(mutated)
    try:
        began = time.monotonic()
        also = [picture_spec(m)["program"]] if "picture" in m else []
        if not build_chapter(build, m["chapter"], jobs, work / "build.log", also):
            errors = [l for l in (work / "build.log").read_text(errors="replace").splitlines() if "error" in l][:2]
            return None, "does not compile: " + " | ".join(errors)
        built = time.monotonic()
        caught, summary = verdict(m, build, timeout, work, points)
        timing = f" [build {built - began:.0f} s, suite {time.monotonic() - built:.0f} s]"
        if "picture" in m:
            problem = draw_picture(m, build, work, right_way)
            if problem:
                return None, problem
            summary += f"; drew out/chapter-{m['chapter']}/mistake_{picture_spec(m)['name']}.png"
        return caught, summary + timing
    finally:
        path.write_bytes(original)  # a new mtime: the next build compiles it back (from ccache)


def command_run(args):
    """mutants.py run: every mutant (or those asked for), one line each; 1 when one survives."""
    mutants = load(args.chapter)
    if args.only:
        mutants = [m for m in mutants if m["name"] in args.only]
        if not mutants:
            sys.exit(f"mutants: no mutant named {', '.join(args.only)} (mutants.py list)")
    if args.pictures:
        mutants = [m for m in mutants if "picture" in m]
    problems = check(load())  # a misspelt test name would otherwise read as a survivor
    if problems:
        print("\n".join("mutants: " + p for p in problems))
        return 1
    digest = tree_digest()  # before the run: the tree the pictures are drawn from
    work = pathlib.Path(args.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    chapters = sorted({m["chapter"] for m in mutants} | {picture_spec(m)["program"] for m in mutants if "picture" in m})
    start = time.monotonic()
    src, build = prepare(work)
    points = {}
    for ch in chapters:
        print(f"mutants: building chapter {ch}'s suite in {build}", flush=True)
        if not build_chapter(build, ch, args.jobs, work / f"build-{ch}.log"):
            sys.exit(f"mutants: test-{ch} does not build without a mutant (see {work / f'build-{ch}.log'})")
        failed, how = suite_result(build, ch, args.timeout, work)
        if failed is None or failed:
            sys.exit(f"mutants: chapter {ch}'s suite fails without a mutant ({how}: {sorted(failed or [])[:3]}); "
                     "fix that first")
        points[ch] = points_table(build, ch, work)
    right_way = {}  # the unmutated program's picture, by (program, args, image)
    for m in mutants:
        if "picture" in m:
            spec = picture_spec(m)
            key = (spec["program"], tuple(spec["args"]), spec["image"])
            if key not in right_way:
                right_way[key] = run_program(build, spec, work / "pictures" / f"right-{len(right_way)}")
                if right_way[key] is None:
                    sys.exit(f"mutants: chapter-{spec['program']} {' '.join(spec['args'])} does not write {spec['image']} "
                             f"without a mutant (see {work / 'program.log'})")
    print(f"mutants: {len(mutants)} mutants over chapters {', '.join(chapters)} "
          f"(set up in {time.monotonic() - start:.0f} s)", flush=True)
    counted = caught = 0
    survivors, broken = [], []
    per_chapter = {}
    progress = Progress(len(mutants))
    for m in mutants:
        progress.start(f"mutants: {m['chapter']} {m['name']}: building and running chapter {m['chapter']}'s suite")
        result, line = try_mutant(m, src, build, args.jobs, args.timeout, work, points[m["chapter"]], right_way)
        equivalent = "equivalent" in m
        if result is None:
            verdict = "BROKEN"
            broken.append(m["name"])
        elif equivalent:
            verdict = "equivalent" if not result else "CAUGHT-BUT-MARKED-EQUIVALENT"
            if result:
                broken.append(m["name"])
            line = m["equivalent"] if not result else line
        else:
            counted += 1
            caught += bool(result)
            verdict = "caught" if result else "SURVIVED"
            if not result:
                survivors.append(m["name"])
            tally = per_chapter.setdefault(m["chapter"], [0, 0])
            tally[0] += bool(result)
            tally[1] += 1
        progress.done(f"{verdict:8} {m['chapter']} {m['name']}: {m['says']} -- {line}")
    print("mutants: per chapter: " + ", ".join(f"{ch} {c}/{n}" for ch, (c, n) in sorted(per_chapter.items())))
    if survivors:
        print("mutants: survived: " + ", ".join(survivors))
    if broken:
        print("mutants: catalogue entries to fix (do not compile, or marked equivalent but caught): "
              + ", ".join(broken))
    pictures = [m for m in mutants if "picture" in m]
    if pictures and not broken and not args.chapter and not args.only:
        STAMP.parent.mkdir(parents=True, exist_ok=True)
        STAMP.write_text(digest + "\n")  # every picture of this tree is drawn
    print(f"mutants: caught {caught} of {counted} ({time.monotonic() - start:.0f} s)")
    return 1 if survivors or broken else 0


STAMP = ROOT / "out" / "mistakes.stamp"  # the tree whose pictures out/ holds


def tree_digest():
    """A digest of the project's files (names and bytes): the pictures' source."""
    digest = hashlib.sha256()
    for name in project_files.project_files(ROOT):
        digest.update(name.encode() + b"\0" + (ROOT / name).read_bytes() + b"\0")
    return digest.hexdigest()


def command_pictures(args):
    """make mistakes: the pictures of the mutants that have one, unless out/ already holds
    those of this very tree (make mutants draws them too)."""
    digest = tree_digest()
    if STAMP.exists() and STAMP.read_text().strip() == digest:
        print("mistakes: the pictures in out/chapter-NN/ are this tree's (drawn by the last make mutants)")
        return 0
    args.pictures, args.chapter, args.only = True, None, None
    return command_run(args)


def command_check(_args):
    """mutants.py check: the catalogue applies (no build)."""
    try:
        problems = check(load())
    except CatalogueError as e:
        problems = [str(e)]
    for p in problems:
        print("mutants: " + p)
    if not problems:
        mutants = load()
        print(f"mutants: the catalogue applies: {len(mutants)} mutants, every solution region has one")
    return 1 if problems else 0


def command_list(args):
    """mutants.py list: one line a mutant."""
    for m in load(args.chapter):
        mark = " (equivalent)" if "equivalent" in m else ""
        print(f"{m['chapter']} {m['name']}{mark}: {m['says']}")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("check").set_defaults(fn=command_check)
    p = sub.add_parser("list")
    p.add_argument("--chapter")
    p.set_defaults(fn=command_list)
    for name, fn in (("run", command_run), ("pictures", command_pictures)):
        p = sub.add_parser(name)
        p.add_argument("--chapter")
        p.add_argument("--only", nargs="+")
        p.add_argument("--work", default=str(ROOT / "build" / "mutants"))
        p.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
        p.add_argument("--timeout", type=float, default=120.0)
        p.add_argument("--pictures", action="store_true",
                       help="only the mutants that have a picture (make mistakes): each is still checked as caught")
        p.set_defaults(fn=fn)
    args = parser.parse_args()
    try:
        return args.fn(args)
    except CatalogueError as e:
        print(f"mutants: {e}")
        return 1


if __name__ == "__main__":
    sys.exit(main())
