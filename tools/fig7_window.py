#!/usr/bin/env python3
"""The report's Fig. 7 ("the program's graphical interface") as Motor has it: a screenshot
of `chapter-08 --window` with its overlay, taken on a private Xvfb.

    tools/fig7_window.py --program build/bin/chapter-08 [--out out/chapter-08/fig7_window.png]
                         [-- more chapter-08 options, e.g. --keys 2 --size 600x400]

Exit status: 0 written; 77 nothing written because the machine cannot show the window
(no Xvfb, xdotool or ImageMagick, no X server, or chapter-08 built without SDL2: the reason
is printed); 1 the window failed. Takes about 1 s. `make report` calls it.
"""

import argparse
import os
import signal
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import window_driver as wd  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description="Fig. 7: a screenshot of chapter-08 --window")
    parser.add_argument("--program", required=True, help="the chapter-08 binary")
    parser.add_argument("--out", default="out/chapter-08/fig7_window.png", help="the PNG to write")
    parser.add_argument("rest", nargs="*", help="options for chapter-08, after --")
    a = parser.parse_args()

    def too_long(*_):
        raise wd.Failure("no screenshot within 60 s")
    signal.signal(signal.SIGALRM, too_long)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    signal.alarm(60)
    try:
        wd.require_tools()
        with wd.XServer() as x, tempfile.TemporaryDirectory(prefix="motor-fig7-") as work:
            win = wd.Window(x, a.program, a.rest, workdir=work)
            try:
                win.wait_shown()
                # The frame is printed once it is in the texture; take the picture once two
                # screenshots in a row agree (the X server has drawn it).
                last = [None]

                def steady():
                    shot = win.screenshot_ppm()
                    same = shot == last[0]
                    last[0] = shot
                    return same
                wd.poll("the window to settle", steady, 10.0)
                os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
                wd.write_png(a.out, last[0])
                win.close("q")
            finally:
                win.kill()
        print("wrote %s (%dx%d)" % (a.out, last[0][0], last[0][1]))
        return 0
    except wd.Unavailable as e:
        print("fig7_window: skipped, %s" % e, file=sys.stderr)
        return 77
    except wd.Failure as e:
        print("fig7_window: error: %s" % e, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
