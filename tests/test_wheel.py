"""The built wheel, installed into a fresh virtual environment, runs from an unrelated folder."""

from __future__ import annotations

import json
import subprocess
import sys
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_wheel_in_a_fresh_venv_runs_simulate(tmp_path):
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(REPO)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    (wheel,) = wheels.glob("plasma_fcs-*.whl")
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    python = env_dir / "bin" / "python"
    subprocess.run(
        [str(python), "-m", "pip", "install", "-q", str(wheel)],
        check=True,
        capture_output=True,
        timeout=900,
    )
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    run = subprocess.run(
        [str(env_dir / "bin" / "plasma-fcs"), "simulate", "--json"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    metrics = json.loads(run.stdout)
    assert abs(metrics["arrival_time_s"] - 1.5) <= 0.1
    where = subprocess.run(
        [str(python), "-c", "import plasma_fcs.vehicles.resources as r; print(r.jsbsim_root())"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        check=True,
    )
    assert Path(where.stdout.strip()).is_relative_to(env_dir)
    # the packaged scripts, and the physical dynamics (strip system, null engine), from the wheel
    script = subprocess.run(
        [str(env_dir / "bin" / "plasma-fcs"), "script", "roll_10deg", "--out", str(elsewhere)],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert script.returncode == 0, script.stderr
    assert (elsewhere / "roll_10deg.csv").is_file()
    physical = subprocess.run(
        [str(env_dir / "bin" / "plasma-fcs"), "simulate", "--dynamics", "physical", "--json"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert physical.returncode == 0, physical.stderr
    assert json.loads(physical.stdout)["arrival_time_s"] > 2.5  # roll damping slows it down
    # the AR-10 reading, which reaches plasma_wing's systems by relative path, from the wheel
    ar10 = subprocess.run(
        [str(env_dir / "bin" / "plasma-fcs"), "simulate", "--wing", "ar10", "--json"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert ar10.returncode == 0, ar10.stderr
    assert abs(json.loads(ar10.stdout)["arrival_time_s"] - 1.5) <= 0.1  # recalibrated to R1
    # the free-flight UAV (its systems shared with the rig by relative path) from the wheel
    trim = subprocess.run(
        [str(env_dir / "bin" / "plasma-fcs"), "trim", "--json"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert trim.returncode == 0, trim.stderr
    assert abs(json.loads(trim.stdout)["wdot_m_s2"]) <= 1e-3
