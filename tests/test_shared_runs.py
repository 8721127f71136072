"""Runs two studies of one report fly alike are flown once (issue 22, `plasma_fcs.execution.shared`),
on the real engine: the later study's tables are those it flies on its own, bit for bit."""

from __future__ import annotations

import pandas as pd

from plasma_fcs import tally
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.execution.shared import SharedRuns
from plasma_fcs.studies.definitions import LawComparisonStudy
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
