#!/usr/bin/env python3
"""What the grade summary (tools/grade.py) makes of a failed test: the explanation the test
streamed first, then the values; GLM values as numbers; a failed golden image's one folder;
every stub of a chapter named once.

Usage: test_grade.py SUPPORT_PRINT_TEST (the binary of tests/tools/support_print_test.cpp,
whose DISABLED_ cases fail on purpose and are run here in a process of their own)."""
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import grade  # noqa: E402
import solution_regions  # noqa: E402

BINARY = None  # set from the command line


def run_failing(case, failure_dir):
    """Runs FailingOnPurpose.DISABLED_<case>; (its output, its failure texts)."""
    result = pathlib.Path(failure_dir).parent / f"{case}.json"
    done = subprocess.run([BINARY, "--gtest_also_run_disabled_tests", f"--gtest_filter=FailingOnPurpose.DISABLED_{case}",
                           f"--gtest_output=json:{result}"], capture_output=True, text=True, timeout=60,
                          env={"MOTOR_FAILURE_DIR": str(failure_dir), "PATH": "/usr/bin:/bin"})
    return done.stdout, grade.failures_of(result)


class SplitFailure(unittest.TestCase):
    """Each kind of GoogleTest message, split into what it generated and what the test said."""

    def test_equality_with_an_explanation(self):
        where, values, explanation = grade.split_failure(
            "a.cpp:12\nExpected equality of these values:\n  x_left\n    Which is: 6.5\n  6.25\n"
            "row 3: x_left 6.50, expected 6.25\nis the row's centre y + 1/2?")
        self.assertEqual(where, "a.cpp:12")
        self.assertEqual(values, ["Expected equality of these values:", "  x_left", "    Which is: 6.5", "  6.25"])
        self.assertEqual(explanation, ["row 3: x_left 6.50, expected 6.25", "is the row's centre y + 1/2?"])

    def test_each_generated_form_is_told_from_the_explanation(self):
        forms = {
            "Failed": 1,
            "Expected: (dropped) > (100), actual: 0 vs 100": 1,
            "The difference between a and b is 0.5, which exceeds 0.1, where\na evaluates to 1,\n"
            "b evaluates to 0.5, and\n0.1 evaluates to 0.1.": 4,
            "Value of: covered\n  Actual: false\nExpected: true": 3,
            "Expected: load(path) throws an exception of type motor::Error.\n  Actual: it throws nothing.": 2,
            "Expected: render() doesn't throw an exception.\n  Actual: it throws.": 2,
        }
        for generated, count in forms.items():
            _, values, explanation = grade.split_failure(f"b.cpp:3\n{generated}\nthe test's own words")
            self.assertEqual(len(values), count, generated)
            self.assertEqual(explanation, ["the test's own words"], generated)
            self.assertTrue(grade.is_bare(values[0]), generated)
        self.assertFalse(grade.is_bare("the test's own words"))

    def test_a_checks_own_words_are_its_explanation(self):
        # EXPECT_TRUE on a testing::AssertionResult that says why it is false.
        _, _, explanation = grade.split_failure(
            "d.cpp:7\nValue of: near_wins(test)\n  Actual: false (pixel 0 shows the far square)\nExpected: true")
        self.assertEqual(explanation, ["pixel 0 shows the far square"])

    def test_values_read_as_one_line(self):
        _, values, _ = grade.split_failure("e.cpp:1\nExpected equality of these values:\n  b.x_left[1]\n"
                                           "    Which is: 299.75\n  299.5f\n    Which is: 299.5\nrow 1")
        self.assertEqual(grade.values_line(values), "values: b.x_left[1] = 299.75 vs 299.5f = 299.5")
        self.assertTrue(grade.is_bare(grade.values_line(values)))

    def test_paths_are_the_projects_own(self):
        headline, text = grade.explain(["/tmp/x/work/src/tests/04_a/t.cpp:3\nFailed\nrow 3"],
                                       "/tmp/x/work/src/tests/04_a/t.cpp:3: Failure", "", [pathlib.Path("/tmp/x/work/src")])
        self.assertEqual(headline, ["row 3"])
        self.assertNotIn("/tmp/x", text)
        self.assertIn("tests/04_a/t.cpp:3", text)

    def test_an_unwritten_stub_is_its_own_explanation(self):
        _, values, explanation = grade.split_failure(
            'unknown file\nC++ exception with description "chapter 04 is not implemented yet: write walk_edge() '
            '(common/course/src/raster.cpp:39)" thrown in the test body.')
        self.assertEqual(values, [])
        self.assertEqual(explanation, ["chapter 04 is not implemented yet: write walk_edge() "
                                       "(common/course/src/raster.cpp:39)"])
        _, _, thrown = grade.split_failure(
            'f.cpp:9\nExpected: motor::look_at_frame(e, t, y) doesn\'t throw an exception.\n  Actual: it throws '
            'motor::NotImplemented with description "chapter 02 is not implemented yet: write look_at_frame() '
            '(common/course/src/camera.cpp:48)".')
        self.assertEqual(thrown, ["chapter 02 is not implemented yet: write look_at_frame() "
                                  "(common/course/src/camera.cpp:48)"])
        _, _, other = grade.split_failure('unknown file\nC++ exception with description "bad" thrown in the test body.')
        self.assertEqual(other, ["the test stopped at an exception: bad"])

    def test_the_summary_reads_the_explanation_first(self):
        failure = "c.cpp:1\nExpected: (err) <= (0.001), actual: 0.0337 vs 0.001\nrow 3 is a quarter pixel right"
        headline, text = grade.explain([failure, failure], "the whole output", "")
        self.assertEqual(headline[0], "row 3 is a quarter pixel right")
        self.assertEqual(headline[1], "values: Expected: (err) <= (0.001), actual: 0.0337 vs 0.001")
        self.assertIn("1 more failed assertion", headline[2])
        self.assertTrue(text.startswith("row 3 is a quarter pixel right\n"))
        self.assertIn("the whole output", text)


class FailingSuite(unittest.TestCase):
    """The failing cases of support-print-test, read as grade.py reads a graded suite."""

    def test_a_failed_vec3_comparison_prints_numbers(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, failures = run_failing("Vec3Comparison", pathlib.Path(tmp) / "failures")
        self.assertIn("Which is: vec3(0.25, NaN, 1)", out)
        self.assertIn("Which is: vec3(0.25, 0.5, 1)", out)
        self.assertNotIn("-byte object", out)
        headline, _ = grade.explain(failures, out, "")
        self.assertEqual(headline[0], "the normal at pixel (3, 4) is not a number: normalised a zero vector?")
        self.assertEqual(headline[1], "second line of the explanation")
        self.assertIn("vec3(0.25, NaN, 1)", headline[2])

    def test_a_failure_with_nothing_streamed_is_seen_as_bare(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, failures = run_failing("NothingExplained", pathlib.Path(tmp) / "failures")
        headline, _ = grade.explain(failures, out, "")
        self.assertTrue(headline[0].startswith("values: Expected: (2.5) <= (1.0)"))
        _, values, explanation = grade.split_failure(failures[0])
        self.assertEqual(explanation, [])
        self.assertTrue(grade.is_bare(values[0]))

    def test_a_golden_image_failure_writes_one_folder_and_says_why_first(self):
        with tempfile.TemporaryDirectory() as tmp:
            failure_dir = pathlib.Path(tmp) / "failures" / "chapter-99"
            out, failures = run_failing("GoldenImage", failure_dir)
            folder = failure_dir / "FailingOnPurpose.DISABLED_GoldenImage"
            pngs = sorted(p.name for p in pathlib.Path(tmp).rglob("*.png"))
            self.assertEqual(pngs, sorted(f"01_obj_loading_bunny_wireframe.{k}.png"
                                          for k in ("rendered", "expected", "diff")))
            self.assertEqual(sorted(p.parent for p in pathlib.Path(tmp).rglob("*.png"))[0], folder)
            self.assertEqual(grade.images_of(pathlib.Path(tmp) / "failures", "99",
                                             "FailingOnPurpose.DISABLED_GoldenImage"), folder)
            headline, _ = grade.explain(failures, out, "")
            self.assertTrue(headline[0].startswith("01_obj_loading_bunny_wireframe: rmse "), headline[0])
            self.assertEqual([l for l in headline if str(folder) in l],
                             [l for l in headline if l.startswith("images: ")])
            self.assertEqual(len([l for l in headline if l.startswith("images: ")]), 1)


class StubsNamed(unittest.TestCase):
    """A chapter's stubs, every one, with file and line, once at the top of its summary."""

    REFERENCE = ("#include \"motor/error.hpp\"\n"
                 "void walk_edge(int a,\n"
                 "               int b) {\n"
                 "    // BEGIN SOLUTION chapter-04\n"
                 "    a += b;\n"
                 "    // END SOLUTION\n"
                 "}\n"
                 "void Framebuffer::clear(int c) {\n"
                 "    // BEGIN SOLUTION chapter-04\n"
                 "    c = 0;\n"
                 "    // END SOLUTION\n"
                 "}\n"
                 "// BEGIN SOLUTION chapter-04 helpers\n"
                 "// END SOLUTION\n"
                 "int other(int d) {\n"
                 "    // BEGIN SOLUTION chapter-05\n"
                 "    return d;\n"
                 "    // END SOLUTION\n"
                 "}\n")

    def test_every_stub_of_the_chapter_with_its_line_and_function(self):
        starter = solution_regions.strip(self.REFERENCE, ["04", "05"], "common/course/src/raster.cpp")[0]
        stubs = grade.stubs_left({"common/course/src/raster.cpp": starter}, "04")
        lines = starter.split("\n")
        self.assertEqual(len(stubs), 2)  # the helpers region is no stub
        for stub, function in zip(stubs, ("walk_edge", "Framebuffer::clear")):
            name, line = stub.split(" ")[0].rsplit(":", 1)
            self.assertEqual(name, "common/course/src/raster.cpp")
            self.assertIn('throw motor::NotImplemented("04")', lines[int(line) - 1])
            self.assertTrue(stub.endswith(f" {function}()"), stub)
        written = solution_regions.strip(self.REFERENCE, ["05"], "common/course/src/raster.cpp")[0]
        self.assertEqual(grade.stubs_left({"common/course/src/raster.cpp": written}, "04"), [])

    def test_the_chapter_section_names_them_once_and_groups_the_tests_that_stop_there(self):
        stubs = ["common/course/src/raster.cpp:5 walk_edge()", "common/course/src/framebuffer.cpp:9 clear()"]
        stopped = [({"name": f"chapter-04 Suite.T{i}", "max_score": 4},
                    ["chapter 04 is not implemented yet: write walk_edge() (common/course/src/raster.cpp:5)"], None)
                   for i in range(3)]
        real = ({"name": "chapter-04 Suite.Real", "max_score": 5}, ["row 3 is off", "values: Expected: ..."], None)
        text = "\n".join(grade.chapter_section("04", stubs, [], stopped + [real]))
        for s in stubs:
            self.assertEqual(text.count(s), 1)
        self.assertIn("3 tests stop at a stub (listed above): Suite.T0, Suite.T1, Suite.T2", text)
        many = [({"name": f"chapter-04 Suite.LongTestName{i}", "max_score": 4}, stopped[0][1], None) for i in range(30)]
        long_text = "\n".join(grade.chapter_section("04", stubs, [], many))
        for i in range(30):  # every test that stops is named, on lines a terminal can show
            self.assertIn(f"Suite.LongTestName{i}", long_text)
        self.assertLessEqual(max(len(l) for l in long_text.splitlines()), 110)
        self.assertIn("failed: chapter-04 Suite.Real (5 points): row 3 is off", text)
        self.assertNotIn("failed: chapter-04 Suite.T0", text)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_grade.py SUPPORT_PRINT_TEST")
    BINARY = sys.argv.pop(1)
    unittest.main()
