"""The solution regions of the reference code: finding, stripping and composing them.

The reference implementation marks each chapter's solution regions:

    glm::mat4 world_to_camera(const CameraFrame& frame) {
        // BEGIN SOLUTION chapter-02
        ... the body ...
        // END SOLUTION
    }

A starter copy (make_starter.py) keeps the two marker lines, renamed for the student, and
puts a stub between them:

    glm::mat4 world_to_camera(const CameraFrame& frame) {
        // BEGIN YOUR CODE chapter-02
        throw motor::NotImplemented("02");  // chapter 02: write this
        // END YOUR CODE
    }

A region whose BEGIN line ends in "helpers" holds whole helper functions; in a starter copy
it is left empty for the student's own. Because the markers stay, a grader can put any
chapter's code back from the reference (compose()): chapter 06 is then graded on the
student's chapter 06 and the reference's chapters 01-05, whatever state those are in.
"""
import re

BEGIN = re.compile(r"^(\s*)// BEGIN (SOLUTION|YOUR CODE) chapter-(\d\d)( helpers)?\s*$")
END = re.compile(r"^\s*// END (SOLUTION|YOUR CODE)\s*$")
# Where solution regions may be: the library and the chapter programs.
MARKED_TREES = ("common", "chapters")
SUFFIXES = (".cpp", ".hpp", ".h")
PRAGMAS = [
    "// Starter code: until its stubs are written, parameters and helpers go unused.",
    '#pragma GCC diagnostic ignored "-Wunused-parameter"',
    '#pragma GCC diagnostic ignored "-Wunused-function"',
    '#pragma GCC diagnostic ignored "-Wunused-variable"',
    '#pragma GCC diagnostic ignored "-Wunused-but-set-variable"',
]


class MarkerError(Exception):
    pass


def is_marked(name):
    """Whether the file `name` (relative to the project) may hold solution regions."""
    return name.endswith(SUFFIXES) and name.split("/")[0] in MARKED_TREES


def regions(text, name):
    """[(chapter, helpers, begin_line, end_line)] of a text (line indices of the two
    markers); checks that regions neither nest nor stay open."""
    found, open_at = [], None
    for i, line in enumerate(text.split("\n")):
        m = BEGIN.match(line)
        if m:
            if open_at is not None:
                raise MarkerError(f"{name}:{i + 1}: a BEGIN marker inside the region opened on line {open_at[2] + 1}")
            open_at = (m.group(3), bool(m.group(4)), i)
        elif END.match(line):
            if open_at is None:
                raise MarkerError(f"{name}:{i + 1}: an END marker without a BEGIN")
            found.append(open_at + (i,))
            open_at = None
        elif re.search(r"// (BEGIN|END) (SOLUTION|YOUR CODE)", line):
            raise MarkerError(f"{name}:{i + 1}: malformed marker (write // BEGIN SOLUTION chapter-NN)")
    if open_at is not None:
        raise MarkerError(f"{name}:{open_at[2] + 1}: a region that never ends (its END marker is missing)")
    return found


def stub(indent, chapter, helpers):
    """The line a starter copy puts in place of a region's body."""
    if helpers:
        return f"{indent}// Chapter {chapter}: helper functions of your own can go here."
    return f'{indent}throw motor::NotImplemented("{chapter}");  // chapter {chapter}: write this'


def strip(text, chapters, name):
    """The text with the regions of `chapters` replaced by stubs between "YOUR CODE"
    markers, and the pragmas that quiet what the stubs leave unused; and how many regions
    that was."""
    lines = text.split("\n")
    found = [r for r in regions(text, name) if r[0] in chapters]
    for chapter, helpers, begin, end in reversed(found):
        indent = BEGIN.match(lines[begin]).group(1)
        lines[begin:end + 1] = [f"{indent}// BEGIN YOUR CODE chapter-{chapter}{' helpers' if helpers else ''}",
                                stub(indent, chapter, helpers), f"{indent}// END YOUR CODE"]
    if found and PRAGMAS[0] not in lines:
        last_include = max((i for i, l in enumerate(lines) if l.startswith("#include")), default=-1)
        # Every marked file of the reference includes error.hpp already (so that a graded
        # file without stubs can be the reference's byte for byte); this is for any other.
        extra = [] if any('#include "motor/error.hpp"' in l for l in lines) else ['#include "motor/error.hpp"']
        lines[last_include + 1:last_include + 1] = extra + [""] + PRAGMAS
    return "\n".join(lines), len(found)


def has_stub(lines, name):
    """Whether a region of `lines` still holds the stub a starter copy put there."""
    text = "\n".join(lines)
    for chapter, helpers, begin, end in regions(text, name):
        indent = BEGIN.match(lines[begin]).group(1)
        if lines[begin + 1:end] == [stub(indent, chapter, helpers)]:
            return True
    return False


def enclosing_function(lines, at):
    """The name of the function whose body holds line `at` (a region's BEGIN marker), e.g.
    "Framebuffer::clear" or "walk_edge": the nearest line above it, less indented, that opens
    a parameter list (a lambda: the name it is assigned to); None when there is none."""
    indent = len(lines[at]) - len(lines[at].lstrip())
    for line in reversed(lines[:at]):
        stripped = line.strip()
        if not stripped or stripped.startswith(("//", "*", "/*", "#")) or len(line) - len(line.lstrip()) >= indent:
            continue
        lambda_name = re.search(r"(\w+)\s*=\s*\[[^\]]*\]\s*\(", line)
        if lambda_name:
            return lambda_name.group(1)
        call = re.search(r"([A-Za-z_~][\w:~]*)\s*\(", line)
        if call and call.group(1) not in ("if", "for", "while", "switch", "return"):
            return call.group(1)
        return None
    return None


def stubs(text, name):
    """[(chapter, line, function)] of the regions of `text` that still hold the stub a
    starter copy puts in a function (helpers regions excluded): `line` is the stub's own
    line (1-based, the line motor::NotImplemented names), `function` enclosing_function()."""
    lines = text.split("\n")
    found = []
    for chapter, helpers, begin, end in regions(text, name):
        indent = BEGIN.match(lines[begin]).group(1)
        if not helpers and lines[begin + 1:end] == [stub(indent, chapter, helpers)]:
            found.append((chapter, begin + 2, enclosing_function(lines, begin)))
    return found


def without_pragmas(lines):
    """`lines` without the blank line and the pragmas strip() put in."""
    if PRAGMAS[0] in lines:
        at = lines.index(PRAGMAS[0])
        if lines[at:at + len(PRAGMAS)] == PRAGMAS:
            start = at - 1 if at > 0 and lines[at - 1] == "" else at
            return lines[:start] + lines[at + len(PRAGMAS):]
    return lines


def compose(own, reference, keep, name):
    """`own` with the regions of every chapter but `keep` taken from `reference`: the
    regions are matched by chapter and order; when no stub is left, strip()'s pragmas go
    too. Raises MarkerError when a chapter's regions differ in number (a marker line
    deleted or added)."""
    own_lines, ref_lines = own.split("\n"), reference.split("\n")
    mine, theirs = regions(own, name), regions(reference, name)
    replace = []
    for chapter in sorted({r[0] for r in mine + theirs} - {keep}):
        a = [r for r in mine if r[0] == chapter]
        b = [r for r in theirs if r[0] == chapter]
        if len(a) != len(b):
            raise MarkerError(f"{name}: {len(b)} chapter-{chapter} regions in the reference, {len(a)} here "
                              "(keep the BEGIN and END lines around your code)")
        replace += list(zip(a, b))
    for (_, _, begin, end), (_, _, ref_begin, ref_end) in sorted(replace, key=lambda p: p[0][2], reverse=True):
        own_lines[begin:end + 1] = ref_lines[ref_begin:ref_end + 1]
    # With no stub left the pragmas quiet nothing, and without them a file whose code is
    # all the reference's is the reference's file.
    if not has_stub(own_lines, name):
        own_lines = without_pragmas(own_lines)
    return "\n".join(own_lines)
