"""``gusts`` on a JSBSim aircraft with plasma retrofitted (issue 20, item 6), on the real engine:
the command runs and writes valid outputs, the UAV's inner loops do not fly the Cessna (its
elevator and throttle stay at the trim's), the plasma energy is the retrofit's own power, and a
diverged run's undefined figures are shown as n/a, never a crash."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.runs.gusts import GustCase, flies_inner_loops, fly_gust, gust_metrics, vehicle_for
from plasma_fcs.runs.turbulence import parse_turbulence
from plasma_fcs.studies.gusts import hold_table
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.builtin import plasma_uav
from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.retrofit import retrofit

BANKS = Path(__file__).resolve().parents[1] / "airframes" / "plasma_banks_c172.toml"
#: The retrofit's power per side, W: 900 W/m over the banks' 2.5-5.4 m of each semi-span.
C172_SIDE_POWER_W = 900.0 * (5.4 - 2.5)
AIRSPEED_M_S = 50.0
#: A short case: 0.5 s lead-in and a 2 s window in light turbulence (a few seconds of CPU).
SHORT = dict(window_s=2.0, lead_in_s=0.5, dt_s=0.002, airspeed_m_s=AIRSPEED_M_S)


@pytest.fixture(scope="module")
def cessna():
    return retrofit(resolve("c172x"), BANKS).vehicle


def _strict_json(text: str):
    """JSON as the project writes it: no NaN or infinity (json.loads would take them)."""

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


def test_the_retrofit_gust_command_runs_and_writes_its_outputs(tmp_path):
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "plasma_fcs",
            "gusts",
            "--aircraft",
            "c172x",
            "--plasma",
            str(BANKS),
            "--airspeed",
            str(AIRSPEED_M_S),
            "--turbulence",
            "light",
            "--seeds",
            "1",
            "--window",
            "1",
            "--limit-grid",
            "1",
            "--series",
            "0:5",
            "--dt",
            "0.002",
            "--workers",
            "1",
            "--out",
            "g",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    # the answer says what held the pitch and airspeed: nothing, and how far they drifted
    assert "no inner loops" in done.stdout and "airspeed drift" in done.stdout, done.stdout
    assert "this aircraft's bank" in done.stdout
    out = tmp_path / "g"
    summary = _strict_json((out / "summary.json").read_text())
    assert summary["inner_loops"]["flown"] is False
    assert summary["parameters"]["aircraft"]["name"] == "c172x+plasma"
    assert summary["parameters"]["coordination"] is False  # what flew (was recorded true)
    runs = pd.read_csv(out / "runs.csv")
    assert len(runs) == 6 and not runs["inner_loops"].any() and not runs["coordination"].any()
    holds = pd.read_csv(out / "holds.csv")
    assert (holds["airspeed_error_max_m_s"] > 0).all() and (holds["pitch_error_max_deg"] > 0).all()
    assert (out / "histories.csv").is_file()


def test_the_retrofit_flies_with_elevator_and_throttle_at_the_trim(cessna):
    """The UAV's autopilot writes the elevator and throttle commands at every step when on; off,
    they end the run where the trim put them, and the airspeed is left to drift."""
    assert not flies_inner_loops(cessna) and flies_inner_loops(plasma_uav)
    case = GustCase(parse_turbulence("light"), control="compensated", aircraft=cessna, **SHORT)
    vehicle = vehicle_for(case)
    state, controls, _ = vehicle._aircraft._require_trim()
    run = fly_gust(case, vehicle)
    assert vehicle._get(props.AUTOPILOT) == 0.0
    assert vehicle._get(props.ELEVATOR_CMD) == 0.0
    assert vehicle._get(props.PITCH_TRIM_CMD) == controls["pitch_trim"]
    assert vehicle._get(props.THROTTLE_CMD) == controls["throttle"]
    assert vehicle._get(props.ELEVATOR) == pytest.approx(
        math.radians(vehicle.trim.elevator_deg), abs=1e-9
    )
    # nothing holds them: the gusts move the airspeed and the pitch, and the run reports both
    assert run.metrics.airspeed_error_m_s > 0.01 and run.metrics.pitch_error_deg > 0.01
    assert np.isnan(run.metrics.diverged_s)


def test_retrofit_plasma_energy_is_its_side_power_times_the_time_on(cessna):
    assert cessna.plasma_power_W == pytest.approx(C172_SIDE_POWER_W)
    case = GustCase(parse_turbulence("light"), control="compensated", aircraft=cessna, **SHORT)
    run = fly_gust(case)
    columns = run.columns
    inside = columns["time_s"] >= case.lead_in_s - 1e-9
    # the last row's command acts after the window: the rows before it, one step each
    on_s = np.count_nonzero(columns["u"][inside][:-1]) * case.dt_s
    assert on_s > 0.5  # the law fired: the energy is no 0 = 0
    assert run.metrics.plasma_energy_J == pytest.approx(C172_SIDE_POWER_W * on_s, rel=1e-9)


def test_a_diverged_run_has_no_statistics_and_does_not_hold():
    """A run whose state turns NaN (a departed Cessna's integration blowing up under the UAV's
    old loops) is diverged: no error figures from the rows before, and the hold table's group
    has none either (a median of the survivors would flatter it)."""
    t = np.arange(8) * 0.5
    phi = np.array([0.0, 1.0, 2.0, 1.0, np.nan, np.nan, np.nan, np.nan])
    u = np.array([1.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    m = gust_metrics(t, phi, np.zeros(8), u, np.zeros(8), np.full(8, 50.0), 0.5, 50.0)
    assert m.diverged_s == 2.0 and not m.holds
    assert all(np.isnan(v) for v in (m.rms_error_deg, m.peak_error_deg, m.airspeed_error_m_s))
    assert m.plasma_energy_J == pytest.approx(180.0 * 1.0)  # rows 1, 2 on (the command flown)
    fine = gust_metrics(t, np.zeros(8), np.zeros(8), u, np.zeros(8), np.full(8, 50.0), 0.5, 50.0)
    row = dict(label="hold 0", turbulence="light", w20_kt=15.0, target_deg=0.0, control="none")
    runs = pd.DataFrame([{**row, "seed": k, **vars(x)} for k, x in enumerate((fine, m, fine))])
    (group,) = hold_table(runs).to_dict(orient="records")
    assert group["diverged_runs"] == 1 and group["hold_fraction"] == pytest.approx(2 / 3)
    assert np.isnan(group["rms_error_median_deg"]) and np.isnan(group["peak_error_max_deg"])


def test_the_summary_prints_na_for_an_undefined_figure(capsys):
    from plasma_fcs.cli.gusts import _print_summary

    hold = {
        "turbulence": "moderate",
        "target_deg": 20.0,
        "control": "compensated",
        "seeds": 1,
        **dict.fromkeys(
            (
                "rms_error_median_deg",
                "rms_error_p10_deg",
                "rms_error_p90_deg",
                "peak_error_median_deg",
                "airspeed_error_max_m_s",
                "pitch_error_max_deg",
            )
        ),
        "duty_mean": 0.4,
        "plasma_energy_mean_J": 4314.2,
        "switches_per_s_mean": 0.18,
        "hold_fraction": 0.0,
        "diverged_runs": 1,
    }
    summary = {
        "verdict": "No.",
        "inner_loops": {"flown": False, "note": "no inner loops"},
        "holds": [hold],
        "intensity_limit": {"per_seed_kt": {}, "median_kt": None},
        "series": {"rms_error_median_deg": None, "peak_error_max_deg": None, "diverged_runs": 1},
    }
    args = type("Args", (), {"series": "0:5", "series_turbulence": "light", "out": "g"})
    _print_summary(summary, args)
    printed = capsys.readouterr().out
    assert "RMS error n/a deg (p10-p90 n/a-n/a)" in printed
    assert "1 of 1 runs diverged" in printed and "airspeed drift n/a m/s" in printed
    assert "4314 J" in printed and "run(s) diverged, no statistics" in printed


def test_simulate_in_turbulence_flies_the_retrofit_without_the_uav_loops(cessna):
    """``simulate --aircraft c172x --plasma ... --turbulence`` (`simulate_uav`) is the same flight
    as the door's with the autopilot off, to round-off, and far from the one with it on."""
    from plasma_fcs.fdm.free_flight import FreeFlight
    from plasma_fcs.runs.case import Case
    from plasma_fcs.runs.simulate import law_for
    from plasma_fcs.runs.simulate_free_flight import free_flight_case, simulate_uav

    light = parse_turbulence("light")
    case = free_flight_case(
        Case(aircraft=cessna, airspeed_m_s=AIRSPEED_M_S, dt_s=0.002, duration_s=3.0)
    )
    flown = np.radians(simulate_uav(case, turbulence=light, seed=4).history["phi_deg"].to_numpy())
    door = FreeFlight(
        aircraft=cessna, airspeed_m_s=AIRSPEED_M_S, dt_s=0.002, plasma_lag_s=case.lag_s
    )
    # the law's model first, at the trim with the loops off (a linearisation with them on is
    # not what any run does)
    law = law_for(case, door)
    door.set_turbulence(light.w20_fps, light.severity, 4)
    with pytest.raises(InputError, match="flies none of the UAV's inner loops"):
        door.set_autopilot(True)  # refused: on the c172x they depart it
    phi = {}
    for on in (False, True):
        door.set_autopilot(False)
        # the loops forced on behind the refusal, to show they would have changed the flight
        door._autopilot = (on, on)
        phi[on] = door.fly(law, np.full(flown.shape, case.target_rad)).phi_rad
    assert np.abs(flown - phi[False]).max() < 1e-9
    assert np.abs(phi[True] - phi[False]).max() > 1e-4  # the loops would have shown
