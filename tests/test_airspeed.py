"""Plasma authority against airspeed: the C_mu scaling of the increment, against closed forms.

A DBD actuator's body force per span F' is fixed by voltage and frequency, so its momentum
coefficient C_mu = F' / (qbar c) falls as 1/qbar. With the increment linear in C_mu below its
saturation the plasma moment is qbar S b C_lp (qbar_ref / qbar) = qbar_ref S b C_lp at every speed,
while the strip-theory roll damping L_p = -(a/6) qbar S b^2 / (2U) grows as U, so
tau_R = I_x / (-L_p) falls as 1/U.
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import (
    AREA_M2,
    IXX_KG_M2,
    QBAR_PA,
    RHO_KG_M3,
    SPAN_M,
    SPEED_M_S,
    clp_at,
    xml_table,
    xml_value,
)

from plasma_fcs.errors import InputError
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.runs.simulate import simulate_hold
from plasma_fcs.studies.definitions import LawComparisonStudy, MonteCarloStudy, SeriesStudy

#: The issue's bound on the moment's change with airspeed in the linear range.
MOMENT_REL = 0.01
#: The issue's bound on tau_R U = const.
TAU_REL = 0.02
#: The model's density is JSBSim's standard sea level (1.22498 kg/m^3), the references use the
#: paper's 1.225: 2e-5 apart.
DENSITY_REL = 1e-4
#: Saturation of the increment, C_mu / C_mu(15 m/s) (tools/build_aircraft.py, stated there).
SATURATION_RATIO = 4.0
#: Moments at two speeds differ only by qbar, which JSBSim's initial condition reproduces to a few
#: 1e-10 (the airspeed round-trips through its frames).
ROUND_OFF_REL = 1e-9


def held_moment_Nm(airspeed_m_s: float, scaling: str = "cmu", alpha_deg: float = 12.0) -> float:
    """The plasma moment JSBSim computes with the left bank held on (paper dynamics)."""
    case = Case(alpha_deg=alpha_deg, airspeed_m_s=airspeed_m_s, plasma_scaling=scaling)
    return float(simulate_hold(case, 1.0, 0.01)["roll_moment_Nm"].iloc[-1])


def hand_moment_Nm(alpha_deg: float, airspeed_m_s: float, scaling: str) -> float:
    """M = qbar S b C_lp(alpha) g, g = min(qbar_ref / qbar, saturation) for C_mu scaling."""
    qbar = 0.5 * RHO_KG_M3 * airspeed_m_s**2
    g = min(QBAR_PA / qbar, SATURATION_RATIO) if scaling == "cmu" else 1.0
    return qbar * AREA_M2 * SPAN_M * clp_at(alpha_deg) * g


@pytest.mark.parametrize("alpha_deg", [8.0, 12.0])
def test_with_cmu_scaling_the_moment_is_the_same_at_10_15_and_30_m_s(alpha_deg):
    moments = {u: held_moment_Nm(u, alpha_deg=alpha_deg) for u in (10.0, 15.0, 30.0)}
    for u, moment in moments.items():
        assert moment == pytest.approx(moments[15.0], rel=MOMENT_REL), u
        assert moment == pytest.approx(hand_moment_Nm(alpha_deg, u, "cmu"), rel=DENSITY_REL)


def test_constant_scaling_keeps_the_coefficient_and_the_moment_grows_as_qbar():
    base = held_moment_Nm(15.0, "constant")
    for u in (5.0, 10.0, 30.0, 40.0):
        assert held_moment_Nm(u, "constant") == pytest.approx(
            base * (u / 15.0) ** 2, rel=ROUND_OFF_REL
        )
    # the two are one model at 15 m/s (to the round-off wobble of qbar while rolling, which the
    # C_mu-scaled moment qbar g = qbar_ref does not see)
    assert held_moment_Nm(15.0, "cmu") == pytest.approx(base, rel=ROUND_OFF_REL)


def test_the_increment_saturates_below_7_5_m_s():
    # g = 4 from 7.5 m/s down: the moment falls as qbar there, 4 (U / 15)^2 of the 15 m/s one
    at_15 = held_moment_Nm(15.0)
    for u in (5.0, 6.0, 7.5):
        assert held_moment_Nm(u) == pytest.approx(
            SATURATION_RATIO * (u / 15.0) ** 2 * at_15, rel=ROUND_OFF_REL
        )
        assert held_moment_Nm(u) == pytest.approx(hand_moment_Nm(12.0, u, "cmu"), rel=DENSITY_REL)


@pytest.mark.parametrize("scaling", ["cmu", "constant"])
@pytest.mark.parametrize("airspeed_m_s", [10.0, 30.0])
def test_the_laws_nominal_authority_carries_the_scaling(airspeed_m_s, scaling):
    rig = Rig(alpha_deg=12.0, airspeed_m_s=airspeed_m_s, dt_s=0.001, plasma_scaling=scaling)
    moment = held_moment_Nm(airspeed_m_s, scaling)
    assert rig.nominal_moment_Nm == pytest.approx(moment, rel=ROUND_OFF_REL)
    assert rig.nominal_authority_rad_s2 == pytest.approx(moment / IXX_KG_M2, rel=1e-7)
    expected_ratio = (SPEED_M_S / airspeed_m_s) ** 2
    assert rig.cmu_ratio == pytest.approx(expected_ratio, rel=ROUND_OFF_REL)
    assert rig.increment_scale == (
        pytest.approx(expected_ratio, rel=ROUND_OFF_REL) if scaling == "cmu" else 1.0
    )


def strip_tau_s(alpha_deg: float, airspeed_m_s: float) -> float:
    """tau_R = I_x / (-L_p), L_p = -(a/6) qbar S b^2 / (2U) with the tables' own slope a."""
    alpha, cz = xml_table("aero/coefficient/Cz-off")
    i = int(np.flatnonzero(alpha == alpha_deg)[0])
    slope = 0.5 * (cz[i + 1] - cz[i - 1]) / math.radians(1.0)
    qbar = 0.5 * RHO_KG_M3 * airspeed_m_s**2
    return IXX_KG_M2 / (slope / 6 * qbar * AREA_M2 * SPAN_M**2 / (2 * airspeed_m_s))


@pytest.mark.parametrize("alpha_deg", [4.0, 12.0])
def test_roll_time_constant_falls_as_one_over_airspeed(alpha_deg):
    taus = {
        u: Rig(
            alpha_deg=alpha_deg, airspeed_m_s=u, dt_s=0.001, dynamics="physical"
        ).roll_time_constant_s()
        for u in (10.0, 15.0, 30.0)
    }
    for u, tau in taus.items():
        assert tau * u == pytest.approx(taus[15.0] * 15.0, rel=TAU_REL), u
        assert tau == pytest.approx(strip_tau_s(alpha_deg, u), rel=TAU_REL), u


def hand_steady_rate_rad_s(alpha_deg: float, airspeed_m_s: float) -> float:
    """p_ss = M / (-L_p) under the held left bank: L_p is the wing's strip-theory damping plus the
    bank's own increment seeing alpha + p y / U (dL/dp = -qbar c K g dC_z'(alpha) / U int y^2
    over the bank, 0.375..1.125 m): the first grows as U, the second, scaled by g, falls as 1/U."""
    alpha, off = xml_table("aero/coefficient/Cz-off")
    _, on = xml_table("aero/coefficient/Cz-on")
    i = int(np.flatnonzero(alpha == alpha_deg)[0])
    increment_slope = 0.5 * ((on - off)[i + 1] - (on - off)[i - 1]) / math.radians(1.0)
    qbar = 0.5 * RHO_KG_M3 * airspeed_m_s**2
    g = min(QBAR_PA / qbar, SATURATION_RATIO)
    calibration = xml_value("aero/plasma/calibration-factor")
    bank = (
        -qbar * 0.3 * calibration * g * increment_slope / airspeed_m_s * (1.125**3 - 0.375**3) / 3
    )
    wing = -IXX_KG_M2 / strip_tau_s(alpha_deg, airspeed_m_s)
    return hand_moment_Nm(alpha_deg, airspeed_m_s, "cmu") / -(wing + bank)


def test_steady_roll_rate_under_full_plasma_is_moment_over_damping():
    for u in (10.0, 15.0, 30.0):
        case = Case(airspeed_m_s=u, dynamics="physical", plasma_lag_s=0.0)
        rate = float(simulate_hold(case, 1.0, 10 * strip_tau_s(12.0, u))["p_deg_s"].iloc[-1])
        assert math.radians(rate) == pytest.approx(hand_steady_rate_rad_s(12.0, u), rel=TAU_REL)


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.parametrize("scaling", ["cmu", "constant"])
def test_simulate_flies_the_airspeed_and_scaling_it_is_given(tmp_path, scaling):
    run = cli(
        "simulate", "--airspeed", "30", "--plasma-scaling", scaling, "--out", "h.csv", cwd=tmp_path
    )
    assert run.returncode == 0, run.stderr
    history = pd.read_csv(tmp_path / "h.csv")
    moment = history["roll_moment_Nm"].abs().max()
    assert moment == pytest.approx(hand_moment_Nm(12.0, 30.0, scaling), rel=DENSITY_REL)


@pytest.mark.parametrize(
    "command",
    [
        ["simulate", "--out", "h.csv"],
        ["montecarlo", "--runs", "1", "--out", "mc"],
        ["compare", "--targets", "10", "--alphas", "12", "--out", "c"],
    ],
)
@pytest.mark.parametrize("value", ["50", "4.9", "nan"])
def test_bad_airspeed_is_one_line_naming_the_flag(tmp_path, command, value):
    run = cli(*command, "--airspeed", value, cwd=tmp_path)
    assert run.returncode == 2
    assert len(run.stderr.strip().splitlines()) == 1
    assert "--airspeed" in run.stderr and "[5, 40]" in run.stderr
    assert list(tmp_path.iterdir()) == []


def test_every_study_gives_its_airspeed_and_scaling_to_every_run():
    studies = [
        MonteCarloStudy(runs=2, airspeed_m_s=30.0, plasma_scaling="constant"),
        LawComparisonStudy(
            targets_deg=(10.0,), alphas_deg=(), airspeed_m_s=30.0, plasma_scaling="constant"
        ),
        SeriesStudy(
            CommandSeries((0.0, 3.0), (10.0, 0.0)), airspeed_m_s=30.0, plasma_scaling="constant"
        ),
    ]
    for study in studies:
        for spec in study.specs():
            assert (spec.case.airspeed_m_s, spec.case.plasma_scaling) == (30.0, "constant")
    with pytest.raises(InputError, match="plasma_scaling"):
        Case(plasma_scaling="quadratic")
    with pytest.raises(InputError, match=r"airspeed_m_s.*\[5, 40\]"):
        MonteCarloStudy(airspeed_m_s=41.0)
