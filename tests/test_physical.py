"""Physical dynamics against physics: roll damping, roll-mode time constant, body-axis roll,
plasma lag, and the laws that know about them."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import (
    AREA_M2,
    IXX_KG_M2,
    QBAR_PA,
    SPAN_M,
    SPEED_M_S,
    hand_authority_rad_s2,
    xml_table,
    xml_value,
)
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading import flying_qualities as fq
from plasma_fcs.grading.metrics import after_arrival, minimum_time_damped_s, step_metrics
from plasma_fcs.laws.bang_bang import damped_law, damped_switching_function, hold_law, paper_law
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate, simulate_hold

#: The issue's tolerance on damping and time constant against strip theory.
PHYSICS_REL = 0.02


def table_slope_per_rad(alpha_deg: float, name: str = "aero/coefficient/Cz-off") -> float:
    """A table's own slope at a breakpoint, per rad: the mean of the two segments either side,
    which is what strips rolling both ways (alpha +- p y / U) see."""
    alpha, cz = xml_table(name)
    i = int(np.flatnonzero(alpha == alpha_deg)[0])
    left = (cz[i] - cz[i - 1]) / math.radians(alpha[i] - alpha[i - 1])
    right = (cz[i + 1] - cz[i]) / math.radians(alpha[i + 1] - alpha[i])
    return 0.5 * (left + right)


def strip_theory_damping_Nm_s(alpha_deg: float) -> float:
    """L_p = C_l_p qbar S b (b / 2U), with strip theory's C_l_p = -a / 6."""
    return (
        -table_slope_per_rad(alpha_deg) / 6 * QBAR_PA * AREA_M2 * SPAN_M * SPAN_M / (2 * SPEED_M_S)
    )


@pytest.mark.parametrize("alpha_deg", [4.0, 8.0, 12.0])
def test_small_p_roll_damping_is_strip_theory(alpha_deg):
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical")
    assert rig.roll_damping_Nm_s() == pytest.approx(
        strip_theory_damping_Nm_s(alpha_deg), rel=PHYSICS_REL
    )
    assert Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001).roll_damping_Nm_s() == 0.0


def plasma_bank_damping_Nm_s(alpha_deg: float) -> float:
    """Extra damping while a bank is on: its lift increment K dC_z also sees alpha + p y / U.

    dL/dp = -qbar c K dC_z'(alpha) / U * integral of y^2 over the bank (0.375..1.125 m)."""
    _, on = xml_table("aero/coefficient/Cz-on")
    alpha, off = xml_table("aero/coefficient/Cz-off")
    i = int(np.flatnonzero(alpha == alpha_deg)[0])
    increment = on - off
    slope = 0.5 * (increment[i + 1] - increment[i - 1]) / math.radians(1.0)
    calibration = xml_value("aero/plasma/calibration-factor")
    second_moment = (1.125**3 - 0.375**3) / 3
    return -QBAR_PA * 0.3 * calibration * slope / SPEED_M_S * second_moment


@pytest.mark.parametrize("alpha_deg", [4.0, 12.0])
def test_roll_time_constant_fit_and_linearisation_match_ix_over_lp(alpha_deg):
    plasma_off = IXX_KG_M2 / -strip_theory_damping_Nm_s(alpha_deg)
    # under the held command the bank's own increment adds damping: the step response's tau
    plasma_on = IXX_KG_M2 / -(
        strip_theory_damping_Nm_s(alpha_deg) + plasma_bank_damping_Nm_s(alpha_deg)
    )
    case = Case(alpha_deg=alpha_deg, dynamics="physical", plasma_lag_s=0.0)
    tau, fit = fq.tau_r(simulate_hold(case, 1.0, 3.0), "I", "A")
    assert tau.value == pytest.approx(plasma_on, rel=PHYSICS_REL)
    assert tau.value == pytest.approx(plasma_off, rel=0.03)  # and within 3 % of plasma off
    assert fit.r_squared > 0.999 and tau.level == 1  # well under Table VII's 1.0 s
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical")
    assert rig.linearised_roll_time_constant_s() == pytest.approx(plasma_off, rel=PHYSICS_REL)
    assert (
        Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001).linearised_roll_time_constant_s()
        == math.inf
    )


def test_near_stall_the_damping_changes_and_past_it_the_roll_mode_diverges():
    taus = {
        a: Rig(
            alpha_deg=a, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical"
        ).roll_time_constant_s()
        for a in (12.0, 16.0, 20.0)
    }
    assert taus[16.0] > 1.5 * taus[12.0]  # the lift slope falls off towards stall
    assert taus[20.0] < 0  # negative lift slope past stall: the wing autorotates


def test_body_axis_roll_trades_alpha_into_beta():
    rig = Rig(alpha_deg=6.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", roll_axis="body")
    trace = rig.hold(1.0, 1)
    assert rig.effective_alpha_deg() == pytest.approx(6.0, abs=1e-9)
    steps = 0
    while math.degrees(trace.phi_rad[-1]) < 61.0:
        trace = rig.continue_hold(1.0, 100)
        steps += 100
    phi = trace.phi_rad[-1]
    expected = math.degrees(math.atan(math.tan(math.radians(6.0)) * math.cos(phi)))
    assert rig.effective_alpha_deg() == pytest.approx(expected, abs=0.01)  # about 2.9 deg


def test_plasma_lag_is_first_order():
    lag = 0.04
    history = simulate_hold(Case(plasma_lag_s=lag), 1.0, 0.3)
    moment = history["roll_moment_Nm"].to_numpy()
    full = moment[-1] / (1 - math.exp(-history["time_s"].iloc[-1] / lag))
    t = history["time_s"].to_numpy()
    np.testing.assert_allclose(moment[1:] / full, -np.expm1(-t[1:] / lag), rtol=1e-9, atol=1e-12)
    assert moment[0] == 0.0  # banks off at t = 0


# --- the laws, without JSBSim --------------------------------------------------------------


def test_damped_switching_curve_is_the_final_arcs():
    """Integrate backwards from the target at rest along both final arcs: sigma stays zero."""
    a, tau = 0.31, 0.2
    for u in (-1.0, 1.0):  # u = -1 brakes a positive rate into the target, u = +1 a negative one
        solution = solve_ivp(
            lambda t, x, u=u: [x[1], -x[1] / tau + a * u],
            (0.0, -0.6),
            [0.0, 0.0],
            rtol=1e-11,
            atol=1e-13,
            dense_output=True,
        )
        for t in np.linspace(-0.05, -0.6, 12):
            e, p = solution.sol(t)
            assert abs(damped_switching_function(e, p, a, tau)) < 1e-9
            law = damped_law(a, tau)
            assert law(e - 1e-6, p, 0.0) == 1.0 and law(e + 1e-6, p, 0.0) == -1.0


def test_damped_law_cases_and_limit():
    a, tau = 0.31, 0.2
    law = damped_law(a, tau)
    assert law(0.0, 0.0, 0.2) == 1.0 and law(0.4, 0.0, 0.2) == -1.0 and law(0.2, 0.0, 0.2) == 0.0
    assert law(0.198, 0.05, 0.2) == -1.0  # 0.002 rad short at 0.05 rad/s: brake (needs 0.0027)
    # tau -> infinity: the paper's switching function
    for e, p in [(-0.1, 0.2), (0.05, -0.1), (-0.02, 0.03)]:
        assert damped_switching_function(e, p, a, 1e7) == pytest.approx(
            e + p * abs(p) / (2 * a), abs=1e-6
        )
    assert damped_law(a, math.inf)(0.1, 0.2, 0.0) == paper_law(a)(0.1, 0.2, 0.0)


def test_hold_law_rests_inside_its_band():
    law = hold_law(0.31, math.radians(0.05))
    assert law(math.radians(10.04), 0.01, math.radians(10.0)) == 0.0
    assert law(math.radians(10.06), 0.0, math.radians(10.0)) == -1.0
    assert law(0.0, 0.0, math.radians(10.0)) == 1.0


def scipy_minimum_time_s(change: float, a: float, tau: float) -> float:
    """Independent reference: integrate the damped roll, find the single switch by brentq."""

    def stop_rate(t1):
        def accelerate(t, x):
            return [x[1], -x[1] / tau + a]

        first = solve_ivp(accelerate, (0, t1), [0, 0], rtol=1e-11, atol=1e-13)

        def rate_zero(t, x):
            return x[1]

        rate_zero.terminal, rate_zero.direction = True, -1
        second = solve_ivp(
            lambda t, x: [x[1], -x[1] / tau - a],
            (0, 100),
            first.y[:, -1],
            events=rate_zero,
            rtol=1e-11,
            atol=1e-13,
        )
        return second.y_events[0][0][0] - change, t1 + second.t_events[0][0]

    t1 = brentq(lambda t: stop_rate(t)[0], 1e-6, 100.0, xtol=1e-12)
    return stop_rate(t1)[1]


@pytest.mark.parametrize(
    ("change", "a", "tau"), [(0.1745, 0.31, 0.1975), (1.57, 0.15, 0.194), (0.05, 2.0, 0.4)]
)
def test_damped_minimum_time_closed_form_against_scipy(change, a, tau):
    assert minimum_time_damped_s(change, a, tau) == pytest.approx(
        scipy_minimum_time_s(change, a, tau), rel=1e-8
    )


# --- the laws on the physical dynamics ------------------------------------------------------


@pytest.mark.parametrize(
    ("alpha_deg", "target_deg"), [(4.0, 10.0), (12.0, 10.0), (12.0, 60.0), (8.0, -30.0)]
)
def test_damped_law_arrives_within_2_percent_of_the_true_minimum(alpha_deg, target_deg):
    case = Case(
        alpha_deg=alpha_deg,
        target_deg=target_deg,
        dynamics="physical",
        plasma_lag_s=0.0,
        law="damped",
    )
    result = simulate(case)
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical")
    t_min = scipy_minimum_time_s(
        math.radians(abs(target_deg)), hand_authority_rad_s2(alpha_deg), rig.roll_time_constant_s()
    )
    assert 0.98 <= result.metrics.arrival_time_s / t_min <= 1.02
    assert result.metrics.overshoot_pct < 1.0


@pytest.mark.parametrize("target_deg", [10.0, 45.0])
def test_hold_band_stops_the_chatter(target_deg):
    case = Case(target_deg=target_deg, dynamics="physical", plasma_lag_s=0.0, law="hold")
    history = simulate(case).history
    metrics = step_metrics(history)
    rate, error = after_arrival(
        history["time_s"].to_numpy(),
        history["phi_deg"].to_numpy(),
        target_deg,
        history["u"].to_numpy(),
        metrics.arrival_time_s,
    )
    assert rate <= 2.0 and error <= 0.1
    paper = simulate(Case(target_deg=target_deg, dynamics="physical", plasma_lag_s=0.0)).history
    paper_rate, _ = after_arrival(
        paper["time_s"].to_numpy(),
        paper["phi_deg"].to_numpy(),
        target_deg,
        paper["u"].to_numpy(),
        step_metrics(paper).arrival_time_s,
    )
    assert paper_rate > 20.0  # the paper's law chatters at the target
