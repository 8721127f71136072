"""Stock JSBSim script runs of the paper's cases, and the XML law against the Python law."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.fdm.scripts import run_script
from plasma_fcs.grading.metrics import step_metrics
from plasma_fcs.laws.bang_bang import paper_law
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import PAPER_DELAY_BOUND_S, CommandSeries, tracking
from plasma_fcs.runs.simulate import simulate, simulate_series
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.resources import jsbsim_root, script_file, script_names

REPO = Path(__file__).resolve().parents[1]
SCRIPTS = ["roll_10deg", "roll_10deg_compensated", "roll_series", "roll_sine_1hz", "roll_sine_30hz"]
#: The free-flight script (tests/test_free_flight.py flies it).
FREE_FLIGHT_SCRIPTS = ["uav_bank_30deg", "uav_gusts_light"]  # tests/test_gusts.py flies the second
COLUMNS = ["Time", "time_s", "phi_deg", "p_deg_s", "alpha_deg", "target_deg", "u", "roll_moment_Nm"]
#: The XML law against the Python law, as README and bang_bang_law.xml state it: the same
#: switches, and phi equal to 1e-12 rad (measured: a few 1e-16, the CSV's deg -> rad conversion
#: and one-ulp differences of the moment; before the C_mu scaling and the scripts' exact
#: airspeed it was 2.5e-13).
EQUIVALENCE_10DEG_RAD = 1e-12
EQUIVALENCE_SERIES_RAD = 1e-12


def stock_jsbsim() -> str:
    runner = Path(sys.executable).with_name("jsbsim")
    return str(runner) if runner.exists() else shutil.which("jsbsim")


def script_end_s(name: str) -> float:
    return float(ET.parse(script_file(name)).getroot().find("run").get("end"))


def script_series(name: str) -> CommandSeries:
    """The command schedule written in a script: the initial target, then its events."""
    run = ET.parse(script_file(name)).getroot().find("run")
    initial = next(
        float(p.get("value")) for p in run.findall("property") if p.text.strip() == "law/target-deg"
    )
    times, targets = [0.0], [initial]
    for event in run.findall("event"):
        condition = event.find("condition").text.split()
        assert condition[:2] == ["simulation/sim-time-sec", "ge"]
        times.append(float(condition[2]))
        targets.append(float(event.find("set").get("value")))
    return CommandSeries(tuple(times), tuple(targets))


def test_the_package_ships_the_scripts():
    assert script_names() == sorted(SCRIPTS + FREE_FLIGHT_SCRIPTS)


@pytest.mark.parametrize("root", ["checkout", "packaged"])
@pytest.mark.parametrize("name", SCRIPTS)
def test_stock_runner_flies_each_script_to_its_end(tmp_path, name, root):
    root_dir = REPO if root == "checkout" else jsbsim_root()
    if root == "checkout" and not (REPO / "scripts" / f"{name}.xml").is_file():
        pytest.skip("not running from a checkout")
    run = subprocess.run(
        [
            stock_jsbsim(),
            f"--root={root_dir}",
            f"--script={root_dir / 'scripts' / f'{name}.xml'}",
            "--simulation-rate=1000",
            f"--outputpath={tmp_path}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    assert "error" not in (run.stdout + run.stderr).lower()
    history = pd.read_csv(tmp_path / f"{name}.csv")
    assert list(history.columns) == COLUMNS
    assert history["time_s"].iloc[-1] >= script_end_s(name)
    assert history["alpha_deg"].eq(12.0).all()


def test_r1_holds_for_the_script_run(tmp_path):
    (csv,) = run_script(script_file("roll_10deg"), tmp_path)
    metrics = step_metrics(pd.read_csv(csv))
    assert metrics.arrival_time_s == pytest.approx(1.5, abs=0.1)
    assert metrics.overshoot_pct <= 2.0


def _python_trace(name: str, amplitude: float = 0.0, freq_hz: float = 0.0):
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    rig.set_authority(1.0, amplitude, freq_hz)
    n = int(round(script_end_s(name) / 0.001))
    return rig.fly(paper_law(rig.nominal_authority_rad_s2), np.full(n + 1, math.radians(10.0)))


@pytest.mark.parametrize(
    ("name", "amplitude", "freq_hz"),
    [("roll_10deg", 0.0, 0.0), ("roll_sine_1hz", 0.2, 1.0), ("roll_sine_30hz", 0.2, 30.0)],
)
def test_xml_law_equals_python_law(tmp_path, name, amplitude, freq_hz):
    (csv,) = run_script(script_file(name), tmp_path)
    xml = pd.read_csv(csv)
    python = _python_trace(name, amplitude, freq_hz)
    rows = min(len(xml), len(python.phi_rad))
    difference = np.abs(np.radians(xml["phi_deg"].to_numpy()[:rows]) - python.phi_rad[:rows])
    assert difference.max() < EQUIVALENCE_10DEG_RAD
    # the script records the actuator state, one row after the Python law's command
    np.testing.assert_array_equal(xml["u"].to_numpy()[1:rows], python.u[: rows - 1])


def _enabled_mid_run(xml: bool):
    """The rig at alpha 12 deg: the left bank on open loop for 0.5 s (past the switching curve of
    the 3 deg target, so the law's first decision is the reversal), then the paper law for 1 s, flown by
    the XML law (law/enabled set to 1 at 0.5 s, between two steps) or by the Python law."""
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    rig._set(props.LAW_TARGET, 3.0)
    python = paper_law(rig.nominal_authority_rad_s2)
    calls = [-2]  # the step index: fly() asks once before its first step (-1), then at 0, 1, ...

    def law(phi_rad, p_rad_s, target_rad):
        calls[0] += 1
        if calls[0] < 500:
            return 1.0
        if xml and calls[0] == 500:
            rig._set(props.LAW_ENABLED, 1.0)  # the XML law drives from this step on
        return python(phi_rad, p_rad_s, target_rad)

    try:
        trace = rig.fly(law, np.full(1501, math.radians(3.0)))
    finally:
        rig._set(props.LAW_ENABLED, 0.0)
    return trace


def test_xml_law_enabled_mid_run_equals_the_python_law_from_then_on():
    """The XML law acts on the sample held one frame earlier even when a run enables it midway
    (its sample hold runs every frame; only its decision is gated by law/enabled): from 0.5 s on
    it flies what the Python law flies, to the bound of the whole-run comparison."""
    xml, python = _enabled_mid_run(True), _enabled_mid_run(False)
    # the first decision is the reversal (a stale sample, phi = p = 0, would say +1)
    assert python.u[499] == 1.0 and python.u[500] == -1.0
    np.testing.assert_array_equal(xml.phi_rad[:501], python.phi_rad[:501])
    assert np.abs(xml.phi_rad - python.phi_rad).max() < EQUIVALENCE_10DEG_RAD
    assert np.abs(xml.p_rad_s - python.p_rad_s).max() < EQUIVALENCE_10DEG_RAD
    # the law switched: the roll rate reversed after 0.5 s and the run settles near the target
    assert xml.p_rad_s[1500] < xml.p_rad_s[500]
    assert abs(xml.phi_rad[-1] - math.radians(3.0)) < math.radians(0.5)


def test_series_xml_law_equals_python_law_and_tracks_within_half_a_second(tmp_path):
    series = script_series("roll_series")
    assert len(series.times_s) >= 5
    (csv,) = run_script(script_file("roll_series"), tmp_path)
    xml = pd.read_csv(csv)
    python = simulate_series(series, Case(duration_s=script_end_s("roll_series")))
    rows = min(len(xml), len(python.history))
    difference = np.abs(
        np.radians(xml["phi_deg"].to_numpy()[:rows])
        - np.radians(python.history["phi_deg"].to_numpy()[:rows])
    )
    assert difference.max() < EQUIVALENCE_SERIES_RAD
    # the same switches, at the same steps (the script records the state one row later)
    np.testing.assert_array_equal(
        xml["u"].to_numpy()[1:rows], python.history["u"].to_numpy()[: rows - 1]
    )

    table = tracking(xml, series, python.authority_rad_s2)
    directions = np.sign(np.diff((0.0,) + series.targets_deg))
    assert {-1.0, 1.0} <= set(directions)
    reached = table[table["reached"]]
    superseded = table[~table["reached"]]
    assert len(superseded) == 1  # the designed reversal: 20 deg is not reached before -5 deg
    assert (reached["delay_s"].abs() < PAPER_DELAY_BOUND_S).all()
    assert (reached["response_time_s"] >= reached["ideal_response_time_s"] - 0.1).all()


def test_script_command_from_the_installed_package(tmp_path):
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "script", "roll_10deg", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert run.returncode == 0 and run.stderr == ""
    assert run.stdout.strip() == str(tmp_path / "roll_10deg.csv")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["roll_10deg.csv"]


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["no_such_script"], "roll_10deg"),
        (["roll_10deg", "--out", "missing"], "--out"),
        ([], "NAME"),
        (["roll_10deg", "--out", "/proc"], "--out"),
    ],
)
def test_script_command_rejects_bad_input(tmp_path, args, needle):
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "script", *args],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert run.returncode == 2 and needle in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_nominal_python_run_matches_r1_script_numbers(tmp_path):
    (csv,) = run_script(script_file("roll_10deg"), tmp_path)
    script_metrics = step_metrics(pd.read_csv(csv))
    python_metrics = simulate(Case(duration_s=4.0)).metrics
    assert script_metrics.arrival_time_s == pytest.approx(python_metrics.arrival_time_s, abs=1e-9)
