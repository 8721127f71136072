"""Free flight: the plasma UAV on the real JSBSim engine - its build, trim, modes and grading.

References are physics or the other implementation: the vortex-lattice codes against each other,
JSBSim's linearisation against fits of the nonlinear 6-DOF responses, the free-flight roll mode
against the rig's strip theory, hand-derived stability-derivative algebra.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.cli.main import main
from plasma_fcs.errors import JSBSimError
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.fdm.scripts import run_script
from plasma_fcs.grading import milspec
from plasma_fcs.grading.modes import classify, response_roots
from plasma_fcs.runs import free_flight
from plasma_fcs.vehicles.airframe import load_airframe
from plasma_fcs.vehicles.resources import script_file

REPO = Path(__file__).resolve().parents[1]
DERIVATIVES = REPO / "airframes" / "plasma_uav_derivatives.json"
GENERATED = [
    f"aircraft/{name}/{path}"
    for name in ("plasma_uav", "plasma_uav_tailless")
    for path in (
        f"{name}.xml",
        "Systems/wing_strips.xml",
        "Systems/uav_controls.xml",
        "uav_level_15.xml",
    )
]

#: The issue's bound on the trim residuals, SI (m/s^2 and rad/s^2).
TRIM_RESIDUAL_SI = 1e-3
#: The issue's bound on linear against nonlinear lateral roots.
LINEAR_NONLINEAR_REL = 0.10
#: The issue's bound on the two vortex-lattice codes' lateral derivatives.
VLM_AGREEMENT_REL = 0.15
#: The issue's bound on the tailless free-flight tau_R against the rig's.
TAILLESS_RIG_REL = 0.05
#: Where the build tool's note says the codes agree without the horizontal tail (its numbers).
NO_HTAIL_AGREEMENT = {"CYb": 0.05, "Cnb": 0.05, "Cnr": 0.16}
#: Sig Rascal 110 (ArduPilot's JSBSim model): C_l_p about -0.40 for a 2.8 m, aspect-ratio-8
#: tapered wing; a rectangular aspect-ratio-10 wing damps more (lifting-line theory: -a/6 with
#: its higher slope). A sanity band, not a reference.
RASCAL_CLP_BAND = (-0.70, -0.35)


def derivatives() -> dict:
    return json.loads(DERIVATIVES.read_text())


# --- build ------------------------------------------------------------------------------
# (the committed UAV files against the generator: tests/test_generated.py)


def test_lateral_derivatives_of_the_two_codes_agree_or_are_explained():
    data = derivatives()["cross_check"]
    design = data["checks"]["design"]["rows"]
    for name, row in design.items():
        if row["relative_difference"] > VLM_AGREEMENT_REL:
            assert name in data["explained"], name
    # the explanations hold: C_l_beta's lift-dependent part vanishes at zero lift ...
    assert data["checks"]["at_zero_lift"]["rows"]["Clb"]["relative_difference"] <= VLM_AGREEMENT_REL
    # ... and the fin's derivatives agree once the tailplane junction is taken away
    for name, bound in NO_HTAIL_AGREEMENT.items():
        if name in data["explained"]:
            assert data["checks"]["no_htail"]["rows"][name]["relative_difference"] <= bound, name
    # the roll damping, the derivative this project is about, agrees outright
    assert design["Clp"]["relative_difference"] <= VLM_AGREEMENT_REL


def test_derivatives_have_the_signs_of_a_stable_conventional_airplane():
    avl = derivatives()["avl"]["full"]
    assert avl["Clb"] < 0 and avl["Cnb"] > 0 and avl["CYb"] < 0  # dihedral, weathercock
    assert avl["Clp"] < 0 and avl["Cnr"] < 0 and avl["Cmq"] < 0 and avl["Cma"] < 0
    assert avl["Clr"] > 0  # the advancing wing lifts more in a yaw
    assert avl["Cmde"] < 0 and avl["Cndr"] < 0  # trailing edge down / left: nose down / left
    assert RASCAL_CLP_BAND[0] <= avl["Clp"] <= RASCAL_CLP_BAND[1]
    # C_l_r of an unswept wing is about C_L / 4 (strip theory of a yawing wing)
    assert avl["Clr"] == pytest.approx(avl["CL"] / 4, rel=0.1)


def test_mass_and_inertia_sum_their_components():
    airframe = load_airframe(REPO / "airframes" / "plasma_uav.toml")
    parts = airframe.mass.components
    mass = sum(p.mass_kg for p in parts)
    assert airframe.mass.mass_kg == pytest.approx(mass)
    x_cg = sum(p.mass_kg * p.x_m for p in parts) / mass
    assert airframe.mass.x_m == pytest.approx(x_cg)
    # the parallel-axis theorem, written out: Ixx about the CG from the items' own and their z
    z_cg = sum(p.mass_kg * p.z_m for p in parts) / mass
    ixx = sum(p.ixx_kg_m2 + p.mass_kg * (p.z_m - z_cg) ** 2 for p in parts)
    assert airframe.mass.ixx_kg_m2 == pytest.approx(ixx)
    # the slab keeps the paper's I_x = m b^2 / 12; the rest sit near the roll axis
    assert 4.05 <= airframe.mass.ixx_kg_m2 <= 4.05 * 1.01


def test_the_model_loads_with_no_jsbsim_error_or_warning():
    vehicle = FreeFlight(airspeed_m_s=15.0)
    assert vehicle.warnings == []


def test_the_jsbsim_roll_damping_is_the_vlm_one():
    """C_l_p measured from JSBSim's linearisation (L_p I_x / (qbar S b (b / 2V))) against AVL's
    whole-configuration value: the wing's strips (strip theory's -a/6), brought to AVL's wing
    alone by a linear term, plus AVL's tail increment."""
    vehicle = FreeFlight(airspeed_m_s=15.0)
    system, names = vehicle.state_space()
    i = names.index("P")
    qbar, span = vehicle.qbar_Pa, vehicle.span_m
    clp = system[i, i] * vehicle.ixx_kg_m2 / (qbar * 0.9 * span * span / (2 * 15.0))
    assert clp == pytest.approx(derivatives()["avl"]["full"]["Clp"], rel=0.05)


# --- trim -------------------------------------------------------------------------------
@pytest.mark.parametrize("airspeed", [12.0, 15.0, 20.0])
def test_trimmed_state_has_small_residuals(airspeed):
    vehicle = FreeFlight(airspeed_m_s=airspeed)
    udot, wdot, qdot = vehicle.residuals()
    assert abs(udot) <= TRIM_RESIDUAL_SI and abs(wdot) <= TRIM_RESIDUAL_SI
    assert abs(qdot) <= TRIM_RESIDUAL_SI
    trim = vehicle.trim
    assert trim.alpha_deg == pytest.approx(trim.theta_deg, abs=1e-6)  # level: gamma = 0
    assert 0.0 < trim.throttle < 1.0 and trim.elevator_deg < 0  # tail download, as in AVL's C_m


def test_trim_lift_balances_the_weight():
    """At trim the wing's C_z table plus the tail's lift carry m g: a hand check of alpha."""
    data = derivatives()
    trim = FreeFlight(airspeed_m_s=15.0).trim
    qs = 0.5 * 1.225 * 15.0**2 * 0.9
    weight = data["mass"]["mass_kg"] * 9.80665
    alpha = math.radians(trim.alpha_deg)
    full, wing = data["avl"]["full"], data["avl"]["wing"]
    from plasma_fcs.vehicles import model_data

    table_alpha, cz = model_data.table("aero/coefficient/Cz-off", "plasma_uav")  # its own wing
    lift = qs * (
        np.interp(trim.alpha_deg, table_alpha, cz)
        + (full["CLa"] - wing["CLa"]) * alpha
        + full["CLde"] * math.radians(trim.elevator_deg)
    )
    thrust_lift = 0.0  # thrust along the body axis: its vertical part is T sin(alpha), small
    assert lift + thrust_lift == pytest.approx(weight * math.cos(0.0), rel=0.02)


def test_trim_failure_names_what_did_not_converge():
    with pytest.raises(JSBSimError, match="9 m/s did not converge.*wdot by the angle of attack"):
        FreeFlight(airspeed_m_s=9.0)


def test_cli_trim_json_and_failure(capsys):
    assert main(["trim", "--airspeed", "15", "--json"]) == 0
    point = json.loads(capsys.readouterr().out)
    assert abs(point["wdot_m_s2"]) <= TRIM_RESIDUAL_SI
    assert main(["trim", "--airspeed", "9"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "did not converge" in err
    assert main(["trim", "--airspeed", "50"]) == 2
    assert "--airspeed must be in [5, 40]" in capsys.readouterr().err


def test_cli_trim_sweep_table_and_figure(tmp_path, capsys):
    figure = tmp_path / "envelope.png"
    # 8 m/s is below the stall speed (C_L 1.84 needed, C_z,max 1.37): the first row has no trim
    assert main(["trim", "--sweep", "8:12:2", "--plot", str(figure)]) == 0
    out = capsys.readouterr().out
    assert "no trim" in out.splitlines()[1] and figure.stat().st_size > 0
    assert main(["trim", "--sweep", "10:14:2", "--plot", str(tmp_path / "x.pdf")]) == 2
    assert not (tmp_path / "x.pdf").exists()


# --- modes ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def check_15():
    return free_flight.modes_check(15.0)


@pytest.mark.parametrize("airspeed", [12.0, 15.0, 20.0])
def test_linear_lateral_roots_match_the_nonlinear_fits(airspeed, check_15):
    check = check_15 if airspeed == 15.0 else free_flight.modes_check(airspeed)
    lin, fit = check.linear, check.fitted_dutch_roll
    assert check.fitted_roll_tau_s == pytest.approx(lin.roll_tau_s, rel=LINEAR_NONLINEAR_REL)
    assert fit.zeta == pytest.approx(lin.dutch_roll.zeta, rel=LINEAR_NONLINEAR_REL)
    assert fit.omega_rad_s == pytest.approx(lin.dutch_roll.omega_rad_s, rel=LINEAR_NONLINEAR_REL)
    assert check.fitted_spiral_root_1_s == pytest.approx(
        lin.spiral_root_1_s, rel=LINEAR_NONLINEAR_REL
    )


def test_modes_are_the_classical_set(check_15):
    lin = check_15.linear
    assert 0.05 < lin.roll_tau_s < 1.0
    assert lin.dutch_roll.zeta > 0 and lin.short_period.omega_rad_s > lin.phugoid.omega_rad_s
    assert lin.phugoid.zeta > 0 and lin.short_period.zeta > 0


def test_tailless_free_flight_roll_mode_tends_to_the_wings_own():
    """Without its tail the free-flight roll subsidence is the single-degree roll of its wing:
    tau_R = I_x / (-qbar S b (b / 2V) C_l_p), C_l_p the wing alone's (AVL, to which the strips
    are brought; the rig's strips of the AR-10 wing damp 1.5 times more, strip theory)."""
    check = free_flight.modes_check(15.0, tail=False)
    clp = derivatives()["avl"]["wing"]["Clp"]
    qbar = 0.5 * 1.225 * 15.0**2
    airframe = load_airframe(REPO / "airframes" / "plasma_uav_tailless.toml")
    tau = airframe.mass.ixx_kg_m2 / (-qbar * 0.9 * 3.0 * 3.0 / (2 * 15.0) * clp)
    assert check.linear.roll_tau_s == pytest.approx(tau, rel=TAILLESS_RIG_REL)


def test_classify_a_hand_built_lateral_matrix():
    names = ["Vt", "Alpha", "Theta", "Q", "Beta", "Phi", "P", "R"]
    a = np.zeros((8, 8))
    a[0, 0], a[0, 2], a[2, 3] = -0.1, -9.8, 1.0  # a slow longitudinal pair
    a[1, 1], a[1, 3], a[3, 1], a[3, 3] = -4.0, 1.0, -50.0, -10.0
    a[3, 0] = 0.001
    a[6, 6], a[5, 6] = -4.0, 1.0
    a[4, 4], a[4, 7], a[7, 4] = -0.2, -1.0, 9.0
    a[5, 5] = 0.05  # a divergent spiral: T2 = ln 2 / 0.05
    modes = classify(a, names)
    assert modes.roll_tau_s == pytest.approx(0.25)
    assert modes.spiral_time_to_double_s == pytest.approx(math.log(2) / 0.05)
    assert modes.dutch_roll.omega_rad_s == pytest.approx(math.sqrt(9.0 - 0.01), rel=1e-3)


def test_prony_recovers_known_roots():
    t = np.arange(0, 8, 0.02)
    y1 = np.exp(-0.25 * t) * np.sin(2.7 * t) + 0.5 * np.exp(-5.0 * t) + 0.1 * np.exp(0.07 * t)
    y2 = np.exp(-0.25 * t) * np.cos(2.7 * t) - np.exp(-5.0 * t) + 0.2 * np.exp(0.07 * t)
    roots = response_roots(t, np.vstack([y1, y2]), 4)
    expected = [-5.0, -0.25 - 2.7j, -0.25 + 2.7j, 0.07]
    assert sorted(roots, key=lambda r: (r.real, r.imag)) == pytest.approx(expected, abs=1e-6)


def test_cli_modes_json(capsys):
    assert main(["modes", "--airspeed", "15", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["linear"]["roll_tau_s"] == pytest.approx(
        doc["nonlinear"]["roll_tau_s"], rel=LINEAR_NONLINEAR_REL
    )
    assert {g["category"] for g in doc["milspec"]} == {"A", "B", "C"}


# --- MIL-F-8785C lateral-directional ---------------------------------------------------
def test_table_vi_rows():
    zeta, zw, omega = milspec.dutch_roll("I", "A")
    assert zeta.limits == (0.19, 0.02, 0.0) and zw.limits[:2] == (0.35, 0.05)
    assert omega.limits == (1.0, 0.4, 0.4)
    assert milspec.dutch_roll("II-L", "A")[2].limits[0] == 0.4
    assert milspec.dutch_roll("I", "B")[0].limits[0] == 0.08
    assert milspec.dutch_roll("II-C", "C")[2].limits[0] == 1.0
    assert milspec.dutch_roll("III", "C")[2].limits[0] == 0.4
    assert milspec.dutch_roll("II-L", "C")[1].limits[0] == 0.10  # the one C row with 0.10
    assert milspec.dutch_roll("II-C", "C")[1].limits[0] == 0.15
    assert zeta.level(0.10) == 2 and zeta.level(0.19) == 1 and zeta.level(-0.01) is None
    assert "3.3.1.1, Table VI" in zeta.reference


def test_grading_follows_the_tables(check_15):
    rows = {(c.criterion): c for c in free_flight.grade_modes(check_15.linear, "I", "A")}
    dr = check_15.linear.dutch_roll
    expected = milspec.dutch_roll("I", "A")[0].level(dr.zeta)
    assert rows["dutch_roll_zeta"].level == expected
    t2 = check_15.linear.spiral_time_to_double_s
    assert rows["spiral_time_to_double"].level == milspec.spiral_stability("A").level(t2)
    assert rows["roll_spiral_oscillation"].reason.startswith("not evaluated")


@pytest.mark.freeflight
def test_held_command_roll_in_free_flight_is_graded():
    table = free_flight.grade_free_flight(free_flight.uav(15.0))
    assert set(table["category"]) == {"A", "B", "C"}
    perf = table[(table["criterion"] == "roll_performance") & (table["category"] == "A")]
    assert len(perf) == 1  # flown from trim under a held full command


# --- simulate --vehicle, the stock script ---------------------------------------------
@pytest.mark.freeflight
def test_simulate_uav_history_columns(tmp_path, capsys):
    out = tmp_path / "ff.csv"
    assert (
        main(
            ["simulate", "--vehicle", "uav", "--target", "5", "--duration", "3", "--out", str(out)]
        )
        == 0
    )
    # free flight has no linear closed form: its nan is not printed (round-4 review)
    assert "nan" not in capsys.readouterr().out
    frame = pd.read_csv(out)
    for column in ("theta_deg", "psi_deg", "beta_deg", "altitude_m", "airspeed_m_s"):
        assert column in frame.columns
    assert frame["airspeed_m_s"].iloc[0] == pytest.approx(15.0, rel=1e-9)
    assert frame["altitude_m"].iloc[0] == pytest.approx(100.0, abs=1e-6)
    assert frame["phi_deg"].iloc[-1] > 0.5  # the plasma rolled it
    assert main(["simulate", "--vehicle", "uav", "--roll-axis", "body"]) == 2
    with pytest.raises(SystemExit) as exit_info:
        main(["simulate", "--vehicle", "plane"])
    assert exit_info.value.code == 2


def test_rig_history_keeps_its_columns():
    from plasma_fcs.fdm.history import COLUMNS
    from plasma_fcs.runs.case import Case
    from plasma_fcs.runs.simulate import simulate

    assert list(simulate(Case(duration_s=0.1)).history.columns) == list(COLUMNS)


@pytest.mark.freeflight
def test_stock_script_trims_and_banks(tmp_path):
    written = run_script(script_file("uav_bank_30deg"), tmp_path)
    frame = pd.read_csv(written[0])
    assert frame["time_s"].iloc[-1] == pytest.approx(40.0)
    trim = FreeFlight(airspeed_m_s=15.0).trim
    # FGTrim in the script finds the same level flight as the Python path
    engaged = frame[frame["time_s"] < 1.0].iloc[-1]
    assert engaged["alpha_deg"] == pytest.approx(trim.alpha_deg, abs=1e-3)
    assert engaged["alpha_trim_deg"] == pytest.approx(trim.alpha_deg, abs=1e-3)
    assert frame["phi_deg"].max() > 30.0  # the law reached the commanded bank


@pytest.mark.freeflight
def test_stock_runner_runs_the_uav_script(tmp_path):
    runner = Path(sys.executable).with_name("jsbsim")
    if not runner.exists():
        pytest.skip("no jsbsim console script")
    done = subprocess.run(
        [
            str(runner),
            f"--root={REPO}",
            f"--script={REPO / 'scripts' / 'uav_bank_30deg.xml'}",
            "--simulation-rate=1000",
            f"--outputpath={tmp_path}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0
    assert "ERROR" not in done.stdout.upper() and "ERROR" not in done.stderr.upper()
    assert (tmp_path / "uav_bank_30deg.csv").stat().st_size > 0


def test_uav_files_pass_jsbsims_schemas():
    etree = pytest.importorskip("lxml.etree")
    schemas = REPO.parent / "shared" / "reference" / "jsbsim-schema"
    if not schemas.is_dir():
        pytest.skip("JSBSim's schemas are not beside the checkout")
    pairs = [("JSBSim.xsd", f) for f in GENERATED if f.endswith(("uav.xml", "tailless.xml"))]
    pairs += [("JSBSimSystem.xsd", f) for f in GENERATED if "/Systems/" in f]
    pairs += [("JSBSimScript.xsd", "scripts/uav_bank_30deg.xml")]
    for xsd, name in pairs:
        schema = etree.XMLSchema(etree.parse(str(schemas / xsd)))
        assert schema.validate(etree.parse(str(REPO / name))), (name, str(schema.error_log))


def test_linearising_the_rig_leaves_it_able_to_fly():
    """FGLinearization suspends JSBSim's integration; the door restores it (both vehicles)."""
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical")
    rig.linearised_roll_time_constant_s()
    trace = rig.hold(1.0, 200)
    assert trace.p_rad_s[-1] > 0.0 and trace.time_s[-1] == pytest.approx(0.2)


def test_cli_check_grades_the_uav_for_every_category(capsys):
    assert main(["check", "--vehicle", "uav", "--category", "all", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {r["category"] for r in rows} == {"A", "B", "C"}
    assert {"tau_R", "spiral_time_to_double", "dutch_roll_zeta", "roll_performance"} <= {
        r["criterion"] for r in rows
    }
    assert main(["check", "--vehicle", "uav", "--category", "D"]) == 2
    assert "--category must be one of A, B, C" in capsys.readouterr().err
    assert main(["check", "--vehicle", "uav", "--history", "x.csv"]) == 2
