"""Drives chapter 08's window (`chapter-08 --window`) as a user would, on a private X server.

Used by the window's test (tests/gui/window_test.py) and by the Fig. 7 screenshot
(tools/fig7_window.py). Needs Xvfb (Debian xvfb), xdotool and ImageMagick's import and
convert; `Unavailable` says which is missing, or that no X server would start.

Every wait here polls with a deadline: nothing sleeps a fixed time, nothing waits forever,
and the X server and the program die with the Python process that started them (even when
it is killed: PR_SET_PDEATHSIG).
"""

import ctypes
import os
import re
import shutil
import signal
import struct
import subprocess
import tempfile
import time
import zlib


class Unavailable(Exception):
    """The machine cannot run the window: a tool is missing or no X server starts."""


class Failure(Exception):
    """The window did not do what it should."""


class Timeout(Failure):
    """A wait of poll() ran out."""


def _die_with_parent():
    # Linux: the child gets SIGTERM when the Python process that started it ends, however it
    # ends; and it leads a process group of its own, so that stopping it stops its children.
    os.setpgid(0, 0)
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def _stop(proc):
    """Stops a process started with _die_with_parent, and its process group."""
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def require_tools():
    missing = [t for t in ("Xvfb", "xdotool", "import", "convert") if shutil.which(t) is None]
    if missing:
        raise Unavailable("not installed: " + ", ".join(missing) + " (make setup installs xvfb, xdotool, imagemagick)")


def poll(what, test, timeout, interval=0.02):
    """Calls test() until it returns something true, or raises Failure after `timeout` s."""
    deadline = time.monotonic() + timeout
    while True:
        got = test()
        if got:
            return got
        if time.monotonic() > deadline:
            raise Timeout("timed out after %.0f s waiting for %s" % (timeout, what))
        time.sleep(interval)
        interval = min(interval * 1.5, 0.2)


class XServer:
    """Xvfb on a free display (chosen by Xvfb itself: -displayfd), killed on exit."""

    def __init__(self, screen="1024x768x24", timeout=10.0):
        self.screen, self.timeout = screen, timeout
        self.proc, self.display = None, None

    def __enter__(self):
        read_fd, write_fd = os.pipe()
        # Its messages go to a file: a pipe would block reading them while anything it
        # started still holds the pipe open.
        self.err = tempfile.TemporaryFile()
        try:
            self.proc = subprocess.Popen(
                ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", self.screen, "-nolisten", "tcp"],
                pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=self.err,
                preexec_fn=_die_with_parent)
        finally:
            os.close(write_fd)
        # Xvfb writes the display number once it accepts connections; EOF means it died.
        number = b""
        deadline = time.monotonic() + self.timeout
        os.set_blocking(read_fd, False)
        try:
            while not number.endswith(b"\n"):
                try:
                    chunk = os.read(read_fd, 16)
                except BlockingIOError:
                    chunk = None
                if chunk == b"":
                    break
                if chunk:
                    number += chunk
                elif time.monotonic() > deadline:
                    break
                else:
                    time.sleep(0.02)
        finally:
            os.close(read_fd)
        if not number.strip().isdigit():
            err = self._stop()
            raise Unavailable("Xvfb did not start: " + (err.strip().splitlines() or ["no display within %.0f s" % self.timeout])[-1])
        self.display = ":" + number.strip().decode()
        return self

    def _stop(self):
        if self.proc:
            _stop(self.proc)
            self.proc = None
        self.err.seek(0)
        err = self.err.read().decode(errors="replace")
        self.err.close()
        return err

    def __exit__(self, *exc):
        self._stop()

    def env(self):
        env = dict(os.environ, DISPLAY=self.display)
        env.pop("WAYLAND_DISPLAY", None)
        env["SDL_VIDEODRIVER"] = "x11"
        return env


SHOT_LINE = re.compile(r'^screenshot (\d+): (.+)$')
FRAME_LINE = re.compile(r'^frame (\d+): keys "([^"]*)", (\d+)x(\d+), .* (render|reshade) ([0-9.]+) ms$')


class Window:
    """chapter-08 --window on an XServer: its window id, its frame lines, keys, screenshots."""

    def __init__(self, xserver, program, args=(), workdir=None, timeout=20.0):
        self.x, self.timeout = xserver, timeout
        self.dir = workdir or tempfile.mkdtemp(prefix="motor-window-")
        self.out_path = os.path.join(self.dir, "window.out")
        self.err_path = os.path.join(self.dir, "window.err")
        with open(self.out_path, "w") as out, open(self.err_path, "w") as err:
            self.proc = subprocess.Popen([program, "--window", *args], stdout=out, stderr=err,
                                         stdin=subprocess.DEVNULL, env=xserver.env(),
                                         preexec_fn=_die_with_parent)
        self.id = None

    def _read(self, path):
        with open(path, errors="replace") as f:
            return f.read()

    def _alive(self):
        if self.proc.poll() is not None:
            err = self._read(self.err_path).strip()
            if "built without SDL2" in err:
                raise Unavailable("chapter-08 was built without SDL2 (apt-get install libsdl2-dev, configure again)")
            raise Failure("chapter-08 --window exited with %d: %s" % (self.proc.returncode, err))

    def frames(self):
        """The frame lines printed so far: (number, keys, width, height, how, ms)."""
        rows = []
        for line in self._read(self.out_path).splitlines():
            m = FRAME_LINE.match(line)
            if m:
                rows.append((int(m[1]), m[2], int(m[3]), int(m[4]), m[5], float(m[6])))
        return rows

    def xdotool(self, *args):
        try:
            r = subprocess.run(["xdotool", *args], env=self.x.env(), capture_output=True, text=True, timeout=10)
        except subprocess.TimeoutExpired:
            raise Failure("xdotool %s: no answer in 10 s" % " ".join(args))
        if r.returncode != 0:
            raise Failure("xdotool %s: %s" % (" ".join(args), r.stderr.strip()))
        return r.stdout

    def wait_shown(self):
        """Waits for the window to be mapped and its first frame printed, and focuses it."""
        def found():
            self._alive()
            r = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "^Motor chapter 08"],
                               env=self.x.env(), capture_output=True, text=True, timeout=10)
            ids = r.stdout.split()
            return ids[0] if ids and self.frames() else None
        self.id = poll("the window", found, self.timeout)
        # No window manager on Xvfb: give the window the keyboard ourselves.
        self.xdotool("windowfocus", "--sync", self.id)
        return self.id

    def wait_frame(self, keys, size):
        """Waits for the frame line of `keys` at `size` (w, h); returns it."""
        def shown():
            self._alive()
            rows = [r for r in self.frames() if r[1] == keys and (r[2], r[3]) == size]
            return rows[-1] if rows else None
        return poll('the frame of keys "%s" at %dx%d' % (keys, size[0], size[1]), shown, self.timeout)

    def key(self, name):
        self.xdotool("key", name)

    def drag(self, start, by, steps=3):
        """Drags with the left button from `start` (x, y in the window) by `by` (dx, dy)
        pixels, through `steps` motions, all in one xdotool run."""
        (x, y), (dx, dy) = start, by
        args = ["mousemove", "--window", self.id, str(x), str(y), "mousedown", "1"]
        for i in range(1, steps + 1):
            args += ["mousemove", "--window", self.id, str(x + dx * i // steps), str(y + dy * i // steps)]
        self.xdotool(*args, "mouseup", "1")

    def wheel(self, notches):
        """Turns the wheel `notches` away from the user (X button 4), or towards (5) when negative."""
        if notches:
            self.xdotool("click", "--repeat", str(abs(notches)), "4" if notches > 0 else "5")

    def screenshots_saved(self):
        """The screenshot lines printed so far (P): (number, path)."""
        lines = self._read(self.out_path).splitlines()
        return [(int(m[1]), m[2]) for m in map(SHOT_LINE.match, lines) if m]

    def resize(self, width, height):
        self.xdotool("windowsize", self.id, str(width), str(height))

    def screenshot_ppm(self):
        r = subprocess.run(["import", "-window", self.id, "-depth", "8", "ppm:-"], env=self.x.env(), capture_output=True, timeout=20)
        if r.returncode != 0:
            raise Failure("import -window %s: %s" % (self.id, r.stderr.decode(errors="replace").strip()))
        return parse_ppm(r.stdout)

    def screenshot_png(self, path):
        r = subprocess.run(["import", "-window", self.id, path], env=self.x.env(), capture_output=True, timeout=20)
        if r.returncode != 0:
            raise Failure("import -window %s: %s" % (self.id, r.stderr.decode(errors="replace").strip()))

    def close(self, key="Escape", timeout=5.0):
        """Presses `key` (Esc or q) and waits for a clean exit; returns its exit status.
        Kills the program if it does not go."""
        if self.proc.poll() is None and self.id:
            try:
                self.key(key)
                self.proc.wait(timeout)
            except (Failure, subprocess.TimeoutExpired):
                pass
        return self.kill()

    def kill(self):
        """Stops the program if it still runs; returns its exit status, None if it had to be stopped."""
        status = self.proc.poll()
        _stop(self.proc)
        return status


def parse_ppm(data):
    """(width, height, bytes) of a binary PPM (P6, maxval 255)."""
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        raise Failure("not an 8-bit binary PPM")
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:pos + 1 + 3 * w * h]
    if len(pixels) != 3 * w * h:
        raise Failure("truncated PPM")
    return w, h, pixels


def read_png(path):
    r = subprocess.run(["convert", path, "-depth", "8", "ppm:-"], capture_output=True, timeout=20)
    if r.returncode != 0:
        raise Failure("convert %s: %s" % (path, r.stderr.decode(errors="replace").strip()))
    return parse_ppm(r.stdout)


def difference(a, b):
    """(pixels that differ in any channel, the largest channel difference); sizes must match."""
    (wa, ha, pa), (wb, hb, pb) = a, b
    if (wa, ha) != (wb, hb):
        return wa * ha, 255
    if pa == pb:
        return 0, 0
    differing, largest = 0, 0
    for i in range(0, len(pa), 3):
        d = max(abs(pa[i] - pb[i]), abs(pa[i + 1] - pb[i + 1]), abs(pa[i + 2] - pb[i + 2]))
        if d:
            differing += 1
            largest = max(largest, d)
    return differing, largest


def write_png(path, image):
    """Writes (width, height, RGB bytes) as an 8-bit RGB PNG (no filtering: it is for looking at)."""
    w, h, pixels = image
    rows = b"".join(b"\0" + pixels[3 * w * y:3 * w * (y + 1)] for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))
    with open(path + ".tmp", "wb") as f:
        f.write(png)
    os.replace(path + ".tmp", path)
