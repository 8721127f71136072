"""Vortex-lattice derivatives of a free-flying description: AVL and AeroSandbox (the build extra).

Two uses, both behind an import guard (the codes are imported inside the functions, so that
importing this module needs numpy only, and a package installed without the ``build`` extra
never needs them):

* `asb_document`: a description without a ``[free_flight] derivatives_file`` and with
  ``derivatives = "auto"`` (the default) or ``"aerosandbox"`` gets its lateral-directional
  derivatives from AeroSandbox's vortex lattice (`asb_derivatives`) when AeroSandbox is
  installed; the longitudinal ones and the controls stay the textbook estimates
  (`plasma_fcs.vehicles.airframe_estimates`), and the XML says so. Without AeroSandbox, "auto"
  is the estimates alone (``"aerosandbox"`` is refused in one line).
* `run_vlm`: AVL (pyavl-wrapper, the source of every derivative) cross-checked by AeroSandbox,
  the document ``python tools/build_uav.py --vlm`` writes for a description (the plasma UAV's
  ``airframes/plasma_uav_derivatives.json``).

Geometry (AVL, AeroSandbox) in JSBSim's structural frame: x aft from the wing's leading edge,
y right, z up, m; the moment reference is the description's CG. The derivatives are
stability-axis ones (AVL's own; AeroSandbox's body-axis ones rotated by alpha), non-dimensional
rates p b / 2V, q c / 2V, r b / 2V, per radian.
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import importlib.util
import io
import math
import tempfile
from dataclasses import asdict
from pathlib import Path

import numpy as np

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.airframe import Airframe
from plasma_fcs.vehicles.paper_tunnel import RHO_KG_M3

__all__ = [
    "AGREEMENT",
    "asb_derivatives",
    "asb_document",
    "avl_derivatives",
    "code_version",
    "derivatives_method",
    "EXPLANATIONS",
    "LATERAL",
    "run_vlm",
    "vlm_alpha_deg",
]

#: The lateral-directional derivatives the codes are compared on.
LATERAL = ("CYb", "Clb", "Cnb", "Clp", "Clr", "Cnp", "Cnr")
#: Every lateral-directional derivative AeroSandbox gives (`LATERAL` and the side-force rates).
ASB_LATERAL = ("CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr")
#: Agreement the issue asks of the two codes' lateral derivatives.
AGREEMENT = 0.15
#: Why the codes differ where they do (checked by the tests against the numbers in the JSON).
EXPLANATIONS = {
    "lift-dependent": (
        "AVL computes the forces with the full local velocity on every vortex leg, so C_l_beta "
        "and C_n_p gain the lift-proportional parts of an unswept wing in sideslip and in roll "
        "(C_l_beta grows from -0.07 at C_L = 0 to -0.10 at the level-flight C_L); AeroSandbox's VLM "
        "keeps its horseshoes along the geometry x-axis and its lift-dependent terms are "
        "smaller. At C_L = 0 (alpha = 0) the two agree (see at_zero_lift)."
    ),
    "tail junction": (
        "The vertical tail's root sits on the horizontal tail's plane. AeroSandbox's lattice makes "
        "the horizontal tail an end plate that raises the fin's lift slope by about 35 %, AVL's by "
        "about 5 % (the textbook end-plate gain for a fin on a tailplane at its root is 5-15 %, "
        "DATCOM 5.3.1.1). Without the horizontal tail the two codes agree within 5 % on C_Y_beta and "
        "C_n_beta and within 16 % on C_n_r (see no_htail): the difference is the junction, and "
        "AVL's value is the one used."
    ),
}
#: The packages of the build extra, by the module they import as.
_CODES = {"aerosandbox": "aerosandbox", "pyavl": "pyavl-wrapper"}


def code_version(module: str) -> str | None:
    """The installed version of a vortex-lattice code (``"aerosandbox"`` or ``"pyavl"``), or
    None when it is not installed (nothing is imported)."""
    if importlib.util.find_spec(module) is None:
        return None
    try:
        return importlib.metadata.version(_CODES[module])
    except importlib.metadata.PackageNotFoundError:
        return "unknown version"


def derivatives_method(airframe: Airframe) -> str:
    """Where a free-flying description's derivatives come from: ``"file"`` (its
    ``derivatives_file``), ``"avl"``, ``"aerosandbox"`` or ``"estimates"`` (``derivatives =
    "auto"`` resolved by what is installed: AVL and AeroSandbox, AeroSandbox, or neither).

    Raises
    ------
    InputError
        If the method asked for needs a code that is not installed.
    """
    ff = airframe.free_flight
    if ff.derivatives_file is not None:
        return "file"
    asb, avl = code_version("aerosandbox"), code_version("pyavl")
    if ff.derivatives == "auto":
        return "avl" if asb and avl else "aerosandbox" if asb else "estimates"
    missing = {"avl": not (asb and avl), "aerosandbox": not asb}.get(ff.derivatives, False)
    if missing:
        needs = "AVL (pyavl-wrapper) and AeroSandbox" if ff.derivatives == "avl" else "AeroSandbox"
        raise InputError(
            f"{airframe.path}: [free_flight] derivatives = '{ff.derivatives}' needs {needs}, "
            "the package's build extra (pip install 'plasma-fcs[build]'); 'auto' or "
            "'estimates' fly the textbook estimates"
        )
    return ff.derivatives


def _speed(airframe: Airframe) -> float:
    return airframe.reference_airspeed_m_s


def design_cl(airframe: Airframe) -> float:
    """The lift coefficient of level flight at the reference airspeed, m g / (qbar S)."""
    qbar = 0.5 * RHO_KG_M3 * _speed(airframe) ** 2
    return airframe.mass.mass_kg * 9.80665 / (qbar * airframe.wing.area_m2)


def _tip(wing) -> tuple[float, float]:
    """The tip section's leading-edge x, m (the quarter-chord line swept back by sweep_deg),
    and its chord, m."""
    tip = wing.tip_chord_m
    if not (wing.tapered or wing.sweep_deg):
        return 0.0, tip
    x = wing.span_m / 2 * math.tan(math.radians(wing.sweep_deg)) + (wing.chord_m - tip) / 4
    return x, tip


def _avl_geometry(airframe: Airframe, config: str) -> str:
    """AVL input file of the configuration: "full", "wing" or "no_htail"."""
    wing, ff, mass = airframe.wing, airframe.free_flight, airframe.mass
    span, chord = wing.span_m, wing.chord_m
    z_tip = span / 2 * math.tan(math.radians(wing.dihedral_deg))
    x_tip, tip = _tip(wing)
    h, v = ff.htail, ff.vtail
    text = [
        f"{airframe.name} {config}",
        "0.0",
        "0 0 0.0",
        f"{wing.area_m2} {wing.mac_m} {span}",
        f"{mass.x_m:.6f} 0.0 {mass.z_m:.6f}",
        "0.0",
        "SURFACE",
        "Wing",
        "10 1.0 30 -2.0",
        "YDUPLICATE",
        "0.0",
        "SECTION",
        f"0.0 0.0 0.0 {chord} 0.0",
        "NACA",
        "0015",
        "SECTION",
        f"{x_tip} {span / 2} {z_tip:.6f} {tip} 0.0",
        "NACA",
        "0015",
    ]
    if config == "full":
        for y in (0.0, h["span_m"] / 2):
            if y == 0.0:
                text += ["SURFACE", "Htail", "8 1.0 10 1.0", "YDUPLICATE", "0.0"]
            text += [
                "SECTION",
                f"{h['x_le_m']} {y} 0.0 {h['chord_m']} 0.0",
                "NACA",
                "0012",
                "CONTROL",
                f"elevator 1.0 {h['hinge_xc']} 0.0 0.0 0.0 1.0",
            ]
    if config in ("full", "no_htail"):
        text += ["SURFACE", "Vtail", "8 1.0 8 1.0"]
        for x, c, z in (
            (v["x_le_root_m"], v["chord_root_m"], 0.0),
            (v["x_le_tip_m"], v["chord_tip_m"], v["height_m"]),
        ):
            text += [
                "SECTION",
                f"{x} 0.0 {z} {c} 0.0",
                "NACA",
                "0012",
                "CONTROL",
                f"rudder 1.0 {v['hinge_xc']} 0.0 0.0 0.0 1.0",
            ]
    return "\n".join(text) + "\n"


def avl_derivatives(airframe: Airframe, alpha_deg: float, config: str) -> dict:
    """Stability-axis derivatives from AVL (pyavl-wrapper), per rad and per non-dimensional rate.

    Controls: AVL's are per degree of its own sign; they are returned per radian in this model's
    convention: elevator positive trailing edge down (nose down), rudder positive trailing edge
    left (nose left), as JSBSim's stock aircraft.

    Parameters
    ----------
    airframe : Airframe
        A ``free_flight`` description (its wing, tails and CG).
    alpha_deg : float
        Angle of attack, deg.
    config : str
        ``full``, ``wing`` (the wing alone) or ``no_htail`` (wing and fin).

    Returns
    -------
    dict
        C_L, C_m at ``alpha_deg``, and the derivatives by name (``CLa``, ``Clp``, ``Cndr`` ...),
        per rad or per non-dimensional rate; the control ones only where ``config`` has the
        control.
    """
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        from pyavl import AVLSolver
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "uav.avl"
        path.write_text(_avl_geometry(airframe, config))
        solver = AVLSolver(geo_file=str(path))
        solver.set_case_parameter("velocity", _speed(airframe))
        solver.set_case_parameter("density", RHO_KG_M3)
        solver.add_constraint("alpha", alpha_deg)
        solver.execute_run()
        total = solver.get_case_total_data()
        stab = solver.get_case_stab_derivs()
        controls = solver.get_case_coef_derivs() if config != "wing" else {}
    f = float  # AVL hands back 0-d arrays
    out = dict(
        CL=f(total["CL"]),
        Cm=f(total["CM"]),
        CLa=f(stab["CL"]["alpha"]),
        Cma=f(stab["CM"]["alpha"]),
        CLq=f(stab["CL"]["pitch rate"]),
        Cmq=f(stab["CM"]["pitch rate"]),
        CYb=f(stab["CY"]["beta"]),
        Clb=f(stab["CR SA"]["beta"]),
        Cnb=f(stab["CN SA"]["beta"]),
        CYp=f(stab["CY"]["roll rate"]),
        Clp=f(stab["CR SA"]["roll rate"]),
        Cnp=f(stab["CN SA"]["roll rate"]),
        CYr=f(stab["CY"]["yaw rate"]),
        Clr=f(stab["CR SA"]["yaw rate"]),
        Cnr=f(stab["CN SA"]["yaw rate"]),
    )
    per_rad = 180.0 / math.pi
    alpha = math.radians(alpha_deg)
    if "elevator" in controls.get("CL", {}):
        out.update(
            CLde=per_rad * f(controls["CL"]["elevator"]),
            Cmde=per_rad * f(controls["CM"]["elevator"]),
        )
    if "rudder" in controls.get("CY", {}):
        # AVL's body-axis control moments, rotated into stability axes; AVL's positive rudder
        # (right-hand rotation about the upward hinge) is trailing edge right: sign flipped.
        l_b, n_b = f(controls["CR"]["rudder"]), f(controls["CN"]["rudder"])
        out.update(
            CYdr=-per_rad * f(controls["CY"]["rudder"]),
            Cldr=-per_rad * (l_b * math.cos(alpha) + n_b * math.sin(alpha)),
            Cndr=-per_rad * (n_b * math.cos(alpha) - l_b * math.sin(alpha)),
        )
    return out


def _asb_airplane(airframe: Airframe, config: str):
    """AeroSandbox's model of the configuration: "full", "wing" or "no_htail"."""
    import aerosandbox as asb

    wing, ff, mass = airframe.wing, airframe.free_flight, airframe.mass
    span, chord = wing.span_m, wing.chord_m
    naca15, naca12 = asb.Airfoil("naca0015"), asb.Airfoil("naca0012")
    z_tip = span / 2 * math.tan(math.radians(wing.dihedral_deg))
    x_tip, tip = _tip(wing)
    h, v = ff.htail, ff.vtail
    wings = [
        asb.Wing(
            name="wing",
            symmetric=True,
            xsecs=[
                asb.WingXSec(xyz_le=[0, 0, 0], chord=chord, airfoil=naca15),
                asb.WingXSec(xyz_le=[x_tip, span / 2, z_tip], chord=tip, airfoil=naca15),
            ],
        )
    ]
    if config == "full":
        wings.append(
            asb.Wing(
                name="htail",
                symmetric=True,
                xsecs=[
                    asb.WingXSec(xyz_le=[h["x_le_m"], 0, 0], chord=h["chord_m"], airfoil=naca12),
                    asb.WingXSec(
                        xyz_le=[h["x_le_m"], h["span_m"] / 2, 0], chord=h["chord_m"], airfoil=naca12
                    ),
                ],
            )
        )
    if config in ("full", "no_htail"):
        wings.append(
            asb.Wing(
                name="vtail",
                symmetric=False,
                xsecs=[
                    asb.WingXSec(
                        xyz_le=[v["x_le_root_m"], 0, 0], chord=v["chord_root_m"], airfoil=naca12
                    ),
                    asb.WingXSec(
                        xyz_le=[v["x_le_tip_m"], 0, v["height_m"]],
                        chord=v["chord_tip_m"],
                        airfoil=naca12,
                    ),
                ],
            )
        )
    return asb.Airplane(
        wings=wings,
        xyz_ref=[mass.x_m, 0, mass.z_m],
        s_ref=wing.area_m2,
        c_ref=wing.mac_m,
        b_ref=span,
    )


def _asb_run(airframe: Airframe, alpha_deg: float, config: str, derivatives: bool) -> dict:
    import aerosandbox as asb

    op = asb.OperatingPoint(velocity=_speed(airframe), alpha=alpha_deg, beta=0.0)
    vlm = asb.VortexLatticeMethod(
        _asb_airplane(airframe, config),
        op,
        spanwise_resolution=12,
        chordwise_resolution=8,
        verbose=False,
    )
    if derivatives:
        return vlm.run_with_stability_derivatives(alpha=False, q=False)
    return vlm.run()


def _body_to_stability(d: dict, alpha_deg: float) -> dict:
    """Rotate body-axis lateral derivatives into stability axes at alpha (Etkin & Reid 4.8)."""
    a = math.radians(alpha_deg)
    c, s = math.cos(a), math.sin(a)
    t = np.array([[c, s], [-s, c]])  # (L, N) body -> stability; also (p, r) stability -> body
    rates = t @ np.array([[d["Clp"], d["Clr"]], [d["Cnp"], d["Cnr"]]]) @ t.T
    beta = t @ np.array([d["Clb"], d["Cnb"]])
    side_rates = np.array([d["CYp"], d["CYr"]]) @ t.T
    return dict(
        CYb=d["CYb"],
        Clb=float(beta[0]),
        Cnb=float(beta[1]),
        CYp=float(side_rates[0]),
        CYr=float(side_rates[1]),
        Clp=float(rates[0, 0]),
        Clr=float(rates[0, 1]),
        Cnp=float(rates[1, 0]),
        Cnr=float(rates[1, 1]),
    )


def asb_derivatives(airframe: Airframe, alpha_deg: float, config: str) -> dict:
    """Lateral-directional stability-axis derivatives from AeroSandbox's vortex-lattice method.

    Parameters
    ----------
    airframe : Airframe
        A ``free_flight`` description.
    alpha_deg : float
        Angle of attack, deg.
    config : str
        ``full``, ``wing`` or ``no_htail``, as for `avl_derivatives`.

    Returns
    -------
    dict
        The `ASB_LATERAL` derivatives, per rad or per non-dimensional rate.
    """
    run = _asb_run(airframe, alpha_deg, config, derivatives=True)
    return _body_to_stability({k: float(run[k]) for k in ASB_LATERAL}, alpha_deg)


def vlm_alpha_deg(airframe: Airframe, cl: float, code: str = "avl") -> float:
    """The angle of attack of the full configuration at the lift coefficient ``cl``, deg, by
    AVL (``code = "avl"``) or AeroSandbox (``"aerosandbox"``), elevator neutral.

    The derivatives are evaluated there, not at the wing table's angle: the lift-dependent ones
    (C_l_r ~ C_L / 4, C_n_p, the lift part of C_l_beta) must belong to the lift the UAV flies at.
    """

    def lift(alpha: float) -> float:
        if code == "avl":
            return avl_derivatives(airframe, alpha, "full")["CL"]
        return float(_asb_run(airframe, alpha, "full", derivatives=False)["CL"])

    if code == "avl":
        slope = avl_derivatives(airframe, 0.0, "full")["CLa"]
    else:  # a secant over 4 deg of the (nearly linear) attached lift curve
        slope = (lift(4.0) - lift(0.0)) / math.radians(4.0)
    alpha = math.degrees(cl / slope)
    for _ in range(20):  # Newton (AVL) or the secant slope (AeroSandbox) on C_L(alpha)
        run_cl = lift(alpha)
        step = math.degrees((cl - run_cl) / slope)
        alpha += step
        if abs(step) < 1e-6:
            break
    return alpha


def asb_document(base: dict, airframe: Airframe) -> dict:
    """The estimates' derivatives document (`airframe_estimates.estimate_derivatives`) with its
    lateral-directional derivatives from AeroSandbox's vortex lattice, at AeroSandbox's angle of
    the level-flight lift; longitudinal and control derivatives stay the estimates'.

    """
    version = code_version("aerosandbox")
    cl = design_cl(airframe)
    alpha = round(vlm_alpha_deg(airframe, cl, "aerosandbox"), 3)
    full = dict(base["avl"]["full"])
    wing = dict(base["avl"]["wing"])
    estimated = {k: full[k] for k in ASB_LATERAL}
    full.update(asb_derivatives(airframe, alpha, "full"))
    wing.update(asb_derivatives(airframe, alpha, "wing"))
    compared = ", ".join(f"{k} {full[k]:+.4f} (estimate {estimated[k]:+.4f})" for k in LATERAL)
    provenance = dict(
        base["provenance"],
        avl=(
            f"AeroSandbox {version} VortexLatticeMethod for the lateral-directional derivatives "
            f"(12 x 8 panels a surface, at alpha {alpha:g} deg); longitudinal and controls: "
            + base["provenance"]["avl"]
        ),
        aerosandbox=f"the textbook estimates, for comparison: {compared}",
        vlm_alpha_deg=alpha,
        method="aerosandbox",
    )
    return dict(base, provenance=provenance, avl={"full": full, "wing": wing})


def _relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b), 1e-12)


def run_vlm(airframe: Airframe, design_alpha_deg: float) -> dict:
    """Both codes on every configuration: the derivatives document of a description.

    Parameters
    ----------
    airframe : Airframe
        A ``free_flight`` description: its geometry and masses are the codes' inputs.
    design_alpha_deg : float
        The angle at which the wing's own C_z table carries the weight (the trim's starting
        guess, recorded only).

    Returns
    -------
    dict
        What ``airframes/plasma_uav_derivatives.json`` holds: the provenance (code versions,
        axes, reference S in m^2 and b, c in m, speed in m/s, density in kg/m^3, the design
        angles in deg), the geometry, the masses, AVL's derivatives of the full configuration
        and of the wing alone, and the cross-check.
    """
    wing, ff, mass = airframe.wing, airframe.free_flight, airframe.mass
    cl = design_cl(airframe)
    alpha_v = round(vlm_alpha_deg(airframe, cl), 3)
    avl = {c: avl_derivatives(airframe, alpha_v, c) for c in ("full", "wing")}
    asb_full = asb_derivatives(airframe, alpha_v, "full")
    checks = {}
    for name, config, alpha in (
        ("design", "full", alpha_v),
        ("at_zero_lift", "full", 0.0),
        ("no_htail", "no_htail", 0.0),
    ):
        a = avl_derivatives(airframe, alpha, config) if name != "design" else avl["full"]
        b = asb_derivatives(airframe, alpha, config) if name != "design" else asb_full
        checks[name] = {
            "alpha_deg": alpha,
            "configuration": config,
            "rows": {
                k: {"avl": a[k], "aerosandbox": b[k], "relative_difference": _relative(a[k], b[k])}
                for k in LATERAL
            },
        }
    explained = {}
    for k, row in checks["design"]["rows"].items():
        if row["relative_difference"] > AGREEMENT:
            explained[k] = "lift-dependent" if k in ("Clb", "Cnp") else "tail junction"
    mass_doc = {
        "mass_kg": mass.mass_kg,
        "x_cg_m": mass.x_m,
        "z_cg_m": mass.z_m,
        "ixx_kg_m2": mass.ixx_kg_m2,
        "iyy_kg_m2": mass.iyy_kg_m2,
        "izz_kg_m2": mass.izz_kg_m2,
        "ixz_kg_m2": mass.ixz_kg_m2,
    }
    return {
        "provenance": {
            "generator": "tools/build_uav.py --vlm",
            "avl": f"AVL 3.x through pyavl-wrapper {code_version('pyavl')}",
            "aerosandbox": f"AeroSandbox {code_version('aerosandbox')} VortexLatticeMethod",
            "axes": "stability axes; rates non-dimensional (p b/2V, q c/2V, r b/2V); per rad",
            "reference": {
                "S_m2": wing.area_m2,
                "b_m": wing.span_m,
                "c_m": wing.mac_m,
                "moment_reference": "the CG below",
            },
            "speed_m_s": _speed(airframe),
            "rho_kg_m3": RHO_KG_M3,
            "design_alpha_deg": round(design_alpha_deg, 2),
            "design_alpha_from": "the wing's C_z table carrying the weight at the reference "
            "airspeed (the trim's starting guess)",
            "design_cl": cl,
            "vlm_alpha_deg": alpha_v,
            "vlm_alpha_from": "AVL's angle of attack of the full configuration at design_cl, "
            "elevator neutral: every derivative is evaluated there",
        },
        "geometry": {
            "span_m": wing.span_m,
            "chord_m": wing.chord_m,
            "dihedral_deg": wing.dihedral_deg,
            "htail": dict(ff.htail),
            "vtail": dict(ff.vtail),
        },
        "mass": mass_doc,
        "components": [asdict(p) for p in mass.components],
        "avl": avl,
        "cross_check": {
            "agreement": AGREEMENT,
            "checks": checks,
            "explained": {k: EXPLANATIONS[v] for k, v in explained.items()},
        },
    }
