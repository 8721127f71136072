"""Airframe descriptions built and flown on the real JSBSim engine (issue 19).

References are physics: Helmbold's closed form and strip theory's C_l_p = -a/6 against the
roll damping JSBSim measures on a built wing, Glauert's lifting-line chart value, the exact
scaling of area, weight and roll subsidence of a geometrically scaled copy, and the same
numbers from a root built first and from ``--aircraft FILE.toml`` built on the fly.
"""

from __future__ import annotations

import math
import subprocess
import sys
import tomllib
from pathlib import Path

import jsbsim
import pandas as pd
import pytest

from plasma_fcs.cli.main import main
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.runs import free_flight
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate
from plasma_fcs.vehicles import builtin
from plasma_fcs.vehicles.airframe import load_airframe, scaled_table
from plasma_fcs.vehicles.airframe_build import build_root, vehicle_of_airframe, vehicle_of_toml
from plasma_fcs.vehicles.airframe_section import helmbold, lifting_line
from plasma_fcs.vehicles.root import jsbsim_root

AIRFRAMES = jsbsim_root() / "airframes"
SECTION_FILE = AIRFRAMES / "sections" / "naca0015_sheldahl_klimas_re1e6.csv"
FT = 0.3048
LBF_PER_KG = 1 / 0.45359237  # weight-lbs of 1 kg at standard gravity
#: Strip theory's midpoint sum against its integral: within (dy / b)^2 with 12 strips a side.
STRIP_SUM_REL = 0.01


def dump_toml(data: dict, prefix: str = "") -> str:
    """A TOML text of a parsed description (tables, arrays of tables, inline bank tables)."""
    lines, tables = [], []

    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        return repr(float(v)) if isinstance(v, float) else str(v)

    for key, v in data.items():
        if isinstance(v, dict) and key != "banks":
            tables.append((key, v))
        elif isinstance(v, list) and v and isinstance(v[0], dict) and key != "banks":
            tables.extend((f"[{key}]", item) for item in v)
        else:
            lines.append(f"{key} = {value(v)}")
    out = "\n".join(lines) + "\n"
    for key, v in tables:
        if key.startswith("["):
            out += f"\n[[{prefix}{key[1:-1]}]]\n" + dump_toml(v, f"{prefix}{key[1:-1]}.")
        else:
            out += f"\n[{prefix}{key}]\n" + dump_toml(v, f"{prefix}{key}.")
    return out


def description_copy(tmp_path: Path, name: str, factor: float = 1.0, rename: str = "") -> Path:
    """A (scaled) copy of a built-in description in ``tmp_path``, its files named absolutely."""
    data = tomllib.loads((AIRFRAMES / f"{name}.toml").read_text())
    data = scaled_table(data, factor)
    data["name"] = rename or name
    data.pop("systems_of", None)
    data["wing"]["section"]["file"] = str(AIRFRAMES / data["wing"]["section"]["file"])
    if "free_flight" in data:
        data["free_flight"]["derivatives_file"] = str(
            AIRFRAMES / data["free_flight"]["derivatives_file"]
        )
    path = tmp_path / f"{data['name']}.toml"
    path.write_text(dump_toml(data))
    return path


def test_the_built_ins_are_descriptions_and_their_vehicles():
    for name in builtin.NAMES:
        airframe = load_airframe(AIRFRAMES / f"{name}.toml")
        vehicle = builtin.BUILTIN[name]
        assert (airframe.name, airframe.kind) == (vehicle.name, vehicle.kind)
        assert airframe.wing.span_m == vehicle.span_m and airframe.wing.chord_m == vehicle.chord_m
        assert airframe.reference_airspeed_m_s == vehicle.reference_airspeed_m_s
    uav = load_airframe(AIRFRAMES / "plasma_uav.toml")
    assert uav.wing.section.reading == "helmbold" and uav.wing.aspect == pytest.approx(10.0)
    assert load_airframe(AIRFRAMES / "plasma_wing.toml").wing.section.reading == "as_measured"


def test_lifting_line_against_glauerts_chart():
    """A rectangular wing of aspect ratio 6 with a0 = 2 pi: the induced-drag factor delta is
    about 0.05 (Glauert, as charted in Anderson, Fundamentals of Aerodynamics, Fig. 5.20), and
    the slope lies between the elliptic wing's and Helmbold's less-corrected value."""
    line = lifting_line(6.0, 2 * math.pi, terms=80)
    assert 1 / line.span_efficiency - 1 == pytest.approx(0.05, abs=0.01)
    elliptic = 2 * math.pi / (1 + 2 / 6.0)
    assert line.lift_slope_per_rad < elliptic
    assert line.lift_slope_per_rad == pytest.approx(helmbold(6.0, 2 * math.pi), rel=0.03)
    # strip theory over-predicts roll damping: the lifting line's is smaller than -a0/6
    assert -2 * math.pi / 6 < line.roll_damping < 0


@pytest.fixture(scope="module")
def file_wing(tmp_path_factory):
    """A 2 m x 0.25 m rig wing from a section-data file, built into its own root."""
    import test_airframe_hostile as hostile

    folder = tmp_path_factory.mktemp("file_wing")
    path = hostile.write(folder)
    airframe = load_airframe(path)
    root = build_root(airframe, folder / "root")
    return airframe, vehicle_of_airframe(airframe, root)


def test_a_section_file_wing_damps_as_strip_theory_with_helmbolds_slope(file_wing):
    """JSBSim's measured roll damping of the built wing against -a/6, a = Helmbold(A, a0) with
    the section's own slope (Sheldahl & Klimas: 0.11 per deg below 7 deg)."""
    airframe, vehicle = file_wing
    rig = Rig(alpha_deg=0.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", aircraft=vehicle)
    qbar = 0.5 * 1.225 * 15.0**2
    b, s = airframe.wing.span_m, airframe.wing.area_m2
    clp = rig.roll_damping_Nm_s() / (qbar * s * b * b / (2 * 15.0))
    a = helmbold(airframe.wing.aspect, 0.11 * 180 / math.pi)
    assert clp == pytest.approx(-a / 6, rel=STRIP_SUM_REL)


def test_a_built_root_loads_in_the_stock_runner_and_in_fgfdmexec(file_wing):
    _, vehicle = file_wing
    fdm = jsbsim.FGFDMExec(str(vehicle.root))
    fdm.set_debug_level(0)
    assert fdm.load_model(vehicle.model)
    runner = Path(sys.executable).with_name("jsbsim")
    done = subprocess.run(
        [
            str(runner),
            f"--root={vehicle.root}",
            f"--aircraft={vehicle.model}",
            "--initfile=rig_wings_level",
            "--end=0.2",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    assert "ERROR" not in done.stdout + done.stderr


@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_a_scaled_copy_scales_area_weight_and_roll_subsidence(tmp_path, factor):
    """Strip theory at constant airspeed: S x N^2, m x N^3, I_x x N^5 and L_p x N^4, so
    tau_R = I_x / (-L_p) x N (measured by JSBSim on both built wings)."""
    answers = {}
    for n, scale in (("base", 1.0), ("scaled", factor)):
        path = description_copy(tmp_path, "plasma_wing_ar10", scale, f"ar10_{n}")
        airframe = load_airframe(path)
        vehicle = vehicle_of_airframe(airframe, build_root(airframe, tmp_path / f"root_{n}"))
        fdm = jsbsim.FGFDMExec(str(vehicle.root))
        fdm.set_debug_level(0)
        fdm.load_model(vehicle.model)
        rig = Rig(
            alpha_deg=5.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", aircraft=vehicle
        )
        answers[n] = (
            fdm["metrics/Sw-sqft"] * FT**2,
            fdm["inertia/weight-lbs"] / LBF_PER_KG,
            rig.roll_time_constant_s(),
        )
    (s0, m0, tau0), (s1, m1, tau1) = answers["base"], answers["scaled"]
    assert s1 / s0 == pytest.approx(factor**2, rel=1e-9)
    assert m1 / m0 == pytest.approx(factor**3, rel=1e-9)
    assert tau1 / tau0 == pytest.approx(factor, rel=1e-6)


def test_built_first_or_on_the_fly_the_same_run(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = description_copy(tmp_path, "plasma_wing_ar10", rename="ar10_copy")
    airframe = load_airframe(path)
    built = vehicle_of_airframe(airframe, build_root(airframe, tmp_path / "root"))
    case = dict(alpha_deg=12.0, target_deg=10.0, dynamics="physical", duration_s=2.0)
    first = simulate(Case(aircraft=built, **case)).history
    assert (
        main(
            [
                "simulate",
                "--aircraft",
                str(path),
                "--dynamics",
                "physical",
                "--duration",
                "2",
                "--out",
                str(tmp_path / "fly.csv"),
            ]
        )
        == 0
    )
    capsys.readouterr()
    flown = pd.read_csv(tmp_path / "fly.csv")
    assert flown["phi_deg"].to_numpy() == pytest.approx(first["phi_deg"].to_numpy(), abs=1e-9)
    # and the copy flies as the built-in it copies
    builtin_run = simulate(Case(aircraft="plasma_wing_ar10", **case)).history
    assert first["phi_deg"].to_numpy() == pytest.approx(
        builtin_run["phi_deg"].to_numpy(), abs=1e-12
    )
    # the cache: built once per content
    vehicle_of_toml(path)
    assert len(list((tmp_path / "cache" / "airframes").iterdir())) == 1


def test_a_free_flight_description_trims_as_the_built_in(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = description_copy(tmp_path, "plasma_uav")
    vehicle = vehicle_of_toml(path)
    assert vehicle.root is not None and vehicle.tail
    mine, theirs = free_flight.trim(vehicle, 15.0), free_flight.trim("plasma_uav", 15.0)
    assert mine.alpha_deg == pytest.approx(theirs.alpha_deg, abs=1e-9)
    assert mine.throttle == pytest.approx(theirs.throttle, abs=1e-9)


#: Textbook estimates against AVL for the plasma UAV: the derivatives the modes rest on.
ESTIMATE_AVL_REL = 0.25
ESTIMATED = (
    "CLa",
    "Cma",
    "CLq",
    "Cmq",
    "CLde",
    "Cmde",
    "CYb",
    "Clb",
    "Cnb",
    "Clp",
    "CYr",
    "Clr",
    "Cnr",
    "CYdr",
    "Cndr",
)


def test_textbook_estimates_agree_with_avl_on_the_plasma_uav():
    """Two independent methods: the tail-volume and strip-theory estimates against AVL's
    vortex lattice on the same geometry and CG."""
    import json

    import numpy as np

    from plasma_fcs.vehicles.airframe_estimates import estimate_derivatives
    from plasma_fcs.vehicles.airframe_rig import wing_aero

    airframe = load_airframe(AIRFRAMES / "plasma_uav.toml")
    aero = wing_aero(airframe)
    cd0 = airframe.free_flight.parasite_cd + float(np.interp(0.0, aero.alpha_deg, aero.cd))
    facts = aero.facts
    est = estimate_derivatives(
        airframe, facts["slope_wing"], facts["clp_damping_lifting_line"], cd0
    )["avl"]["full"]
    avl = json.loads((AIRFRAMES / "plasma_uav_derivatives.json").read_text())["avl"]["full"]
    for name in ESTIMATED:
        assert est[name] == pytest.approx(avl[name], rel=ESTIMATE_AVL_REL), name


def test_a_free_flight_description_without_avl_flies_the_estimates(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = description_copy(tmp_path, "plasma_uav", rename="uav_estimated")
    text = path.read_text()
    text = "\n".join(x for x in text.splitlines() if not x.startswith("derivatives_file"))
    # the estimates asked for: "auto" would run the build extra's codes where they are installed
    text = text.replace("[free_flight]\n", '[free_flight]\nderivatives = "estimates"\n', 1)
    path.write_text(text + "\n")
    vehicle = vehicle_of_toml(path)
    xml = (vehicle.root / "aircraft" / "uav_estimated" / "uav_estimated.xml").read_text()
    assert "textbook estimates" in xml
    trim, trim_avl = free_flight.trim(vehicle, 15.0), free_flight.trim("plasma_uav", 15.0)
    assert trim.alpha_deg == pytest.approx(trim_avl.alpha_deg, abs=0.5)
    mine, avl = free_flight.modes(vehicle), free_flight.modes("plasma_uav")
    assert mine.roll_tau_s == pytest.approx(avl.roll_tau_s, rel=0.15)
    assert mine.dutch_roll.omega_rad_s == pytest.approx(avl.dutch_roll.omega_rad_s, rel=0.25)


def test_a_free_flight_description_with_a_section_file_trims(tmp_path, monkeypatch):
    """The other path: a section-data file read onto the wing by Helmbold, no AVL document."""
    import test_airframe_hostile as hostile

    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    (tmp_path / "section.csv").write_text(hostile.section_text())
    path = description_copy(tmp_path, "plasma_uav", rename="uav_file")
    lines = [x for x in path.read_text().splitlines() if not x.startswith("derivatives_file")]
    text = "\n".join(lines) + "\n"
    text = text.replace('source = "paper_tunnel"', 'source = "file"')
    text = text.replace(f'file = "{SECTION_FILE}"', 'file = "section.csv"')
    text = text.replace("[free_flight]\n", '[free_flight]\nderivatives = "estimates"\n', 1)
    path.write_text(text)
    vehicle = vehicle_of_toml(path)
    xml = (vehicle.root / "aircraft" / "uav_file" / "uav_file.xml").read_text()
    assert "section.csv" in xml and "textbook estimates" in xml
    trim = free_flight.trim(vehicle, 15.0)
    # the section's 5 % plasma-on lift does not enter level flight; the wing's slope is
    # Helmbold's with the section's 6.30 /rad: it trims near the paper-tunnel UAV's angle
    assert 4.0 < trim.alpha_deg < 7.0 and 0.0 < trim.throttle < 1.0
    assert 0.05 < free_flight.modes(vehicle).roll_tau_s < 1.0


def test_a_froude_scaled_uav_trims_alike_and_its_modes_scale(tmp_path, monkeypatch):
    """Froude scaling of the whole free-flying UAV (N = 1/2: lengths x N, masses x N^3,
    inertias x N^5, airspeed and propeller pitch speed x sqrt(N), the calibration time x sqrt(N),
    the same altitude): the same trim angle and throttle, tau_R x sqrt(N), Dutch roll frequency
    x 1 / sqrt(N), its damping ratio unchanged. Non-dimensional derivatives and tables hold."""
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    n = 0.5
    path = description_copy(tmp_path, "plasma_uav", n, "uav_half")
    data = tomllib.loads(path.read_text())
    data["reference_airspeed_m_s"] = 15.0 * math.sqrt(n)
    data["plasma"]["calibration_time_s"] = 1.5 * math.sqrt(n)
    data["free_flight"]["propulsion"]["pitch_speed_m_s"] = 45.0 * math.sqrt(n)
    data["free_flight"]["initial_altitude_m"] = 100.0
    path.write_text(dump_toml(data))
    half = vehicle_of_toml(path)
    small, full = free_flight.trim(half, 15.0 * math.sqrt(n)), free_flight.trim("plasma_uav", 15.0)
    assert small.alpha_deg == pytest.approx(full.alpha_deg, abs=1e-3)
    assert small.throttle == pytest.approx(full.throttle, rel=1e-3)
    m_small = free_flight.modes(half, 15.0 * math.sqrt(n))
    m_full = free_flight.modes("plasma_uav", 15.0)
    assert m_small.roll_tau_s == pytest.approx(m_full.roll_tau_s * math.sqrt(n), rel=1e-3)
    assert m_small.dutch_roll.omega_rad_s == pytest.approx(
        m_full.dutch_roll.omega_rad_s / math.sqrt(n), rel=1e-3
    )
    assert m_small.dutch_roll.zeta == pytest.approx(m_full.dutch_roll.zeta, rel=1e-3)
