"""Progress of a long command on stderr: a live bar on a terminal, a line now and then elsewhere.

On an interactive terminal the bar is tqdm's. Off a terminal (CI logs, pipes, a notebook's
captured stderr) a plain line is written every 10 % of the runs or every 10 s, whichever comes
first, so a log shows the command is alive without filling up.
"""

from __future__ import annotations

import sys
import time

__all__ = ["LINE_EVERY_FRACTION", "LINE_EVERY_S", "Progress", "study_label"]

#: Off a terminal, a line at least this often, s ...
LINE_EVERY_S = 10.0
#: ... and at every this fraction of the runs.
LINE_EVERY_FRACTION = 0.1


def study_label(kind: str, total: int, nominal: int = 0, searches: int = 0) -> str:
    """What a study's progress counts, e.g. ``"montecarlo 301 runs (300 + 1 nominal)"``; a study
    with ``searches`` (jobs of several runs each that end where their answer is decided, the
    gust study's) counts jobs.

    Examples
    --------
    >>> study_label("montecarlo", 301, nominal=1)
    'montecarlo 301 runs (300 + 1 nominal)'
    >>> study_label("sweep", 1919, nominal=19)
    'sweep 1919 runs (1900 + 19 nominal)'
    >>> study_label("laws", 54)
    'laws 54 runs'
    >>> study_label("gusts", 8, searches=6)
    'gusts 8 jobs (6 searches of several runs + 2 runs)'
    """
    if searches:
        return (
            f"{kind} {total} jobs ({searches} search{'es' if searches != 1 else ''} of several "
            f"runs + {total - searches} run{'s' if total - searches != 1 else ''})"
        )
    plural = "run" if total == 1 else "runs"
    extra = f" ({total - nominal} + {nominal} nominal)" if nominal else ""
    return f"{kind} {total} {plural}{extra}"


class Progress:
    """Counts finished runs of one study and shows them on stderr.

    Parameters
    ----------
    total : int
        Number of runs of the study.
    done : int
        Runs already finished (resumed from disk).
    enabled : bool or None
        Show progress; None: show it (a bar on a terminal, lines elsewhere).
    label : str
        What is counted, e.g. ``study_label("sweep", 1919, 19)``.
    stream : file-like or None
        Where to write (default ``sys.stderr``).

    Examples
    --------
    >>> import io
    >>> out = io.StringIO()
    >>> progress = Progress(4, label="demo 4 runs", stream=out)
    >>> progress.advance(4)
    >>> progress.close()
    >>> print(out.getvalue().strip())
    demo 4 runs: 0/4
    demo 4 runs: 4/4, done in 0 s
    """

    def __init__(
        self,
        total: int,
        done: int = 0,
        *,
        enabled: bool | None = None,
        label: str = "runs",
        stream=None,
    ) -> None:
        self.total, self.done, self.label = total, done, label
        self.stream = sys.stderr if stream is None else stream
        self.enabled = True if enabled is None else bool(enabled)
        self._start = time.monotonic()
        self._resumed = done
        self._bar = None
        self._last_line_t = self._start
        self._last_line_done = done
        self._closed = False
        if not self.enabled:
            return
        interactive = getattr(self.stream, "isatty", lambda: False)()
        if interactive:
            from tqdm import tqdm

            self._bar = tqdm(
                total=total,
                initial=done,
                desc=label,
                unit="run",
                file=self.stream,
                dynamic_ncols=True,
                leave=True,
            )
        else:
            resumed = f" ({done} already on disk)" if done else ""
            self._line(f"{self.done}/{self.total}{resumed}")

    def advance(self, n: int) -> None:
        """Record ``n`` more finished runs."""
        self.done += n
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(n)
            return
        now = time.monotonic()
        step = max(1, int(LINE_EVERY_FRACTION * self.total))
        if (
            self.done >= self.total
            or self.done - self._last_line_done >= step
            or now - self._last_line_t >= LINE_EVERY_S
        ):
            self._last_line_t, self._last_line_done = now, self.done
            elapsed = now - self._start
            fresh = self.done - self._resumed
            if self.done >= self.total:
                self._line(f"{self.done}/{self.total}, done in {elapsed:.0f} s")
            else:
                left = (self.total - self.done) * elapsed / fresh if fresh else float("nan")
                eta = f", about {left:.0f} s left" if left == left else ""
                self._line(f"{self.done}/{self.total}, {elapsed:.0f} s{eta}")

    def close(self) -> None:
        """End the bar (a terminal) or say where the count stopped (elsewhere), once."""
        if self._closed or not self.enabled:
            self._closed = True
            return
        self._closed = True
        if self._bar is not None:
            self._bar.close()
        elif self.done < self.total and self.done != self._last_line_done:
            self._line(f"{self.done}/{self.total}, stopped")

    def _line(self, text: str) -> None:
        self.stream.write(f"{self.label}: {text}\n")
        self.stream.flush()
