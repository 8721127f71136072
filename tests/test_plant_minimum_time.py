"""The plant's numerical minimum time (flown on JSBSim) against an independent scipy integration
of the same strip model, and against the linear closed form it replaces."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import IXX_KG_M2, QBAR_PA, SPEED_M_S, hand_minimum_time_s, xml_table, xml_value
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from plasma_fcs.runs.plant_minimum_time import plant_minimum_time

#: The issue's bound: JSBSim's numerical minimum against scipy's integration of the same model.
SCIPY_REL = 0.002
#: Without damping the numerical minimum is the double integrator's T*: the rig follows
#: phi = a t^2 / 2 to round-off, so only the interpolation between 1 ms steps is left.
PAPER_REL = 1e-5
#: The strip model's minimum is longer than the linear one, by less than this (attached flow).
NONLINEAR_EXCESS_MAX = 0.03

CHORD_M = 0.3
STRIP_WIDTH_M = 0.125
BANK_INNER_M, BANK_OUTER_M = 0.375, 1.125  # each bank centred on its semi-span


class StripModel:
    """The physical dynamics written out from the aircraft's tables (DESIGN.md section 3):
    I_x p' = -qbar c dy sum_i y_i [C_z,off(alpha_i) + K max(+-u, 0) dC_z(alpha_i)] on the bank
    that is on, alpha_i = alpha + p y_i / U, 24 strips of 0.125 m."""

    def __init__(self, alpha_deg: float) -> None:
        self.alpha_deg = alpha_deg
        self.breaks, self.off = xml_table("aero/coefficient/Cz-off")
        _, on = xml_table("aero/coefficient/Cz-on")
        self.increment = on - self.off
        self.calibration = xml_value("aero/plasma/calibration-factor")
        half = (np.arange(12) + 0.5) * STRIP_WIDTH_M
        self.y = np.concatenate([-half[::-1], half])
        in_bank = (np.abs(self.y) >= BANK_INNER_M) & (np.abs(self.y) <= BANK_OUTER_M)
        self.left_bank = in_bank & (self.y < 0)
        self.right_bank = in_bank & (self.y > 0)

    def moment_Nm(self, p: float, u: float) -> float:
        alpha = self.alpha_deg + np.degrees(p * self.y / SPEED_M_S)
        lift = np.interp(alpha, self.breaks, self.off)
        bank = self.left_bank if u > 0 else self.right_bank
        lift = lift + np.where(
            bank, self.calibration * np.interp(alpha, self.breaks, self.increment), 0.0
        )
        return -QBAR_PA * CHORD_M * STRIP_WIDTH_M * float(np.sum(self.y * lift))

    def stop(self, t1: float) -> tuple[float, float]:
        """(phi, t) where the rate is back at zero after switching from +1 to -1 at t1."""

        def rhs(u):
            return lambda t, x: [x[1], self.moment_Nm(x[1], u) / IXX_KG_M2]

        first = solve_ivp(rhs(1.0), (0.0, t1), [0.0, 0.0], rtol=1e-10, atol=1e-12)

        def rate_zero(t, x):
            return x[1]

        rate_zero.terminal, rate_zero.direction = True, -1
        second = solve_ivp(
            rhs(-1.0), (t1, t1 + 10.0), first.y[:, -1], events=rate_zero, rtol=1e-10, atol=1e-12
        )
        return float(second.y_events[0][0][0]), float(second.t_events[0][0])

    def minimum_time_s(self, change_rad: float, t1_high: float) -> float:
        t1 = brentq(lambda t: self.stop(t)[0] - change_rad, 1e-3, t1_high, xtol=1e-9)
        return self.stop(t1)[1]


@pytest.mark.parametrize(("alpha_deg", "target_deg"), [(12.0, 30.0), (12.0, 10.0), (4.0, 10.0)])
def test_numerical_minimum_time_matches_scipy_on_the_same_strip_model(alpha_deg, target_deg):
    change = math.radians(target_deg)
    plant = plant_minimum_time(change, alpha_deg=alpha_deg)
    reference = StripModel(alpha_deg).minimum_time_s(change, 1.5 * plant.time_s)
    assert plant.time_s == pytest.approx(reference, rel=SCIPY_REL)
    # the closed form is the linear model's: the real plant needs a little longer
    assert 0.0 < plant.excess_over_linear < NONLINEAR_EXCESS_MAX


def test_numerical_minimum_time_is_the_double_integrators_without_damping():
    plant = plant_minimum_time(math.radians(10.0), alpha_deg=12.0, dynamics="paper")
    assert plant.time_s == pytest.approx(hand_minimum_time_s(10.0, 12.0), rel=PAPER_REL)
    assert plant.switch_time_s == pytest.approx(plant.time_s / 2, rel=PAPER_REL)


def test_the_law_comparison_measures_arrival_against_the_plants_own_minimum(tmp_path):
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.studies.definitions import LawComparisonStudy
    from plasma_fcs.studies.results import run_study

    study = LawComparisonStudy(targets_deg=(30.0,), alphas_deg=(), laws=("damped",), lags_s=(0.0,))
    table = run_study(study, tmp_path / "laws", Execution(workers=1, progress=False)).law_table()
    (row,) = table.to_dict("records")
    plant = plant_minimum_time(math.radians(30.0), alpha_deg=12.0)
    assert row["minimum_time_s"] == plant.time_s
    assert row["minimum_time_linear_s"] == pytest.approx(plant.linear_time_s, rel=1e-12)
    assert row["arrival_over_minimum"] == row["arrival_time_s"] / plant.time_s
    # the plant needs longer than the linear model says: 1.8 % for 30 deg at 12 deg (the issue)
    assert row["minimum_time_s"] / row["minimum_time_linear_s"] - 1 == pytest.approx(
        0.018, abs=0.002
    )


def test_the_law_comparisons_plant_times_spread_over_workers_are_those_of_one_process(tmp_path):
    """Issue 22: the plant minimum times are flown by the campaign's workers, one spec per
    (alpha, target), the longest first, instead of one after the other in the study's process;
    every number is the one `plant_minimum_time` gives for that target alone (on its own fresh
    rig), bit for bit, and the times are those of one rig flying an alpha's targets in order."""
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.fdm.rig import Rig
    from plasma_fcs.studies.definitions import LawComparisonStudy
    from plasma_fcs.studies.results import run_study

    study = LawComparisonStudy(
        targets_deg=(10.0, 30.0), alphas_deg=(8.0,), laws=("damped",), lags_s=(0.0,)
    )
    result = run_study(study, tmp_path / "laws", Execution(workers=2, progress=False))
    # the study's own targets (its metrics' |target_deg|: 30 deg is 29.999999999999996 there,
    # through radians and back)
    metrics = result.metrics
    alone, one_rig = {}, {}
    for alpha in sorted(set(float(a) for a in metrics["alpha_deg"])):
        rig = Rig(
            alpha_deg=alpha,
            airspeed_m_s=study.airspeed_m_s,
            dt_s=study.dt_s,
            dynamics="physical",
            plasma_scaling=study.plasma_scaling,
            wing=study.wing,
        )
        rows = metrics[metrics["alpha_deg"] == alpha]
        for target in sorted({abs(float(t)) for t in rows["target_deg"]}):
            alone[(alpha, target)] = plant_minimum_time(
                math.radians(target),
                alpha_deg=alpha,
                airspeed_m_s=study.airspeed_m_s,
                plasma_scaling=study.plasma_scaling,
                dt_s=study.dt_s,
            )
            one_rig[(alpha, target)] = plant_minimum_time(
                math.radians(target), alpha_deg=alpha, dynamics="physical", rig=rig
            )
    assert len(alone) == 3  # the target line at 12 deg (10, 30) and the alpha line at 8 deg (10)
    assert result.plant_minimum_time == alone
    assert list(result.plant_minimum_time) == list(alone)  # the saved file's order too
    for key, found in result.plant_minimum_time.items():
        assert (found.time_s, found.switch_time_s) == (
            one_rig[key].time_s,
            one_rig[key].switch_time_s,
        )
