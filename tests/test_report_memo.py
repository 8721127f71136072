"""The report's single runs and flown sections kept (issue 22, `plasma_fcs.report.memo`), on the
real engine: a case asked twice in one report is flown once, and ``--resume`` reads back every
number and page line that flying it again would give, bit for bit."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pandas as pd
import pytest

from plasma_fcs import tally
from plasma_fcs.report.memo import RunMemo
from plasma_fcs.report.render import to_markdown
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate


def _same_run(a, b) -> None:
    pd.testing.assert_frame_equal(a.history, b.history)
    # NaN equal to NaN, every other number bit for bit
    np.testing.assert_array_equal(dataclasses.astuple(a.metrics), dataclasses.astuple(b.metrics))
    for name in (
        "authority_rad_s2",
        "nominal_moment_Nm",
        "minimum_time_s",
        "roll_time_constant_s",
        "increment_scale",
        "minimum_time_linear_s",
    ):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.case == b.case


@pytest.mark.parametrize("case", [Case(), Case(dynamics="physical")], ids=["paper", "physical"])
def test_a_kept_single_run_is_the_run_flown_again(tmp_path, case):
    fresh = simulate(case)
    first = RunMemo(tmp_path, resume=False)
    flown = first.simulate(case)
    before = tally.snapshot()
    same = dataclasses.replace(case)  # another object, the same content
    assert first.simulate(same) is flown
    resumed = RunMemo(tmp_path, resume=True).simulate(case)
    assert tally.since(before) == (0, 0)  # nothing flown: asked twice, then read back
    _same_run(flown, fresh)
    _same_run(resumed, fresh)
    # a fresh report (no resume) flies again
    again = RunMemo(tmp_path, resume=False)
    again.simulate(case)
    assert again.reused == 0


@pytest.mark.freeflight
def test_the_free_flight_section_read_back_is_the_section_flown(tmp_path):
    from plasma_fcs.report.free_flight import free_flight_report

    flown = free_flight_report("I", ("A", "B", "C"), RunMemo(tmp_path, resume=False))
    before = tally.snapshot()
    memo = RunMemo(tmp_path, resume=True)
    resumed = free_flight_report("I", ("A", "B", "C"), memo)
    assert tally.since(before) == (0, 0) and memo.reused == 1
    assert to_markdown("t", [resumed.section]) == to_markdown("t", [flown.section])
    assert resumed.tables.keys() == flown.tables.keys()
    for name in flown.tables:
        pd.testing.assert_frame_equal(resumed.tables[name], flown.tables[name])
    # as --json prints it
    assert json.dumps(resumed.summary, sort_keys=True) == json.dumps(flown.summary, sort_keys=True)
    assert set(resumed.figures) == set(flown.figures)
    # another Class or Category is another section: flown, not read back
    other = RunMemo(tmp_path, resume=True)
    other.part("free_flight", ("II", ("A",)), lambda: {"flown": True})
    assert other.reused == 0


def test_figures_drawn_by_forked_workers_are_the_figures_drawn_here(tmp_path):
    """Issue 22: the report draws its PNGs in forked processes; the files are byte for byte the
    ones drawn in the report's own process, whether given as a figure or as a callable."""
    from plasma_fcs.plot.model import plot_model
    from plasma_fcs.report.drawing import draw_figures

    files = {}
    for workers in (1, 2):
        # a figure object is drawn once (drawing lays it out): each round builds its own
        figures = {"built": plot_model(), "lazy": plot_model}
        paths = {name: tmp_path / f"{name}-{workers}.png" for name in figures}
        draw_figures(figures, paths, workers)
        files[workers] = {name: path.read_bytes() for name, path in paths.items()}
    assert files[1] == files[2]
    assert files[1]["built"][:8] == b"\x89PNG\r\n\x1a\n" and files[1]["built"] == files[1]["lazy"]


def _figure_in_a_quiet_worker():
    """A figure drawn only where SIGTERM ends the process quietly (a forked worker)."""
    import signal

    from plasma_fcs.plot.model import plot_model

    handler = signal.getsignal(signal.SIGTERM)
    assert handler == signal.SIG_DFL, f"a figure worker inherited the stop handler {handler}"
    return plot_model()


def test_figure_workers_do_not_inherit_the_commands_stop_handler(tmp_path):
    """The pool's end sends SIGTERM to its workers: with the command's stop handler inherited by
    the fork, a worker still putting its result raised `Stopped` and printed a traceback after
    "report written" (seen on a --runs 2 report)."""
    import signal

    from plasma_fcs.cli.errors import install_stop_signals
    from plasma_fcs.report.drawing import draw_figures

    before = signal.getsignal(signal.SIGTERM)
    install_stop_signals()  # as the command line does before a report
    try:
        figures = {name: _figure_in_a_quiet_worker for name in ("a", "b")}
        paths = {name: tmp_path / f"{name}.png" for name in figures}
        draw_figures(figures, paths, 2)
    finally:
        signal.signal(signal.SIGTERM, before)
    assert all(path.read_bytes()[:4] == b"\x89PNG" for path in paths.values())


def test_calls_spread_over_forked_workers_are_the_calls_flown_here():
    """Issue 22: `map_calls` (the report's nominal rolls and held commands) flies each call in
    a forked worker; each on its own fresh rig, so the histories are the serial loop's, bit for
    bit, and the workers' steps and flights are counted here."""
    from functools import partial

    from plasma_fcs.execution.calls import map_calls
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.runs.simulate import simulate_hold

    calls = [
        partial(simulate_hold, Case(), 1.0, 0.3),
        partial(simulate_hold, Case(dynamics="physical"), -1.0, 0.2),
        partial(simulate_hold, Case(dynamics="physical", plasma_lag_s=0.0), 1.0, 0.1),
    ]
    before = tally.snapshot()
    serial = [call() for call in calls]
    counted = tally.since(before)
    before = tally.snapshot()
    spread = map_calls(calls, Execution(workers=2, progress=False))
    assert tally.since(before) == counted == (600, 3)
    for a, b in zip(spread, serial):
        pd.testing.assert_frame_equal(a, b, check_exact=True)
