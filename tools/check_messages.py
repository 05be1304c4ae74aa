#!/usr/bin/env python3
"""Every graded assertion carries a message in the course's words (issue 18, item 2).

Usage: check_messages.py [--chapter NN] [--list]

Reads the graded suites, tests/NN_name/*.cpp and *.hpp (what cmake/Motor.cmake compiles into
test-NN), and the helpers they share, tests/support/. It finds every GoogleTest assertion —
EXPECT_*(...), ASSERT_*(...), ADD_FAILURE(), FAIL(), GTEST_FAIL() — with its parentheses
balanced across lines (comments, string and character literals skipped), and looks at what
follows the closing parenthesis. The rule:

- An assertion must stream a message: `<< ...` right after it. The message must say
  something: it holds a string literal with a word in it, or a name longer than two
  characters (a variable or a call that builds the words, e.g. `<< why` or
  `<< row_text(r)`). `<< i` alone, `<< ""` are bare.
- EXPECT_NO_FATAL_FAILURE / ASSERT_NO_FATAL_FAILURE(helper(...)) need none: the failure a
  student reads first is the helper's own assertion, which this rule checks where it is.
- EXPECT_TRUE / ASSERT_TRUE(check(...)) needs none when `check` returns a
  testing::AssertionResult (declared `::testing::AssertionResult check(` or a lambda
  `-> ::testing::AssertionResult`, in the same file or in tests/support): its failure's words
  are the explanation, and grade.py shows them first ("Actual: false (<the words>)"). The
  check's own `AssertionFailure()` must then stream words: it is held to the rule as an
  assertion is.
- A helper's assertion that streams the message its caller passed in (`<< what`) passes as
  any named message does: the words are at the call site, where a reviewer sees them.
- A SCOPED_TRACE does not stand in for a message. GoogleTest prints the trace after its own
  "Expected equality of these values:" lines, so the first line of the grade summary would
  still be GoogleTest's; and a trace names the case, not what was expected and what was seen.
  Put the case's name into the message instead.

Why the first thing streamed matters: tools/grade.py shows, for each failed test, the lines
the test streamed into its first failed assertion before GoogleTest's expression.

Chapters listed in UNFINISHED are counted and listed but do not fail the check (the suites
are being given their messages chapter by chapter); remove a chapter from it when its
suites are done. Exits 1, naming file:line for each bare assertion, when a chapter outside
UNFINISHED (or tests/support) has one. Plain python3, no build, well under a second.
"""

import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Chapters whose suites still have bare assertions; they are reported, not failed.
UNFINISHED: set[str] = set()

ASSERTION = re.compile(r"\b(EXPECT_[A-Z0-9_]+|ASSERT_[A-Z0-9_]+|ADD_FAILURE|GTEST_FAIL|FAIL|AssertionFailure)\s*\(")
NEEDS_NO_MESSAGE = {"EXPECT_NO_FATAL_FAILURE", "ASSERT_NO_FATAL_FAILURE"}
# Macros of GoogleTest's that take a message but are not assertions of a test's subject.
NOT_ASSERTIONS = {"ASSERT_DEATH_IF_SUPPORTED", "EXPECT_DEATH_IF_SUPPORTED"}


def blank_literals(text):
    """`text` with comments blanked and the insides of string and character literals replaced
    by 'x' (letters kept as letters, so that a message's words can still be seen), line
    breaks kept, so that offsets and line numbers stay those of the file. Returns (code,
    literals): `literals` the list of (start, end, contents) of the string literals."""
    out = list(text)
    literals = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out[i:j] = " " * (j - i)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out[i:j] = [ch if ch == "\n" else " " for ch in text[i:j]]
            i = j
        elif c == "R" and text.startswith('R"', i) and not (i and (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            if m and end >= 0:
                start = i + m.end()
                literals.append((i, end + len(m.group(1)) + 2, text[start:end]))
                out[start:end] = [ch if ch == "\n" else "x" for ch in text[start:end]]
                i = end + len(m.group(1)) + 2
            else:
                i += 1
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            if c == '"':
                literals.append((i, j + 1, text[i + 1:j]))
            out[i + 1:j] = "x" * (j - i - 1)
            i = j + 1
        else:
            i += 1
    return "".join(out), literals


def closing(code, start):
    """The index just past the parenthesis that closes the one at `start`, or None."""
    depth = 0
    for k in range(start, len(code)):
        if code[k] == "(":
            depth += 1
        elif code[k] == ")":
            depth -= 1
            if depth == 0:
                return k + 1
    return None


def message_after(code, text, end, literals):
    """What the assertion ending at `end` streams: the text of its `<< ...` up to the end of
    the statement, or None when it streams nothing."""
    rest = code[end:]
    m = re.match(r"\s*<<", rest)
    if not m:
        return None
    stop = end + m.end()
    depth = 0
    while stop < len(code):
        ch = code[stop]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            if depth == 0:
                break
            depth -= 1
        elif ch == ";" and depth == 0:
            break
        stop += 1
    return text[end + m.end():stop], [lit for s, e, lit in literals if end <= s < stop]


def says_something(message, literals):
    """Whether a streamed message could explain: a literal with a word in it, or a name of
    more than two characters (a variable or a call that builds the words)."""
    if any(re.search(r"[A-Za-z]{2}", lit) for lit in literals):
        return True
    code, _ = blank_literals(message)
    code = re.sub(r'"x*"', " ", code)
    names = re.findall(r"\b[A-Za-z_][A-Za-z0-9_]*\b", code)
    return any(len(name) > 2 and name not in {"std", "endl"} for name in names)


CHECK_DECLARED = re.compile(r"AssertionResult\s+(\w+)\s*\(|\b(\w+)\s*=\s*\[[^\]]*\]\s*\([^)]*\)\s*->\s*"
                            r"(?:::)?testing::AssertionResult")


def checks_declared(code):
    """The names of the functions and lambdas in `code` that return testing::AssertionResult."""
    return {a or b for a, b in CHECK_DECLARED.findall(code)}


def is_check_call(argument, checks):
    """Whether `argument`, an EXPECT_TRUE's, is one call of a check: `name(...)` (or
    `ns::name(...)`) and nothing else."""
    m = re.fullmatch(r"\s*(?:[\w:]+::)?(\w+)\s*(\(.*\))\s*", argument, re.S)
    return bool(m) and m.group(1) in checks and closing(m.group(2), 0) == len(m.group(2))


def assertions(path, shared_checks=frozenset()):
    """[(line, macro, message or None, ok)] for every assertion in the file at `path`;
    `shared_checks` the AssertionResult checks of tests/support."""
    text = path.read_text()
    code, literals = blank_literals(text)
    checks = checks_declared(code) | set(shared_checks)
    found = []
    for m in ASSERTION.finditer(code):
        macro = m.group(1)
        if macro in NOT_ASSERTIONS or re.search(r"#\s*define\s+\w*\s*$", code[:m.start()].rsplit("\n", 1)[-1]):
            continue
        line = code.count("\n", 0, m.start()) + 1
        end = closing(code, m.end() - 1)
        if end is None:
            found.append((line, macro, "unbalanced parentheses", False))
            continue
        if macro in NEEDS_NO_MESSAGE:
            found.append((line, macro, "(the helper's own message)", True))
            continue
        streamed = message_after(code, text, end, literals)
        if streamed is None and macro in ("EXPECT_TRUE", "ASSERT_TRUE") and is_check_call(code[m.end():end - 1], checks):
            found.append((line, macro, "(the check's own words)", True))
        elif streamed is None:
            found.append((line, macro, None, False))
        else:
            message, lits = streamed
            found.append((line, macro, message.strip(), says_something(message, lits)))
    return found


def suites(root, chapter=None):
    """{group: [files]}: each graded suite's files by chapter number, and tests/support."""
    groups = {}
    for folder in sorted((root / "tests").glob("[0-9][0-9]_*")):
        number = folder.name[:2]
        if folder.is_dir() and (chapter is None or number == chapter):
            groups[number] = sorted(p for p in folder.iterdir() if p.suffix in (".cpp", ".hpp"))
    if chapter is None and (root / "tests" / "support").is_dir():
        groups["support"] = sorted(p for p in (root / "tests" / "support").iterdir() if p.suffix in (".cpp", ".hpp"))
    return groups


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--chapter", help="check one chapter's suite (NN)")
    parser.add_argument("--list", action="store_true", help="also list the bare assertions of unfinished chapters")
    parser.add_argument("--root", default=str(ROOT), help=argparse.SUPPRESS)
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    chapter = args.chapter.zfill(2) if args.chapter else None
    groups = suites(root, chapter)
    if chapter and chapter not in groups:
        sys.exit(f"check_messages: no graded suite tests/{chapter}_*/ in {root}")
    support = root / "tests" / "support"
    shared = set()
    for path in sorted(support.glob("*.[hc]pp")) if support.is_dir() else []:
        shared |= checks_declared(blank_literals(path.read_text())[0])
    failed = False
    for group, files in groups.items():
        total, bare = 0, []
        for path in files:
            for line, macro, message, ok in assertions(path, shared):
                total += 1
                if not ok:
                    what = "streams no message" if message is None else f"says nothing: << {message[:60]}"
                    bare.append(f"{path.relative_to(root)}:{line}: {macro} {what}")
        allowed = group in UNFINISHED
        name = f"chapter {group}" if group != "support" else "tests/support"
        state = "ok" if not bare else ("unfinished, not failed" if allowed else "FAILED")
        print(f"{name}: {total} assertions, {len(bare)} without a message ({state})")
        if bare and (not allowed or args.list or chapter):
            print("\n".join(f"  {b}" for b in bare))
        failed |= bool(bare) and not allowed
    if failed:
        print("check_messages: give each assertion above a message in the course's words: what was "
              "expected, what was seen, with the numbers (docs/grading.md, \"Writing a graded test\")")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
