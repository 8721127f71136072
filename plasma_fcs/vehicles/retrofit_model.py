"""The plasma roll moment a retrofit adds to a JSBSim aircraft: the model, its numbers, its XML.

**The model** (every step an ASSUMPTION, written into the generated XML as well):

1. The banks act on the wing's section at the aircraft's reference chord c (``<metrics>
   chord``): the wing is taken as rectangular over the banks (taper and sweep ignored).
2. A bank's section lift increment follows issue 21's C_mu model (`plasma_fcs.vehicles.dbd`,
   plasma_wing.xml's C_mu scaling): linear in the momentum coefficient C_mu = F' / (qbar c) up to
   a saturation at four times the data's C_mu,

       dC_l = a dalpha_ref min(C_mu / C_mu,ref, 4),

   where the only measured increment is the paper's: C_z 0.705 -> 0.73 at alpha 12 deg on the
   AR-3 tunnel model (0.9 m x 0.3 m, 15 m/s), at the C_mu of its actuator,
   C_mu,ref = 1.14 N/m / (137.8 Pa x 0.3 m) = 2.76 % (the body force estimated in
   `plasma_fcs.vehicles.dbd`, the 19 electrodes counted as adding). That increment is carried
   over as an equivalent change of angle of attack, dalpha_ref = dC_z / a_tunnel (a_tunnel the
   tunnel model's own slope, Helmbold at A = 3: 3.37 /rad; 0.43 deg), and turned into lift by
   THE AIRCRAFT'S OWN lift-curve slope a (read from its C_L-alpha table, `lift_slope`): a wing
   with a steeper lift curve gets more lift from the same flow change.
3. Strip theory over the bank, one side firing: the rolling moment is
   L = qbar c dC_l (y_o^2 - y_i^2) / 2 summed over the banks (the increment uniform over the
   bank; no spanwise relief of the load, which lifting line would add at the banks' ends, so
   this is the favourable side). Each side sums its own banks' strips: with banks that differ
   by side (a ``side`` key), the left bank's moment (positive command, rolling right) and the
   right's (negative, rolling left) differ.
4. In the linear range (every airspeed a light aircraft flies) qbar cancels:
   L = a (dalpha_ref / C_mu,ref) F' sum (y_o^2 - y_i^2) / 2: body force times a lever arm times
   a lift-per-thrust gain. The plasma adds no drag, no lift change of the whole wing (the two
   sides' increments are not both on) and no yaw.

The XML carries the same property names as the plasma UAV (`plasma_fcs.vehicles.properties`),
so that the rig's laws and the free-flight door fly it: ``aero/coefficient/Clp-nominal`` (the
roll coefficient of the left bank at C_mu,ref), ``aero/plasma/cmu-ratio`` (C_mu / C_mu,ref) and
``aero/plasma/increment-scale`` (g = min(ratio, 4), or 1 with plasma/cmu-scaling 0). With
asymmetric banks the copy also holds ``aero/coefficient/Clp-right`` (the right bank's), and the
roll function takes each side's; the laws' switching curve stays the left bank's
(``Clp-nominal``, the property the laws and the door read).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from plasma_fcs.vehicles.actuator import PlasmaActuator
from plasma_fcs.vehicles.dbd import AIR_DENSITY_KG_M3, PAPER_BODY_FORCE_N_PER_M
from plasma_fcs.vehicles.paper_tunnel import (
    CMU_SATURATION_RATIO,
    CZ_OFF_FACT,
    CZ_ON_FACT,
    TUNNEL_ASPECT,
    TUNNEL_SPEED_M_S,
    helmbold,
)

__all__ = [
    "CMU_REF",
    "DALPHA_REF_RAD",
    "LiftSlope",
    "lift_slope",
    "PlasmaModel",
    "plasma_model",
    "TUNNEL_CHORD_M",
]

#: The paper's tunnel model chord, m (0.9 m x 0.3 m).
TUNNEL_CHORD_M = 0.3
#: C_mu of the paper's increment: its actuator's estimated body force over qbar c at 15 m/s.
CMU_REF = PAPER_BODY_FORCE_N_PER_M / (
    0.5 * AIR_DENSITY_KG_M3 * TUNNEL_SPEED_M_S**2 * TUNNEL_CHORD_M
)
#: The paper's one measured increment as an angle of attack, rad: dC_z / a(AR 3).
DALPHA_REF_RAD = (CZ_ON_FACT - CZ_OFF_FACT) / helmbold(TUNNEL_ASPECT)
#: The attached range a lift slope is fitted over, rad (-4 to 8 deg): below every light
#: aircraft's and jet's stall, above its zero-lift angle's neighbourhood.
SLOPE_RANGE_RAD = (math.radians(-4.0), math.radians(8.0))
_ALPHA_PROPS = {"aero/alpha-rad": 1.0, "aero/alpha-deg": math.pi / 180.0}
PA_PER_PSF = 47.88025898033584


@dataclass(frozen=True)
class LiftSlope:
    """The aircraft's lift-curve slope and where it came from.

    Attributes
    ----------
    per_rad : float
        dC_L / dalpha, 1/rad.
    source : str
        The table read (function name and the points used), or the estimate made.
    """

    per_rad: float
    source: str


def _table_points(table: ET.Element) -> list[tuple[float, float]] | None:
    """(alpha rad, value) of a table whose row variable is alpha (first column if 2-D)."""
    variables = table.findall("independentVar")
    if not variables:
        return None
    row = next((v for v in variables if (v.get("lookup") or "row") == "row"), variables[0])
    factor = _ALPHA_PROPS.get((row.text or "").strip())
    data = table.find("tableData")
    if factor is None or data is None or data.text is None:
        return None
    try:
        if len(variables) == 1:  # JSBSim reads a 1-D table as pairs of numbers, lines or not
            tokens = [float(t) for t in data.text.split()]
            return [(x * factor, y) for x, y in zip(tokens[0::2], tokens[1::2])]
        lines = [line.split() for line in data.text.strip().splitlines() if line.split()]
        # a 2-D table: the first line holds the column breakpoints (a control's deflection, a
        # flap's, a Mach number); the column nearest 0 is read, the neutral control (the first
        # column is the f16's CLDh at -25 deg of elevator: 2 % off the slope at 0)
        breakpoints = [float(b) for b in lines[0]]
        column = 1 + min(range(len(breakpoints)), key=lambda k: abs(breakpoints[k]))
        return [(float(c[0]) * factor, float(c[column])) for c in lines[1:] if len(c) > column]
    except ValueError:
        return None


def _inside(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The table's points in `SLOPE_RANGE_RAD`; where fewer than two lie there (a coarse table:
    the 737's has -0.2, 0 and 0.23 rad), the ends of the range as JSBSim interpolates the table
    between its breakpoints are added, so the line is the table's own, not an estimate."""
    low, high = SLOPE_RANGE_RAD
    inside = [(x, y) for x, y in points if low <= x <= high]
    if len(inside) >= 2 or len(points) < 2:
        return inside
    ordered = sorted(points)
    xs = [x for x, _ in ordered]
    for end in (low, high):
        if xs[0] < end < xs[-1] and all(x != end for x, _ in inside):
            k = next(i for i in range(1, len(xs)) if xs[i] >= end)
            (x0, y0), (x1, y1) = ordered[k - 1], ordered[k]
            inside.append((end, y0 + (y1 - y0) * (end - x0) / (x1 - x0)))
    return sorted(inside)


def _alpha_named_first(function: ET.Element) -> int:
    """0 for a function named for the lift due to alpha (``CLalpha``, ``Lift_alpha``), 1 for
    the others: the J3Cub's first alpha-indexed LIFT table is its propwash's increment (0.65
    /rad), its wing's is ``Lift_alpha`` (sorted stably: the order within each is the file's)."""
    name = (function.get("name") or "").rsplit("/", 1)[-1].lower()
    return 0 if "alpha" in name and not any(w in name for w in ("rate", "dot")) else 1


def lift_slope(tree: ET.Element, span_m: float, area_m2: float) -> LiftSlope:
    """The aircraft's lift slope: a least-squares line through its C_L-alpha table's points in
    `SLOPE_RANGE_RAD`, the first ``LIFT`` axis function whose table is indexed by the angle of
    attack, one named for alpha first (the wing-body lift; the other terms, flaps or elevator, add to it; of a 2-D table,
    the column at the other variable's breakpoint nearest 0); else Helmbold's
    estimate at its aspect ratio b^2 / S with a thin-airfoil section slope 2 pi (stated).

    Examples
    --------
    >>> tree = ET.fromstring('<fdm_config><aerodynamics><axis name="LIFT"><function name="CL">'
    ...     '<table><independentVar>aero/alpha-rad</independentVar><tableData> -0.1 -0.3 '
    ...     '0.0 0.2 0.1 0.7 0.4 1.0</tableData></table></function></axis></aerodynamics>'
    ...     '</fdm_config>')
    >>> round(lift_slope(tree, 10.0, 16.0).per_rad, 6)
    5.0
    """
    for axis in tree.iter("axis"):
        if (axis.get("name") or "").upper() != "LIFT":
            continue
        for function in sorted(axis.iter("function"), key=_alpha_named_first):
            for table in function.iter("table"):
                points = _table_points(table)
                if not points:
                    continue
                inside = _inside(points)
                if len(inside) < 2:
                    continue
                n = len(inside)
                mx = sum(x for x, _ in inside) / n
                my = sum(y for _, y in inside) / n
                sxx = sum((x - mx) ** 2 for x, _ in inside)
                if sxx <= 0:
                    continue
                slope = sum((x - mx) * (y - my) for x, y in inside) / sxx
                if slope > 0:
                    name = function.get("name") or "a LIFT function"
                    return LiftSlope(
                        slope,
                        f"read from its {name} table: a least-squares line through {n} of "
                        f"its points (or its values at the ends) between {math.degrees(SLOPE_RANGE_RAD[0]):g} and "
                        f"{math.degrees(SLOPE_RANGE_RAD[1]):g} deg of alpha",
                    )
    aspect = span_m**2 / area_m2
    return LiftSlope(
        helmbold(aspect, 2.0 * math.pi),
        f"ESTIMATED (no C_L-alpha table could be read): Helmbold at its aspect ratio "
        f"b^2/S = {aspect:.3g} with a thin-airfoil section slope of 2 pi /rad",
    )


@dataclass(frozen=True)
class PlasmaModel:
    """The numbers of a retrofit's plasma moment (see the module docstring).

    Attributes
    ----------
    actuator : PlasmaActuator
        The banks.
    span_m, chord_m, area_m2 : float
        The aircraft's reference span, chord (m) and area (m^2), from its ``<metrics>``.
    slope : LiftSlope
        Its lift-curve slope.
    """

    actuator: PlasmaActuator
    span_m: float
    chord_m: float
    area_m2: float
    slope: LiftSlope

    def side_arm_m2(self, side: str) -> float:
        """sum over the banks of ``side`` ("left" or "right") of (y_o^2 - y_i^2) / 2, m^2: a
        uniform strip load's first moment per unit load per metre."""
        return sum((b.outer_m**2 - b.inner_m**2) / 2.0 for b in self.actuator.side_banks(side))

    @property
    def arm_m2(self) -> float:
        """`side_arm_m2` of the left side (the only one for mirrored banks), m^2."""
        return self.side_arm_m2("left")

    def side_clp(self, side: str) -> float:
        """Roll coefficient of ``side`` firing at C_mu,ref: c a dalpha_ref arm / (S b)."""
        return (
            self.chord_m
            * self.slope.per_rad
            * DALPHA_REF_RAD
            * self.side_arm_m2(side)
            / (self.area_m2 * self.span_m)
        )

    @property
    def clp_nominal(self) -> float:
        """`side_clp` of the left bank (the laws' nominal coefficient, ``Clp-nominal``)."""
        return self.side_clp("left")

    @property
    def qbar_ref_Pa(self) -> float:
        """Dynamic pressure at which the banks' C_mu is C_mu,ref, Pa: F' / (c C_mu,ref)."""
        return self.actuator.body_force_N_per_m / (self.chord_m * CMU_REF)

    def moment_Nm(self, qbar_Pa: float, cmu_scaling: bool = True, side: str = "left") -> float:
        """Rolling moment of ``side`` firing at ``qbar_Pa``, N m (authority scale 1; its
        magnitude: the left rolls right, the right left)."""
        g = min(self.qbar_ref_Pa / qbar_Pa, CMU_SATURATION_RATIO) if cmu_scaling else 1.0
        return self.side_clp(side) * qbar_Pa * self.area_m2 * self.span_m * g

    def side_linear_moment_Nm(self, side: str) -> float:
        """The moment of ``side`` in the linear range, N m: a (dalpha_ref / C_mu,ref) F' arm."""
        return (
            (self.slope.per_rad * DALPHA_REF_RAD / CMU_REF)
            * self.actuator.body_force_N_per_m
            * self.side_arm_m2(side)
        )

    @property
    def linear_moment_Nm(self) -> float:
        """The left bank's moment in the linear range, N m, at any airspeed."""
        return self.side_linear_moment_Nm("left")


def plasma_model(
    actuator: PlasmaActuator, span_m: float, chord_m: float, area_m2: float, tree: ET.Element
) -> PlasmaModel:
    """The retrofit's model for an aircraft of these ``<metrics>`` and this XML ``tree``."""
    return PlasmaModel(actuator, span_m, chord_m, area_m2, lift_slope(tree, span_m, area_m2))
