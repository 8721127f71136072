"""The report's PNGs drawn early: the figures of the sections already written, drawn in the
background while the later sections fly (issue 22).

Drawing the 15 figures took about 5.5 CPU-s, a tail of some 3 s on two cores after the last
flight. Meanwhile, during the flying sections, a core idles for a few seconds in all (the
campaigns' first and last runs, the serial free-flight section). `EarlyFigures` forks one
process per flying section, at its start, that draws the figures added before it at the lowest
priority (nice 19), so that it takes the idle core time and next to none of the flying's. At the
end the report takes what they finished and draws the rest as before; a figure a drawer had not
finished is drawn again. A figure is the same PNG whichever process draws it (the same code on
the same data, `tests/test_report_memo.py`), so the report's files do not depend on which
figures were drawn early.

A section's figure must therefore be final when its section returns: drawn from what it holds
then (every section builder's figure is a callable over results that nothing changes later).
"""

from __future__ import annotations

import multiprocessing
import os
import shutil
import signal
import tempfile
from pathlib import Path

from plasma_fcs.execution.campaign import die_with_parent, worker_signals
from plasma_fcs.plot.runs import save_png

__all__ = ["draw_figure", "draw_figures", "EarlyFigures"]

#: The drawers' niceness: the lowest priority, so that a flying worker keeps its core (CFS gives
#: a nice-19 process about 1.5 % of a core it shares with a nice-0 one).
DRAWER_NICENESS = 19
#: The name of the drawers' private folder begins so.
_PREFIX = ".early-"


def draw_figure(figure, path: Path) -> None:
    """Draw ``figure`` (a matplotlib Figure or a callable that builds one) into ``path``."""
    save_png(figure() if callable(figure) else figure, path)


#: The figures being drawn by `draw_figures`' forked processes (name -> figure, name -> path):
#: a forked child inherits them, so that figures built by closures need not pickle.
_DRAWING: tuple[dict, dict] = ({}, {})


def _draw_one(name: str) -> None:
    figures, paths = _DRAWING
    draw_figure(figures[name], paths[name])


def draw_figures(figures: dict, paths: dict, workers: int) -> None:
    """Draw every figure (`draw_figure`) into its path: in ``workers`` forked processes where the
    platform forks (issue 22: drawing the PNGs was a serial tail of several seconds), else here.
    The files are the same either way (the same code on the same data)."""
    global _DRAWING
    names = list(figures)
    workers = min(workers, len(names))
    if workers <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        for name in names:
            draw_figure(figures[name], paths[name])
        return
    _DRAWING = (figures, paths)
    try:
        # the workers take the campaign's signals: the parent's stop handler, inherited by the
        # fork, printed a traceback from a worker the pool ended at its exit
        pool = multiprocessing.get_context("fork").Pool(workers, initializer=worker_signals)
        try:
            # one figure at a time, the costliest first would need their costs: in page order
            pool.map(_draw_one, names, chunksize=1)
        except BaseException:
            pool.terminate()
            raise
        else:
            pool.close()  # every figure drawn: the workers end of themselves, no SIGTERM
        finally:
            pool.join()
    finally:
        _DRAWING = ({}, {})


class EarlyFigures:
    """Background drawers of the report's finished figures, into a private folder.

    Parameters
    ----------
    folder : Path
        Where the private drawing folder is made (the report's ``figures/``).
    enabled : bool
        False: `start` draws nothing (a resume, one worker, or no ``fork``).

    Examples
    --------
    >>> with EarlyFigures(Path("figures"), enabled=False) as early:  # doctest: +SKIP
    ...     early.start({"model": plot_model})       # drawn in the background from here
    ...     drawn = early.collect()                  # {"model": Path(...)} if it finished
    """

    def __init__(self, folder: Path, enabled: bool) -> None:
        self.enabled = enabled and hasattr(os, "fork")
        self._folder = Path(folder)
        # what the drawers of a report killed outright left (the caller holds the folder's lock)
        for stale in self._folder.glob(f"{_PREFIX}*"):
            shutil.rmtree(stale, ignore_errors=True)
        self._drawing: Path | None = None
        self._pids: list[int] = []
        self._handed: list[str] = []

    def __enter__(self) -> EarlyFigures:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def start(self, figures: dict) -> None:
        """Fork a drawer for the figures of ``figures`` not handed to one yet (page order)."""
        names = [name for name in figures if name not in self._handed]
        if not (self.enabled and names):
            return
        if self._drawing is None:
            self._drawing = Path(tempfile.mkdtemp(prefix=_PREFIX, dir=self._folder))
        pid = os.fork()
        if pid == 0:  # the drawer: figures only, then out without the parent's exit handlers
            code = 0
            try:
                worker_signals()  # Ctrl-C is the parent's; SIGKILL from `collect` ends it
                die_with_parent()  # no drawer outlives a killed report
                os.nice(DRAWER_NICENESS)
                for name in names:
                    part = self._drawing / f".{name}.part"
                    draw_figure(figures[name], part)
                    os.replace(part, self._drawing / f"{name}.png")  # whole, or not there
            except BaseException:  # noqa: BLE001 - the report draws it again and says why
                code = 1
            os._exit(code)
        self._pids.append(pid)
        self._handed += names

    def collect(self) -> dict[str, Path]:
        """End the drawers; return name -> PNG file for the figures they finished (files in
        the private folder, to be moved into place; the rest are the caller's to draw)."""
        self._end_drawers()
        if self._drawing is None:
            return {}
        finished = {name: self._drawing / f"{name}.png" for name in self._handed}
        return {name: path for name, path in finished.items() if path.is_file()}

    def close(self) -> None:
        """End the drawers and remove the private folder with whatever is left in it."""
        self._end_drawers()
        if self._drawing is not None:
            shutil.rmtree(self._drawing, ignore_errors=True)
            self._drawing = None

    def _end_drawers(self) -> None:
        # at once, not waited for: a drawer still busy at the end runs at the lowest priority
        # beside the figure pool, so its figure is drawn again there (at most one a drawer)
        for pid in self._pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            os.waitpid(pid, 0)  # its CPU counts from here, after the cost table
        self._pids.clear()
