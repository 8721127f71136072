"""Plasma retrofitted onto a JSBSim aircraft (issue 20, item 6), on the real engine.

* the retrofit loads in FGFDMExec and in the stock ``jsbsim --root`` runner;
* the plasma moment at trim is the hand-derived one from the bank description;
* plasma off, the retrofitted copy trims exactly as the original;
* the user's folder, and the wheel's own files, are byte-identical after retrofitting and flying;
* a hostile plasma file, a bank beyond the span, a vehicle with banks of its own: refused.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import jsbsim
import numpy as np
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.fdm.aircraft import Aircraft
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.vehicles.jsbsim_vehicle import resolve, shipped_root
from plasma_fcs.vehicles.retrofit import retrofit
from plasma_fcs.vehicles.retrofit_plasma import load_plasma

REPO = Path(__file__).resolve().parent.parent
BANKS = REPO / "airframes" / "plasma_banks_c172.toml"
FT = 0.3048
AIRSPEED_M_S = 50.0
ALTITUDE_M = 1000.0


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))


def _hashes(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _banks(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "banks.toml"
    path.write_text(text)
    return path


GOOD = """[plasma]
body_force_N_per_m = 1.14
power_W_per_m = 900.0
x_over_c = 0.05

[[plasma.banks]]
inner_m = 2.5
outer_m = 5.4
"""


def test_the_retrofit_loads_in_fgfdmexec_and_in_the_stock_runner():
    done = retrofit(resolve("c172x"), BANKS).vehicle
    fdm = jsbsim.FGFDMExec(str(done.root))
    fdm.set_debug_level(0)
    assert fdm.load_model(done.model)
    for name in ("aero/coefficient/Clp-nominal", "law/authority-rad_sec2", "autopilot/enabled"):
        assert fdm.get_property_manager().get_node(name) is not None, name
    runner = Path(sys.executable).with_name("jsbsim")
    run = subprocess.run(
        [
            str(runner),
            f"--root={done.root}",
            f"--aircraft={done.model}",
            "--initfile=plasma_fcs_level",
            "--end=0.5",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr
    assert "ERROR" not in run.stdout + run.stderr


def test_the_plasma_moment_at_trim_is_the_hand_derived_one():
    """L = a (dalpha_ref / C_mu_ref) F' (y_o^2 - y_i^2) / 2 in the C_mu model's linear range,
    with every number derived here from its source:

    * a: the least-squares slope of c172x.xml's CLwbh table (alpha rad, C_L) at 0, 0.09, 0.10,
      0.12 rad (its points between -4 and 8 deg);
    * dalpha_ref = 0.025 / a_3, the paper's C_z 0.705 -> 0.73 over Helmbold's slope at A = 3
      with the NACA 0015's 6.3 /rad, a_3 = a0 / (sqrt(1 + k^2) + k), k = a0 / (3 pi);
    * C_mu_ref = F'_paper / (qbar_15 c_tunnel) = 19 x 1.225 x 7^2 x 1e-3 / (0.5 x 1.225 x 15^2
      x 0.3);
    * F' = 1.14 N/m, banks 2.5-5.4 m (the file).
    The door's row 0 with the left bank on, less the row with the banks off, is that moment.
    """
    alpha = np.array([0.0, 0.09, 0.10, 0.12])
    cl = np.array([0.25, 0.73, 0.83, 0.92])
    a = np.polyfit(alpha, cl, 1)[0]
    k = 6.3 / (3.0 * math.pi)
    dalpha = 0.025 / (6.3 / (math.sqrt(1 + k * k) + k))
    cmu_ref = 19 * 1.225 * 7.0**2 * 1e-3 / (0.5 * 1.225 * 15.0**2 * 0.3)
    expected = a * dalpha / cmu_ref * 1.14 * (5.4**2 - 2.5**2) / 2
    flight = FreeFlight(
        aircraft=retrofit(resolve("c172x"), BANKS).vehicle,
        airspeed_m_s=AIRSPEED_M_S,
        altitude_m=ALTITUDE_M,
    )
    on = flight.hold(1.0, 2).roll_moment_Nm[0]
    off = flight.hold(0.0, 2).roll_moment_Nm[0]
    assert on - off == pytest.approx(expected, rel=1e-9)
    assert flight.nominal_moment_Nm == pytest.approx(expected, rel=1e-9)
    # the C_mu ratio qbar_ref / qbar, qbar_ref = F' / (c C_mu_ref), c = 4.9 ft
    assert flight.cmu_ratio == pytest.approx(1.14 / (4.9 * FT * cmu_ref) / flight.qbar_Pa, rel=1e-9)
    assert flight.cmu_ratio < 4.0  # the linear range the closed form holds in
    # the right bank rolls the other way, by as much
    right = flight.hold(-1.0, 2).roll_moment_Nm[0]
    assert off - right == pytest.approx(expected, rel=1e-9)


def test_plasma_off_the_copy_trims_as_the_original():
    original = Aircraft(resolve("c172x")).trim(AIRSPEED_M_S, ALTITUDE_M)
    copy = Aircraft(retrofit(resolve("c172x"), BANKS).vehicle).trim(AIRSPEED_M_S, ALTITUDE_M)
    for field in (
        "alpha_deg",
        "theta_deg",
        "elevator_deg",
        "pitch_trim",
        "throttle",
        "aileron",
        "rudder",
        "phi_deg",
        "airspeed_m_s",
    ):
        assert getattr(copy, field) == pytest.approx(getattr(original, field), abs=1e-6), field


def test_the_free_flight_door_starts_every_run_at_the_trim():
    """The retrofit flies from a full trim with its engine in the trimmed state at every start:
    a run flown before does not move the next one (beyond round-off: the c172x's propeller rpm
    survives JSBSim's re-initialisation, and its steady state is iterated from there), and the
    accelerations at start are nulled."""
    flight = FreeFlight(
        aircraft=retrofit(resolve("c172x"), BANKS).vehicle,
        airspeed_m_s=AIRSPEED_M_S,
        altitude_m=ALTITUDE_M,
    )
    udot, wdot, qdot = flight.residuals()
    assert abs(udot) < 3e-3 and abs(wdot) < 3e-3 and abs(qdot) < 1e-3
    first = flight.hold(1.0, 400)
    flight.hold(-1.0, 1000)  # something else in between
    again = flight.hold(1.0, 400)
    assert np.max(np.abs(first.phi_rad - again.phi_rad)) < 1e-12
    # with the plasma off it stays near wings level over 2 s (the full trim holds the propeller
    # torque with the aileron: a longitudinal trim would roll away at several deg/s)
    off = flight.hold(0.0, 400)
    assert abs(math.degrees(off.phi_rad[-1] - off.phi_rad[0])) < 0.2


def test_the_users_folder_and_the_wheels_files_stay_byte_identical(tmp_path):
    user = tmp_path / "mine" / "c172x"
    shutil.copytree(shipped_root() / "aircraft" / "c172x", user)
    wheel = {
        name: _hashes(shipped_root() / name) for name in ("aircraft/c172x", "engine", "systems")
    }
    before = _hashes(user)
    done = retrofit(resolve(str(user)), BANKS).vehicle
    assert done.root != user.parent and user not in done.aircraft_dir.parents
    flight = FreeFlight(aircraft=done, airspeed_m_s=AIRSPEED_M_S, altitude_m=ALTITUDE_M)
    flight.hold(1.0, 200)
    assert _hashes(user) == before
    assert {
        name: _hashes(shipped_root() / name) for name in ("aircraft/c172x", "engine", "systems")
    } == wheel
    # the same content again: the same cache folder, not a second copy
    assert retrofit(resolve(str(user)), BANKS).vehicle.root == done.root


def test_the_plasma_moment_on_a_pa28_is_the_hand_derived_one(tmp_path):
    """The same closed form on another aircraft, every number read by hand from pa28.xml:
    wingspan 30 ft (semi-span 4.572 m), chord 5.25 ft; CLwbh (alpha rad, C_L) has five points
    between -4 and 8 deg (-0.070 rad lies just below -4 deg, 0.140 just above 8 deg):
    (-0.035, 0.321), (0, 0.522), (0.035, 0.729), (0.070, 0.941), (0.105, 1.155). Banks
    2.0-4.5 m (inside the semi-span), 1.14 N/m."""
    alpha = np.array([-0.035, 0.0, 0.035, 0.070, 0.105])
    cl = np.array([0.321, 0.522, 0.729, 0.941, 1.155])
    a = np.polyfit(alpha, cl, 1)[0]
    k = 6.3 / (3.0 * math.pi)
    dalpha = 0.025 / (6.3 / (math.sqrt(1 + k * k) + k))
    cmu_ref = 19 * 1.225 * 7.0**2 * 1e-3 / (0.5 * 1.225 * 15.0**2 * 0.3)
    expected = a * dalpha / cmu_ref * 1.14 * (4.5**2 - 2.0**2) / 2
    text = GOOD.replace("inner_m = 2.5", "inner_m = 2.0").replace("outer_m = 5.4", "outer_m = 4.5")
    flight = FreeFlight(
        aircraft=retrofit(resolve("pa28"), _banks(tmp_path, text)).vehicle,
        airspeed_m_s=AIRSPEED_M_S,
        altitude_m=ALTITUDE_M,
    )
    on = flight.hold(1.0, 2).roll_moment_Nm[0]
    off = flight.hold(0.0, 2).roll_moment_Nm[0]
    assert flight.cmu_ratio == pytest.approx(1.14 / (5.25 * FT * cmu_ref) / flight.qbar_Pa)
    assert flight.cmu_ratio < 4.0  # the linear range the closed form holds in
    assert on - off == pytest.approx(expected, rel=1e-9)


def test_an_f16s_lift_slope_is_read_at_neutral_elevator_and_flown(tmp_path):
    """The f16's first alpha-indexed LIFT table, CLDh, is 2-D (alpha rad x elevator rad): its
    column at 0 elevator is read (the first column, -0.436 rad, gave 3.540 /rad): between -4 and
    8 deg it has (0, 0.100) and (0.087, 0.414), a = 0.314 / 0.087 = 3.6092 /rad. Wingspan 30 ft
    (semi-span 4.572 m), chord 11.32 ft; banks 1.5-4.5 m. The moment flown is the closed form's."""
    a = (0.414 - 0.100) / 0.087
    k = 6.3 / (3.0 * math.pi)
    dalpha = 0.025 / (6.3 / (math.sqrt(1 + k * k) + k))
    cmu_ref = 19 * 1.225 * 7.0**2 * 1e-3 / (0.5 * 1.225 * 15.0**2 * 0.3)
    expected = a * dalpha / cmu_ref * 1.14 * (4.5**2 - 1.5**2) / 2
    text = GOOD.replace("inner_m = 2.5", "inner_m = 1.5").replace("outer_m = 5.4", "outer_m = 4.5")
    done = retrofit(resolve("f16"), _banks(tmp_path, text)).vehicle
    flight = FreeFlight(aircraft=done, airspeed_m_s=150.0, altitude_m=3000.0)
    on = flight.hold(1.0, 2).roll_moment_Nm[0]
    off = flight.hold(0.0, 2).roll_moment_Nm[0]
    assert flight.cmu_ratio < 4.0
    assert on - off == pytest.approx(expected, rel=1e-9)


def test_a_coarse_table_and_a_propwash_term_still_give_the_wings_own_slope():
    """Two of the wheel's aircraft, by hand from their XML:

    * 737, CLalpha (alpha rad, C_L) at -0.20, 0, 0.23 rad: one point in -4..8 deg, so the
      table's values at the ends, as JSBSim interpolates it: C_L(-4 deg) = -0.68 + 0.88 x
      (0.2 - 0.069813) / 0.2, C_L(8 deg) = 0.2 + 1.0 x 0.139626 / 0.23 (was Helmbold's estimate);
    * J3Cub: its first alpha-indexed LIFT table is the propwash's (aero/force/Lift_propwash),
      its wing's is Lift_alpha: (0, 0.5339), (0.0873, 1.2204), (0.1309, 1.4746) inside the range.
    """
    import xml.etree.ElementTree as ET

    from plasma_fcs.vehicles.retrofit_model import lift_slope

    wheel = shipped_root() / "aircraft"
    lo, hi = math.radians(-4.0), math.radians(8.0)
    x = [lo, 0.0, hi]
    y = [-0.68 + 0.88 * (0.2 + lo) / 0.2, 0.2, 0.2 + 1.0 * hi / 0.23]
    b737 = lift_slope(ET.parse(wheel / "737" / "737.xml").getroot(), 28.9, 125.0)
    assert b737.per_rad == pytest.approx(np.polyfit(x, y, 1)[0], rel=1e-12)
    assert "CLalpha" in b737.source
    cub = lift_slope(ET.parse(wheel / "J3Cub" / "J3Cub.xml").getroot(), 10.7, 16.6)
    expected = np.polyfit([0.0, 0.0873, 0.1309], [0.5339, 1.2204, 1.4746], 1)[0]
    assert cub.per_rad == pytest.approx(expected, rel=1e-12)
    assert "Lift_alpha" in cub.source


def test_the_runs_lag_and_authority_survive_the_linearisation():
    """simulate on a retrofit linearises (tau_R) before it flies; the linearisation's re-trim
    re-initialises every model, which put the plasma lag and the authority scale back to the
    XML's (0 s, x1): `--plasma-lag` and `--authority-scale` were flown as the defaults. By hand,
    a first-order lag tau_p from 0 gives the state 1 - exp(-dt / tau_p) after one step, so the
    moment of authority x100 less that of x1 is 0 at row 0 and 99 M (1 - exp(-dt / tau_p)) at
    row 1 (the roll rate is still ~1e-7 rad/s there: no damping to speak of)."""
    from plasma_fcs.runs.authority import Authority
    from plasma_fcs.runs.case import Case
    from plasma_fcs.runs.simulate_free_flight import simulate_uav

    cessna = retrofit(resolve("c172x"), BANKS).vehicle
    lag_s, dt_s = 0.06, 0.001
    runs = [
        simulate_uav(
            Case(
                aircraft=cessna,
                airspeed_m_s=AIRSPEED_M_S,
                duration_s=0.01,
                dt_s=dt_s,
                plasma_lag_s=lag_s,
                authority=Authority(scale=scale),
            )
        )
        for scale in (1.0, 100.0)
    ]
    moment = runs[0].nominal_moment_Nm
    more = runs[1].history.roll_moment_Nm - runs[0].history.roll_moment_Nm
    assert more.iloc[0] == pytest.approx(0.0, abs=1e-9)
    assert more.iloc[1] == pytest.approx(99 * moment * (1 - math.exp(-dt_s / lag_s)), rel=1e-6)


@pytest.mark.parametrize(
    "text, words",
    [
        (GOOD.replace("body_force_N_per_m", "body_force"), ":2: [plasma] body_force: missing unit"),
        (GOOD.replace("x_over_c", "x_over_chord"), "did you mean 'x_over_c'?"),
        (GOOD.replace("1.14", "50.0"), ":2: [plasma] body_force_N_per_m must be in (0, 10]"),
        (GOOD.replace("outer_m = 5.4", "outer_m = 2.0"), "[plasma.banks][0] outer_m must be"),
        (GOOD.replace("[plasma]\n", "[plasma]\ncalibration_time_s = 1.5\n"), "not a calibration"),
        (GOOD.replace("body_force_N_per_m = 1.14\n", ""), "missing key 'body_force_N_per_m'"),
        ("[plasma\n", "not valid TOML"),
        # found by the round-4 review: a traceback, a quoted number read, a truth value read
        ("plasma = 3\n", "[plasma]: must be a table"),
        (GOOD.replace("1.14", '"1.14"'), "body_force_N_per_m must be a number in (0, 10]"),
        (GOOD.replace("inner_m = 2.5", "inner_m = true"), "inner_m must be a number in [0, 100]"),
        ("", "banks.toml: missing key 'plasma'"),  # "FILE: missing", not "FILE:: missing"
        ("#" * 1_000_001, "a plasma description is at most 1 MB"),  # not "an plasma"
    ],
)
def test_a_hostile_plasma_file_is_refused_in_one_line(tmp_path, text, words):
    with pytest.raises(InputError) as caught:
        load_plasma(_banks(tmp_path, text))
    message = str(caught.value)
    assert words in message and "\n" not in message
    assert message.startswith(str(tmp_path / "banks.toml"))


def test_a_bank_beyond_the_span_is_refused_and_nothing_is_written(tmp_path):
    path = _banks(tmp_path, GOOD.replace("outer_m = 5.4", "outer_m = 6.0"))
    with pytest.raises(
        InputError,
        match=r"banks.toml:8: \[plasma.banks\] outer_m: the bank .* semi-span of 5.486 m",
    ):
        retrofit(resolve("c172x"), path)
    assert not (tmp_path / "cache").exists()


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=cwd,
        env={**os.environ, "PYTHONPATH": str(REPO), "PLASMA_FCS_CACHE": str(cwd / "cache")},
    )


def test_simulate_flies_a_retrofitted_cessna_and_writes_its_history(tmp_path):
    out = tmp_path / "history.csv"
    done = _cli(
        "simulate",
        "--aircraft",
        "c172x",
        "--plasma",
        str(BANKS),
        "--airspeed",
        "50",
        "--duration",
        "2",
        "--out",
        str(out),
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    import pandas as pd

    history = pd.read_csv(out)
    assert {"phi_deg", "u", "roll_moment_Nm", "airspeed_m_s", "beta_deg"} <= set(history)
    assert history["u"].iloc[0] == 1.0  # the bang-bang law fires toward the target
    assert history["phi_deg"].iloc[-1] > history["phi_deg"].iloc[0]
    assert "nominal plasma moment M = 19.71" in done.stdout


@pytest.mark.parametrize(
    "args, words",
    [
        (["simulate", "--aircraft", "plasma_uav"], "plasma banks of its own"),
        (["simulate"], "the default vehicle, plasma_wing"),
        (["trim", "--aircraft", "c172x", "--airspeed", "50"], "banks.toml:"),
        # check grades a retrofit at the aircraft's own speeds (was the UAVs' 5-40 m/s)
        (["check", "--aircraft", "c172x", "--airspeed", "2000"], "--airspeed must be in [1, 1000]"),
        # the library's keyword is this flag (was "plasma: Short_S23's ...")
        (["trim", "--aircraft", "Short_S23", "--airspeed", "60"], f"--plasma {BANKS}: Short_S23"),
    ],
)
def test_the_cli_refuses_in_one_line(tmp_path, args, words):
    bad = _banks(tmp_path, GOOD.replace("x_over_c", "x_over"))
    given = str(bad) if words == "banks.toml:" else str(BANKS)
    out = tmp_path / "h.csv"
    done = _cli(
        *args,
        "--plasma",
        given,
        *(["--out", str(out)] if args[0] == "simulate" else []),
        cwd=tmp_path,
    )
    assert done.returncode == 2
    assert words in done.stderr and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_check_grades_a_retrofit_at_its_own_cruise(tmp_path):
    """50 m/s, the c172x's cruise, was refused as beyond the plasma UAVs' 5-40 m/s."""
    import json

    done = _cli(
        "check",
        "--aircraft",
        "c172x",
        "--plasma",
        str(BANKS),
        "--airspeed",
        "50",
        "--json",
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    rows = {row["criterion"]: row for row in json.loads(done.stdout)}
    # 0.09 deg in the Level 1 time (docs/plasma-retrofit.md): no Level of roll performance
    assert (
        rows["roll_performance"]["level"] == "beyond 3"
        and rows["roll_performance"]["beyond_level_3"]
    )
    assert rows["tau_R"]["level"] == "1"  # 0.22 s, far inside Class I's 1.0 s


def test_a_retrofitted_aircraft_that_does_not_load_is_one_line_exit_2(tmp_path):
    """A user's folder whose aircraft names an engine file that is nowhere: the retrofit copies
    it (it only reads XML), JSBSim refuses to load the copy, and the command says so in one
    line; the folder is as it was."""
    user = tmp_path / "mine" / "c172x"
    shutil.copytree(shipped_root() / "aircraft" / "c172x", user)
    xml = user / "c172x.xml"
    xml.write_text(xml.read_text().replace('engine file="eng_io320"', 'engine file="eng_nowhere"'))
    before = _hashes(user)
    out = tmp_path / "h.csv"
    done = _cli(
        "simulate", "--aircraft", str(user), "--plasma", str(BANKS), "--airspeed", "50",
        "--out", str(out), cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "could not load" in lines[0] and "eng_nowhere" in lines[0]
    assert "Traceback" not in done.stderr and not out.exists()
    assert _hashes(user) == before


def test_a_load_error_names_the_users_own_file_and_line(tmp_path):
    """JSBSim names the cached copy's line, shifted by the header the retrofit inserts; the
    error names the user's file at the line they wrote (found here by searching their file)."""
    user = tmp_path / "mine" / "c172x"
    shutil.copytree(shipped_root() / "aircraft" / "c172x", user)
    xml = user / "c172x.xml"
    good = "<property> gear/unit[2]/compression-ft </property>"
    xml.write_text(xml.read_text().replace(good, good.replace("property>", "propertyx>"), 1))
    line = 1 + next(n for n, text in enumerate(xml.read_text().splitlines()) if "propertyx" in text)
    before = _hashes(user)
    done = _cli(
        "simulate", "--aircraft", str(user), "--plasma", str(BANKS), "--airspeed", "50",
        "--out", str(tmp_path / "h.csv"), cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    assert f"{xml.resolve()}:{line} (retrofitted copy " in lines[0], lines[0]
    assert "Bad operation <propertyx>" in lines[0]
    copied = re.search(r"retrofitted copy (\S+\.xml):(\d+)\)", lines[0])
    assert copied and int(copied[2]) > line  # the copy's line, shifted by the inserted header
    assert _hashes(user) == before and not (tmp_path / "h.csv").exists()


@pytest.mark.parametrize(
    "command, keys",
    [
        ("trim", ("alpha_deg", "theta_deg", "elevator_deg", "throttle", "pitch_trim")),
        ("modes", ("roll_tau_s", "dutch_roll", "short_period", "phugoid")),
    ],
)
def test_trim_and_modes_with_plasma_are_the_aircrafts_own(tmp_path, command, keys):
    """``trim``/``modes --plasma`` fly the copy: plasma off, its JSON is the original's."""
    import json

    runs = [
        _cli(command, "--aircraft", "c172x", *extra, "--airspeed", "50", "--json", cwd=tmp_path)
        for extra in ((), ("--plasma", str(BANKS)))
    ]
    assert all(run.returncode == 0 for run in runs), [run.stderr for run in runs]
    original, copy = (json.loads(run.stdout) for run in runs)
    for key in keys:
        if isinstance(original[key], dict):
            for part, value in original[key].items():
                assert copy[key][part] == pytest.approx(value, rel=1e-6, abs=1e-9), (key, part)
        else:
            assert copy[key] == pytest.approx(original[key], abs=1e-6), key


def test_the_xml_law_in_the_copy_flies_as_the_python_law():
    """The copy carries the rig's XML bang-bang law on the retrofit's own nominal authority
    (law/authority-rad_sec2 = Clp-nominal qbar S b g / I_x): flown with law/enabled 1 it makes
    the Python paper law's decisions step for step (the authority scaled x300 so that the roll
    reaches its 10 deg and the law switches)."""
    from plasma_fcs.laws.bang_bang import paper_law
    from plasma_fcs.vehicles import properties as props

    flight = FreeFlight(
        aircraft=retrofit(resolve("c172x"), BANKS).vehicle,
        airspeed_m_s=AIRSPEED_M_S,
        altitude_m=ALTITUDE_M,
        dt_s=0.002,
    )
    flight.set_authority(300.0)
    targets = np.full(1501, math.radians(10.0))
    python = flight.fly(paper_law(flight.nominal_authority_rad_s2), targets)
    flight._set(props.LAW_ENABLED, 1.0)  # the XML law drives; the Python command is ignored
    xml = flight.fly(lambda phi, p, target: 0.0, targets)
    assert np.count_nonzero(np.diff(python.u)) > 10
    assert np.max(np.abs(python.phi_rad - xml.phi_rad)) < 1e-12


def test_a_retrofitted_glider_flies_from_its_glide_trim():
    """An aircraft without an engine (the wheel's SGS glider): the door trims its glide
    (Aircraft's glide angle, then FGTrim), linearises it by central differences (FGLinearization
    needs an engine), and the left bank rolls it right."""
    flight = FreeFlight(
        aircraft=retrofit(resolve("SGS"), BANKS).vehicle, airspeed_m_s=26.0, altitude_m=1000.0
    )
    assert flight.trim.flight_path_deg < -1.0  # a glide, not level flight
    udot, wdot, qdot = flight.residuals()
    assert abs(udot) < 3e-3 and abs(wdot) < 3e-3 and abs(qdot) < 1e-3
    assert 0.0 < flight.roll_time_constant_s() < 2.0
    held = flight.hold(1.0, 400)
    assert held.phi_rad[-1] > held.phi_rad[0] and held.u[0] == 1.0


def test_qualities_with_plasma_grades_the_copy_as_the_aircraft_itself(tmp_path):
    """``qualities --plasma``: the page of the retrofitted copy, plasma off, is the original's
    (the plasma adds no moment while off: trims, modes and Levels equal)."""
    import pandas as pd

    runs = [
        _cli(
            "qualities",
            "--aircraft",
            "c172x",
            *extra,
            "--airspeeds",
            "45:55:10",
            "--out",
            str(tmp_path / name),
            cwd=tmp_path,
        )  # fmt: skip
        for name, extra in (("own", ()), ("copy", ("--plasma", str(BANKS))))
    ]
    assert all(run.returncode == 0 for run in runs), [run.stderr for run in runs]
    assert "c172x+plasma: 2 of 2 airspeeds trimmed" in runs[1].stdout
    assert "c172x+plasma" in (tmp_path / "copy" / "qualities.md").read_text()
    own, copy = (pd.read_csv(tmp_path / name / "qualities.csv") for name in ("own", "copy"))
    assert list(own.columns) == list(copy.columns) and own["trimmed"].all()
    numbers = [
        c for c in own.columns if pd.api.types.is_float_dtype(own[c]) and own[c].notna().all()
    ]
    assert {"roll_tau_s", "dutch_roll_omega_rad_s", "short_period_zeta", "alpha_deg"} <= set(
        numbers
    )
    for column in numbers:
        assert copy[column].to_numpy() == pytest.approx(
            own[column].to_numpy(), rel=1e-6, abs=1e-9
        ), column
    levels = [c for c in own.columns if c.startswith("level_")]
    assert levels and (own[levels].astype(str) == copy[levels].astype(str)).all().all()
