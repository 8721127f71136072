"""The report's sizes (issue 22): the defaults, --full, and their flags, applied or refused."""

from __future__ import annotations

import subprocess
import sys

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.report.build import _studies
from plasma_fcs.report.data import ReportOptions
from plasma_fcs.report.gusts import REPORT_SEEDS
from plasma_fcs.studies.results import run_study
from plasma_fcs.studies.sizes import (
    DEFAULT_GUST_SEEDS,
    DEFAULT_RUNS,
    DEFAULT_SCENARIO_RUNS,
    DEFAULT_SWEEP_RUNS,
    FULL_GUST_SEEDS,
    FULL_RUNS,
)


def _sizes(options: ReportOptions) -> tuple:
    return options.runs, options.sweep_runs, options.scenario_runs, options.gust_seeds


def test_the_default_and_full_sizes():
    assert _sizes(ReportOptions()) == (
        DEFAULT_RUNS,
        DEFAULT_SWEEP_RUNS,
        DEFAULT_SCENARIO_RUNS,
        DEFAULT_GUST_SEEDS,
    )
    # the paper's 100 Monte Carlo runs stay; a smaller size is docs/report-sizes.md's
    assert DEFAULT_RUNS == FULL_RUNS
    assert DEFAULT_SWEEP_RUNS <= FULL_RUNS and DEFAULT_SCENARIO_RUNS <= FULL_RUNS
    assert _sizes(ReportOptions(full=True)) == (FULL_RUNS,) * 3 + (FULL_GUST_SEEDS,)
    assert (FULL_RUNS, FULL_GUST_SEEDS) == (100, 5)
    # --runs N is every study's size, with or without --full; a study's own size wins
    assert _sizes(ReportOptions(runs=7))[:3] == _sizes(ReportOptions(full=True, runs=7))[:3]
    assert _sizes(ReportOptions(runs=7))[:3] == (7, 7, 7)
    assert _sizes(ReportOptions(runs=7, sweep_runs=3, scenario_runs=4))[:3] == (7, 3, 4)
    # what is given explicitly wins over --full's sizes
    assert (
        ReportOptions(full=True, runs=7).runs,
        ReportOptions(full=True, gust_seeds=3).gust_seeds,
    ) == (
        7,
        3,
    )
    assert REPORT_SEEDS == DEFAULT_GUST_SEEDS < FULL_GUST_SEEDS


def test_the_report_flies_its_studies_at_those_sizes():
    for options in (ReportOptions(), ReportOptions(full=True), ReportOptions(runs=3)):
        studies = _studies(options)
        assert (
            studies["montecarlo"].runs,
            studies["sweep"].runs,
            studies["scenarios"].runs,
        ) == _sizes(options)[:3]


@pytest.mark.parametrize("name", ["sweep_runs", "scenario_runs"])
@pytest.mark.parametrize("value", [0, 2.5, True])
def test_bad_study_sizes_are_refused(name, value):
    with pytest.raises(InputError, match=f"{name} must be an integer in"):
        ReportOptions(**{name: value})


def test_a_size_taken_from_runs_is_refused_as_runs():
    # 10^6 passes the Monte Carlo's bound and fails the scenarios': the error names the field
    # given (the CLI's --runs), not scenario_runs, which no flag sets
    with pytest.raises(InputError, match=r"^runs must be an integer in \[1, 100000\]"):
        ReportOptions(runs=1_000_000)


def test_a_sweep_flown_at_another_size_is_refused_on_resume(tmp_path):
    # a changed size is a changed study: the report's resume refuses its folder, as for --runs
    quiet = Execution(workers=1, progress=False)
    run_study(_studies(ReportOptions(sweep_runs=1))["sweep"], tmp_path / "sweep", quiet)
    with pytest.raises(InputError, match="different study"):
        run_study(
            _studies(ReportOptions(sweep_runs=2))["sweep"],
            tmp_path / "sweep",
            Execution(workers=1, progress=False, resume=True),
        )
    again = run_study(
        _studies(ReportOptions(sweep_runs=1))["sweep"],
        tmp_path / "sweep",
        Execution(workers=1, progress=False, resume=True),
    )
    assert set(again.metrics["run"]) == {-1, 0}


@pytest.mark.parametrize("seeds", [0, 101, 2.5, True])
def test_bad_gust_seeds_are_refused(seeds):
    with pytest.raises(InputError, match="gust_seeds must be an integer in"):
        ReportOptions(gust_seeds=seeds)


@pytest.mark.parametrize("value", ["0", "101", "x"])
def test_the_gust_seeds_flag_is_refused_in_one_line(tmp_path, value):
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--out", "r", "--gust-seeds", value],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2 and "--gust-seeds" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_the_help_states_the_sizes():
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--help"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    text = " ".join(run.stdout.split())
    assert f"(default {DEFAULT_GUST_SEEDS}; {FULL_GUST_SEEDS} with --full)" in text
    sizes = f"(default {DEFAULT_RUNS}, {DEFAULT_SWEEP_RUNS} and {DEFAULT_SCENARIO_RUNS}; "
    assert "--full" in text and f"{sizes}{FULL_RUNS} each with --full)" in text
