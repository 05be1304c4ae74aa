#!/usr/bin/env python3
"""The window of chapter 08 tested as a user would (label gui, tests/gui/README.md).

On a private Xvfb it starts `chapter-08 --window --overlay off`, presses keys, drags with the
left button and turns the wheel with xdotool, and after each step takes a screenshot of the
window with ImageMagick's `import` and compares it with what `chapter-08 --keys SEQ --size WxH`
writes for the controls so far (a drag is spelt "(dx,dy)", a wheel notch "+" or "-"). One
resize in the middle checks that the window renders at its new size; P twice checks that the
screenshot it writes is the frame shown, under the next free numbered name.

Tolerance: at most 0.05% of the pixels may differ, by any amount (0 are expected: the
window's render_fast() equals the offline render() bit for bit and the screenshot is the
texture copied 1:1; the slack is for render_fast's one documented way to differ, a nearly
edge-on front face, which would flip single pixels).

Also checked: B re-shades (the frame line says "reshade") instead of rasterising; each key
makes exactly one frame, a key that is not a control (X) or that changes nothing (3 when
camera 3 already looks) makes none, P makes none; a camera key after a drag draws again (it
resets the orbit, even for the camera already looking); Esc quits with status 0.

Exit status: 0 passed, 1 failed, 77 skipped (no Xvfb, xdotool or ImageMagick, no X server,
or chapter-08 built without SDL2). Hard limit: 90 s; every wait polls with a deadline.
"""

import argparse
import concurrent.futures
import os
import shutil
import signal
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import window_driver as wd  # noqa: E402

MAX_DIFFERING = 0.0005  # fraction of the pixels
HARD_LIMIT_S = 90

# (what to do, argument): a key as xdotool names it, or a resize. The keys cover every
# control; B twice (off and on again), S three times (a full cycle), T twice. Two presses
# must draw nothing, which the next step checks (it must be the one frame after the last):
# "none", a key that is no control, and "same", a key that changes nothing (the camera
# already looking), which --keys then plays too. The mouse: "drag" (dx, dy) pixels with the
# left button from DRAG_FROM, in DRAG_MOTIONS steps; "wheel" notches (positive: away from the
# user, nearer); the second drag goes past the elevation's clamp, the wheel past the zoom's
# is covered offline (controls_test.cpp). "shot": P, whose PNG must equal the frame shown.
STEPS = [
    ("key", "2"), ("key", "r"), ("key", "b"), ("none", "x"), ("key", "m"), ("key", "s"), ("key", "t"),
    ("key", "3"), ("same", "3"), ("key", "b"), ("key", "s"),
    ("resize", (480, 320)),
    ("key", "1"), ("key", "r"), ("key", "s"), ("key", "t"), ("key", "m"),
    ("drag", (60, -20)), ("wheel", 3), ("shot", None), ("drag", (-30, 200)), ("wheel", -2),
    ("key", "b"), ("key", "plus"), ("key", "1"), ("key", "minus"), ("shot", None),
]
DRAG_FROM = {(60, -20): (240, 160), (-30, 200): (240, 60)}
DRAG_MOTIONS = 3
# The keys' characters in --keys, where xdotool's name is not the character.
KEY_CHARS = {"plus": "+", "minus": "-"}
# A file already there where the first screenshot would go: P must take the next free name.
TAKEN_SHOT = "screenshot_001.png"


def spelt(what, arg):
    """What a step adds to --keys."""
    if what in ("key", "same"):
        return KEY_CHARS.get(arg, arg.upper())
    if what == "drag":
        return "(%d,%d)" % arg
    if what == "wheel":
        return ("+" if arg > 0 else "-") * abs(arg)
    return ""


def frames_allowed(actions):
    """How many frames the step's last action may make, fewest first."""
    if not actions:
        return 1, 1
    what, arg = actions[-1]
    if what == "drag":
        return 1, DRAG_MOTIONS
    if what == "wheel":
        return 1, abs(arg)
    if what == "shot":
        return 0, 0
    return 1, 1


def offline(program, keys, size, path, assets):
    args = [program, "--size", "%dx%d" % size, "--out", path]
    if keys:
        args += ["--keys", keys]
    if assets:
        args += ["--assets", assets]
    r = subprocess.run(args, capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise wd.Failure("offline %s: %s" % (" ".join(args[1:]), r.stderr.strip()))
    return wd.read_png(path)


def plan():
    """Each compared step: (label, actions before it, keys pressed so far, window size)."""
    keys, size, actions, label = "", (400, 400), [], "start"
    steps = [("start", [], "", size)]
    for what, arg in STEPS:
        actions.append((what, arg))
        keys += spelt(what, arg)
        if what == "resize":
            size = arg
        if what not in ("none", "same"):
            label = " then ".join(w if a is None else "%s %s" % (w, "%dx%d" % a if w == "resize" else
                                                                 "%d,%d" % a if w == "drag" else a)
                                  for w, a in actions)
            steps.append((label, actions, keys, size))
            actions = []
    return steps


def check_screenshot(n, saved, shown, expected, folder):
    """P's file: the next free numbered name in the --out folder, whole, and the frame shown."""
    problems = []
    number, path = saved
    taken = int(TAKEN_SHOT[len("screenshot_"):-len(".png")])
    want = os.path.join(folder, "screenshot_%03d.png" % number)
    if number <= taken or path != want:
        problems.append("step %d: screenshot %d written to %s, expected a number above %d and %s"
                        % (n, number, path, taken, want))
    leftovers = [f for f in os.listdir(folder) if not f.endswith(".png")]
    if leftovers:
        problems.append("step %d: the screenshot folder holds %s (a write that was not atomic?)" % (n, leftovers))
    image = wd.read_png(path)
    for what, other in (("the window's screenshot", shown), ("the offline image", expected)):
        differing, largest = wd.difference(image, other)
        print("step %2d screenshot %s: %d pixels differ from %s" % (n, os.path.basename(path), differing, what))
        if differing:
            problems.append("step %d: %s differs from %s in %d pixels (largest by %d)"
                            % (n, path, what, differing, largest))
    return problems


def screenshot_with_overlay(x, program, work, assets):
    """P with the overlay on: the file is the frame on the screen, text and all (not the
    frame under it). The window's screenshot is taken before P: after it the overlay says
    where the file went, so the screen changes."""
    folder = os.path.join(work, "shots-overlay")
    args = ["--keys", "(60,-20)+", "--out", folder] + (["--assets", assets] if assets else [])
    os.makedirs(os.path.join(work, "overlay"))
    win = wd.Window(x, program, args, workdir=os.path.join(work, "overlay"))
    try:
        win.wait_shown()
        last = [None]

        def steady():
            shot = win.screenshot_ppm()
            same, last[0] = shot == last[0], shot
            return same
        wd.poll("two screenshots in a row to agree", steady, 5.0)
        win.key("p")
        number, path = wd.poll("the screenshot line", win.screenshots_saved, 10.0)[0]
        image = wd.read_png(path)
        differing, largest = wd.difference(image, last[0])
        plain = wd.read_png(os.path.join(work, "offline_00.png"))  # no orbit, no overlay: must differ
        print("overlay on: %s, %d pixels differ from the window's screenshot" % (os.path.basename(path), differing))
        problems = []
        if number != 1 or path != os.path.join(folder, "screenshot_001.png"):
            problems.append("overlay on: screenshot %d written to %s, expected 1 in %s" % (number, path, folder))
        if differing:
            problems.append("overlay on: %s differs from the window's screenshot in %d pixels (largest by %d)"
                            % (path, differing, largest))
        if wd.difference(image, plain)[0] == 0:
            problems.append("overlay on: %s shows neither the orbit nor the overlay" % path)
        status = win.close("q")
        if status != 0:
            problems.append("overlay on: Q: chapter-08 did not exit cleanly (status %s)" % status)
        return problems
    finally:
        win.kill()


def run(program, work, assets):
    wd.require_tools()
    started = time.monotonic()
    failures = []
    with wd.XServer() as x:
        print("Xvfb on display %s" % x.display)
        # The offline images are known in advance: render them beside the window, two at a time.
        pool = concurrent.futures.ThreadPoolExecutor(max_workers=2)
        expected_images = [pool.submit(offline, program, keys, size, os.path.join(work, "offline_%02d.png" % n), assets)
                           for n, (_, _, keys, size) in enumerate(plan())]
        shots = os.path.join(work, "shots")
        os.makedirs(shots)
        with open(os.path.join(shots, TAKEN_SHOT), "wb"):
            pass
        args = ["--overlay", "off", "--out", shots] + (["--assets", assets] if assets else [])
        win = wd.Window(x, program, args, workdir=work)
        try:
            win.wait_shown()
            frames_before = shots_taken = 0
            for n, (label, actions, keys, size) in enumerate(plan()):
                for what, arg in actions:
                    if what == "resize":
                        win.resize(*arg)
                    elif what == "drag":
                        win.drag(DRAG_FROM[arg], arg, DRAG_MOTIONS)
                    elif what == "wheel":
                        win.wheel(arg)
                    elif what == "shot":
                        win.key("p")
                    else:
                        win.key(arg)
                saved = None
                if actions and actions[-1][0] == "shot":
                    saved = wd.poll("the screenshot line", lambda: win.screenshots_saved()[shots_taken:], 10.0)[0]
                    shots_taken += 1
                frame = win.wait_frame(keys, size)
                made, frames_before = frame[0] - frames_before, frame[0]
                expected = expected_images[n].result()
                allowed = MAX_DIFFERING * size[0] * size[1]
                # The frame line is printed once the texture is updated; the X server may show
                # it a moment later, so look until the picture settles on the expected one.
                shot = [None]

                def settled():
                    shot[0] = win.screenshot_ppm()
                    return wd.difference(shot[0], expected)[0] <= allowed
                t0 = time.monotonic()
                try:
                    wd.poll("the window to show the offline image", settled, 5.0)
                except wd.Timeout:
                    pass  # compared and reported below
                differing, largest = wd.difference(shot[0], expected)
                wd.write_png(os.path.join(work, "window_%02d.png" % n), shot[0])
                print('step %2d %-18s keys "%s" %dx%d: %s %.1f ms; %d pixels differ (largest %d), settled in %.2f s'
                      % (n, label, keys, size[0], size[1], frame[4], frame[5], differing, largest,
                         time.monotonic() - t0))
                if differing > allowed:
                    failures.append("step %d (%s): %d pixels differ from --keys \"%s\" --size %dx%d (largest by %d);"
                                    " see window_%02d.png and offline_%02d.png"
                                    % (n, label, differing, keys, size[0], size[1], largest, n, n))
                if actions == [("key", "b")] and frame[4] != "reshade":
                    failures.append("step %d: B rasterised again instead of re-shading" % n)
                fewest, most = frames_allowed(actions)
                if n > 0 and not fewest <= made <= most:
                    failures.append("step %d (%s): %d frames, not %d to %d" % (n, label, made, fewest, most))
                if saved:
                    failures += check_screenshot(n, saved, shot[0], expected, shots)
            status = win.close("Escape")
            if status != 0:
                failures.append("Esc: chapter-08 did not exit cleanly (status %s)" % status)
        finally:
            win.kill()
            for f in expected_images:
                f.cancel()
            pool.shutdown(wait=True)
        failures += screenshot_with_overlay(x, program, work, assets)
    print("%d steps in %.1f s; screenshots in %s" % (len(plan()), time.monotonic() - started, work))
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", required=True, help="the chapter-08 binary")
    parser.add_argument("--work", required=True, help="folder for screenshots and offline images (emptied)")
    parser.add_argument("--assets", default="", help="the assets folder (default: the program's)")
    a = parser.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)

    def too_long(*_):
        raise wd.Failure("hard limit of %d s reached" % HARD_LIMIT_S)
    signal.signal(signal.SIGALRM, too_long)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # so that Xvfb is stopped on the way out
    signal.alarm(HARD_LIMIT_S)
    try:
        return run(a.program, a.work, a.assets)
    except wd.Unavailable as e:
        print("SKIPPED: " + str(e))
        return 77
    except wd.Failure as e:
        print("FAILED: " + str(e))
        return 1


if __name__ == "__main__":
    sys.exit(main())
