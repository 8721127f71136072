"""The report's figures drawn early, in the background (issue 22, `plasma_fcs.report.drawing`):
the PNGs are the ones drawn in the report's own process, and a drawer that has not finished is
ended and leaves nothing behind."""

from __future__ import annotations

import os
import time

import pytest

from plasma_fcs.plot.model import plot_model
from plasma_fcs.report.drawing import EarlyFigures, draw_figure

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the drawers are forked")


def _never_done():
    time.sleep(600)  # a figure still being drawn when the report ends


def test_early_figures_are_the_figures_drawn_here(tmp_path):
    here = tmp_path / "here.png"
    draw_figure(plot_model, here)
    with EarlyFigures(tmp_path, enabled=True) as early:
        early.start({"model": plot_model})
        early.start({"model": plot_model, "built": plot_model()})  # only the new one is handed
        deadline = time.monotonic() + 120.0
        while time.monotonic() < deadline and len(list(early._drawing.glob("*.png"))) < 2:
            time.sleep(0.05)
        drawn = early.collect()
        assert set(drawn) == {"model", "built"}
        assert all(path.read_bytes() == here.read_bytes() for path in drawn.values())
    assert [p.name for p in tmp_path.iterdir()] == ["here.png"]  # the private folder is gone


def test_an_unfinished_drawer_is_ended_and_its_figures_left_to_the_caller(tmp_path):
    with EarlyFigures(tmp_path, enabled=True) as early:
        early.start({"slow": _never_done, "after": plot_model})
        pids = list(early._pids)
        time.sleep(0.2)
        assert early.collect() == {}  # neither finished: both are the caller's to draw
        for pid in pids:
            with pytest.raises(ChildProcessError):  # ended and reaped
                os.waitpid(pid, os.WNOHANG)
    assert list(tmp_path.iterdir()) == []


def test_disabled_draws_nothing(tmp_path):
    with EarlyFigures(tmp_path, enabled=False) as early:
        early.start({"model": plot_model})
        assert early._pids == [] and early.collect() == {}
    assert list(tmp_path.iterdir()) == []
