#!/usr/bin/env python3
"""tools/check_messages.py on made-up suites: which assertions it calls bare, and its exit."""

import pathlib
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import check_messages  # noqa: E402

SUITE = r'''
#include "test_support.hpp"
namespace {
::testing::AssertionResult rows_match(int a) {
    if (a) return ::testing::AssertionFailure() << "row " << a << " differs";
    return ::testing::AssertionSuccess();
}
::testing::AssertionResult quiet(int a) {
    if (a) return ::testing::AssertionFailure();
    return ::testing::AssertionSuccess();
}
}  // namespace
TEST(Made, Up) {
    EXPECT_EQ(1, 2);
    EXPECT_EQ(f(1,
                (2)), 3) << "row 3: x_left 6.50, expected 6.25";
    EXPECT_LE(a, b) << i;
    EXPECT_TRUE(rows_match(1));
    EXPECT_TRUE(rows_match(1) && ok);
    // EXPECT_EQ(commented, out);
    const char* text = "EXPECT_EQ(in, a string);";
    SCOPED_TRACE("case 4");
    ASSERT_GT(n, 0);
    ASSERT_NO_FATAL_FAILURE(helper());
    FAIL() << why;
    ADD_FAILURE() << "";
}
'''


class CheckMessages(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = pathlib.Path(self.tmp.name)
        (root / "tests" / "04_made_up").mkdir(parents=True)
        (root / "tests" / "support").mkdir()
        self.suite = root / "tests" / "04_made_up" / "made_up_test.cpp"
        self.suite.write_text(SUITE)
        self.root = root

    def tearDown(self):
        self.tmp.cleanup()

    def verdicts(self):
        return {line: ok for line, _, _, ok in check_messages.assertions(self.suite)}

    def line_of(self, text):
        return next(i + 1 for i, l in enumerate(SUITE.splitlines()) if text in l)

    def test_bare_and_explained_assertions(self):
        found = self.verdicts()
        bare = {self.line_of(t) for t in ("EXPECT_EQ(1, 2)", "<< i;", "rows_match(1) && ok", "ASSERT_GT(n, 0)",
                                          "AssertionFailure();", 'ADD_FAILURE() << ""')}
        explained = {self.line_of(t) for t in ("EXPECT_EQ(f(1,", "EXPECT_TRUE(rows_match(1));", "FAIL() << why",
                                               "ASSERT_NO_FATAL_FAILURE", 'AssertionFailure() << "row "')}
        self.assertEqual({line for line, ok in found.items() if not ok}, bare)
        self.assertTrue(explained <= {line for line, ok in found.items() if ok})
        # Neither the comment nor the string literal is an assertion.
        self.assertNotIn(self.line_of("commented, out"), found)
        self.assertNotIn(self.line_of("in, a string"), found)

    def test_exit_status_and_file_line(self):
        run = subprocess.run([sys.executable, str(ROOT / "tools" / "check_messages.py"), "--root", str(self.root)],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 1, run.stdout)
        self.assertIn("chapter 04: 11 assertions, 6 without a message (FAILED)", run.stdout)
        self.assertIn(f"tests/04_made_up/made_up_test.cpp:{self.line_of('EXPECT_EQ(1, 2)')}: EXPECT_EQ streams no "
                      "message", run.stdout)
        self.suite.write_text('TEST(A, B) { EXPECT_EQ(1, 1) << "one is one"; }\n')
        run = subprocess.run([sys.executable, str(ROOT / "tools" / "check_messages.py"), "--root", str(self.root),
                              "--chapter", "4"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stdout)


if __name__ == "__main__":
    unittest.main()
