"""Studies with every law and with sensors (issue 9): --law and the sensor flags on the study
commands, seeded sensor noise serial or parallel, and compare --scenarios."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.laws.bang_bang import LAW_NAMES
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.runs.simulate import simulate
from plasma_fcs.studies.definitions import MonteCarloStudy
from plasma_fcs.studies.law_scenarios import SCENARIOS, ScenarioComparisonStudy
from plasma_fcs.studies.results import run_study


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_noisy_monte_carlo_is_the_same_serial_or_parallel(tmp_path):
    study = MonteCarloStudy(
        runs=4, seed=3, law="compensated", history_stride=0, sensors=Sensors(0.05, 0.2)
    )
    serial = run_study(study, tmp_path / "serial", Execution(workers=1, progress=False)).metrics
    parallel = run_study(study, tmp_path / "parallel", Execution(workers=2, progress=False)).metrics
    pd.testing.assert_frame_equal(serial, parallel)
    # each run has its own noise: the runs' metrics differ beyond their authority draws
    seeds = {spec.case.sensors.seed for spec in study.specs()}
    assert len(seeds) == len(study.specs())
    assert set(serial["law"]) == {"compensated"}


@pytest.mark.parametrize(
    "command",
    [
        ["montecarlo", "--runs", "2"],
        ["disturbance", "--freq", "1"],
        ["series", "--commands", "0:10,2:-5"],
        ["sweep", "--runs", "1", "--targets", "10", "--alphas", "12"],
    ],
)
def test_study_commands_take_the_law_and_sensor_flags(tmp_path, command):
    run = cli(
        *command,
        "--law",
        "adaptive",
        "--sensor-noise",
        "0.05:0.2",
        "--out",
        "out",
        "--json",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    runs = pd.read_csv(tmp_path / "out" / "runs.csv")
    assert set(runs["law"]) == {"adaptive"}
    parameters = json.loads((tmp_path / "out" / "study.json").read_text())["parameters"]
    assert parameters["sensors"]["noise_p_deg_s"] == 0.2


@pytest.mark.parametrize(
    ("flags", "needle"),
    [
        (["--law", "bogus"], "--law"),
        (["--sensor-noise", "1"], "--sensor-noise"),
        (["--sensor-bits", "2"], "--sensor-bits"),
    ],
)
def test_study_commands_reject_bad_law_and_sensor_flags(tmp_path, flags, needle):
    run = cli("montecarlo", "--runs", "2", *flags, "--out", "out", cwd=tmp_path)
    assert run.returncode == 2 and needle in run.stderr
    assert not (tmp_path / "out").exists()


def test_compare_scenarios_tabulates_every_law_on_every_case(tmp_path):
    run = cli(
        "compare",
        "--scenarios",
        "--runs",
        "3",
        "--workers",
        "2",
        "--out",
        "out",
        "--json",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    table = pd.read_csv(tmp_path / "out" / "scenarios.csv")
    assert (tmp_path / "out" / "scenarios.png").stat().st_size > 0
    assert len(table) == len(LAW_NAMES) * len(SCENARIOS)
    assert list(table.columns) == [
        "scenario",
        "law",
        "runs",
        "overshoot_pct",
        "arrival_over_minimum",
        "switch_rate_after_arrival_hz",
        "error_after_arrival_deg",
        "plasma_energy_J",
    ]
    rows = table.set_index(["scenario", "law"])
    assert rows.loc[("MC +-20 %", "paper"), "runs"] == 3
    # what the new laws buy, on the table itself
    assert rows.loc[("nominal", "compensated"), "switch_rate_after_arrival_hz"] == 0.0
    assert rows.loc[("nominal", "paper"), "switch_rate_after_arrival_hz"] > 50.0
    assert rows.loc[("sensor noise", "compensated"), "switch_rate_after_arrival_hz"] <= 5.0
    assert np.isfinite(table["arrival_over_minimum"]).all()


def _noise_runs(study, metrics=None):
    """The sensor-noise runs of a scenarios study: their specs, or their rows of ``metrics``."""
    if metrics is None:
        return [spec for spec in study.specs() if spec.label == SCENARIOS[5]]
    rows = metrics[metrics["label"] == SCENARIOS[5]]
    return rows.drop(columns="index").reset_index(drop=True)


def test_the_sensor_noise_runs_are_the_same_at_every_size(tmp_path):
    # their draw comes from (seed, the law), not from their place in the study, so a smaller
    # study's sensor-noise row is the full one's (docs/report-sizes.md); on the real engine
    quiet = Execution(workers=2, progress=False)
    laws = ("paper", "compensated")
    small, large = (ScenarioComparisonStudy(laws=laws, runs=r, seed=2) for r in (3, 7))
    flown = {study.runs: run_study(study, None, quiet).metrics for study in (small, large)}
    pd.testing.assert_frame_equal(_noise_runs(small, flown[3]), _noise_runs(large, flown[7]))
    # the same with any subset of the laws
    alone = ScenarioComparisonStudy(laws=("compensated",), runs=3, seed=2)
    assert _noise_runs(alone)[0].case == _noise_runs(small)[1].case
    # and one draw per law: the paper law flown with the compensated law's noise is another run
    paper, compensated = (spec.case for spec in _noise_runs(small))
    assert paper.sensors.seed != compensated.sensors.seed
    own, swapped = simulate(paper), simulate(replace(paper, sensors=compensated.sensors))
    assert not own.history["u"].equals(swapped.history["u"])


def test_scenario_study_validates_its_parameters():
    with pytest.raises(ValueError, match="^laws must"):
        ScenarioComparisonStudy(laws=("paper", "nope"))
    with pytest.raises(ValueError, match="^runs must"):
        ScenarioComparisonStudy(runs=0)
