"""Searching a starter copy for its chapter's answers.

A starter copy for chapter NN replaces NN's solution regions with stubs; it must hold no
readable answer elsewhere either: not in another library file, not in a chapter program,
not in a tool. This module finds the statements of chapter NN's regions in the reference
and looks for each of them, line by line, in every text file of the starter copy outside
tests/ and outside the student's own regions.

A statement is one line of a region with its comment and spacing taken away. Only the
lines that compute are searched for: those with arithmetic or a call of a vector or rounding
function (dot, normalize, floor, ...), at least 16 characters long, without a string literal
(a message is no answer) and not the head of a loop. A copy with renamed variables is not
found this way; make_starter.py's LEFT_OUT keeps out the files that hold such copies on
purpose (the fast renderer, the double reference), and this search catches the copy that
is pasted.
"""
import re

from solution_regions import is_marked, regions

# What a statement that computes has: an operator between operands, or a call of the
# functions the course's formulas are made of.
COMPUTES = re.compile(r"[\w)\]] ?[-+*/] ?[\w(]|\b(dot|cross|normalize|safe_normalize|sqrt|pow|floor|ceil|"
                      r"round|inverse|inverseTranspose|transpose|determinant|clamp|min|max|abs|fabs|mix)\(")
NOT_A_FORMULA = ("for (", "while (", "#", "///", "throw ", "case ")
SEARCHED_SUFFIXES = (".cpp", ".hpp", ".h", ".md", ".py", ".sh", ".txt", ".in", ".cmake", ".mjs")


def normalised(line):
    """`line` without its // comment and with its spacing collapsed."""
    return re.sub(r"\s+", " ", re.sub(r"//.*$", "", line)).strip()


def computes(statement):
    """Whether a normalised line is one this search looks for."""
    return (len(statement) >= 16 and '"' not in statement and not statement.startswith(NOT_A_FORMULA)
            and COMPUTES.search(statement) is not None)


def statements(reference, chapter):
    """{statement: "file:line"} of `chapter`'s solution regions in the tree {name: text}."""
    found = {}
    for name, text in sorted(reference.items()):
        if not is_marked(name):
            continue
        lines = text.split("\n")
        for region_chapter, _helpers, begin, end in regions(text, name):
            if region_chapter != chapter:
                continue
            for i in range(begin + 1, end):
                s = normalised(lines[i])
                if computes(s):
                    found.setdefault(s, f"{name}:{i + 1}")
    return found


def answers_in(starter, reference, chapter):
    """Where the starter copy {name: text} holds a statement of `chapter`'s regions of the
    reference {name: text}: ["file:line: statement (the reference's file:line)"]."""
    wanted = statements(reference, chapter)
    hits = []
    for name, text in sorted(starter.items()):
        if name.startswith("tests/") or not name.endswith(SEARCHED_SUFFIXES):
            continue
        lines = text.split("\n")
        own = set()
        if is_marked(name):
            for region_chapter, _helpers, begin, end in regions(text, name):
                if region_chapter == chapter:
                    own.update(range(begin, end + 1))
        for i, line in enumerate(lines):
            s = normalised(line)
            if i not in own and s in wanted:
                hits.append(f"{name}:{i + 1}: {s} (the answer at {wanted[s]})")
    return hits
