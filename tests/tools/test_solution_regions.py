"""The solution-region tools that starter copies and grading rest on (tools/solution_regions.py),
checked on every marked file of the project: stripping keeps the markers, composing with the
reference puts back exactly the chapters asked for (the reference's file itself when no stub
is left), and a deleted marker is a clear error.

Run: python3 tests/tools/test_solution_regions.py  (CTest: tools.solution_regions)
"""
import pathlib
import sys
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import project_files  # noqa: E402
import solution_regions as sr  # noqa: E402


def marked_texts():
    """{name: text} of every project file that holds at least one region."""
    texts = {}
    for name in project_files.project_files(ROOT):
        if sr.is_marked(name):
            text = (ROOT / name).read_text()
            if sr.regions(text, name):
                texts[name] = text
    return texts


def region_bodies(text, name, chapter):
    lines = text.split("\n")
    return [lines[b + 1:e] for c, _, b, e in sr.regions(text, name) if c == chapter]


class SolutionRegions(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.texts = marked_texts()
        cls.chapters = sorted({r[0] for n, t in cls.texts.items() for r in sr.regions(t, n)})

    def test_every_chapter_has_regions(self):
        self.assertEqual(self.chapters, [f"{c:02d}" for c in range(1, 9)])

    def test_every_marked_file_includes_error_hpp(self):
        # So that stripping adds nothing outside the regions but the pragmas.
        for name, text in self.texts.items():
            self.assertIn('#include "motor/error.hpp"', text.split("\n"), name)

    def test_stripping_keeps_the_markers_and_stubs_the_bodies(self):
        for name, text in self.texts.items():
            for chapter in self.chapters:
                stripped, count = sr.strip(text, [chapter], name)
                before = sr.regions(text, name)
                after = sr.regions(stripped, name)
                self.assertEqual([r[:2] for r in after], [r[:2] for r in before], name)
                self.assertEqual(count, sum(r[0] == chapter for r in before), name)
                for body in region_bodies(stripped, name, chapter):
                    self.assertEqual(len(body), 1, f"{name}: a stripped region holds one line")
                    self.assertTrue("NotImplemented" in body[0] or "helper functions" in body[0], body[0])
                for other in set(self.chapters) - {chapter}:
                    self.assertEqual(region_bodies(stripped, name, other), region_bodies(text, name, other))

    def test_composing_puts_back_every_chapter_but_the_one_graded(self):
        for name, text in self.texts.items():
            for stripped_chapter in self.chapters:
                stripped, count = sr.strip(text, [stripped_chapter], name)
                if not count:
                    continue
                # Graded for another chapter: the reference's file comes back byte for byte
                # (the stubs' pragmas go with the last stub).
                other = next(c for c in self.chapters if c != stripped_chapter)
                self.assertEqual(sr.compose(stripped, text, other, name), text, name)
                # Graded for the stripped chapter itself: the stub stays.
                kept = sr.compose(stripped, text, stripped_chapter, name)
                self.assertEqual(kept, stripped, name)

    def test_every_stub_is_found_with_the_function_it_is_in(self):
        # What the grade summary lists for a chapter not written yet: each stub, the line
        # motor::NotImplemented names, and a function name read off the code above it.
        for name, text in self.texts.items():
            for chapter in self.chapters:
                stripped, _ = sr.strip(text, [chapter], name)
                lines = stripped.split("\n")
                found = sr.stubs(stripped, name)
                bodies = [r for r in sr.regions(text, name) if r[0] == chapter and not r[1]]
                self.assertEqual(len(found), len(bodies), name)
                for c, line, function in found:
                    self.assertEqual(c, chapter)
                    self.assertIn(f'NotImplemented("{chapter}")', lines[line - 1], name)
                    self.assertRegex(function or "", r"^[A-Za-z_][\w:]*$", f"{name}:{line}: no function name")
                self.assertEqual(sr.stubs(text, name), [], name)

    def test_a_deleted_marker_is_named(self):
        name, text = next(iter(self.texts.items()))
        chapter = sr.regions(text, name)[0][0]
        lines = text.split("\n")
        begin = sr.regions(text, name)[0][2]
        end = sr.regions(text, name)[0][3]
        without_region = "\n".join(lines[:begin] + lines[begin + 1:end] + lines[end + 1:])
        other = next(c for c in self.chapters if c != chapter)
        with self.assertRaisesRegex(sr.MarkerError, f"chapter-{chapter} regions in the reference"):
            sr.compose(without_region, text, other, name)
        last_end = sr.regions(text, name)[-1][3]
        with self.assertRaisesRegex(sr.MarkerError, "never ends"):
            sr.regions("\n".join(lines[:last_end] + lines[last_end + 1:]), name)
        if len(sr.regions(text, name)) > 1:
            with self.assertRaisesRegex(sr.MarkerError, "inside the region opened"):
                sr.regions("\n".join(lines[:end] + lines[end + 1:]), name)

    def test_starter_markers_read_like_the_reference(self):
        text = "a\n  // BEGIN YOUR CODE chapter-03\n  x\n  // END YOUR CODE\n  // BEGIN SOLUTION chapter-04 helpers\n// END SOLUTION"
        self.assertEqual(sr.regions(text, "t"), [("03", False, 1, 3), ("04", True, 4, 5)])
        with self.assertRaisesRegex(sr.MarkerError, "malformed"):
            sr.regions("// BEGIN SOLUTION chapter-4", "t")


if __name__ == "__main__":
    unittest.main()
