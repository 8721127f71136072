"""A bank hold at 0 deg in turbulence is a run of its own (issue 23, item 7): ``simulate`` flies
it as a hold, graded by the hold's metrics; a rest-to-rest roll keeps its 0.01 deg minimum."""

from __future__ import annotations

import subprocess
import sys

import pandas as pd
import pytest

HOLD = ["simulate", "--aircraft", "plasma_uav", "--turbulence", "light", "--turbulence-seed", "3"]


def _cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_the_readme_gust_hold_flies(tmp_path):
    run = _cli(*HOLD, "--target", "0", "--duration", "60", "--out", "gust.csv", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert "wings-level hold" in run.stdout and "rms_error_deg" in run.stdout
    history = pd.read_csv(tmp_path / "gust.csv")
    assert (history["target_deg"] == 0).all()
    assert history["time_s"].iloc[-1] == pytest.approx(60.0, abs=1e-3)  # one step, 1 ms
    assert history["phi_deg"].abs().max() > 0  # the gusts moved it, the law held it


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--vehicle", "uav", "--target", "0"], "--target"),  # still air: no hold to fly
        (["--target", "0"], "--target"),  # the rig: a roll from rest
        (["--vehicle", "uav", "--target", "0.001", "--turbulence", "light"], "--target"),
        (HOLD[1:] + ["--target", "0", "--authority-scale", "0.5"], "--authority-scale"),
        (HOLD[1:] + ["--target", "0", "--plasma-lag", "0.1"], "--plasma-lag"),
        (HOLD[1:] + ["--target", "0", "--plot", "p.png"], "--plot"),
        (HOLD[1:] + ["--target", "0", "--duration", "0.5"], "--duration"),
    ],
)
def test_target_zero_is_refused_where_it_is_not_a_hold(tmp_path, args, flag):
    run = _cli("simulate", *args, "--out", "h.csv", cwd=tmp_path)
    assert run.returncode == 2, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr
    (line,) = run.stderr.strip().splitlines()
    assert flag in line, line
    assert list(tmp_path.iterdir()) == []
