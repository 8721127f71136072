"""A progress line on stderr, shown only on an interactive terminal."""

from __future__ import annotations

import sys
import time


class Progress:
    """Counts finished runs and redraws one status line at most ten times a second.

    Parameters
    ----------
    total : int
        Number of runs of the study.
    done : int
        Runs already finished (resumed from disk).
    enabled : bool or None
        Show the line; None: only when stderr is a terminal.
    """

    def __init__(self, total: int, done: int = 0, *, enabled: bool | None = None,
                 label: str = "runs") -> None:
        self.total, self.done, self.label = total, done, label
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self._start = time.monotonic()
        self._resumed = done
        self._last_draw = 0.0
        self._draw(force=True)

    def advance(self, n: int) -> None:
        """Record ``n`` more finished runs."""
        self.done += n
        self._draw(force=self.done >= self.total)

    def close(self) -> None:
        """End the line."""
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()

    def _draw(self, force: bool = False) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if not force and now - self._last_draw < 0.1:
            return
        self._last_draw = now
        elapsed = now - self._start
        fraction = self.done / self.total if self.total else 1.0
        fresh = self.done - self._resumed
        eta = (self.total - self.done) * elapsed / fresh if fresh else float("nan")
        bar = "#" * int(30 * fraction)
        eta_text = f", {eta:.0f} s left" if eta == eta else ""
        sys.stderr.write(f"\r[{bar:<30}] {self.done}/{self.total} {self.label}, "
                         f"{elapsed:.0f} s{eta_text}   ")
        sys.stderr.flush()
