"""Runs two studies of one report fly alike are flown once (issue 22, `plasma_fcs.execution.shared`),
on the real engine: the later study's tables are those it flies on its own, bit for bit."""

from __future__ import annotations

import pandas as pd

from plasma_fcs import tally
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.execution.shared import SharedRuns
from plasma_fcs.studies.definitions import LawComparisonStudy, MonteCarloStudy
from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy
from plasma_fcs.studies.results import run_study


def test_the_scenarios_take_the_law_comparisons_identical_runs_unchanged(tmp_path):
    execution = Execution(workers=2, progress=False)
    # the comparison's target line at the nominal 12 deg, with the default lag, and the
    # scenarios' "physical, lag" rows of the same laws are the same runs
    laws = LawComparisonStudy(
        targets_deg=(10.0,), alphas_deg=(), laws=("paper", "hold"), lags_s=(None,)
    )
    scenarios = ScenarioComparisonStudy(laws=("paper", "hold"), runs=1)
    alone = run_study(scenarios, tmp_path / "alone", execution)
    shared = SharedRuns()
    run_study(laws, tmp_path / "laws", execution, shared=shared)
    before = tally.snapshot()
    together = run_study(scenarios, tmp_path / "together", execution, shared=shared)
    flown = tally.since(before)[1]
    assert shared.reused == 2  # one per law
    assert flown == len(scenarios.specs()) - 2
    pd.testing.assert_frame_equal(together.metrics, alone.metrics)
    # and read back on resume, as any study
    again = run_study(
        scenarios,
        tmp_path / "together",
        Execution(workers=1, progress=False, resume=True),
        shared=shared,
    )
    pd.testing.assert_frame_equal(again.metrics, alone.metrics)


def test_the_scenarios_take_the_monte_carlos_runs_without_their_history(tmp_path):
    # the scenarios' paper-law nominal and Monte Carlo runs draw as the Monte Carlo's (run i from
    # (seed, i)); the Monte Carlo keeps every 10th history row, the scenarios none
    execution = Execution(workers=2, progress=False)
    montecarlo = MonteCarloStudy(runs=3, seed=4)
    scenarios = ScenarioComparisonStudy(laws=("paper", "hold"), runs=3, seed=4)
    alone = run_study(scenarios, tmp_path / "alone", execution)
    shared = SharedRuns()
    flown_mc = run_study(montecarlo, tmp_path / "mc", execution, shared=shared)
    assert len(flown_mc.histories)  # the Monte Carlo kept its history
    before = tally.snapshot()
    together = run_study(scenarios, tmp_path / "together", execution, shared=shared)
    assert shared.reused == 4  # the paper law's nominal and its 3 Monte Carlo runs
    assert tally.since(before)[1] == len(scenarios.specs()) - 4
    pd.testing.assert_frame_equal(together.metrics, alone.metrics)
    assert together.histories is None and alone.histories is None


def test_a_run_kept_without_history_is_not_handed_to_a_study_that_keeps_it(tmp_path):
    execution = Execution(workers=1, progress=False)
    scenarios = ScenarioComparisonStudy(laws=("paper",), runs=2, seed=4)
    shared = SharedRuns()
    run_study(scenarios, tmp_path / "scenarios", execution, shared=shared)
    montecarlo = MonteCarloStudy(runs=2, seed=4)
    alone = run_study(montecarlo, tmp_path / "alone", execution)
    together = run_study(montecarlo, tmp_path / "mc", execution, shared=shared)
    assert shared.reused == 0  # the scenarios kept no history rows for the Monte Carlo's figure
    pd.testing.assert_frame_equal(together.histories, alone.histories)
