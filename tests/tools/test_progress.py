#!/usr/bin/env python3
"""tools/progress.py: a line a step with the count and the time left when the output is not a
terminal; on a terminal the step under way on one line redrawn in place (carriage return),
each finished step's line kept."""
import io
import pathlib
import re
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
from progress import Progress, duration  # noqa: E402


def main():
    assert duration(5) == "5 s" and duration(300) == "5 min" and duration(3 * 3600) == "3.0 h"

    log = io.StringIO()
    progress = Progress(3, stream=log, interactive=False)
    for k in range(3):
        progress.start(f"step {k}")
        time.sleep(0.05)
        progress.done(f"step {k} done")
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue(), log.getvalue()
    assert len(lines) == 3, lines
    assert lines[0].startswith("[1/3, ~0 s left] step 0 done"), lines
    assert lines[2].startswith("[3/3, ") and lines[2].endswith("step 2 done"), lines

    # Two steps of 1.2 s: after the first, the time left is shown; the line is redrawn meanwhile.
    screen = io.StringIO()
    progress = Progress(2, stream=screen, interactive=True)
    progress.start("first")
    time.sleep(1.2)
    progress.done("first done")
    progress.start("second")
    time.sleep(1.2)
    progress.done("second done")
    text = screen.getvalue()
    assert "\r\033[K[1/2] first (0 s)" in text, repr(text)
    assert re.search(r"\r\033\[K\[1/2, ~\d+ s left\] first done\n", text), repr(text)
    assert re.search(r"\r\033\[K\[2/2, ~\d+ s left\] second \(1 s\)", text), repr(text)  # redrawn as it runs
    assert text.endswith("second done\n"), repr(text)
    print("progress: a line a step in a log, one line redrawn on a terminal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
