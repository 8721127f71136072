"""Build ``aircraft/plasma_uav/``: the plasma wing on a small UAV, for 6-DOF free flight.

Two steps, so that the tests never need the vortex-lattice codes:

1. ``python tools/build_uav.py --vlm`` (needs the ``build`` extra: ``pip install ".[build]"``)
   lays out the geometry below, runs two vortex-lattice codes on it - AVL (Drela & Youngren,
   through ``pyavl-wrapper``) as the source of every derivative, and AeroSandbox's VLM as the
   cross-check of the lateral-directional ones - and writes the derivatives, with their
   provenance and the two codes' differences, to ``tools/data/plasma_uav_derivatives.json``.
2. ``python tools/build_uav.py`` (numpy only) writes the JSBSim files from that JSON and from the
   committed rig aircraft ``aircraft/plasma_wing/`` (its C_z, C_D and plasma tables, and its
   strip-theory roll system), so that the wing flies exactly as it does on the rig.
   ``--tail none`` writes ``aircraft/plasma_uav_tailless/`` instead: the same aircraft with
   the tail's lateral-directional contribution removed (the wing-alone derivatives), used to
   show that the free-flight roll mode tends to the rig's.

Axes. Geometry (AVL, AeroSandbox) and JSBSim's structural frame: x aft from the wing's leading
edge, y right, z up, metres. The body x-axis lies along the wing chord, so the body angle of
attack is the wing's. The derivatives are stability-axis ones (AVL's own; AeroSandbox's body-axis
ones are rotated by alpha), non-dimensional rates p b / 2V, q c / 2V, r b / 2V, per radian;
JSBSim applies the moments in its STABILITY frame.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from aircraft_xml import INCREMENT_SCALE, cmu_scaling_xml
from rig_wing import CMU_REFERENCE_SPEED_M_S, CMU_SATURATION_RATIO

ROOT = Path(__file__).resolve().parents[1]
DERIVATIVES_JSON = ROOT / "tools" / "data" / "plasma_uav_derivatives.json"
RIG_XML = ROOT / "aircraft" / "plasma_wing" / "plasma_wing.xml"
RIG_STRIPS = ROOT / "aircraft" / "plasma_wing" / "Systems" / "physical_roll.xml"

FT = 0.3048  # exact
N_PER_LBF = 4.4482216152605
NM_PER_LBFFT = N_PER_LBF * FT
KGM2_PER_SLUGFT2 = N_PER_LBF * FT
KG_PER_LBM = 0.45359237
G_M_S2 = 9.80665
RHO_KG_M3 = 1.225
DESIGN_SPEED_M_S = 15.0

# --- geometry (SI, geometry axes) ---------------------------------------------------------
SPAN_M = 3.0
CHORD_M = 0.3
AREA_M2 = SPAN_M * CHORD_M
#: Dihedral of each wing panel, deg. ASSUMPTION (the paper's wing is a flat tunnel model): a
#: plasma-rolled UAV has no ailerons, and 4 deg is the mid-range of hand-launched UAVs with
#: ailerons (2-5 deg); it makes C_l_beta about -0.1 at the trim lift, enough for a spiral mode
#: that is stable or only slowly divergent.
DIHEDRAL_DEG = 4.0
HTAIL = dict(x_le_m=1.05, span_m=0.80, chord_m=0.20, hinge_xc=0.65)  # elevator: aft 35 % chord
VTAIL = dict(x_le_root_m=1.03, chord_root_m=0.22, x_le_tip_m=1.08, chord_tip_m=0.17,
             height_m=0.35, hinge_xc=0.60)  # rudder: aft 40 % chord
#: Travel of the controls, rad: elevator +-20 deg, rudder +-25 deg.
ELEVATOR_MAX_RAD = math.radians(20.0)
RUDDER_MAX_RAD = math.radians(25.0)
#: Parasite drag of what the wing's table does not hold, on the wing area: two tails (wetted
#: area 2 x (0.16 + 0.069) m^2 at a turbulent skin friction of 0.0055 with form factor 1.2),
#: the boom (20 mm x 1.7 m, C_D = 1.0 on its side projection at the 9-deg trim is a small part;
#: 0.0012 on S) and the motor pod (0.0015 on S): 0.0067 + 0.0012 + 0.0015, rounded up to 0.010.
PARASITE_CD = 0.010

# --- propulsion: a direct thrust on the throttle ------------------------------------------
#: Static thrust of the electric tractor motor at full throttle, N, and the speed at which its
#: thrust would fall to zero (propeller pitch speed), m/s: T = throttle T0 (1 - V / V_p).
#: ASSUMPTION, typical of a 600 W class motor with a 13x10 in propeller (10 in of pitch at
#: 10 500 rpm is about 45 m/s).
STATIC_THRUST_N = 30.0
PITCH_SPEED_M_S = 45.0
MOTOR_X_M = -0.42


@dataclass(frozen=True)
class Component:
    """One mass item: mass, centroid (geometry axes) and its own inertia about its centroid."""

    name: str
    mass_kg: float
    x_m: float
    z_m: float
    ixx_own: float = 0.0
    iyy_own: float = 0.0
    izz_own: float = 0.0
    tail: bool = False


def components() -> list[Component]:
    """The UAV's mass items (stated masses; the wing slab is the paper's 5.4 kg).

    ASSUMPTIONS (typical of a 3 m electric UAV): carbon boom 0.18 kg, tails 0.10 + 0.06 kg (foam
    and balsa), motor and propeller 0.25 kg, a 4S 3300 mAh battery 0.40 kg placed for a static
    margin near 20 % of the chord, avionics and payload 0.21 kg. Total 6.6 kg: at 15 m/s the
    wing's C_z table trims near 9 deg, as DESIGN.md section 7 plans.
    """
    wing_mass = 5.4
    z_wing = SPAN_M / 4 * math.tan(math.radians(DIHEDRAL_DEG))  # mean height of a dihedral panel
    slab = Component("wing slab (the paper's, uniform)", wing_mass, CHORD_M / 2, z_wing,
                     wing_mass * SPAN_M**2 / 12, wing_mass * CHORD_M**2 / 12,
                     wing_mass * (SPAN_M**2 + CHORD_M**2) / 12)
    boom_len, boom_x0 = 1.70, -0.45
    boom = Component("carbon boom, 1.7 m", 0.18, boom_x0 + boom_len / 2, 0.0, 0.0,
                     0.18 * boom_len**2 / 12, 0.18 * boom_len**2 / 12)
    h_span = HTAIL["span_m"]
    htail = Component("horizontal tail with elevator", 0.10, HTAIL["x_le_m"] + 0.4 * HTAIL["chord_m"],
                      0.0, 0.10 * h_span**2 / 12, 0.0, 0.10 * h_span**2 / 12, tail=True)
    vtail = Component("vertical tail with rudder", 0.06, VTAIL["x_le_root_m"] + 0.08,
                      VTAIL["height_m"] * 0.45, 0.06 * VTAIL["height_m"]**2 / 12, 0.06 *
                      VTAIL["height_m"]**2 / 12, 0.0, tail=True)
    return [slab, boom, htail, vtail,
            Component("motor and propeller (tractor)", 0.25, MOTOR_X_M, 0.0),
            Component("battery, 4S 3300 mAh", 0.40, -0.25, 0.0),
            Component("avionics and payload", 0.21, -0.15, 0.0)]


def mass_properties(parts: list[Component]) -> dict:
    """Total mass, CG, and the inertia about the CG (parallel-axis theorem), SI."""
    mass = sum(p.mass_kg for p in parts)
    x_cg = sum(p.mass_kg * p.x_m for p in parts) / mass
    z_cg = sum(p.mass_kg * p.z_m for p in parts) / mass
    ixx = sum(p.ixx_own + p.mass_kg * (p.z_m - z_cg) ** 2 for p in parts)
    iyy = sum(p.iyy_own + p.mass_kg * ((p.x_m - x_cg) ** 2 + (p.z_m - z_cg) ** 2) for p in parts)
    izz = sum(p.izz_own + p.mass_kg * (p.x_m - x_cg) ** 2 for p in parts)
    ixz = sum(p.mass_kg * (p.x_m - x_cg) * (p.z_m - z_cg) for p in parts)
    return dict(mass_kg=mass, x_cg_m=x_cg, z_cg_m=z_cg, ixx_kg_m2=ixx, iyy_kg_m2=iyy,
                izz_kg_m2=izz, ixz_kg_m2=ixz)


# --- the rig's tables, read from the committed rig aircraft --------------------------------
def rig_tables() -> dict[str, np.ndarray]:
    """The rig's 1-D tables (alpha_deg, value) by function name, from plasma_wing.xml."""
    tree = ET.parse(RIG_XML)
    tables = {}
    for function in tree.iter("function"):
        data = function.find(".//tableData")
        if data is not None:
            rows = np.array([[float(v) for v in line.split()]
                             for line in data.text.strip().splitlines()])
            tables[function.get("name")] = rows
    drag = tree.find(".//axis[@name='DRAG']//tableData")
    tables["drag"] = np.array([[float(v) for v in line.split()]
                               for line in drag.text.strip().splitlines()])
    return tables


def rig_constant(name: str) -> float:
    for function in ET.parse(RIG_XML).iter("function"):
        if function.get("name") == name:
            return float(function.find("value").text)
    raise KeyError(name)


def design_alpha_deg(mass_kg: float) -> float:
    """Angle of attack at which the wing's own C_z table carries the weight at 15 m/s, deg."""
    alpha, cz = rig_tables()["aero/coefficient/Cz-off"].T
    needed = mass_kg * G_M_S2 / (0.5 * RHO_KG_M3 * DESIGN_SPEED_M_S**2 * AREA_M2)
    attached = (alpha >= 0) & (alpha <= 16)
    return float(np.interp(needed, cz[attached], alpha[attached]))


# --- vortex-lattice models ----------------------------------------------------------------
def _avl_geometry(x_cg: float, z_cg: float, config: str) -> str:
    """AVL input file of the configuration: "full", "wing" or "no_htail"."""
    z_tip = SPAN_M / 2 * math.tan(math.radians(DIHEDRAL_DEG))
    h, v = HTAIL, VTAIL
    text = [f"plasma_uav {config}", "0.0", "0 0 0.0", f"{AREA_M2} {CHORD_M} {SPAN_M}",
            f"{x_cg:.6f} 0.0 {z_cg:.6f}", "0.0",
            "SURFACE", "Wing", "10 1.0 30 -2.0", "YDUPLICATE", "0.0",
            "SECTION", f"0.0 0.0 0.0 {CHORD_M} 0.0", "NACA", "0015",
            "SECTION", f"0.0 {SPAN_M / 2} {z_tip:.6f} {CHORD_M} 0.0", "NACA", "0015"]
    if config == "full":
        for y in (0.0, h["span_m"] / 2):
            if y == 0.0:
                text += ["SURFACE", "Htail", "8 1.0 10 1.0", "YDUPLICATE", "0.0"]
            text += ["SECTION", f"{h['x_le_m']} {y} 0.0 {h['chord_m']} 0.0", "NACA", "0012",
                     "CONTROL", f"elevator 1.0 {h['hinge_xc']} 0.0 0.0 0.0 1.0"]
    if config in ("full", "no_htail"):
        text += ["SURFACE", "Vtail", "8 1.0 8 1.0"]
        for x, c, z in ((v["x_le_root_m"], v["chord_root_m"], 0.0),
                        (v["x_le_tip_m"], v["chord_tip_m"], v["height_m"])):
            text += ["SECTION", f"{x} 0.0 {z} {c} 0.0", "NACA", "0012",
                     "CONTROL", f"rudder 1.0 {v['hinge_xc']} 0.0 0.0 0.0 1.0"]
    return "\n".join(text) + "\n"


def avl_derivatives(alpha_deg: float, x_cg: float, z_cg: float, config: str) -> dict:
    """Stability-axis derivatives from AVL (pyavl-wrapper), per rad and per non-dimensional rate.

    Controls: AVL's are per degree of its own sign; they are returned per radian in this model's
    convention: elevator positive trailing edge down (nose down), rudder positive trailing edge
    left (nose left), as JSBSim's stock aircraft.
    """
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        from pyavl import AVLSolver
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "uav.avl"
        path.write_text(_avl_geometry(x_cg, z_cg, config))
        solver = AVLSolver(geo_file=str(path))
        solver.set_case_parameter("velocity", DESIGN_SPEED_M_S)
        solver.set_case_parameter("density", RHO_KG_M3)
        solver.add_constraint("alpha", alpha_deg)
        solver.execute_run()
        total = solver.get_case_total_data()
        stab = solver.get_case_stab_derivs()
        controls = solver.get_case_coef_derivs() if config != "wing" else {}
    f = lambda x: float(x)  # noqa: E731 - AVL hands back 0-d arrays
    out = dict(
        CL=f(total["CL"]), Cm=f(total["CM"]),
        CLa=f(stab["CL"]["alpha"]), Cma=f(stab["CM"]["alpha"]),
        CLq=f(stab["CL"]["pitch rate"]), Cmq=f(stab["CM"]["pitch rate"]),
        CYb=f(stab["CY"]["beta"]), Clb=f(stab["CR SA"]["beta"]), Cnb=f(stab["CN SA"]["beta"]),
        CYp=f(stab["CY"]["roll rate"]), Clp=f(stab["CR SA"]["roll rate"]),
        Cnp=f(stab["CN SA"]["roll rate"]),
        CYr=f(stab["CY"]["yaw rate"]), Clr=f(stab["CR SA"]["yaw rate"]),
        Cnr=f(stab["CN SA"]["yaw rate"]))
    per_rad = 180.0 / math.pi
    alpha = math.radians(alpha_deg)
    if "elevator" in controls.get("CL", {}):
        out.update(CLde=per_rad * f(controls["CL"]["elevator"]),
                   Cmde=per_rad * f(controls["CM"]["elevator"]))
    if "rudder" in controls.get("CY", {}):
        # AVL's body-axis control moments, rotated into stability axes; AVL's positive rudder
        # (right-hand rotation about the upward hinge) is trailing edge right: sign flipped.
        l_b, n_b = f(controls["CR"]["rudder"]), f(controls["CN"]["rudder"])
        out.update(CYdr=-per_rad * f(controls["CY"]["rudder"]),
                   Cldr=-per_rad * (l_b * math.cos(alpha) + n_b * math.sin(alpha)),
                   Cndr=-per_rad * (n_b * math.cos(alpha) - l_b * math.sin(alpha)))
    return out


def design_cl(mass_kg: float) -> float:
    """The lift coefficient level flight at 15 m/s needs: m g / (qbar S)."""
    return mass_kg * G_M_S2 / (0.5 * RHO_KG_M3 * DESIGN_SPEED_M_S**2 * AREA_M2)


def vlm_alpha_deg(cl: float, x_cg: float, z_cg: float) -> float:
    """AVL's angle of attack of the full configuration at the lift coefficient ``cl``, deg.

    The derivatives are evaluated there, not at the wing table's angle: the lift-dependent ones
    (C_l_r ~ C_L / 4, C_n_p, the lift part of C_l_beta) must belong to the lift the UAV flies
    at. The vortex lattice's lift slope (5.2 /rad, aspect ratio 10) is higher than the tunnel
    table's (3.37 /rad, aspect ratio 3) that the wing keeps, so the two angles differ.
    """
    slope = avl_derivatives(0.0, x_cg, z_cg, "full")["CLa"]
    alpha = math.degrees(cl / slope)
    for _ in range(20):  # Newton on AVL's C_L(alpha), nearly linear
        run = avl_derivatives(alpha, x_cg, z_cg, "full")
        step = math.degrees((cl - run["CL"]) / run["CLa"])
        alpha += step
        if abs(step) < 1e-6:
            break
    return alpha


def _body_to_stability(d: dict, alpha_deg: float) -> dict:
    """Rotate body-axis lateral derivatives into stability axes at alpha (Etkin & Reid 4.8)."""
    a = math.radians(alpha_deg)
    c, s = math.cos(a), math.sin(a)
    t = np.array([[c, s], [-s, c]])  # (L, N) body -> stability; also (p, r) stability -> body
    rates = t @ np.array([[d["Clp"], d["Clr"]], [d["Cnp"], d["Cnr"]]]) @ t.T
    beta = t @ np.array([d["Clb"], d["Cnb"]])
    side_rates = np.array([d["CYp"], d["CYr"]]) @ t.T
    return dict(CYb=d["CYb"], Clb=float(beta[0]), Cnb=float(beta[1]),
                CYp=float(side_rates[0]), CYr=float(side_rates[1]),
                Clp=float(rates[0, 0]), Clr=float(rates[0, 1]),
                Cnp=float(rates[1, 0]), Cnr=float(rates[1, 1]))


def asb_derivatives(alpha_deg: float, x_cg: float, z_cg: float, config: str) -> dict:
    """Lateral-directional stability-axis derivatives from AeroSandbox's vortex-lattice method."""
    import aerosandbox as asb

    naca15, naca12 = asb.Airfoil("naca0015"), asb.Airfoil("naca0012")
    z_tip = SPAN_M / 2 * math.tan(math.radians(DIHEDRAL_DEG))
    h, v = HTAIL, VTAIL
    wings = [asb.Wing(name="wing", symmetric=True, xsecs=[
        asb.WingXSec(xyz_le=[0, 0, 0], chord=CHORD_M, airfoil=naca15),
        asb.WingXSec(xyz_le=[0, SPAN_M / 2, z_tip], chord=CHORD_M, airfoil=naca15)])]
    if config == "full":
        wings.append(asb.Wing(name="htail", symmetric=True, xsecs=[
            asb.WingXSec(xyz_le=[h["x_le_m"], 0, 0], chord=h["chord_m"], airfoil=naca12),
            asb.WingXSec(xyz_le=[h["x_le_m"], h["span_m"] / 2, 0], chord=h["chord_m"],
                         airfoil=naca12)]))
    if config in ("full", "no_htail"):
        wings.append(asb.Wing(name="vtail", symmetric=False, xsecs=[
            asb.WingXSec(xyz_le=[v["x_le_root_m"], 0, 0], chord=v["chord_root_m"], airfoil=naca12),
            asb.WingXSec(xyz_le=[v["x_le_tip_m"], 0, v["height_m"]], chord=v["chord_tip_m"],
                         airfoil=naca12)]))
    plane = asb.Airplane(wings=wings, xyz_ref=[x_cg, 0, z_cg], s_ref=AREA_M2, c_ref=CHORD_M,
                         b_ref=SPAN_M)
    op = asb.OperatingPoint(velocity=DESIGN_SPEED_M_S, alpha=alpha_deg, beta=0.0)
    run = asb.VortexLatticeMethod(plane, op, spanwise_resolution=12, chordwise_resolution=8,
                                  verbose=False).run_with_stability_derivatives(alpha=False,
                                                                               q=False)
    body = {k: float(run[k]) for k in ("CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr",
                                       "Cnr")}
    return _body_to_stability(body, alpha_deg)


LATERAL = ("CYb", "Clb", "Cnb", "Clp", "Clr", "Cnp", "Cnr")
#: Agreement the issue asks of the two codes' lateral derivatives.
AGREEMENT = 0.15
#: Why the codes differ where they do (checked by the tests against the numbers in the JSON).
EXPLANATIONS = {
    "lift-dependent": (
        "AVL computes the forces with the full local velocity on every vortex leg, so C_l_beta "
        "and C_n_p gain the lift-proportional parts of an unswept wing in sideslip and in roll "
        "(C_l_beta grows from -0.07 at C_L = 0 to -0.10 at the level-flight C_L); AeroSandbox's VLM "
        "keeps its horseshoes along the geometry x-axis and its lift-dependent terms are "
        "smaller. At C_L = 0 (alpha = 0) the two agree (see at_zero_lift)."),
    "tail junction": (
        "The vertical tail's root sits on the horizontal tail's plane. AeroSandbox's lattice makes "
        "the horizontal tail an end plate that raises the fin's lift slope by about 35 %, AVL's by "
        "about 5 % (the textbook end-plate gain for a fin on a tailplane at its root is 5-15 %, "
        "DATCOM 5.3.1.1). Without the horizontal tail the two codes agree within 5 % on C_Y_beta and "
        "C_n_beta and within 16 % on C_n_r (see no_htail): the difference is the junction, and "
        "AVL's value is the one used."),
}


def _relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b), 1e-12)


def run_vlm() -> dict:
    """Both codes on every configuration; the JSON document."""
    import importlib.metadata as md

    parts = components()
    mass = mass_properties(parts)
    alpha_d = round(design_alpha_deg(mass["mass_kg"]), 2)
    x_cg, z_cg = mass["x_cg_m"], mass["z_cg_m"]
    cl = design_cl(mass["mass_kg"])
    alpha_v = round(vlm_alpha_deg(cl, x_cg, z_cg), 3)
    avl = {c: avl_derivatives(alpha_v, x_cg, z_cg, c) for c in ("full", "wing")}
    asb_full = asb_derivatives(alpha_v, x_cg, z_cg, "full")
    checks = {}
    for name, config, alpha in (("design", "full", alpha_v), ("at_zero_lift", "full", 0.0),
                                ("no_htail", "no_htail", 0.0)):
        a = avl_derivatives(alpha, x_cg, z_cg, config) if name != "design" else avl["full"]
        b = asb_derivatives(alpha, x_cg, z_cg, config) if name != "design" else asb_full
        checks[name] = {"alpha_deg": alpha, "configuration": config,
                        "rows": {k: {"avl": a[k], "aerosandbox": b[k],
                                     "relative_difference": _relative(a[k], b[k])}
                                 for k in LATERAL}}
    explained = {}
    for k, row in checks["design"]["rows"].items():
        if row["relative_difference"] > AGREEMENT:
            explained[k] = "lift-dependent" if k in ("Clb", "Cnp") else "tail junction"
    return {
        "provenance": {
            "generator": "tools/build_uav.py --vlm",
            "avl": f"AVL 3.x through pyavl-wrapper {md.version('pyavl-wrapper')}",
            "aerosandbox": f"AeroSandbox {md.version('aerosandbox')} VortexLatticeMethod",
            "axes": "stability axes; rates non-dimensional (p b/2V, q c/2V, r b/2V); per rad",
            "reference": {"S_m2": AREA_M2, "b_m": SPAN_M, "c_m": CHORD_M,
                          "moment_reference": "the CG below"},
            "speed_m_s": DESIGN_SPEED_M_S, "rho_kg_m3": RHO_KG_M3,
            "design_alpha_deg": alpha_d,
            "design_alpha_from": "the rig's C_z table carrying the weight at 15 m/s (the trim's "
                                 "starting guess)",
            "design_cl": cl,
            "vlm_alpha_deg": alpha_v,
            "vlm_alpha_from": "AVL's angle of attack of the full configuration at design_cl, "
                              "elevator neutral: every derivative is evaluated there",
        },
        "geometry": {"span_m": SPAN_M, "chord_m": CHORD_M, "dihedral_deg": DIHEDRAL_DEG,
                     "htail": HTAIL, "vtail": VTAIL},
        "mass": mass, "components": [asdict(p) for p in parts],
        "avl": avl,
        "cross_check": {"agreement": AGREEMENT, "checks": checks,
                        "explained": {k: EXPLANATIONS[v] for k, v in explained.items()}},
    }


# --- the JSBSim files ---------------------------------------------------------------------
def _table_rows(rows: np.ndarray, indent: str, fmt: str) -> str:
    return "\n".join(f"{indent}{a:7.1f}  {fmt.format(v)}" for a, v in rows)


def strips_system(variant: str) -> str:
    """The rig's strip-theory roll system (Systems/physical_roll.xml), re-pointed at free flight.

    The same strips, the same tables and the same plasma terms, read from the committed rig file;
    only its inputs change: the aerodynamic angle of attack for the rig's angle, the
    stability-axis roll rate relative to the air (so that turbulence acts on the damping) for the
    body roll rate, the airspeed for the rig's speed, and the channel always runs.
    """
    text = RIG_STRIPS.read_text()
    replacements = [
        ("rig/alpha-effective-deg", "aero/alpha-deg"),
        ("<property>velocities/p-rad_sec</property>", "<property>uav/ps-aero-rad_sec</property>"),
        ("velocities/u-fps", "velocities/u-aero-fps"),
        ("velocities/v-fps", "velocities/v-aero-fps"),
        ("velocities/w-fps", "velocities/w-aero-fps"),
        ('<channel name="physical roll" execute="rig/dynamics">', '<channel name="physical roll">'),
        ("  The channel runs only when rig/dynamics is non-zero, so the paper dynamics pay nothing "
         "for it.", "  FREE FLIGHT (tools/build_uav.py): the rig's file with its inputs re-pointed - "
         "alpha is\n  aero/alpha-deg, p is the stability-axis roll rate relative to the air "
         "(uav/ps-aero-rad_sec,\n  so turbulence acts on it) and U the airspeed; the channel "
         "always runs."),
    ]
    for old, new in replacements:
        if old not in text:
            raise SystemExit(f"build_uav: the rig's strip system no longer contains {old!r}")
        text = text.replace(old, new)
    return text.replace("GENERATED by tools/build_aircraft.py",
                        f"GENERATED by tools/build_uav.py ({variant}) from the rig's file, itself "
                        "generated by tools/build_aircraft.py")


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def build_xml(data: dict, tail: str = "full") -> dict[str, str]:
    """The UAV's JSBSim files (relative path -> text) from the derivatives document."""
    name = "plasma_uav" if tail == "full" else "plasma_uav_tailless"
    mass = data["mass"]
    avl_full, avl_wing = data["avl"]["full"], data["avl"]["wing"]
    lateral = avl_full if tail == "full" else avl_wing
    tables = rig_tables()
    strip_fraction = 0.25  # each bank covers 0.75 m of the 3 m span, as on the rig
    calibration = rig_constant("aero/plasma/calibration-factor")
    alpha_d = data["provenance"]["design_alpha_deg"]
    x_cg, z_cg = mass["x_cg_m"], mass["z_cg_m"]
    d = {k: _fmt(v) for k, v in avl_full.items()}
    d_lat = {k: _fmt(v) for k, v in lateral.items()}
    tail_cla = avl_full["CLa"] - avl_wing["CLa"]
    tail_clp = lateral["Clp"] - avl_wing["Clp"]
    alpha_v = data["provenance"]["vlm_alpha_deg"]
    cm0 = avl_full["Cm"] - avl_full["Cma"] * math.radians(alpha_v)
    explained = data["cross_check"]["explained"]
    rows = data["cross_check"]["checks"]["design"]["rows"]
    cross = "\n".join(
        f"        {k:4s} AVL {r['avl']:+.4f}  AeroSandbox {r['aerosandbox']:+.4f}  "
        f"({100 * r['relative_difference']:.0f} %{', explained below' if k in explained else ''})"
        for k, r in rows.items())
    notes = "\n".join(f"      * {k}: {v}" for k, v in explained.items())
    notes = "\n".join(_wrap(notes, 96, "        "))
    comp_lines = "\n".join(
        f"         {c['name']:34s} {c['mass_kg']:5.2f} kg at x = {c['x_m']:+.3f} m, z = "
        f"{c['z_m']:+.3f} m" for c in data["components"])
    fields = dict(
        name=name, tail=tail, alpha_d=alpha_d, dihedral=DIHEDRAL_DEG, alpha_v=alpha_v,
        design_cl=data["provenance"]["design_cl"],
        area_ft2=AREA_M2 / FT**2, span_ft=SPAN_M / FT, chord_ft=CHORD_M / FT,
        htail_area=HTAIL["span_m"] * HTAIL["chord_m"],
        htail_arm=HTAIL["x_le_m"] + HTAIL["chord_m"] / 4 - x_cg,
        vtail_area=VTAIL["height_m"] * (VTAIL["chord_root_m"] + VTAIL["chord_tip_m"]) / 2,
        vtail_arm=VTAIL["x_le_root_m"] + VTAIL["chord_root_m"] / 4 - x_cg,
        x_cg=x_cg, z_cg=z_cg, motor_x=MOTOR_X_M, x_cg_pc=100 * x_cg / CHORD_M,
        a_CLa_wing=_fmt(avl_wing["CLa"]), a_Clp_wing=_fmt(avl_wing["Clp"]),
        ixx=mass["ixx_kg_m2"], iyy=mass["iyy_kg_m2"], izz=mass["izz_kg_m2"],
        ixz=mass["ixz_kg_m2"], mass=mass["mass_kg"],
        ixx_e=mass["ixx_kg_m2"] / KGM2_PER_SLUGFT2, iyy_e=mass["iyy_kg_m2"] / KGM2_PER_SLUGFT2,
        izz_e=mass["izz_kg_m2"] / KGM2_PER_SLUGFT2, mass_e=mass["mass_kg"] / KG_PER_LBM,
        components=comp_lines, thrust_lbf=STATIC_THRUST_N / N_PER_LBF, thrust_n=STATIC_THRUST_N,
        pitch_speed=PITCH_SPEED_M_S, pitch_speed_fps=PITCH_SPEED_M_S / FT,
        cz_off=_table_rows(tables["aero/coefficient/Cz-off"], "            ", "{:.6f}"),
        cz_on=_table_rows(tables["aero/coefficient/Cz-on"], "            ", "{:.6f}"),
        cd=_table_rows(tables["drag"], "            ", "{:.6f}"),
        clp=_table_rows(tables["aero/coefficient/Clp-plasma"], "            ", "{:.7f}"),
        strip_fraction=strip_fraction, calibration=calibration, parasite=PARASITE_CD,
        tail_cla=_fmt(tail_cla), tail_clp=_fmt(tail_clp), cm0=_fmt(cm0),
        nm_per_lbfft=f"{NM_PER_LBFFT:.17g}", cross=cross, notes=notes,
        cmu_block=cmu_scaling_xml(CMU_REFERENCE_SPEED_M_S, CMU_SATURATION_RATIO), increment_scale=INCREMENT_SCALE,
        elevator_max=ELEVATOR_MAX_RAD, rudder_max=RUDDER_MAX_RAD,
        pyavl=data["provenance"]["avl"], asb=data["provenance"]["aerosandbox"],
        lat_source="the full configuration" if tail == "full" else
        "the WING ALONE (the tail's lateral-directional contribution removed, build option tail = none)",
        **{f"a_{k}": v for k, v in d.items()}, **{f"l_{k}": v for k, v in d_lat.items()},
    )
    files = {f"aircraft/{name}/{name}.xml": UAV_TEMPLATE.format(**fields),
             f"aircraft/{name}/Systems/wing_strips.xml": strips_system(tail),
             f"aircraft/{name}/Systems/uav_controls.xml": CONTROLS_TEMPLATE.format(**fields),
             f"aircraft/{name}/uav_level_15.xml": IC_TEMPLATE.format(**fields)}
    return files


def _wrap(text: str, width: int, indent: str) -> list[str]:
    out = []
    for paragraph in text.split("\n"):
        line = ""
        lead = paragraph[:len(paragraph) - len(paragraph.lstrip())]
        for word in paragraph.split():
            if len(lead + line + " " + word) > width:
                out.append(lead + line.strip())
                lead = indent
                line = ""
            line += " " + word
        out.append(lead + line.strip())
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vlm", action="store_true",
                        help="rerun AVL and AeroSandbox and rewrite the derivatives JSON first")
    parser.add_argument("--tail", choices=("full", "none", "both"), default="both",
                        help="which aircraft to write (default both)")
    args = parser.parse_args(argv)
    if args.vlm:
        DERIVATIVES_JSON.write_text(json.dumps(run_vlm(), indent=2) + "\n")
        print(f"wrote {DERIVATIVES_JSON.relative_to(ROOT)}")
    data = json.loads(DERIVATIVES_JSON.read_text())
    for tail in (("full", "none") if args.tail == "both" else (args.tail,)):
        for rel, text in build_xml(data, tail).items():
            path = ROOT / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            print(f"wrote {rel}")


IC_TEMPLATE = """<?xml version="1.0"?>
<!-- Starting guess of the trim at 15 m/s (GENERATED by tools/build_uav.py): level flight at
     100 m, wings level, heading north, alpha at the design value {alpha_d:g} deg where the wing's
     own C_z table carries the weight. FGTrim moves alpha, elevator and throttle from here. -->
<initialize name="uav_level_15">
  <vt unit="FT/SEC"> 49.21259842519685 </vt>
  <alpha unit="DEG"> {alpha_d:g} </alpha>
  <beta unit="DEG"> 0 </beta>
  <gamma unit="DEG"> 0 </gamma>
  <phi unit="DEG"> 0 </phi>
  <psi unit="DEG"> 0 </psi>
  <altitude unit="M"> 100 </altitude>
  <latitude unit="DEG"> 0 </latitude>
  <longitude unit="DEG"> 0 </longitude>
</initialize>
"""

CONTROLS_TEMPLATE = """<?xml version="1.0"?>
<!--
  Controls of the plasma UAV (GENERATED by tools/build_uav.py). No ailerons: roll is the plasma
  actuators' (plasma_actuator.xml of the rig, shared).
  * fcs/elevator-cmd-norm + fcs/pitch-trim-cmd-norm, clipped to [-1, 1] -> fcs/elevator-pos-rad,
    +-{elevator_max:.4f} rad (20 deg), positive trailing edge down (nose down). FGTrim moves the
    pitch trim; FGLinearization's DeCmd is the elevator command.
  * fcs/rudder-cmd-norm in [-1, 1] -> fcs/rudder-pos-rad, +-{rudder_max:.4f} rad (25 deg), positive
    trailing edge left (nose left). FGLinearization's DrCmd.
  * Stability-axis rates relative to the air, for the aerodynamics and the wing strips:
      p_s = p cos(alpha) + r sin(alpha),  r_s = r cos(alpha) - p sin(alpha),
    from velocities/p-aero-rad_sec and r-aero (JSBSim's turbulence acts through them).
  * uav/alpha-trim-deg: the angle of attack, frozen from the moment the XML law engages
    (law/enabled 1): a script trims with the law off and then engages it, so the law's nominal
    plasma moment - the C_lp table there (aero/coefficient/Clp-nominal) - is the trim's. With the
    Python law (law/enabled 0) it follows alpha; the Python path reads it once, at the trim.
  * uav/airspeed-m_s: the true airspeed in m/s, for the outputs.
-->
<system name="uav_controls">

  <channel name="controls">
    <fcs_function name="uav/alpha-trim-deg">
      <function>
        <ifthen>
          <lt><property>law/enabled</property><value>0.5</value></lt>
          <property>aero/alpha-deg</property>
          <property>uav/alpha-trim-deg</property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="uav/airspeed-m_s">
      <function>
        <product><property>velocities/vt-fps</property><value>0.3048</value></product>
      </function>
    </fcs_function>
    <summer name="fcs/pitch-trim-sum">
      <input>fcs/elevator-cmd-norm</input>
      <input>fcs/pitch-trim-cmd-norm</input>
      <clipto><min>-1</min><max>1</max></clipto>
    </summer>
    <aerosurface_scale name="fcs/elevator-control">
      <input>fcs/pitch-trim-sum</input>
      <range><min>-{elevator_max:.10f}</min><max>{elevator_max:.10f}</max></range>
      <output>fcs/elevator-pos-rad</output>
    </aerosurface_scale>
    <aerosurface_scale name="fcs/rudder-control">
      <input>fcs/rudder-cmd-norm</input>
      <range><min>-{rudder_max:.10f}</min><max>{rudder_max:.10f}</max></range>
      <output>fcs/rudder-pos-rad</output>
    </aerosurface_scale>
    <fcs_function name="uav/ps-aero-rad_sec">
      <function>
        <sum>
          <product><property>velocities/p-aero-rad_sec</property><cos><property>aero/alpha-rad</property></cos></product>
          <product><property>velocities/r-aero-rad_sec</property><sin><property>aero/alpha-rad</property></sin></product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="uav/rs-aero-rad_sec">
      <function>
        <difference>
          <product><property>velocities/r-aero-rad_sec</property><cos><property>aero/alpha-rad</property></cos></product>
          <product><property>velocities/p-aero-rad_sec</property><sin><property>aero/alpha-rad</property></sin></product>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="uav/p-deg_sec">
      <function>
        <product><property>velocities/p-rad_sec</property><value>57.29577951308232</value></product>
      </function>
    </fcs_function>
  </channel>

</system>
"""

UAV_TEMPLATE = """<?xml version="1.0"?>
<!--
  {name}: the plasma wing of Wei, Niu, Chen & Huang (arXiv 1204.2491) on a small UAV, in free
  flight (6 DOF). GENERATED by tools/build_uav.py from tools/data/plasma_uav_derivatives.json and
  the rig aircraft (aircraft/plasma_wing) - edit the tool, not this file.

  The wing is the rig's: NACA 0015, 3 m x 0.3 m, its C_z(alpha) tables plasma off and on, its two
  plasma banks and their moment (with the rig's C_mu scaling of the increment against airspeed,
  aero/plasma/increment-scale, the block generated by build_aircraft.cmu_scaling_xml), its drag table, and its strip-theory roll damping
  (Systems/wing_strips.xml, the rig's physical_roll.xml re-pointed). No ailerons. Around it: a boom,
  a horizontal tail with an elevator, a vertical tail with a rudder (lateral-directional
  derivatives from {lat_source}), and a tractor electric motor, modelled as a direct thrust
  on the throttle (external_reactions), with a null engine only so that FGTrim and
  FGLinearization have an engine 0 and a throttle.

  Axes: JSBSim's structural frame is the tool's geometry frame: x aft from the wing's leading
  edge, y right, z up, metres. The body x-axis lies along the chord (aero/alpha-deg is the wing's
  angle of attack). Forces in wind axes; moments in STABILITY axes, so the vortex-lattice
  stability derivatives apply as they are.
-->
<fdm_config name="{name}" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>plasma-fcs</author>
    <filecreationdate>2026-12-15</filecreationdate>
    <version>1.0</version>
    <description>The plasma-rolled NACA 0015 wing (3 m x 0.3 m) on a 6.6 kg UAV with boom, tails,
      elevator, rudder and a tractor motor; no ailerons.</description>
    <reference refID="arXiv:1204.2491" author="Q. Wei, Z. Niu, B. Chen, X. Huang"
               title="Airfoil Roll Control by Bang-Bang Optimal Control Method with Plasma Actuators"
               date="2012"/>
    <reference refID="AVL" author="M. Drela, H. Youngren" title="AVL, Athena Vortex Lattice"
               date="2022"/>
  </fileheader>

  <metrics>
    <wingarea unit="FT2"> {area_ft2:.10f} </wingarea>
    <wingspan unit="FT"> {span_ft:.10f} </wingspan>
    <chord unit="FT"> {chord_ft:.10f} </chord>
    <htailarea unit="M2"> {htail_area:.4f} </htailarea>
    <htailarm unit="M"> {htail_arm:.4f} </htailarm>
    <vtailarea unit="M2"> {vtail_area:.4f} </vtailarea>
    <vtailarm unit="M"> {vtail_arm:.4f} </vtailarm>
    <!-- Aerodynamic reference point at the CG: the vortex-lattice moments are about the CG, and
         the forces must add none of their own. -->
    <location name="AERORP" unit="M"> <x> {x_cg:.6f} </x> <y> 0 </y> <z> {z_cg:.6f} </z> </location>
    <location name="EYEPOINT" unit="M"> <x> {x_cg:.6f} </x> <y> 0 </y> <z> {z_cg:.6f} </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <!-- Mass and inertia from the components (tools/build_uav.py, components()), about the CG:
{components}
       total {mass:.3f} kg, CG x = {x_cg:.4f} m ({x_cg_pc:.1f} % chord), z = {z_cg:.4f} m;
       Ixx = {ixx:.4f}, Iyy = {iyy:.4f}, Izz = {izz:.4f} kg m^2 (slab: the paper's m b^2 / 12 = 4.05).
       Ixz = {ixz:.5f} kg m^2, under 0.3 % of Ixx: neglected (0 below). -->
  <mass_balance>
    <ixx unit="SLUG*FT2"> {ixx_e:.10f} </ixx>
    <iyy unit="SLUG*FT2"> {iyy_e:.10f} </iyy>
    <izz unit="SLUG*FT2"> {izz_e:.10f} </izz>
    <ixy unit="SLUG*FT2"> 0 </ixy>
    <ixz unit="SLUG*FT2"> 0 </ixz>
    <iyz unit="SLUG*FT2"> 0 </iyz>
    <emptywt unit="LBS"> {mass_e:.10f} </emptywt>
    <location name="CG" unit="M"> <x> {x_cg:.6f} </x> <y> 0 </y> <z> {z_cg:.6f} </z> </location>
  </mass_balance>

  <!-- In flight only: no contact points. -->
  <ground_reactions/>

  <!-- The motor: T = throttle T0 (1 - V / V_p), T0 = {thrust_n:g} N, V_p = {pitch_speed:g} m/s
       (ASSUMPTION, a 600 W class motor with a 13x10 in propeller), in lbf, along the body x-axis at the
       nose. A direct thrust on fcs/throttle-pos-norm, not JSBSim's propeller model. -->
  <external_reactions>
    <force name="motor" frame="BODY">
      <function>
        <product>
          <property>fcs/throttle-pos-norm</property>
          <value> {thrust_lbf:.10f} </value>
          <max>
            <difference>
              <value>1</value>
              <quotient><property>velocities/vt-fps</property><value> {pitch_speed_fps:.10f} </value></quotient>
            </difference>
            <value>0</value>
          </max>
        </product>
      </function>
      <location unit="M"> <x> {motor_x:.3f} </x> <y> 0 </y> <z> {z_cg:.6f} </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>

  <!-- Null engine (engine/plasma_fcs_null.xml): zero power; FGTrim's throttle and
       FGLinearization need an engine 0. -->
  <propulsion>
    <engine file="plasma_fcs_null">
      <feed> 0 </feed>
      <thruster file="plasma_fcs_direct">
        <location unit="M"> <x> {motor_x:.3f} </x> <y> 0 </y> <z> 0 </z> </location>
        <orient unit="DEG"> <pitch> 0 </pitch> <roll> 0 </roll> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>

  <!-- The inner loops of the gust study (hand-written, off unless autopilot/enabled): pitch
       and airspeed holds, turn coordinator; before the controls, which read their commands. -->
  <system file="../plasma_uav/Systems/uav_autopilot"/>
  <system file="uav_controls"/>
  <!-- The rig's laws and actuator, shared (not copied): the laws before the actuator (the
       actuator reads compensated/enabled). -->
  <system file="../plasma_wing/Systems/bang_bang_law"/>
  <system file="../plasma_wing/Systems/compensated_law"/>
  <system file="../plasma_wing/Systems/plasma_actuator"/>
  <system file="wing_strips"/>

  <aerodynamics>

{cmu_block}

    <!-- The wing's tables, as on the rig (aircraft/plasma_wing/plasma_wing.xml says how they are
         rebuilt from the paper), indexed by the aerodynamic angle of attack. -->
    <function name="aero/coefficient/Cz-off">
      <description>C_z plasma off (the rig's table)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <tableData>
{cz_off}
        </tableData>
      </table>
    </function>

    <function name="aero/coefficient/Cz-on">
      <description>C_z with a plasma bank on (the rig's table)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <tableData>
{cz_on}
        </tableData>
      </table>
    </function>

    <!-- The rig's C_lp(alpha) at the trim angle of attack: the nominal plasma moment the XML law
         assumes (law/authority-rad_sec2). The moment that acts comes from the strips. -->
    <function name="aero/coefficient/Clp-nominal">
      <description>C_lp at the trim alpha, for the laws (calibration {calibration:.4f} as on the rig)</description>
      <table>
        <independentVar lookup="row">uav/alpha-trim-deg</independentVar>
        <tableData>
{clp}
        </tableData>
      </table>
    </function>

    <!--
      Whole-configuration derivatives from AVL ({pyavl}), stability axes, about the CG, at 15 m/s
      and the lift coefficient of level flight, C_L = {design_cl:.4f} (AVL's alpha {alpha_v:g} deg: its
      aspect-ratio-10 lift slope is higher than the wing table's, so the lift-dependent derivatives
      are taken at the lift, not at the angle). Cross-check of the lateral ones by {asb}:
{cross}
      Where they differ by more than 15 %:
{notes}
      Longitudinal (full configuration): C_L_alpha = {a_CLa} (the wing alone {a_CLa_wing};
      the wing's lift here is its own table, so only the tail's part {tail_cla} is added),
      C_m_alpha = {a_Cma}, C_m_q = {a_Cmq}, C_L_q = {a_CLq}, C_m0 = {cm0} (AVL's C_m at alpha minus
      C_m_alpha alpha), C_L_de = {a_CLde}, C_m_de = {a_Cmde} per rad of elevator.
      Lateral ({lat_source}): C_Y_beta = {l_CYb}, C_l_beta = {l_Clb}, C_n_beta = {l_Cnb},
      C_Y_p = {l_CYp}, C_n_p = {l_Cnp}, C_Y_r = {l_CYr}, C_l_r = {l_Clr}, C_n_r = {l_Cnr}.
      C_l_p: the wing's own comes from the strips (Systems/wing_strips.xml, the rig's
      -a/6 through the C_z tables; AVL's wing alone gives {a_Clp_wing}); AVL's difference
      whole-minus-wing, {tail_clp}, is added for the tail. For scale (a sanity check, not a
      source): ArduPilot's JSBSim Sig Rascal 110, a 2.8 m tapered wing of aspect ratio 8, carries
      C_l_p = -0.40; a rectangular aspect-ratio-10 wing damps more (AVL: {a_Clp}). Rudder: C_Y_dr = {a_CYdr},
      C_l_dr = {a_Cldr}, C_n_dr = {a_Cndr} per rad (trailing edge left).
      Not modelled: alpha-dot and beta-dot derivatives (a vortex lattice gives none), the plasma
      banks' own drag (the rig assumes plasma does not change drag, so no adverse yaw from them).
    -->
    <function name="uav/pb2v">
      <description>Stability-axis roll rate, non-dimensional p_s b / 2V</description>
      <product><property>uav/ps-aero-rad_sec</property><property>aero/bi2vel</property></product>
    </function>
    <function name="uav/rb2v">
      <description>Stability-axis yaw rate, non-dimensional r_s b / 2V</description>
      <product><property>uav/rs-aero-rad_sec</property><property>aero/bi2vel</property></product>
    </function>
    <function name="uav/qc2v">
      <description>Pitch rate, non-dimensional q c / 2V</description>
      <product><property>velocities/q-aero-rad_sec</property><property>aero/ci2vel</property></product>
    </function>

    <axis name="LIFT">
      <function name="aero/force/lift-wing">
        <description>Wing lift as on the rig: qbar S (C_z,off + {strip_fraction:g} g |state| (C_z,on - C_z,off))</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/Cz-off</property>
            <product>
              <value> {strip_fraction:g} </value>
              <property>{increment_scale}</property>
              <abs><property>fcs/plasma-state</property></abs>
              <difference>
                <property>aero/coefficient/Cz-on</property>
                <property>aero/coefficient/Cz-off</property>
              </difference>
            </product>
          </sum>
        </product>
      </function>
      <function name="aero/force/lift-tail">
        <description>Tail lift: qbar S (dC_L_alpha,tail alpha + C_L_q qc/2V + C_L_de de)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <product><value> {tail_cla} </value><property>aero/alpha-rad</property></product>
            <product><value> {a_CLq} </value><property>uav/qc2v</property></product>
            <product><value> {a_CLde} </value><property>fcs/elevator-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>Drag: qbar S (the rig's C_D(alpha) + {parasite:g} for the tails, boom and pod)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <value> {parasite:g} </value>
            <table>
              <independentVar lookup="row">aero/alpha-deg</independentVar>
              <tableData>
{cd}
              </tableData>
            </table>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/side">
        <description>Side force: qbar S (C_Y_beta beta + C_Y_p pb/2V + C_Y_r rb/2V + C_Y_dr dr)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <product><value> {l_CYb} </value><property>aero/beta-rad</property></product>
            <product><value> {l_CYp} </value><property>uav/pb2v</property></product>
            <product><value> {l_CYr} </value><property>uav/rb2v</property></product>
            <product><value> {a_CYdr} </value><property>fcs/rudder-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="ROLL" frame="STABILITY">
      <function name="aero/moment/roll-wing">
        <description>The wing's strips (damping and plasma, as on the rig's physical dynamics), lbf ft</description>
        <quotient>
          <property>physical/roll-moment-Nm</property>
          <value> {nm_per_lbfft} </value>
        </quotient>
      </function>
      <function name="aero/moment/roll-config">
        <description>qbar S b (C_l_beta beta + dC_l_p,tail pb/2V + C_l_r rb/2V + C_l_dr dr)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product><value> {l_Clb} </value><property>aero/beta-rad</property></product>
            <product><value> {tail_clp} </value><property>uav/pb2v</property></product>
            <product><value> {l_Clr} </value><property>uav/rb2v</property></product>
            <product><value> {a_Cldr} </value><property>fcs/rudder-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="PITCH" frame="STABILITY">
      <function name="aero/moment/pitch">
        <description>qbar S c (C_m0 + C_m_alpha alpha + C_m_q qc/2V + C_m_de de)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <value> {cm0} </value>
            <product><value> {a_Cma} </value><property>aero/alpha-rad</property></product>
            <product><value> {a_Cmq} </value><property>uav/qc2v</property></product>
            <product><value> {a_Cmde} </value><property>fcs/elevator-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="YAW" frame="STABILITY">
      <function name="aero/moment/yaw">
        <description>qbar S b (C_n_beta beta + C_n_p pb/2V + C_n_r rb/2V + C_n_dr dr)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product><value> {l_Cnb} </value><property>aero/beta-rad</property></product>
            <product><value> {l_Cnp} </value><property>uav/pb2v</property></product>
            <product><value> {l_Cnr} </value><property>uav/rb2v</property></product>
            <product><value> {a_Cndr} </value><property>fcs/rudder-pos-rad</property></product>
          </sum>
        </product>
      </function>
    </axis>

  </aerodynamics>

</fdm_config>
"""


if __name__ == "__main__":
    main()
