#!/usr/bin/env python3
"""The four layers of common/ (common/CMakeLists.txt) keep to their order.

Each layer's target sees only its own include/ folder and those of the layers it is built on,
so a header that reaches up does not compile. This test says the same from the sources, with
the file and line, and also checks what the compiler cannot see from include paths alone:
that the course includes no library beyond its four (GLM, tinyobjloader, stb, nlohmann-json)
and the standard library, that no header name is in two layers, and that no file sits in
common/ outside a layer; and that docs/structure.md's table of the layers lists each
layer's headers as they are.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from make_starter import left_out  # noqa: E402  (a starter copy's page names what it left out)
COMMON = ROOT / "common"
# layer -> the layers it may include from (itself always).
LAYERS = {
    "course": [],
    "plumbing": ["course"],
    "measure": ["course"],
    "fast": ["course"],
}
# What a course file may include with <...>: the standard library (no slash, no .h) and
# the course's four libraries.
COURSE_SYSTEM = re.compile(r"^(glm/.*|tiny_obj_loader\.h|stb_image(_write)?\.h|nlohmann/json\.hpp|[a-z_]+)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_files(layer):
    base = COMMON / layer
    return sorted(p for p in base.rglob("*") if p.suffix in (".hpp", ".cpp", ".h") and p.is_file())


def headers_of(layer):
    return {p.name for p in (COMMON / layer / "include" / "motor").glob("*.hpp")}


def structure_page_problems(present):
    """docs/structure.md's table of the layers names each layer's headers, and only those."""
    page = ROOT / "docs" / "structure.md"
    rows = {}
    for line in page.read_text(encoding="utf-8").splitlines():
        m = re.match(r"^\| `common/(\w+)/` \|", line)
        if m:
            rows[m.group(1)] = set(re.findall(r"\\ref (\w+\.hpp)", line.split("|")[4]))
    problems = []
    for layer in LAYERS:
        if layer not in present:
            continue
        if layer not in rows:
            problems.append(f"docs/structure.md: no row for common/{layer}/ in the table of the layers")
            continue
        for name in sorted(headers_of(layer) - rows[layer]):
            problems.append(f"docs/structure.md: the row of common/{layer}/ does not name {name}")
        for name in sorted(rows[layer] - headers_of(layer)):
            if left_out(f"common/{layer}/include/motor/{name}") or left_out(f"common/{layer}/"):
                continue
            problems.append(f"docs/structure.md: the row of common/{layer}/ names {name}, which is not there")
    return problems


def main():
    problems = []
    present = [layer for layer in LAYERS if (COMMON / layer).is_dir()]
    if "course" not in present:
        problems.append("common/course is missing")
    owner = {}
    for layer in present:
        for name in headers_of(layer):
            if name in owner:
                problems.append(f"motor/{name} is in both common/{owner[name]} and common/{layer}")
            owner[name] = layer
    for path in sorted(COMMON.rglob("*")):
        rel = path.relative_to(COMMON)
        if path.is_file() and path.suffix in (".hpp", ".cpp", ".h") and rel.parts[0] not in LAYERS:
            problems.append(f"common/{rel}: outside the four layers ({', '.join(LAYERS)})")
    for layer in present:
        allowed = {layer, *LAYERS[layer]}
        for path in layer_files(layer):
            rel = path.relative_to(ROOT)
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                quote, target = m.groups()
                if target.startswith("motor/"):
                    name = target[len("motor/"):]
                    where = owner.get(name)
                    if where is None:
                        problems.append(f"{rel}:{number}: includes {target}, which no layer has")
                    elif where not in allowed:
                        problems.append(f"{rel}:{number}: the {layer} layer includes {target} "
                                        f"from common/{where} (it may use {', '.join(sorted(allowed))})")
                elif layer == "course" and (quote == '"' or not COURSE_SYSTEM.match(target)):
                    problems.append(f"{rel}:{number}: the course includes {target}, "
                                    "which is neither the course's nor one of its libraries")
    problems += structure_page_problems(present)
    for p in problems:
        print(p)
    print(f"layers: {len(problems)} problem(s) in {sum(len(layer_files(l)) for l in present)} files of "
          f"{len(present)} layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
