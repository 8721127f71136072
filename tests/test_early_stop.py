"""Early stopping (issue 22): a run that needs only t63 ends at the crossing, and its t63 is the
whole run's, bit for bit; what it does not fly is not reported. The real JSBSim engine."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from plasma_fcs import tally
from plasma_fcs.execution.runner import METRIC_COLUMNS, execute
from plasma_fcs.execution.spec import T63_STOP_FRACTION, RunSpec
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import T63_FRACTION
from plasma_fcs.laws.bang_bang import paper_law
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.case import Case
from plasma_fcs.studies.definitions import SweepStudy


def _flown(spec: RunSpec) -> tuple[dict, int]:
    before = tally.snapshot()
    row = {k: v[0] for k, v in execute(spec)["metrics"].items()}
    return row, tally.since(before)[0]


def test_sweep_runs_end_at_their_t63_with_the_whole_runs_t63():
    # the corners of the paper's sweep (the shortest and longest roll, low and high alpha),
    # nominal and random authorities, and a physical-dynamics roll to the left
    specs = SweepStudy(targets_deg=(10.0, 90.0), alphas_deg=(4.0, 24.0), runs=2).specs()
    specs.append(RunSpec(len(specs), Case(target_deg=-30.0, dynamics="physical"), "mc", 0))
    assert all(s.until_t63 for s in specs[:-1])
    for spec in specs:
        short, short_steps = _flown(dataclasses.replace(spec, until_t63=True))
        whole, whole_steps = _flown(dataclasses.replace(spec, until_t63=False))
        assert math.isfinite(whole["t63_s"])
        assert short["t63_s"] == whole["t63_s"]  # exactly: the same rows, the same arithmetic
        # it ended within a few steps of T63_STOP_FRACTION of the way, well before the whole run
        dt = spec.case.dt_s
        assert short_steps < whole_steps / 1.5
        assert short_steps * dt > whole["t63_s"]
        # nothing it did not fly is reported
        for name in METRIC_COLUMNS:
            if name != "t63_s":
                assert math.isnan(short[name]), name
        assert math.isnan(short["switch_rate_after_arrival_hz"])


def test_a_run_that_never_reaches_its_t63_flies_to_its_end():
    # a tenth of the nominal moment over a fixed 1 s: the roll reaches a few per cent of 60 deg
    case = Case(target_deg=60.0, duration_s=1.0, authority=Authority(scale=0.1))
    short, short_steps = _flown(RunSpec(0, case, "mc", 0, until_t63=True))
    assert math.isnan(short["t63_s"])
    assert short_steps == case.steps(1.0)


@pytest.mark.parametrize("target_deg", [20.0, -20.0])
def test_the_rig_ends_at_the_first_row_beyond_and_keeps_the_rows_before(target_deg):
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    law = paper_law(rig.nominal_authority_rad_s2)
    targets = np.full(3001, math.radians(target_deg))
    whole = rig.fly(law, targets)
    beyond = T63_STOP_FRACTION * math.radians(target_deg)
    short = rig.fly(law, targets, until_beyond_rad=beyond)
    k = len(short.phi_rad) - 1
    side = np.sign(target_deg)
    assert side * short.phi_rad[k] >= side * beyond > side * short.phi_rad[k - 1]
    assert np.flatnonzero(side * whole.phi_rad >= side * beyond)[0] == k
    for name in ("time_s", "phi_rad", "p_rad_s", "u", "roll_moment_Nm", "target_rad"):
        assert np.array_equal(getattr(short, name), getattr(whole, name)[: k + 1]), name
    assert T63_STOP_FRACTION > T63_FRACTION
