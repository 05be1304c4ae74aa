#!/usr/bin/env python3
"""Checks the built HTML report (`make report`) the way a reader would see it.

1. Every page: each <img src>, <object data> and <iframe src> that names a local file names
   one that exists, and no raw Doxygen formula command (\\f$, \\f[, \\f]) is left in the text.
2. In headless Chromium, after MathJax has run: the main page, one chapter page, and every page
   that has formulas. Each formula must have been typeset (one MathJax element per formula,
   no MathJax error, no TeX delimiter left in the text).

Exit 0 when all is well, 1 with one line per problem, 77 (CTest SKIP_RETURN_CODE) when Chromium
or the built report is absent. Usage: check_report.py HTML_DIR
"""

import html
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
# The pages loaded in Chromium even when they have no formula: the front page with its
# thumbnails, and a chapter page with figures and formulas.
ALWAYS = ["index.html", "chapter_03.html"]

REFERENCE = re.compile(r'<(?:img|iframe)\b[^>]*?\bsrc="([^"]*)"|<object\b[^>]*?\bdata="([^"]*)"', re.I)
RAW_COMMAND = re.compile(r'\\f[$\[\]]')
# Doxygen 1.9.4 writes a MathJax formula as \( … \) (inline) or \[ … \] (display).
DELIMITER = re.compile(r'\\[(\[]')
CODE = re.compile(r'<div class="fragment">.*?</div><!-- fragment -->|<pre\b.*?</pre>|<code\b.*?</code>', re.S)
SCRIPT = re.compile(r'<script\b.*?</script>', re.S | re.I)
TEX_SCRIPT = re.compile(r'<script type="math/tex(?:; mode=display)?"', re.I)
TYPESET = re.compile(r'id="MathJax-Element-\d+-Frame"')
STYLE = re.compile(r'<style\b.*?</style>', re.S | re.I)
MATH_ERROR = re.compile(r'class="(?:merror|MathJax_Error)"|Math Processing Error|Math input error', re.I)


def local_file(html_dir, page, ref):
    """The path a page's reference points to, or None for a link off the report."""
    ref = html.unescape(ref).split("#", 1)[0].split("?", 1)[0]
    if not ref or re.match(r"^[a-z][a-z0-9+.-]*:", ref, re.I):
        return None
    return os.path.normpath(os.path.join(html_dir, os.path.dirname(page), ref))


def without_code(text):
    return CODE.sub("", text)


def static_problems(html_dir, pages):
    problems = []
    for page in pages:
        with open(os.path.join(html_dir, page), encoding="utf-8", errors="replace") as f:
            text = f.read()
        for match in REFERENCE.finditer(text):
            path = local_file(html_dir, page, match.group(1) or match.group(2))
            if path is not None and not os.path.isfile(path):
                problems.append(f"{page}: missing image {os.path.relpath(path, html_dir)}")
        if RAW_COMMAND.search(without_code(SCRIPT.sub("", text))):
            problems.append(f"{page}: a raw \\f$ or \\f[ formula command in the text")
    return problems


def formula_count(text):
    return len(DELIMITER.findall(without_code(SCRIPT.sub("", text))))


def dump_dom(chromium, url):
    profile = tempfile.mkdtemp(prefix="motor-report-chromium-")
    try:
        result = subprocess.run(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--virtual-time-budget=20000", "--dump-dom", url],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, timeout=120, check=False)
        return result.stdout.decode("utf-8", errors="replace")
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def browser_problems(chromium, html_dir, page, expected):
    dom = dump_dom(chromium, "file://" + os.path.abspath(os.path.join(html_dir, page)))
    if "</html>" not in dom:
        return [f"{page}: Chromium returned no page"]
    problems = []
    scripts = len(TEX_SCRIPT.findall(dom))
    typeset = len(TYPESET.findall(dom))
    if scripts != expected or typeset != expected:
        problems.append(f"{page}: {expected} formulas, MathJax found {scripts} and typeset {typeset}")
    if MATH_ERROR.search(STYLE.sub("", dom)):
        problems.append(f"{page}: a MathJax error")
    left = formula_count(dom)
    if left:
        problems.append(f"{page}: {left} formulas left as TeX source")
    for match in REFERENCE.finditer(dom):
        path = local_file(html_dir, page, match.group(1) or match.group(2))
        if path is not None and not os.path.isfile(path):
            problems.append(f"{page}: missing image {os.path.relpath(path, html_dir)} (in the browser)")
    return problems


def main():
    if len(sys.argv) != 2:
        print("usage: check_report.py HTML_DIR", file=sys.stderr)
        return 2
    html_dir = sys.argv[1]
    if not os.path.isfile(os.path.join(html_dir, "index.html")):
        print(f"check_report: skipped, no report in {html_dir} (make report builds it)")
        return SKIP
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("check_report: skipped, chromium not found (make setup installs it with --all)")
        return SKIP

    pages = sorted(p for p in os.listdir(html_dir) if p.endswith(".html"))
    problems = static_problems(html_dir, pages)

    to_load = {}
    for page in pages:
        with open(os.path.join(html_dir, page), encoding="utf-8", errors="replace") as f:
            count = formula_count(f.read())
        if count or page in ALWAYS:
            to_load[page] = count
    for page in ALWAYS:
        if page not in to_load:
            problems.append(f"{page}: not in the report")
    formulas = 0
    for page, expected in sorted(to_load.items()):
        problems += browser_problems(chromium, html_dir, page, expected)
        formulas += expected

    for p in problems:
        print("check_report: " + p)
    print(f"check_report: {len(pages)} pages checked for images, {len(to_load)} loaded in Chromium "
          f"({', '.join(sorted(to_load))}), {formulas} formulas; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
