"""The compensated and adaptive laws (issue 9) against the analytic minimum-time roll, on real
JSBSim: the targets of the issue, each a named tolerance."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import IXX_KG_M2, hand_authority_rad_s2, hand_minimum_time_s
from test_physical import plasma_bank_damping_Nm_s, strip_theory_damping_Nm_s

from plasma_fcs.errors import InputError
from plasma_fcs.fdm.history import ESTIMATE_COLUMN
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import (
    PLASMA_POWER_W,
    after_arrival,
    minimum_time_damped_s,
    minimum_time_s,
    minimum_time_trajectory_rad,
    step_metrics,
)
from plasma_fcs.laws.adaptive import adaptive_law
from plasma_fcs.laws.compensated import compensated_law
from plasma_fcs.runs.authority import Authority, AuthorityModel
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.runs.simulate import fly_case, rig_for, simulate

DT_S = 0.001
#: The issue's targets, paper dynamics, compensated law.
DEVIATION_PCT = 0.3  # of the command, against the analytic minimum-time trajectory
OVERSHOOT_PCT = 0.05
ERROR_AFTER_ARRIVAL_DEG = 0.001
ENERGY_FACTOR = 1.05  # times 180 W x T*
#: Physical dynamics with the default 0.04 s lag, alpha <= 14 deg.
PHYSICAL_SWITCH_RATE_HZ = 1.0
PHYSICAL_ERROR_DEG = 0.05
ARRIVAL_FACTOR = 1.03
#: Adaptive law: Monte Carlo +-20 % (100 runs) and the 1 Hz +-20 % sinusoid.
ADAPTIVE_OVERSHOOT_PCT = 0.5
#: The hand-derived authority (rho = 1.225 kg/m^3) against JSBSim's standard atmosphere at the IC.
HAND_REL = 1e-4
#: JSBSim's AB2 attitude update holds to round-off (phi ~ 1 rad, 1e3 steps).
AB2_TOLERANCE_RAD = 1e-12

PAPER_CASES = [
    (4.0, 10.0),
    (8.0, -90.0),
    (12.0, 10.0),
    (12.0, 1.0),
    (16.0, 5.0),
    (20.0, -60.0),
    (24.0, 90.0),
    (24.0, -30.0),
]


def test_the_discrete_model_the_law_predicts_with_is_jsbsims():
    """Euler on the rate, AB2 on the attitude: p_k+1 = p_k + a dt u_k-1 and
    phi_k+1 = phi_k + dt (3 p_k - p_k-1) / 2, for any ternary command sequence."""
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=DT_S)
    a = hand_authority_rad_s2(12.0)
    commands = iter(np.random.default_rng(3).choice([-1.0, 0.0, 1.0], size=1100))
    issued = []

    def law(phi, p, target):
        issued.append(next(commands))
        return issued[-1]

    trace = rig.fly(law, np.zeros(1000))
    phi, p, pending = trace.phi_rad, trace.p_rad_s, np.array(issued[:-2])  # pending: u_k-1
    np.testing.assert_allclose(
        np.diff(p), a * DT_S * pending[: len(p) - 1], rtol=HAND_REL, atol=1e-15
    )
    ab2 = phi[1:-1] + DT_S * (1.5 * p[1:-1] - 0.5 * p[:-2])
    assert np.max(np.abs(phi[2:] - ab2)) < AB2_TOLERANCE_RAD
    # and not the exact double integrator's trapezoid, which differs whenever u changes
    assert np.max(np.abs(phi[2:] - (phi[1:-1] + DT_S * 0.5 * (p[1:-1] + p[2:])))) > 1e-8


@pytest.mark.parametrize(("alpha_deg", "target_deg"), PAPER_CASES)
def test_compensated_law_flies_the_minimum_time_roll(alpha_deg, target_deg):
    result = simulate(Case(alpha_deg=alpha_deg, target_deg=target_deg, law="compensated"))
    h, m = result.history, result.metrics
    change = math.radians(target_deg)
    a = hand_authority_rad_s2(alpha_deg)
    ideal = minimum_time_trajectory_rad(h["time_s"].to_numpy(), change, a)
    deviation = np.max(np.abs(np.radians(h["phi_deg"].to_numpy()) - ideal)) / abs(change) * 100
    assert deviation <= DEVIATION_PCT
    assert m.overshoot_pct <= OVERSHOOT_PCT
    rate, error = after_arrival(
        h["time_s"].to_numpy(),
        h["phi_deg"].to_numpy(),
        target_deg,
        h["u"].to_numpy(),
        m.arrival_time_s,
    )
    assert rate == 0.0
    assert error <= ERROR_AFTER_ARRIVAL_DEG
    t_star = hand_minimum_time_s(target_deg, alpha_deg)
    assert m.plasma_energy_J <= ENERGY_FACTOR * PLASMA_POWER_W * t_star


def test_the_paper_law_misses_what_the_compensated_law_reaches():
    """The reference point of the issue: the paper's law at alpha = 20 deg, 0 -> -60 deg."""
    paper = simulate(Case(alpha_deg=20.0, target_deg=-60.0)).metrics
    assert paper.overshoot_pct > 10 * OVERSHOOT_PCT
    assert paper.plasma_energy_J > 2 * PLASMA_POWER_W * hand_minimum_time_s(-60.0, 20.0)


def plasma_on_tau_s(alpha_deg: float) -> float:
    """The roll-mode time constant under a held full command: strip-theory damping plus the
    bank's own increment (tests/test_physical.py)."""
    return IXX_KG_M2 / -(strip_theory_damping_Nm_s(alpha_deg) + plasma_bank_damping_Nm_s(alpha_deg))


@pytest.mark.parametrize("law", ["compensated", "adaptive"])
@pytest.mark.parametrize(
    ("alpha_deg", "target_deg"),
    [(4.0, 10.0), (8.0, -30.0), (12.0, 10.0), (12.0, -30.0), (14.0, 10.0)],
)
def test_physical_dynamics_with_lag_settle_without_chatter(law, alpha_deg, target_deg):
    result = simulate(
        Case(alpha_deg=alpha_deg, target_deg=target_deg, law=law, dynamics="physical")
    )
    assert result.case.lag_s == pytest.approx(0.04)
    h, m = result.history, result.metrics
    rate, error = after_arrival(
        h["time_s"].to_numpy(),
        h["phi_deg"].to_numpy(),
        target_deg,
        h["u"].to_numpy(),
        m.arrival_time_s,
    )
    assert rate <= PHYSICAL_SWITCH_RATE_HZ
    assert error <= PHYSICAL_ERROR_DEG
    # against the plant's own minimum time (found on JSBSim, plasma_fcs.runs.plant_minimum_time), and
    # against the linear damped roll's closed form with the damping the full command really
    # flies (its bank adds damping: hand-derived, strip theory)
    assert m.arrival_time_s <= ARRIVAL_FACTOR * result.minimum_time_s
    true_t_min = minimum_time_damped_s(
        math.radians(target_deg), hand_authority_rad_s2(alpha_deg), plasma_on_tau_s(alpha_deg)
    )
    assert m.arrival_time_s <= ARRIVAL_FACTOR * true_t_min
    if alpha_deg <= 12.0:  # and the plasma-off linear model's, where the two agree within 2 %
        assert m.arrival_time_s <= ARRIVAL_FACTOR * result.minimum_time_linear_s


def test_adaptive_law_monte_carlo_20_percent():
    base = Case(law="adaptive")
    rig = rig_for(base)
    model = AuthorityModel(spread=0.2)
    a = hand_authority_rad_s2(12.0)
    overshoots, ratios = [], []
    for run in range(100):
        authority = model.draw(0, run)
        history = fly_case(rig, Case(law="adaptive", authority=authority))
        m = step_metrics(history)
        overshoots.append(m.overshoot_pct)
        ratios.append(m.arrival_time_s / minimum_time_s(base.target_rad, a * authority.scale))
    assert max(overshoots) <= ADAPTIVE_OVERSHOOT_PCT
    assert max(ratios) <= ARRIVAL_FACTOR
    # the estimate converged to the true authority of the last run (a check the RLS ran)
    assert history[ESTIMATE_COLUMN].iloc[-1] == pytest.approx(
        rig.nominal_authority_rad_s2 * authority.scale, rel=1e-6
    )


def test_adaptive_law_under_the_1hz_sinusoid():
    result = simulate(Case(law="adaptive", authority=Authority(1.0, 0.2, 1.0)))
    assert result.metrics.overshoot_pct <= ADAPTIVE_OVERSHOOT_PCT
    compensated = simulate(Case(law="compensated", authority=Authority(1.0, 0.2, 1.0)))
    assert compensated.metrics.overshoot_pct > ADAPTIVE_OVERSHOOT_PCT  # what adaptation buys


def test_only_the_adaptive_history_has_the_estimate_column():
    assert ESTIMATE_COLUMN not in simulate(Case(law="compensated", duration_s=0.1)).history
    history = simulate(Case(law="adaptive", duration_s=0.1)).history
    assert history[ESTIMATE_COLUMN].iloc[0] == pytest.approx(
        hand_authority_rad_s2(12.0), rel=HAND_REL
    )


def test_laws_with_memory_fly_the_same_when_reused():
    rig = rig_for(Case())
    law = compensated_law(rig.nominal_authority_rad_s2, DT_S)
    targets = np.full(2001, math.radians(10.0))
    first, second = rig.fly(law, targets), rig.fly(law, targets)
    np.testing.assert_array_equal(first.phi_rad, second.phi_rad)


@pytest.mark.parametrize(
    ("factory", "kwargs", "needle"),
    [
        (compensated_law, {"dt_s": 0.0}, "dt_s"),
        (compensated_law, {"tau_s": -1.0}, "tau_s"),
        (compensated_law, {"lag_s": 2.0}, "lag_s"),
        (adaptive_law, {"forgetting": 0.0}, "forgetting"),
        (compensated_law, {"authority_rad_s2": 0.0}, "authority_rad_s2"),
    ],
)
def test_bad_parameters_name_themselves(factory, kwargs, needle):
    arguments = {"authority_rad_s2": 0.31, "dt_s": DT_S, **kwargs}
    with pytest.raises(InputError, match=needle):
        factory(**arguments)


#: Sensor noise of the issue: 0.05 deg on phi, 0.2 deg/s on p.
NOISE = (0.05, 0.2)
NOISY_ERROR_DEG = 0.3
NOISY_SWITCH_RATE_HZ = 5.0


@pytest.mark.parametrize("law", ["compensated", "adaptive"])
@pytest.mark.parametrize(("alpha_deg", "target_deg"), [(12.0, 10.0), (20.0, -60.0), (4.0, 30.0)])
def test_laws_hold_the_target_under_sensor_noise(law, alpha_deg, target_deg):
    sensors = Sensors(*NOISE, seed=1)
    result = simulate(Case(alpha_deg=alpha_deg, target_deg=target_deg, law=law, sensors=sensors))
    h, m = result.history, result.metrics
    rate, error = after_arrival(
        h["time_s"].to_numpy(),
        h["phi_deg"].to_numpy(),
        target_deg,
        h["u"].to_numpy(),
        m.arrival_time_s,
    )
    assert error <= NOISY_ERROR_DEG
    assert rate <= NOISY_SWITCH_RATE_HZ
    # the law read noise of the stated size: the sensed minus the true bank angle
    noise = h["phi_sensed_deg"] - h["phi_deg"]
    assert noise.std() == pytest.approx(NOISE[0], rel=0.05)
    assert (h["p_sensed_deg_s"] - h["p_deg_s"]).std() == pytest.approx(NOISE[1], rel=0.05)


def test_same_seed_same_noise_on_fresh_and_reused_rigs():
    case = Case(law="compensated", duration_s=0.5, sensors=Sensors(*NOISE, seed=5))
    first = simulate(case).history
    rig = rig_for(case)
    fly_case(rig, Case(law="paper", duration_s=0.3, sensors=Sensors(*NOISE, seed=9)))
    again = fly_case(rig, case)
    np.testing.assert_array_equal(first["phi_sensed_deg"], again["phi_sensed_deg"])
    other = simulate(Case(law="compensated", duration_s=0.5, sensors=Sensors(*NOISE, seed=6)))
    assert not np.array_equal(first["phi_sensed_deg"], other.history["phi_sensed_deg"])


def test_quantised_sensors_step_as_jsbsims_sensor():
    bits = 12
    h = simulate(Case(law="compensated", duration_s=0.5, sensors=Sensors(bits=bits))).history
    step_deg = math.degrees(2 * math.pi / 2**bits)
    levels = (np.radians(h["phi_sensed_deg"]) + math.pi) / math.radians(step_deg)
    np.testing.assert_allclose(levels, np.round(levels), atol=1e-6)
    assert np.all(h["phi_deg"] - h["phi_sensed_deg"] >= -1e-9)  # truncated: never above
    assert np.all(h["phi_deg"] - h["phi_sensed_deg"] < step_deg + 1e-9)


def test_without_sensors_the_history_has_no_sensed_columns():
    assert "phi_sensed_deg" not in simulate(Case(duration_s=0.1)).history


@pytest.mark.parametrize("law", ["compensated", "adaptive"])
def test_a_known_sensor_delay_is_predicted_through(law):
    """20 ms of sensor delay: the law propagates the old sample through its own commands."""
    authority = Authority(1.1) if law == "adaptive" else Authority()
    result = simulate(Case(law=law, authority=authority, sensors=Sensors(delay_s=0.02)))
    h, m = result.history, result.metrics
    assert m.overshoot_pct <= OVERSHOOT_PCT
    rate, error = after_arrival(
        h["time_s"].to_numpy(), h["phi_deg"].to_numpy(), 10.0, h["u"].to_numpy(), m.arrival_time_s
    )
    assert rate == 0.0 and error <= ERROR_AFTER_ARRIVAL_DEG
    # the law read the state 20 steps late
    np.testing.assert_array_equal(
        h["phi_sensed_deg"].to_numpy()[20:], h["phi_deg"].to_numpy()[:-20]
    )
    paper = simulate(Case(sensors=Sensors(delay_s=0.02))).metrics
    assert paper.overshoot_pct > 10 * OVERSHOOT_PCT
