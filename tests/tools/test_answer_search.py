"""The search for a chapter's answers in its starter copy (tools/answer_search.py) finds a
statement of a solution region pasted elsewhere, and only where a student could read it.

Run: python3 tests/tools/test_answer_search.py  (CTest: tools.answer_search)
"""
import pathlib
import sys
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import answer_search  # noqa: E402
import make_starter  # noqa: E402
import solution_regions  # noqa: E402

REFERENCE = {
    "common/course/src/shading.cpp": "\n".join([
        '#include "motor/error.hpp"',
        "float specular(float n_dot_l) {",
        "    // BEGIN SOLUTION chapter-06",
        "    const float cosine = 2.0f * n_dot_l * n_dot_l - 1.0f;  // the mirror direction",
        '    if (cosine < 0.0f) throw Error("", "negative cosine of " + name);',
        "    for (int k = 0; k < 3; ++k)",
        "    return std::pow(cosine, 32.0f);",
        "    // END SOLUTION",
        "}",
    ]),
}
PASTED = "    const float   cosine = 2.0f * n_dot_l * n_dot_l - 1.0f;   // copied\n"


def starter_with(extra):
    starter = {n: solution_regions.strip(t, ["06"], n)[0] for n, t in REFERENCE.items()}
    starter.update(extra)
    return starter


class AnswerSearch(unittest.TestCase):
    def test_a_pasted_formula_is_found_with_its_place(self):
        hits = answer_search.answers_in(starter_with({"chapters/06_phong_gouraud/main.cpp": "x\n" + PASTED}),
                                        REFERENCE, "06")
        self.assertEqual(len(hits), 1, hits)
        self.assertTrue(hits[0].startswith("chapters/06_phong_gouraud/main.cpp:2: const float cosine"), hits)
        self.assertIn("common/course/src/shading.cpp:4", hits[0])

    def test_a_formula_in_a_markdown_code_block_is_found(self):
        hits = answer_search.answers_in(starter_with({"docs/hint.md": "```cpp\n" + PASTED + "```\n"}),
                                        REFERENCE, "06")
        self.assertEqual(len(hits), 1, hits)

    def test_the_stubbed_copy_itself_holds_no_answer(self):
        self.assertEqual(answer_search.answers_in(starter_with({}), REFERENCE, "06"), [])

    def test_tests_messages_and_loop_heads_are_not_answers(self):
        extra = {"tests/06_phong_gouraud/t.cpp": PASTED,
                 "common/course/src/other.cpp": '    if (cosine < 0.0f) throw Error("", "negative cosine of " + name);\n'
                                                "    for (int k = 0; k < 3; ++k)\n"}
        self.assertEqual(answer_search.answers_in(starter_with(extra), REFERENCE, "06"), [])

    def test_another_chapters_search_ignores_it(self):
        extra = {"chapters/06_phong_gouraud/main.cpp": PASTED}
        self.assertEqual(answer_search.answers_in(starter_with(extra), REFERENCE, "04"), [])

    def test_the_starter_leaves_out_the_renderers_that_hold_answers(self):
        for name in ("common/fast/src/fast_render.cpp", "common/measure/src/reference.cpp", "tools/mutants.py",
                     "tests/mutants/chapter-04.toml", "tests/fast/fast_helpers.hpp"):
            self.assertTrue(make_starter.left_out(name), name)
        for name in ("common/measure/src/metrics.cpp", "common/course/src/shading.cpp", "tools/grade.py",
                     "tests/06_phong_gouraud/render_test.cpp", "common/fastidious.cpp"):
            self.assertFalse(make_starter.left_out(name), name)


if __name__ == "__main__":
    unittest.main()
