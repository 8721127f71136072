"""The roll rig against closed-form physics: the real JSBSim engine, no mocks."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import clp_at, hand_authority_rad_s2, hand_minimum_time_s

from plasma_fcs.fdm.history import history_frame
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import minimum_time_trajectory_rad, step_metrics
from plasma_fcs.laws.bang_bang import paper_law
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate

#: The issue's bound on the open-loop double integrator over 2 s.
OPEN_LOOP_TOL_RAD = 1e-4
#: JSBSim's sea-level density is 1.2250099 kg/m^3 against the paper's 1.225.
DENSITY_REL = 2e-5
#: The closed loop must follow phi*(t) within this fraction of the commanded change for t <= T*.
TRAJECTORY_TOL = 0.005


@pytest.mark.parametrize("alpha_deg", [4.0, 12.0, 16.0])
def test_held_left_bank_follows_half_a_t_squared(alpha_deg):
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001)
    trace = rig.hold(1.0, 2000)
    a = hand_authority_rad_s2(alpha_deg)
    expected = 0.5 * a * trace.time_s**2
    assert trace.time_s[-1] == pytest.approx(2.0)
    # phi is JSBSim's Euler angle, which wraps at +-pi
    assert np.max(np.abs(np.unwrap(trace.phi_rad) - expected)) < OPEN_LOOP_TOL_RAD
    np.testing.assert_allclose(trace.p_rad_s, a * trace.time_s, rtol=DENSITY_REL, atol=1e-12)


def test_sign_convention_left_bank_rolls_right_wing_down():
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    left = rig.hold(1.0, 500)
    assert left.phi_rad[-1] > 0 and left.p_rad_s[-1] > 0
    assert np.all(left.roll_moment_Nm > 0)
    right = rig.hold(-1.0, 500)
    assert right.phi_rad[-1] < 0 and np.all(right.roll_moment_Nm < 0)
    np.testing.assert_allclose(right.phi_rad, -left.phi_rad, rtol=1e-12, atol=1e-15)


def test_rig_holds_still_with_plasma_off():
    """Frozen translation and a non-rotating planet: no drift (Earth rotation would give
    about 0.25 deg/min)."""
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.01)
    trace = rig.hold(0.0, 6000)  # one minute
    assert np.max(np.abs(trace.phi_rad)) < 1e-9
    assert np.max(np.abs(trace.p_rad_s)) < 1e-9


def test_roll_moment_is_the_tables_moment():
    rig = Rig(alpha_deg=20.0, airspeed_m_s=15.0, dt_s=0.001)
    trace = rig.hold(1.0, 10)
    assert trace.roll_moment_Nm[0] == pytest.approx(
        clp_at(20.0) * 0.5 * 1.225 * 15.0**2 * 0.9 * 3.0, rel=DENSITY_REL
    )


# (alpha, target, dt): the Python loop acts one step late, which lengthens the first arc by
# about dt and shifts arrival by ~2 dt / T* relative; at high authority the step is shortened
# so that the comparison measures the law, not the sampling.
CLOSED_LOOP_CASES = [
    (12.0, 10.0, 1e-3),
    (12.0, -10.0, 1e-3),
    (12.0, 45.0, 1e-3),
    (4.0, 60.0, 1e-3),
    (8.0, -30.0, 1e-3),
    (16.0, -20.0, 5e-4),
    (20.0, 10.0, 2.5e-4),
    (24.0, 90.0, 5e-4),
]


@pytest.mark.parametrize(("alpha_deg", "target_deg", "dt_s"), CLOSED_LOOP_CASES)
def test_closed_loop_follows_the_analytic_minimum_time_trajectory(alpha_deg, target_deg, dt_s):
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=dt_s)
    a = hand_authority_rad_s2(alpha_deg)
    t_star = hand_minimum_time_s(target_deg, alpha_deg)
    change = math.radians(target_deg)
    n = int(round((1.3 * t_star) / dt_s))
    law = paper_law(rig.nominal_authority_rad_s2)
    trace = rig.fly(law, [change] * (n + 1))
    before = trace.time_s <= t_star
    reference = minimum_time_trajectory_rad(trace.time_s[before], change, a)
    deviation = np.max(np.abs(trace.phi_rad[before] - reference)) / abs(change)
    assert deviation < TRAJECTORY_TOL
    metrics = step_metrics(history_frame(trace, alpha_deg))
    assert 0.95 * t_star <= metrics.arrival_time_s <= 1.01 * t_star


def test_r1_nominal_case():
    """R1: 0 -> 10 deg at alpha = 12 deg in about 1.5 s, almost no overshoot."""
    result = simulate(Case(alpha_deg=12.0, target_deg=10.0))
    assert result.minimum_time_s == pytest.approx(1.5, abs=0.05)
    assert result.metrics.arrival_time_s == pytest.approx(1.5, abs=0.1)
    assert result.metrics.overshoot_pct <= 2.0
    assert list(result.history.columns) == [
        "time_s",
        "phi_deg",
        "p_deg_s",
        "alpha_deg",
        "target_deg",
        "u",
        "roll_moment_Nm",
    ]


def test_a_reused_rig_repeats_a_fresh_one_exactly():
    law = paper_law(hand_authority_rad_s2(12.0))
    targets = [math.radians(10.0)] * 3001
    reused = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    reused.hold(-1.0, 700)
    first = reused.fly(law, targets)
    fresh = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001).fly(law, targets)
    np.testing.assert_array_equal(first.phi_rad, fresh.phi_rad)
    np.testing.assert_array_equal(first.u, fresh.u)


@pytest.mark.parametrize("dynamics", ["paper", "physical"])
def test_a_reused_rig_restarts_its_clock_lag_and_disturbance(dynamics):
    """Time-dependent parts (sinusoidal authority, plasma lag) restart at t = 0 on reuse."""
    from plasma_fcs.runs.authority import Authority
    from plasma_fcs.runs.simulate import fly_case, rig_for

    case = Case(dynamics=dynamics, plasma_lag_s=0.04, authority=Authority(1.0, 0.2, 3.3))
    reused = rig_for(case)
    first = fly_case(reused, case)
    second = fly_case(reused, case)
    fresh = fly_case(rig_for(case), case)
    np.testing.assert_array_equal(first["phi_deg"], second["phi_deg"])
    np.testing.assert_array_equal(first["phi_deg"], fresh["phi_deg"])
