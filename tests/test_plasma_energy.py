"""A run's plasma energy is its vehicle's actuator power x the time on, on the real engine.

The hand computations: power per metre of span x one side's bank length (the law fires one side
at a time) x the seconds the command is on. The paper's rig keeps the paper's 180 W.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate
from plasma_fcs.runs.simulate_free_flight import simulate_uav
from plasma_fcs.vehicles.airframe import load_airframe
from plasma_fcs.vehicles.airframe_build import vehicle_of_airframe
from plasma_fcs.vehicles.builtin import BUILTIN
from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.retrofit import retrofit

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))


def _seconds_on(history) -> float:
    """Seconds with a bank on, by hand: each step's length where the command it applies is not 0
    (the last row's command is never applied)."""
    time, u = history["time_s"].to_numpy(), history["u"].to_numpy()
    return float(sum(b - a for a, b, on in zip(time[:-1], time[1:], u[:-1]) if on != 0.0))


def test_a_retrofitted_cessna_pays_its_own_banks_power():
    """airframes/plasma_banks_c172.toml: 900 W/m on one bank of 2.5 -> 5.4 m per side. In 1 s
    the Cessna banks 0.05 deg of the 10 asked, so the command is on all the time: 2610 J."""
    cessna = retrofit(resolve("c172x"), REPO / "airframes" / "plasma_banks_c172.toml").vehicle
    assert cessna.plasma_power_W == pytest.approx(900.0 * (5.4 - 2.5), rel=1e-12)
    result = simulate_uav(Case(aircraft=cessna, airspeed_m_s=50.0, duration_s=1.0))
    on_s = _seconds_on(result.history)
    assert on_s == pytest.approx(1.0, abs=1e-9)  # never reached: on from the first step
    assert result.metrics.plasma_energy_J == pytest.approx(900.0 * 2.9 * 1.0, rel=1e-9)


def test_the_paper_rig_keeps_the_papers_180_W():
    """R1 on the paper's rig (0 -> 10 deg at alpha 12 deg): the bang-bang law switches, so the
    seconds on are fewer than the run's; the energy is 180 W times them."""
    result = simulate(Case(alpha_deg=12.0, target_deg=10.0, duration_s=3.0))
    on_s = _seconds_on(result.history)
    assert 0.5 < on_s < 3.0 and result.metrics.switches >= 1
    assert result.metrics.plasma_energy_J == pytest.approx(180.0 * on_s, rel=1e-12)
    assert all(BUILTIN[name].plasma_power_W == 180.0 for name in BUILTIN)


@pytest.mark.parametrize("name", ["plasma_uav", "plasma_wing"])
def test_a_description_without_a_stated_power_pays_the_papers_per_metre(name):
    """The shipped descriptions state no power per metre: the paper's 180 W over the tunnel's
    0.2 m (900 W/m, ASSUMPTION of plasma_fcs.vehicles.dbd) on their 0.375 -> 1.125 m banks."""
    vehicle = vehicle_of_airframe(load_airframe(REPO / "airframes" / f"{name}.toml"), None)
    assert vehicle.plasma_power_W == pytest.approx(180.0 / 0.2 * 0.75, rel=1e-12)
    assert np.isfinite(vehicle.to_dict()["plasma_power_W"])


def test_a_study_run_pays_its_vehicles_power_as_a_single_run_does():
    """A campaign worker's run (`plasma_fcs.execution.runner.execute`: the envelope, Monte Carlo
    and sweep runs) of the rig built from airframes/plasma_wing.toml: 675 W, not the paper's 180
    W, times the seconds on of the history it keeps at full rate."""
    from plasma_fcs.execution.runner import execute
    from plasma_fcs.execution.spec import RunSpec

    wing = vehicle_of_airframe(load_airframe(REPO / "airframes" / "plasma_wing.toml"), None)
    case = Case(aircraft=wing, alpha_deg=12.0, target_deg=10.0, duration_s=2.0)
    tables = execute(RunSpec(index=0, case=case, history_stride=1))
    on_s = _seconds_on(pd.DataFrame(tables["history"]))
    assert on_s > 0.5
    (energy,) = tables["metrics"]["plasma_energy_J"]
    assert energy == pytest.approx(180.0 / 0.2 * 0.75 * on_s, rel=1e-9)
