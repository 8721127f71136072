"""Textbook estimates of a free-flying airframe's stability derivatives, when no AVL run is given.

A description without ``[free_flight] derivatives_file`` flies these: classical strip-theory and
tail-volume estimates (Etkin & Reid, *Dynamics of Flight*, 3rd ed., ch. 5; Roskam, *Airplane
Flight Dynamics* part I, ch. 4; DATCOM's forms), evaluated at the lift coefficient of level
flight. Every number and its formula is written into the XML (the document's ``provenance``).
For the plasma UAV they agree with AVL within about 25 % on every derivative that matters for
the modes (``tests/test_airframe.py``).

What they are (stability axes, per rad and per non-dimensional rate, eta = 0.9 the tails'
dynamic-pressure ratio, ASSUMPTION):

* the tails' lift slopes by Helmbold with a0 = 2 pi; the fin's effective aspect ratio 1.55 h^2/S_v
  (the tailplane and boom end-plating it, Raymer's factor, ASSUMPTION); the downwash at the tail
  de/da = 2 a_w / (pi A), far-field lifting line;
* flap effectiveness of elevator and rudder, Glauert's tau = 1 - (theta_f - sin theta_f) / pi,
  cos theta_f = 2 c_f / c - 1;
* longitudinal: C_L_alpha,tail = eta a_h (1 - de/da) S_h/S, C_m_alpha = a_w (x_cg - c/4)/c -
  eta a_h (1 - de/da) V_h, C_m_q = -2 eta a_h V_h l_h/c, C_L_q = (1/2 + 2 (x_cg - c/4)/c) a_w +
  2 eta a_h V_h; C_m0 such that
  the design point trims with the elevator neutral (ASSUMPTION: the tail's incidence is set so);
* lateral: C_Y_beta = -eta a_v S_v/S, C_n_beta = eta a_v V_v, C_l_beta = -a_w Gamma/4 (a
  rectangular wing's dihedral effect by strip theory) + the fin's; the rate derivatives of the
  wing by strip theory (C_l_r = C_L/4, C_n_p = -C_L/8, C_n_r = -C_D0/4) plus the fin's at its arm
  l_v and height z = z_v cos(alpha) - l_v sin(alpha); the wing's C_l_p by lifting line;
  sidewash neglected (ASSUMPTION).
"""

from __future__ import annotations

import math

from plasma_fcs.vehicles.airframe import Airframe
from plasma_fcs.vehicles.airframe_section import helmbold

__all__ = ["estimate_derivatives", "flap_effectiveness", "TAIL_EFFICIENCY"]

#: Dynamic-pressure ratio of the tails, eta (ASSUMPTION: 0.9, the usual planning value).
TAIL_EFFICIENCY = 0.9
#: Effective aspect ratio of the fin over its geometric h^2 / S_v (ASSUMPTION: Raymer's 1.55).
FIN_END_PLATE = 1.55
G_M_S2 = 9.80665


def flap_effectiveness(flap_chord_ratio: float) -> float:
    """Glauert's thin-aerofoil flap effectiveness tau = d alpha / d delta (plain flap).

    Examples
    --------
    >>> round(flap_effectiveness(0.35), 3)
    0.707
    """
    theta = math.acos(2 * flap_chord_ratio - 1)
    return 1 - (theta - math.sin(theta)) / math.pi


def estimate_derivatives(
    airframe: Airframe, wing_slope_per_rad: float, wing_clp: float, cd0: float
) -> dict:
    """The derivatives document (shaped as AVL's, ``tools/build_uav.py --vlm``) by estimate.

    Parameters
    ----------
    airframe : Airframe
        A ``free_flight`` description.
    wing_slope_per_rad : float
        The wing's lift slope a_w, /rad (its tables' attached slope).
    wing_clp : float
        The wing's roll damping C_l_p (lifting line).
    cd0 : float
        The configuration's drag at zero lift (for the wing's C_n_r).
    """
    ff, wing, mass = airframe.free_flight, airframe.wing, airframe.mass
    b, c, s = wing.span_m, wing.mac_m, wing.area_m2
    x_cg, z_cg = mass.x_m, mass.z_m
    qbar = 0.5 * 1.225 * airframe.reference_airspeed_m_s**2
    cl = mass.mass_kg * G_M_S2 / (qbar * s)
    eta = TAIL_EFFICIENCY
    a_w = wing_slope_per_rad
    h, v = ff.htail, ff.vtail
    s_h = h["span_m"] * h["chord_m"]
    a_h = eta * helmbold(h["span_m"] ** 2 / s_h, 2 * math.pi)
    l_h = h["x_le_m"] + h["chord_m"] / 4 - x_cg
    v_h = s_h * l_h / (s * c)
    downwash = 2 * a_w / (math.pi * wing.aspect)
    s_v = v["height_m"] * (v["chord_root_m"] + v["chord_tip_m"]) / 2
    a_v = eta * helmbold(FIN_END_PLATE * v["height_m"] ** 2 / s_v, 2 * math.pi)
    l_v = v["x_le_root_m"] + v["chord_root_m"] / 4 - x_cg
    cla_tail = a_h * (1 - downwash) * s_h / s
    cla = a_w + cla_tail
    alpha = cl / cla
    z_v = 0.45 * v["height_m"] - z_cg  # the fin's centre of pressure above the CG
    z = z_v * math.cos(alpha) - l_v * math.sin(alpha)
    gamma = math.radians(wing.dihedral_deg)
    tau_e = flap_effectiveness(1 - h["hinge_xc"])
    tau_r = flap_effectiveness(1 - v["hinge_xc"])
    fin = a_v * s_v / s  # the fin's side-force slope on the wing area
    cma = a_w * (x_cg - c / 4) / c - a_h * (1 - downwash) * v_h
    # strip theory's dihedral effect, -a Gamma (2 / (S b)) integral of c y dy: -a Gamma / 4 on a
    # rectangular wing, -a Gamma (1 + 2 lambda) / (6 (1 + lambda)) on a trapezoid
    taper = wing.taper_ratio
    clb_wing = (
        -a_w * gamma / 4 if taper == 1.0 else -a_w * gamma * (1 + 2 * taper) / (6 + 6 * taper)
    )
    wing_lat = {
        "CYb": 0.0,
        "Clb": clb_wing,
        "Cnb": 0.0,
        "CYp": 0.0,
        "Clp": wing_clp,
        "Cnp": -cl / 8,
        "CYr": 0.0,
        "Clr": cl / 4,
        "Cnr": -cd0 / 4,
    }
    full = {
        "CL": cl,
        "Cm": 0.0,  # trimmed at the design point with the elevator neutral (ASSUMPTION)
        "CLa": cla,
        "Cma": cma,
        # the wing's own (Roskam I, straight wing: (1/2 + 2 (x_cg - x_ac)/c) a_w) and the tail's
        "CLq": (0.5 + 2 * (x_cg - c / 4) / c) * a_w + 2 * a_h * v_h,
        "Cmq": -2 * a_h * v_h * l_h / c,
        "CYb": -fin,
        "Clb": wing_lat["Clb"] - fin * z / b,
        "Cnb": fin * l_v / b,
        "CYp": -2 * fin * z / b,
        "Clp": wing_clp - 2 * fin * (z / b) ** 2,
        "Cnp": wing_lat["Cnp"] + 2 * fin * l_v * z / b**2,
        "CYr": 2 * fin * l_v / b,
        "Clr": wing_lat["Clr"] + 2 * fin * z * l_v / b**2,
        "Cnr": wing_lat["Cnr"] - 2 * fin * (l_v / b) ** 2,
        "CLde": a_h * tau_e * s_h / s,
        "Cmde": -a_h * tau_e * v_h,
        "CYdr": fin * tau_r,
        "Cldr": fin * tau_r * z / b,
        "Cndr": -fin * tau_r * l_v / b,
    }
    source = (
        "textbook estimates (plasma_fcs.vehicles.airframe_estimates: Etkin & Reid ch. 5, Roskam "
        f"I ch. 4; eta = {eta:g}, a_h = {a_h:.3f}, a_v = {a_v:.3f} /rad with eta, de/da = "
        f"{downwash:.3f}, V_h = {v_h:.3f}, l_v = {l_v:.3f} m, z_v = {z:.3f} m, tau_e = {tau_e:.3f}, "
        f"tau_r = {tau_r:.3f})"
    )
    return {
        "provenance": {
            "avl": source,
            "aerosandbox": "nothing (no vortex-lattice cross-check without the build extra)",
            "design_cl": cl,
            "vlm_alpha_deg": round(math.degrees(alpha), 3),
        },
        "avl": {"full": full, "wing": dict(wing_lat, CLa=a_w)},
        "cross_check": {"explained": {}, "checks": {"design": {"rows": {}}}},
    }
