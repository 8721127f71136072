"""Metrics on synthetic histories with answers known by hand (no simulation)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.grading.metrics import (
    PLASMA_POWER_W,
    first_crossing_time,
    minimum_time_trajectory_rad,
    step_metrics,
)

DT = 0.01


def history(phi_deg, u, target_deg=10.0):
    n = len(phi_deg)
    return pd.DataFrame(
        {
            "time_s": np.arange(n) * DT,
            "phi_deg": phi_deg,
            "target_deg": np.full(n, target_deg),
            "u": u,
        }
    )


def test_ramp_then_hold():
    # phi rises 1 deg per step to 10 deg (t = 0.10 s), then holds
    phi = np.minimum(np.arange(101), 10.0)
    u = np.where(np.arange(101) < 10, 1.0, 0.0)
    m = step_metrics(history(phi, u))
    assert m.t63_s == pytest.approx(0.0632)  # interpolated between 6 and 7 deg
    assert m.arrival_time_s == pytest.approx(0.0999)
    assert m.overshoot_pct == 0.0
    assert m.settling_time_s == pytest.approx(0.10)  # 9.8 deg first reached at row 10
    assert m.switches == 1
    assert m.plasma_on_s == pytest.approx(0.10)
    assert m.plasma_energy_J == pytest.approx(PLASMA_POWER_W * 0.10)
    assert m.final_error_deg == 0.0


def test_overshoot_and_negative_targets():
    phi = np.array([0.0, -5.0, -11.0, -12.0, -10.5, -10.0, -10.0])
    m = step_metrics(history(phi, np.array([1, 1, -1, -1, 1, 0, 0.0]), target_deg=-10.0))
    assert m.overshoot_pct == pytest.approx(20.0)
    assert m.settling_time_s == pytest.approx(5 * DT)
    assert m.switches == 3


def test_never_arriving_gives_nan_and_json_null():
    m = step_metrics(history(np.linspace(0, 5, 50), np.ones(50)))
    assert math.isnan(m.arrival_time_s) and math.isnan(m.t63_s)
    assert math.isnan(m.settling_time_s)
    assert m.to_dict()["arrival_time_s"] is None


def test_first_crossing_time_interpolates():
    assert first_crossing_time(np.array([0.0, 1.0]), np.array([0.0, 2.0]), 0.5) == 0.25
    assert math.isnan(first_crossing_time(np.array([0.0, 1.0]), np.array([0.0, 0.1]), 0.5))


def test_minimum_time_trajectory_is_the_double_integrator():
    a, change = 0.4, 0.2
    t_star = 2 * math.sqrt(change / a)
    t = np.array([0.0, t_star / 4, t_star / 2, 3 * t_star / 4, t_star, 2 * t_star])
    phi = minimum_time_trajectory_rad(t, change, a)
    np.testing.assert_allclose(
        phi,
        [
            0,
            a * (t_star / 4) ** 2 / 2,
            change / 2,
            change - a * (t_star / 4) ** 2 / 2,
            change,
            change,
        ],
    )
    np.testing.assert_allclose(minimum_time_trajectory_rad(t, -change, a), -phi)


def test_directed_distance_is_the_brute_force_hausdorff_half():
    import numpy as np

    from plasma_fcs.grading.metrics import _directed_distance

    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(300, 2)), rng.normal(size=(200, 2)) + 0.5
    brute = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)).min(axis=1).max()
    assert _directed_distance(a, b) == pytest.approx(brute, rel=1e-12)  # rounding only
    b[7, 1] = np.nan  # a line that is not finite is refused, not measured as NaN
    with pytest.raises(ValueError, match="finite"):
        _directed_distance(a, b)


def test_damped_minimum_time_tends_to_the_double_integrator_without_rounding_loss():
    from plasma_fcs.grading.metrics import minimum_time_damped_s, minimum_time_s

    for tau in (1e3, 1e6, 1e9):  # ln(2 - exp(-x)) lost t1 - t2 to rounding here (2.83 at 1e9)
        assert minimum_time_damped_s(0.1, 0.1, tau) == pytest.approx(
            minimum_time_s(0.1, 0.1), rel=1e-5
        )
