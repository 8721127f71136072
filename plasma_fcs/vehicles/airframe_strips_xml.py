"""A rig wing's geometry (`RigGeometry`) and its strip-theory roll system (`physical_system`).

The wing cut into spanwise strips, each with its own angle of attack in roll, its own chord (a
tapered wing's) and the plasma increment on the strips of the bank that is on; the UAV's
``Systems/wing_strips.xml`` is made from the same text (`plasma_fcs.vehicles.airframe_uav_systems`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from plasma_fcs.vehicles.airframe_xml import (
    FT,
    INCREMENT_SCALE,
    NM_PER_LBFFT,
    table_rows,
    table_xml,
)

#: Where a strip's table is cut in two (deg): the last breakpoint at or below it that is a whole
#: degree (exact in binary, so the comparison's value and the table's row parse to one double)
SPLIT_DEG = 0.0

__all__ = ["physical_system", "PHYSICAL_TEMPLATE", "RigGeometry"]


@dataclass(frozen=True)
class RigGeometry:
    """The numbers of a rig's files that come from its description (SI): the wing, the mass,
    the dynamic pressure of the reference airspeed, the plasma banks and the strips."""

    name: str
    description: str
    created: str
    title: str
    span_m: float
    chord_m: float
    mass_kg: float
    ixx_kg_m2: float
    iyy_kg_m2: float
    izz_kg_m2: float
    mass_note: str
    qbar_pa: float
    reference_airspeed_m_s: float
    banks: tuple[tuple[float, float], ...]
    strip_width_m: float
    calibration_time_s: float
    calibration_target_deg: float
    calibration_alpha_deg: float
    #: c_tip / c_root (``chord_m`` is the root chord) and the quarter-chord sweep, deg
    taper_ratio: float = 1.0
    sweep_deg: float = 0.0

    @property
    def tapered(self) -> bool:
        return self.taper_ratio != 1.0

    @property
    def area_m2(self) -> float:
        if not self.tapered:
            return self.span_m * self.chord_m
        return self.span_m * self.chord_m * (1 + self.taper_ratio) / 2

    @property
    def mac_m(self) -> float:
        """Mean aerodynamic chord, m (the chord of a rectangular wing)."""
        if not self.tapered:
            return self.chord_m
        t = self.taper_ratio
        return 2 / 3 * self.chord_m * (1 + t + t * t) / (1 + t)

    def chord_ratio(self, y_m: float) -> float:
        """c(y) / c_root at span station ``y_m``."""
        return 1 - (1 - self.taper_ratio) * 2 * abs(y_m) / self.span_m

    @property
    def strip_area_m2(self) -> float:
        """Area of one side's banks, m^2 (the chord linear in y: exact at the bank's middle)."""
        if not self.tapered:
            return sum(outer - inner for inner, outer in self.banks) * self.chord_m
        return sum((o - i) * self.chord_ratio((o + i) / 2) for i, o in self.banks) * self.chord_m

    @property
    def strip_k(self) -> float:
        """C_lp / dC_z of strip theory: sum over the banks of the integral of c(y) y dy over S b
        (bank area times arm on a rectangular wing)."""
        if not self.tapered:
            moments = sum((o - i) * self.chord_m * (o + i) / 2 for i, o in self.banks)
        else:
            k = (1 - self.taper_ratio) * 2 / self.span_m
            moments = self.chord_m * sum(
                (o * o - i * i) / 2 - k * (o**3 - i**3) / 3 for i, o in self.banks
            )
        return moments / (self.area_m2 * self.span_m)

    def planform_note(self) -> str:
        """A ``<metrics>`` comment stating a tapered or swept planform ("" for a straight
        rectangular wing: the built-ins' files do not change)."""
        if not (self.tapered or self.sweep_deg):
            return ""
        t = self.taper_ratio
        return (
            f"    <!-- Planform: root chord {self.chord_m:g} m, taper {t:g} (tip "
            f"{self.chord_m * t:g} m), quarter-chord sweep {self.sweep_deg:g} deg: S = b c_r "
            f"(1 + l) / 2 = {self.area_m2:.6g} m^2; the reference chord is the MAC (2/3) c_r "
            f"(1 + l + l^2) / (1 + l) = {self.mac_m:.6g} m. -->\n"
        )

    def in_bank(self, y_m: float) -> bool:
        """Whether a strip centred at ``y_m`` lies on a bank (either side)."""
        return any(i - 1e-9 <= abs(y_m) <= o + 1e-9 for i, o in self.banks)


def split_table_xml(var: str, alpha: np.ndarray, values: np.ndarray, indent: str) -> str:
    """A strip's 1-D table cut in two at a breakpoint, for a shorter search, same values.

    JSBSim's `FGTable` finds a key's segment by a linear search from the first row (about 73
    comparisons at 12 deg on the 121 rows from -180 deg), and the strips look up 36 tables a step.
    Cut at breakpoint ``x_s``: ``<ifthen>`` key <= x_s picks the rows up to ``x_(s+1)``, else the
    rows from ``x_s``. Either half holds the very segment the whole table would have used (and
    the whole table's end values at its ends), so the interpolation is the same arithmetic on the
    same four numbers: the value is the same double. A grid without a whole-degree breakpoint at
    or below `SPLIT_DEG` with two rows on either side keeps its one table.

    Parameters
    ----------
    var : str
        The property the table is looked up by.
    alpha : numpy.ndarray
        The breakpoints, deg, increasing.
    values : numpy.ndarray
        The table's values at ``alpha``.
    indent : str
        Indentation of the element.

    Returns
    -------
    str
        An ``<ifthen>`` of two ``<table>`` elements, or one ``<table>``.
    """
    rows = " " * (len(indent) + 4)
    cuts = [
        s
        for s, a in enumerate(alpha)
        if a <= SPLIT_DEG and f"{a:.1f}" == f"{round(a):.1f}" and 1 <= s <= len(alpha) - 3
    ]
    if not cuts:
        return table_xml(var, table_rows(alpha, values, indent=rows), indent)
    s = cuts[-1]
    low = table_xml(var, table_rows(alpha[: s + 2], values[: s + 2], indent=rows), indent + "  ")
    high = table_xml(var, table_rows(alpha[s:], values[s:], indent=rows), indent + "  ")
    return (
        f"{indent}<ifthen>\n{indent}  <le><property>{var}</property><value>{alpha[s]:.1f}</value>"
        f"</le>\n{low}\n{high}\n{indent}</ifthen>"
    )


def physical_system(
    geo: RigGeometry, alpha: np.ndarray, cz_off: np.ndarray, dcz: np.ndarray, calibration: float
) -> str:
    """Systems/physical_roll.xml: strip theory across the span, with roll damping.

    Parameters
    ----------
    geo : RigGeometry
        The description's numbers.
    alpha : numpy.ndarray
        The tables' breakpoints, deg.
    cz_off, dcz : numpy.ndarray
        C_z plasma off and the plasma increment C_z,on - C_z,off at ``alpha``, dimensionless.
    calibration : float
        The factor over strip theory that makes the plasma moment the paper-dynamics one.

    Returns
    -------
    str
        The file's text.
    """
    n_half = int(round(geo.span_m / 2 / geo.strip_width_m))
    centres = [(i + 0.5) * geo.strip_width_m for i in range(n_half)]
    strips = [-y for y in reversed(centres)] + centres
    alpha_fns, terms = [], []
    for i, y in enumerate(strips):
        name = f"physical/strip-{i:02d}-alpha-deg"
        # p y_i (57.3 / U): the same three factors, left to right, as when each strip divided
        # by the speed itself (JSBSim's product is 1.0 times each operand in turn)
        alpha_fns.append(f"""    <fcs_function name="{name}">
      <function>
        <sum>
          <property>rig/alpha-effective-deg</property>
          <product>
            <property>velocities/p-rad_sec</property>
            <value> {y / FT:.10f} </value>
            <property>physical/rad-to-deg-over-speed-sec_ft</property>
          </product>
        </sum>
      </function>
    </fcs_function>""")
        lift = [split_table_xml(name, alpha, cz_off, " " * 12)]
        if geo.in_bank(y):
            side = "left" if y < 0 else "right"
            lift.append(f"""            <product>
              <property>physical/plasma-{side}</property>
{split_table_xml(name, alpha, dcz, " " * 14)}
            </product>""")
        body = (
            lift[0]
            if len(lift) == 1
            else "          <sum>\n" + "\n".join(lift) + "\n          </sum>"
        )
        # a tapered wing's strip: its own chord, c(y) / c_root times the root chord below
        chord = f"\n          <value> {geo.chord_ratio(y):.10f} </value>" if geo.tapered else ""
        terms.append(f"""        <product>
          <value> {y / FT:.10f} </value>{chord}
{body}
        </product>""")
    text = PHYSICAL_TEMPLATE
    if geo.tapered:  # the strips' own chords, and the damping of a trapezoid
        t = geo.taper_ratio
        text = text.replace(
            "and makes the lift q c dy C_z(alpha_i)",
            f"and makes the lift q c_i dy C_z(alpha_i), c_i = c_root (1 - {1 - t:g} |2 y_i / b|)",
        ).replace(
            "C_l_p = -a/6 (a: the tables' lift slope per rad)",
            f"C_l_p = -a (1 + 3 lambda) / (12 (1 + lambda)) = -a x {(1 + 3 * t) / (12 + 12 * t):.4f}"
            f" (lambda = {t:g}; a: the tables' lift slope per rad)",
        )
    return text.format(
        n=len(strips),
        scale=INCREMENT_SCALE,
        split=f"{SPLIT_DEG:g}",
        width=geo.strip_width_m,
        width_ft=geo.strip_width_m / FT,
        chord_ft=geo.chord_m / FT,
        calibration=calibration,
        nm_per_lbfft=NM_PER_LBFFT,
        alpha_fns="\n".join(alpha_fns),
        terms="\n".join(terms),
        inner=geo.banks[0][0],
        outer=geo.banks[0][1],
    )


PHYSICAL_TEMPLATE = """<?xml version="1.0"?>
<!--
  Physical roll dynamics (rig/dynamics = 1): strip theory across the span, beyond the paper.

  GENERATED by tools/build_aircraft.py (with the C_z tables of plasma_wing.xml).

  The wing is cut into {n} spanwise strips of {width:.3f} m. Strip i, at y_i (positive on the right
  wing), sees the local angle of attack
      alpha_i = alpha + p y_i / U        (rolling right-wing-down raises the right wing's alpha)
  and makes the lift q c dy C_z(alpha_i) through the SAME C_z tables as the rest of the model, so
  the roll damping comes from the wing's own lift curve and changes near stall. The roll moment is
      L = - q c dy sum_i y_i [C_z,off(alpha_i) + K authority g max(+-state, 0) dC_z(alpha_i)],
  the plasma term only on the strips of the bank that is on: the left bank (state > 0) on
  y = -{outer:.3f}..-{inner:.3f} m, the right bank (state < 0) on {inner:.3f}..{outer:.3f} m. K = {calibration:.4f} is the
  same calibration over strip theory as the paper-dynamics C_lp table, so with p = 0 both dynamics
  give the same plasma moment M(alpha); g (aero/plasma/increment-scale) is the C_mu scaling of
  the increment with airspeed (plasma_wing.xml). For small p this is the strip-theory damping derivative
  C_l_p = -a/6 (a: the tables' lift slope per rad); the midpoint sum is within (dy/b)^2 = 0.17 %
  of the integral.

  The channel runs only when rig/dynamics is non-zero, so the paper dynamics pay nothing for it.
  The max() in 57.3 / U (computed once, each strip multiplies it in) keeps the division finite
  should the speed ever be 0 on a reset pass; at any real speed it is the speed itself. Each
  strip's table is cut in two at {split} deg (an ifthen on its alpha): JSBSim searches a table's
  rows linearly, and either half holds the very segment the whole table would use, so the value
  is the same (plasma_fcs.vehicles.airframe_strips_xml.split_table_xml).
-->
<system name="physical_roll">

  <property value="0"> physical/roll-moment-Nm </property>

  <channel name="physical roll" execute="rig/dynamics">

    <fcs_function name="physical/speed-fps">
      <function>
        <pow>
          <sum>
            <pow><property>velocities/u-fps</property><value>2</value></pow>
            <pow><property>velocities/v-fps</property><value>2</value></pow>
            <pow><property>velocities/w-fps</property><value>2</value></pow>
          </sum>
          <value>0.5</value>
        </pow>
      </function>
    </fcs_function>

    <fcs_function name="physical/rad-to-deg-over-speed-sec_ft">
      <function>
        <quotient>
          <value>57.29577951308232</value>
          <max><property>physical/speed-fps</property><value>1e-9</value></max>
        </quotient>
      </function>
    </fcs_function>

    <!-- K authority g max(+-state, 0), each bank's factor of dC_z, once for all its strips -->
    <fcs_function name="physical/plasma-left">
      <function>
        <product>
          <value> {calibration:.6f} </value>
          <property>plasma/authority</property>
          <property>{scale}</property>
          <max><property>fcs/plasma-state</property><value>0</value></max>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="physical/plasma-right">
      <function>
        <product>
          <value> {calibration:.6f} </value>
          <property>plasma/authority</property>
          <property>{scale}</property>
          <max><product><value>-1</value><property>fcs/plasma-state</property></product><value>0</value></max>
        </product>
      </function>
    </fcs_function>

{alpha_fns}

    <fcs_function name="physical/roll-moment-Nm">
      <function>
      <product>
        <value>-1</value>
        <property>aero/qbar-psf</property>
        <value> {chord_ft:.10f} </value>
        <value> {width_ft:.10f} </value>
        <value> {nm_per_lbfft:.17g} </value>
        <sum>
{terms}
        </sum>
      </product>
      </function>
    </fcs_function>

  </channel>

</system>
"""
