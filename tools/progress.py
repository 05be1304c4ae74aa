"""A count and an estimate of the time left, for the tools' long loops (make_starter.py check,
mutants.py run).

    progress = Progress(len(items))
    for item in items:
        progress.start(f"chapter {item}")   # on a terminal: one line, redrawn every second
        ...                                  # the step's work
        progress.done(f"chapter {item}: 97/100")  # the step's own line, with the count

On a terminal the current step stays on one line that is redrawn in place (carriage return)
with its count, its running time and the time left; each finished step leaves its line above
it. When the output is not a terminal (a log, CI) nothing is redrawn: a line a step, each
with the count and the time left. The time left is the mean time of the steps done so far
times the steps still to do, so it is shown from the second step on.
"""
import sys
import threading
import time


def duration(seconds):
    """A few seconds, minutes or hours, rounded as a reader of a progress line wants them."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 90 * 60:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


class Progress:
    """The steps of one long job, numbered 1..total."""

    def __init__(self, total, stream=None, interactive=None):
        self.total = total
        self.stream = stream or sys.stdout
        # Redrawing in place only where a person watches: a terminal, and not a dumb one.
        self.interactive = self.stream.isatty() if interactive is None else interactive
        self.finished = 0
        self.began = time.monotonic()
        self.step_began = self.began
        self.what = ""
        self.lock = threading.Lock()
        self.ticker = None

    def left(self):
        """The estimated time to the end, in words, or '' before any step has finished."""
        if self.finished == 0:
            return ""
        mean = (time.monotonic() - self.began - self.running()) / self.finished
        remaining = max(0.0, mean * (self.total - self.finished) - self.running())
        return f", ~{duration(remaining)} left"

    def running(self):
        """Seconds the current step has run (0 between steps)."""
        return time.monotonic() - self.step_began if self.what else 0.0

    def count(self):
        """'[k/total, ~T left]': the step under way, or the last one done between steps."""
        k = min(self.finished + (1 if self.what else 0), self.total)
        return f"[{k}/{self.total}{self.left()}]"

    def start(self, what):
        """Step finished+1 begins; on a terminal its line is drawn and kept up to date."""
        with self.lock:
            self.what, self.step_began = what, time.monotonic()
            self._draw()
        if self.interactive and self.ticker is None:
            self.ticker = threading.Thread(target=self._tick, daemon=True)
            self.ticker.start()

    def done(self, line):
        """The step ends: `line` is printed after its count and the time left."""
        with self.lock:
            self.finished += 1
            self.what = ""
            self._clear()
            print(f"{self.count()} {line}", file=self.stream, flush=True)

    def _draw(self):
        if self.interactive and self.what:
            text = f"{self.count()} {self.what} ({duration(self.running())})"
            print("\r\033[K" + text, end="", file=self.stream, flush=True)

    def _clear(self):
        if self.interactive:
            print("\r\033[K", end="", file=self.stream, flush=True)

    def _tick(self):
        while self.finished < self.total:
            time.sleep(1.0)
            with self.lock:
                self._draw()
