"""``simulate --altitude``: a free-flight run starts from the level trim at that altitude.

The reference is the standard atmosphere's density by hand: at the same true airspeed a level
trim needs the same lift, so C_L, and in the linear range the angle of attack of the plasma UAV
(a symmetric NACA 0015 at zero incidence: zero lift at zero alpha), grows as 1 / rho.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate_free_flight import simulate_uav

REPO = Path(__file__).resolve().parent.parent


def _isa_density_kg_m3(altitude_m: float) -> float:
    """ICAO standard atmosphere's troposphere: rho0 (1 - L h / T0)^(g / (R L) - 1)."""
    t0, lapse, g, r = 288.15, 0.0065, 9.80665, 287.05287
    return 1.225 * (1.0 - lapse * altitude_m / t0) ** (g / (r * lapse) - 1.0)


def test_the_trim_is_flown_at_the_altitude_given():
    low = simulate_uav(Case(aircraft="plasma_uav", duration_s=0.2), altitude_m=100.0)
    high = simulate_uav(Case(aircraft="plasma_uav", duration_s=0.2), altitude_m=3000.0)
    for run, altitude in ((low, 100.0), (high, 3000.0)):
        assert run.history["altitude_m"].iloc[0] == pytest.approx(altitude, abs=0.5)
        assert run.history["airspeed_m_s"].iloc[0] == pytest.approx(15.0, abs=1e-6)
    ratio = _isa_density_kg_m3(100.0) / _isa_density_kg_m3(3000.0)  # 1.334
    alphas = high.history["alpha_deg"].iloc[0] / low.history["alpha_deg"].iloc[0]
    assert alphas == pytest.approx(ratio, rel=0.02)


def test_the_default_is_100_m_and_the_range_is_refused_in_keywords():
    run = simulate_uav(Case(aircraft="plasma_uav", duration_s=0.05))
    assert run.history["altitude_m"].iloc[0] == pytest.approx(100.0, abs=0.5)
    with pytest.raises(InputError, match=r"altitude_m must be in \[0, 30000\]"):
        simulate_uav(Case(aircraft="plasma_uav", duration_s=0.05), altitude_m=30001.0)


def _cli(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "simulate", *args],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
        env={**os.environ, "PYTHONPATH": str(REPO), "PLASMA_FCS_CACHE": str(tmp_path / "c")},
    )


def test_the_cli_applies_it_in_free_flight_and_refuses_it_on_the_rig(tmp_path):
    out = tmp_path / "h.csv"
    done = _cli(tmp_path, "--aircraft", "plasma_uav", "--altitude", "3000", "--duration", "0.2",
                "--out", str(out))  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "level trim at 15 m/s, 3000 m" in done.stdout and out.exists()
    out.unlink()
    done = _cli(tmp_path, "--altitude", "3000", "--out", str(out))
    assert done.returncode == 2 and not out.exists()
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "the roll rig, whose freestream is the tunnel's" in lines[0]
