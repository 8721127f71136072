"""``envelope`` on a JSBSim aircraft with plasma retrofitted (issue 20 item 6): its default
airspeeds are the aircraft's own (0.6 to 1.4 times its reference airspeed, not the tunnel's
8-30 m/s, where a Cessna does not trim), and each point is graded from its own trim."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from plasma_fcs.cli.envelope_free_flight import default_airspeeds_m_s
from plasma_fcs.cli.main import main
from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.retrofit import retrofit

BANKS = Path(__file__).resolve().parent.parent / "airframes" / "plasma_banks_c172.toml"


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))


def test_a_retrofits_default_airspeeds_are_its_own():
    cessna = retrofit(resolve("c172x"), BANKS).vehicle
    ref = cessna.reference_airspeed_m_s  # 44.66 m/s, the c172x's reset file
    speeds = default_airspeeds_m_s(cessna)
    fractions = (0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4)
    assert speeds == tuple(float(round(f * ref)) for f in fractions)
    assert speeds[0] == 27.0 and speeds[-1] == 63.0
    # the project's own vehicles keep the parser's default
    assert default_airspeeds_m_s(vehicle_of("plasma_uav"))[:2] == (8.0, 10.0)


def test_envelope_on_a_retrofit_grades_its_trim(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    argv = [
        "envelope",
        "--aircraft",
        "c172x",
        "--plasma",
        str(BANKS),
        "--airspeeds",
        "45",
        "--out",
        "env",
    ]
    assert main(argv) == 0
    table = pd.read_csv(tmp_path / "env" / "envelope.csv")
    assert set(table["airspeed_m_s"]) == {45.0}
    graded = table.set_index("criterion")
    # 0.09 deg in the Level 1 time (docs/plasma-retrofit.md): no Level of roll performance
    assert graded.loc["roll_performance", "level_label"] == "beyond 3"
    assert 1 <= graded.loc["tau_R", "level"] <= 3
    summary = json.loads((tmp_path / "env" / "summary.json").read_text())
    assert "c172x" in json.dumps(summary)
    assert "Class I" in capsys.readouterr().out


def test_an_envelope_where_no_airspeed_trims_prints_no_warning(tmp_path):
    # 300 m/s: the Cessna's throttle cannot trim it. Its figure has no graded criterion, and its
    # empty legend was matplotlib's "No artists with labels found" warning on the terminal.
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "envelope", "--aircraft", "c172x", "--plasma"]
        + [str(BANKS), "--airspeeds", "300", "--out", "env", "--json"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "PLASMA_FCS_CACHE": str(tmp_path / "cache")},
    )
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""  # --json: no progress line either
    summary = json.loads(run.stdout)
    assert [row["level_label"] for row in summary["rows"]] == ["no trim"]
    assert (tmp_path / "env" / "envelope.png").stat().st_size > 0


def test_resuming_a_finished_free_flight_envelope_flies_nothing_again(tmp_path):
    # Before: a free-flight point keeps one metrics row per criterion graded, and the resume's
    # chunk check counted rows as runs: "chunks/chunk-000000.npz is unreadable ([7] metrics rows
    # instead of 1); flying its 1 runs again", at every resume of every free-flight envelope.
    argv = [sys.executable, "-m", "plasma_fcs", "envelope", "--aircraft", "c172x", "--plasma"]
    argv += [str(BANKS), "--airspeeds", "50", "--out", "env", "--json"]
    env = {**os.environ, "PLASMA_FCS_CACHE": str(tmp_path / "cache")}
    first = subprocess.run(argv, cwd=tmp_path, capture_output=True, text=True, env=env)
    assert first.returncode == 0, first.stderr
    (chunk,) = (tmp_path / "env" / "chunks").iterdir()
    flown = chunk.stat().st_mtime_ns
    again = subprocess.run(
        [*argv, "--resume"], cwd=tmp_path, capture_output=True, text=True, env=env
    )
    assert again.returncode == 0, again.stderr
    assert again.stderr == "" and again.stdout == first.stdout
    assert chunk.stat().st_mtime_ns == flown  # read, not flown again
