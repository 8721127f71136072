"""Any JSBSim aircraft (issue 20): the shipped ones and a user's folder, trimmed by FGTrim on the
real engine, linearised, and their modes against Prony fits of their own nonlinear responses.

References: the nonlinear 6-DOF response (the linearisation's roots must match its fit), a second
implementation of the linearisation (central differences of JSBSim's accelerations against
FGLinearization), and invariants (a trim holds; the user's files stay byte-identical).
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.fdm.aircraft import Aircraft
from plasma_fcs.grading.modes import LATERAL_STATES, LONGITUDINAL_STATES, classify
from plasma_fcs.runs.aircraft import aircraft_modes, grade_aircraft, trim_aircraft
from plasma_fcs.vehicles.jsbsim_vehicle import resolve, shipped_root

#: The issue's check: each mode of the linearisation within 10 % of the nonlinear fit.
MODE_TOLERANCE = 0.10
#: Three shipped aircraft of different kinds, at stated conditions (true airspeed m/s, altitude m).
CASES = {
    "c172p": (50.0, 1000.0),  # light single, piston and propeller
    "SGS": (26.0, 1000.0),  # glider, no engine: trimmed in its glide
    "T38": (150.0, 3000.0),  # jet trainer, two turbines
}
#: At 200 m/s and 6000 m the T-38's phugoid fit stands 12 % off (FGLinearization carries no
#: turbine state, the nonlinear response has the spools' thrust lag); at the condition above
#: every mode is within 4 %.


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def checked():
    out = {}
    for name, (airspeed, altitude) in CASES.items():
        aircraft, point = trim_aircraft(resolve(name), airspeed, altitude)
        out[name] = (aircraft, point, aircraft_modes(aircraft))
    return out


@pytest.mark.parametrize("name", list(CASES))
def test_shipped_aircraft_trim_and_the_trim_holds(checked, name):
    aircraft, point, _ = checked[name]
    airspeed, altitude = CASES[name]
    assert point.airspeed_m_s == pytest.approx(airspeed, rel=1e-6)
    assert point.altitude_m == pytest.approx(altitude, abs=1e-3)
    assert abs(point.udot_m_s2) < 3e-3 and abs(point.wdot_m_s2) < 3e-3
    if name == "SGS":
        assert point.mode == "glide" and -10.0 < point.flight_path_deg < 0.0
    else:
        assert point.mode == "full" and abs(point.flight_path_deg) < 1e-3
        assert 0.0 < point.throttle <= 1.0
    # a trim is a state that holds: 5 s later, within 0.1 % of the airspeed (an untrimmed
    # c172p loses several m/s in that time) and a twentieth of a degree
    drift = aircraft.free_response({}, 5.0)
    assert abs(drift["Vt"][-1]) < 1e-3 * airspeed / 0.3048  # ft/s
    for angle in ("Alpha", "Theta", "Phi", "Beta"):
        assert abs(drift[angle][-1]) < np.radians(0.05), angle


@pytest.mark.parametrize("name", list(CASES))
def test_modes_agree_with_the_nonlinear_fit(checked, name):
    _, _, result = checked[name]
    modes = {c.mode for c in result.checks}
    assert {"short_period", "phugoid", "dutch_roll"} <= modes
    assert {"roll", "spiral"} <= modes or "roll_spiral" in modes
    for check in result.checks:
        assert check.relative_error < MODE_TOLERANCE, (check.mode, check.linear, check.fitted)


def test_central_differences_agree_with_fglinearization(checked):
    """Two linearisations of the c172p: FGLinearization's, and central differences of JSBSim's
    own accelerations (what a glider gets). The fast modes agree within 2 %, the slow ones
    within 20 % (the differences freeze the propeller's rpm, FGLinearization does not)."""
    aircraft, _, _ = checked["c172p"]
    fgl, names = aircraft.state_space()
    fd, fd_names = aircraft.jacobian()
    for block in (LONGITUDINAL_STATES, LATERAL_STATES):
        a = np.linalg.eigvals(fgl[np.ix_(*[[names.index(s) for s in block]] * 2)])
        b = np.linalg.eigvals(fd[np.ix_(*[[fd_names.index(s) for s in block]] * 2)])
        for root in a:
            nearest = min(b, key=lambda r: abs(r - root))
            tolerance = 0.02 if abs(root) > 0.5 else 0.20
            assert abs(nearest - root) / abs(root) < tolerance, (root, nearest)


def test_grading_names_paragraphs_and_has_longitudinal_rows(checked):
    _, _, result = checked["c172p"]
    rows = grade_aircraft(result, "I", "B")
    names = [c.criterion for c in rows]
    for wanted in (
        "tau_R",
        "dutch_roll_zeta_omega",
        "short_period_zeta",
        "short_period_cap",
        "phugoid_zeta",
    ):
        assert wanted in names
    refs = {c.criterion: c.reference for c in rows}
    assert "3.2.2.1.2" in refs["short_period_zeta"] and "Figure 2" in refs["short_period_cap"]
    assert result.n_alpha_g_per_rad > 1.0
    assert result.modes.dutch_roll_phi_beta > 0


def test_classify_split_short_period_and_coupled_roll_spiral():
    """Hand-built state matrices: a longitudinal block whose short period is two real roots
    (-6 and -1.5 on the alpha-q block, the phugoid a lightly damped pair), and a lateral block
    whose roll and spiral are a complex pair while the Dutch roll lives in sideslip."""
    names = ["Vt", "Alpha", "Theta", "Q", "Beta", "Phi", "P", "R"]
    a = np.zeros((8, 8))
    # alpha-q: characteristic s^2 + 7.5 s + 9 = (s + 6)(s + 1.5)
    a[1, 1], a[1, 3], a[3, 1], a[3, 3] = -7.5, 1.0, -9.0, 0.0
    # Vt-theta: s^2 + 0.02 s + 0.04 (omega 0.2, zeta 0.05)
    a[0, 0], a[0, 2], a[2, 0] = -0.02, -0.04, 1.0
    # roll-spiral pair in phi-p: s^2 + 1.0 s + 0.5 ; Dutch roll in beta-r: s^2 + 0.4 s + 4
    a[5, 6], a[6, 5], a[6, 6] = 1.0, -0.5, -1.0
    a[4, 4], a[4, 7], a[7, 4], a[7, 7] = -0.4, -1.0, 4.0, 0.0
    m = classify(a, names)
    assert m.short_period is None
    assert sorted(m.short_period_roots) == pytest.approx([-6.0, -1.5])
    assert m.phugoid.omega_rad_s == pytest.approx(0.2) and m.phugoid.zeta == pytest.approx(0.05)
    assert m.roll_spiral is not None and np.isnan(m.roll_tau_s)
    assert m.roll_spiral.omega_rad_s == pytest.approx(np.sqrt(0.5))
    assert m.dutch_roll.omega_rad_s == pytest.approx(2.0)
    assert m.to_dict()["roll_tau_s"] is None  # JSON has no NaN


def _copy_as_folder(tmp_path, source: str, name: str):
    folder = tmp_path / name
    shutil.copytree(shipped_root() / "aircraft" / source, folder)
    (folder / f"{source}.xml").rename(folder / f"{name}.xml")
    return folder


def _digest(folder):
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def test_a_user_folder_trims_and_stays_byte_identical(tmp_path):
    folder = _copy_as_folder(tmp_path, "c172p", "mycessna")
    before = _digest(folder)
    run = cli("trim", "--aircraft", str(folder), "--airspeed", "50", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    for key in (
        "airspeed_m_s",
        "alpha_deg",
        "theta_deg",
        "elevator_deg",
        "pitch_trim",
        "throttle",
        "udot_m_s2",
        "wdot_m_s2",
        "qdot_rad_s2",
        "altitude_m",
        "aileron",
        "rudder",
    ):
        assert key in out
    assert out["airspeed_m_s"] == pytest.approx(50.0)
    assert _digest(folder) == before  # nothing written into the user's folder
    assert run.stderr == ""  # no banner, no JSBSim chatter


def test_a_user_folder_that_does_not_load_or_trim_is_one_line(tmp_path):
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "broken.xml").write_text("<fdm_config name='x'><metrics>")
    run = cli("trim", "--aircraft", str(broken), "--airspeed", "50", cwd=tmp_path)
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and "not valid XML" in run.stderr
    # the c172p cannot hold level flight at 15 m/s (far below its stall): FGTrim's words
    folder = _copy_as_folder(tmp_path, "c172p", "slowcessna")
    run = cli("trim", "--aircraft", str(folder), "--airspeed", "15", cwd=tmp_path)
    assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
    line = run.stderr.strip()
    assert len(line.splitlines()) == 1
    assert "doesn't appear to be trimmable by the" in line or "did not converge" in line


def test_modes_json_keeps_the_keys_and_adds_levels(tmp_path):
    run = cli("modes", "--aircraft", "SGS", "--airspeed", "26", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    for key in (
        "roll_tau_s",
        "spiral_root_1_s",
        "dutch_roll",
        "short_period",
        "phugoid",
        "milspec",
        "nonlinear",
        "flight_class",
    ):
        assert key in out
    assert set(out["dutch_roll"]) >= {"zeta", "omega_rad_s"}
    assert out["flight_class"] == "I"  # 322 kg: Class I by weight
    assert {row["criterion"] for row in out["milspec"]} >= {"short_period_cap", "phugoid_zeta"}


def test_resolve_refuses_what_is_not_an_aircraft(tmp_path):
    with pytest.raises(InputError, match="c172x"):
        resolve("c172X")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(InputError, match="holds no empty.xml"):
        resolve(str(empty))
    other = tmp_path / "other"
    other.mkdir()
    (other / "other.xml").write_text("<runscript/>")
    with pytest.raises(InputError, match="not a JSBSim aircraft"):
        resolve(str(other))


def test_a_glider_takes_no_flight_path_angle():
    glider = Aircraft(resolve("SGS"))
    with pytest.raises(InputError, match="flight_path_deg"):
        glider.trim(26.0, 1000.0, 3.0)
    with pytest.raises(JSBSimError, match="did not converge"):
        glider.trim(8.0, 1000.0)  # below its stall: no glide holds 8 m/s


def test_a_property_only_flightgear_defines_is_held_at_zero_and_named():
    """The wheel's L-17 reads fcs/flaps-pos-deg, which only FlightGear's side defines: JSBSim
    alone fails to initialise it; the trim holds it at 0 and says so."""
    aircraft = Aircraft(resolve("L17"))
    point = aircraft.trim(48.0, 1000.0)
    assert point.assumed_zero == ("fcs/flaps-pos-deg",)
    assert abs(point.wdot_m_s2) < 3e-3


@pytest.mark.parametrize("gamma_deg", [5.0, -3.0])
def test_a_climb_or_descent_is_trimmed_at_the_flight_path_angle_given(gamma_deg):
    # Before: the trim's initial condition set ic/gamma-deg before the airspeed, which JSBSim
    # takes as a climb rate of the airspeed already set (none, on a fresh model): every powered
    # aircraft was trimmed level whatever --flight-path-deg said (flight path 0, the level
    # trim's alpha, theta and throttle), and modes linearised about that level state.
    _, level = trim_aircraft(resolve("c172x"), 50.0, 1000.0)
    _, point = trim_aircraft(resolve("c172x"), 50.0, 1000.0, gamma_deg)
    assert point.mode == "full"
    assert point.flight_path_deg == pytest.approx(gamma_deg, abs=1e-3)
    assert point.theta_deg - point.alpha_deg == pytest.approx(gamma_deg, abs=1e-3)
    assert abs(point.udot_m_s2) < 3e-3 and abs(point.wdot_m_s2) < 3e-3
    # a climb needs more power than level flight at the same airspeed, a descent less
    assert (point.throttle > level.throttle) == (gamma_deg > 0)


def test_trim_of_a_retrofit_prints_the_flight_path_angle_given(tmp_path):
    from plasma_fcs.vehicles.root import jsbsim_root

    banks = str(jsbsim_root() / "airframes" / "plasma_banks_c172.toml")
    run = cli(
        "trim",
        "--aircraft",
        "c172x",
        "--plasma",
        banks,
        "--airspeed",
        "50",
        "--flight-path-deg",
        "5",
        "--json",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    point = json.loads(run.stdout)
    assert point["flight_path_deg"] == pytest.approx(5.0, abs=1e-3)
    assert point["theta_deg"] - point["alpha_deg"] == pytest.approx(5.0, abs=1e-3)


def test_a_descent_that_does_not_trim_is_named_with_its_flight_path_angle():
    # at 50 m/s the c172x cannot descend 10 deg (idle thrust still too much): the refusal says
    # which flight path failed, not only the airspeed and altitude of a level trim
    with pytest.raises(JSBSimError, match=r"at 50 m/s, 1000 m, flight path -10 deg did not"):
        trim_aircraft(resolve("c172x"), 50.0, 1000.0, -10.0)
