"""Build ``aircraft/plasma_wing/plasma_wing.xml`` from the facts the paper states.

The paper's C_z and C_lp figures are lost; only a handful of numbers survive in
its text. This script rebuilds smooth tables that hold every one of them and
writes them, with their provenance, into the JSBSim aircraft file. Run it from
the repository root after changing any assumption below::

    python tools/build_aircraft.py

It needs numpy only and is not part of the installed package: the generated XML
is what ships. Every number it derives is printed into the XML comments.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

KGM2_PER_SLUGFT2 = 4.4482216152605 * 0.3048  # exact: 1 slug ft^2 = 1 lbf s^2 ft
KG_PER_LBM = 0.45359237  # exact

ROOT = Path(__file__).resolve().parents[1]
SECTION_CSV = ROOT / "tools" / "data" / "naca0015_section_re1e6.csv"
OUT = ROOT / "aircraft" / "plasma_wing" / "plasma_wing.xml"
PHYSICAL = ROOT / "aircraft" / "plasma_wing" / "Systems" / "physical_roll.xml"
#: The AR-10 reading (build option ``--wing ar10``; ``main`` writes both).
OUT_AR10 = ROOT / "aircraft" / "plasma_wing_ar10" / "plasma_wing_ar10.xml"
PHYSICAL_AR10 = ROOT / "aircraft" / "plasma_wing_ar10" / "Systems" / "physical_roll.xml"
#: NACA 0015 section lift slope, /rad (Sheldahl & Klimas, Re 1e6: 0.11 per deg below 7 deg is
#: 6.30 /rad).
SECTION_SLOPE_PER_RAD = 6.3
#: Strip width of the physical dynamics, m: 12 strips per semi-span, so that each plasma bank
#: (0.375..1.125 m) is exactly strips 4..9 and its centroid arm is exactly 0.75 m.
STRIP_WIDTH_M = 0.125

# --- geometry and mass, as the paper states them (SI) ----------------------
SPAN_M = 3.0
CHORD_M = 0.3
AREA_M2 = SPAN_M * CHORD_M
MASS_KG = 5.4
IXX = MASS_KG * SPAN_M**2 / 12.0  # 4.05 kg m^2, the paper's value
IYY = MASS_KG * CHORD_M**2 / 12.0  # thin uniform slab
IZZ = IXX + IYY  # perpendicular-axis theorem for a thin slab
RHO_KG_M3 = 1.225
SPEED_M_S = 15.0
QBAR_PA = 0.5 * RHO_KG_M3 * SPEED_M_S**2  # 137.8 Pa

# --- plasma strips (assumption: each 0.75 m bank centred on its semi-span) --
STRIP_SPAN_M = 0.75
STRIP_INNER_M = (SPAN_M / 2 - STRIP_SPAN_M) / 2  # 0.375 m
STRIP_ARM_M = STRIP_INNER_M + STRIP_SPAN_M / 2  # 0.75 m
STRIP_AREA_M2 = STRIP_SPAN_M * CHORD_M
STRIP_K = STRIP_AREA_M2 * STRIP_ARM_M / (AREA_M2 * SPAN_M)  # 0.0625

# --- stated facts the tables must hold --------------------------------------
ALPHA_FACT_DEG = 12.0
CZ_OFF_FACT = 0.705
CZ_ON_FACT = 0.73
STALL_OFF_DEG = 17.0  # tunnel model (AR 3) stall: 2-D stall 12-13 deg + induced angle ~4 deg
STALL_SHIFT_DEG = 3.0  # "plasma actuation can slightly increase stall angle by 3deg"
STALL_WIDTH_DEG = 1.2  # width of the separation sigmoid: a quick drop beyond stall
# --- plasma authority against airspeed (C_mu scaling; see cmu_scaling_xml) --------------
#: Speed of the tunnel data the tables hold, m/s: the C_mu of the tables.
CMU_REFERENCE_SPEED_M_S = SPEED_M_S
#: Saturation of the lift increment, as a ratio C_mu / C_mu(15 m/s). ASSUMPTION: the paper has one
#: C_mu only. Separation-control data rise about linearly with C_mu and then level off once the
#: flow is fully reattached (Greenblatt & Wygnanski 2000; Post & Corke 2004); the model is not
#: trusted beyond a four-fold extrapolation of the one measured C_mu, i.e. below 7.5 m/s.
CMU_SATURATION_RATIO = 4.0
# R1: 0 -> 10 deg at alpha = 12 deg in about 1.5 s, no damping: T* = 2 sqrt(dphi Ix / M)
R1_TARGET_DEG = 10.0
R1_TIME_S = 1.5


def section_data() -> np.ndarray:
    return np.loadtxt(SECTION_CSV, delimiter=",", comments="#", skiprows=3)


def post_stall_amplitude(data: np.ndarray) -> float:
    """Least-squares A in C = A sin(2 alpha) over the measured 30..150 deg section data."""
    alpha, cl = data[:, 0], data[:, 1]
    mask = (alpha >= 30) & (alpha <= 150)
    s = np.sin(2 * np.radians(alpha[mask]))
    return float(s @ cl[mask] / (s @ s))


def sigmoid(alpha_deg, centre_deg):
    return 1.0 / (1.0 + np.exp((np.abs(alpha_deg) - centre_deg) / STALL_WIDTH_DEG))


def cz(alpha_deg, slope_per_rad, centre_deg, amp):
    """Attached linear lift blended into the post-stall A sin(2 alpha) by a sigmoid."""
    sig = sigmoid(alpha_deg, centre_deg)
    alpha = np.radians(alpha_deg)
    return sig * slope_per_rad * alpha + (1 - sig) * amp * np.sin(2 * alpha)


def bisect(f, lo, hi, tol=1e-12):
    flo = f(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
        if hi - lo < tol:
            break
    return 0.5 * (lo + hi)


def argmax(f, lo=5.0, hi=30.0):
    """Golden-section search for the maximum of a unimodal f on [lo, hi]."""
    g = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    for _ in range(200):
        c, d = b - g * (b - a), a + g * (b - a)
        if f(c) > f(d):
            b = d
        else:
            a = c
    return 0.5 * (a + b)


def fit(amp):
    """Solve sigmoid centres, lift slope and plasma slope gain for the stated facts."""

    def slope_for(centre):
        return bisect(lambda s: cz(ALPHA_FACT_DEG, s, centre, amp) - CZ_OFF_FACT, 1.0, 8.0)

    centre_off = bisect(
        lambda c: argmax(lambda a: cz(a, slope_for(c), c, amp)) - STALL_OFF_DEG, 15.0, 25.0
    )
    slope = slope_for(centre_off)

    def gain_for(centre):
        return bisect(
            lambda e: cz(ALPHA_FACT_DEG, slope * (1 + e), centre, amp) - CZ_ON_FACT, -0.5, 0.5
        )

    stall_on = STALL_OFF_DEG + STALL_SHIFT_DEG
    centre_on = bisect(
        lambda c: argmax(lambda a: cz(a, slope * (1 + gain_for(c)), c, amp)) - stall_on,
        centre_off,
        centre_off + 8.0,
    )
    return centre_off, centre_on, slope, gain_for(centre_on)


def breakpoints():
    outer = np.arange(35, 181, 5)
    return np.concatenate([-outer[::-1], np.arange(-30, 31, 1), outer]).astype(float)


def table_1d(alpha, values, fmt="{:.6f}"):
    return "\n".join(f"            {a:7.1f}  {fmt.format(v)}" for a, v in zip(alpha, values))


def helmbold(aspect: float, a0: float = SECTION_SLOPE_PER_RAD) -> float:
    """Helmbold's lift slope of a straight wing of aspect ratio ``aspect``, /rad:
    a = a0 / (sqrt(1 + (a0 / (pi A))^2) + a0 / (pi A)).

    Examples
    --------
    >>> round(helmbold(10.0), 3)
    5.159
    """
    k = a0 / (math.pi * aspect)
    return a0 / (math.sqrt(1 + k * k) + k)


def main(wing: str = "ar3") -> None:
    """Write the aircraft of one reading of the tunnel data: ``ar3`` (default, the paper-faithful
    tunnel coefficients) or ``ar10`` (converted to the simulation wing by Helmbold's slope)."""
    data = section_data()
    amp = post_stall_amplitude(data)
    centre_off, centre_on, slope, gain = fit(amp)
    alpha = breakpoints()
    # AR-10: the attached slope times F = a_Helmbold(10) / a_tunnel, the plasma's relative slope
    # gain and both separation sigmoids kept, so the increment is F times the tunnel's too
    factor = helmbold(10.0) / slope if wing == "ar10" else 1.0
    cz_off = cz(alpha, factor * slope, centre_off, amp)
    cz_on = cz(alpha, factor * slope * (1 + gain), centre_on, amp)
    dcz = cz_on - cz_off

    # Drag: section cd (|alpha|, Re 1e6) plus induced drag of the AR-3 tunnel model where the flow
    # is attached. Drag does not enter the roll rig (translation is frozen); it is carried so the
    # model is a complete wing.
    cd_section = np.interp(np.abs(alpha), data[:, 0], data[:, 2])
    aspect = 10.0 if wing == "ar10" else 0.9 / 0.3
    cd = cd_section + sigmoid(alpha, centre_off) * cz_off**2 / (math.pi * 0.9 * aspect)

    i12 = int(np.where(alpha == ALPHA_FACT_DEG)[0][0])
    dcz12 = float(dcz[i12])
    clp_strip12 = STRIP_K * dcz12
    dphi = math.radians(R1_TARGET_DEG)
    moment_r1 = 4 * dphi * IXX / R1_TIME_S**2
    clp_r1 = moment_r1 / (QBAR_PA * AREA_M2 * SPAN_M)
    calibration = clp_r1 / clp_strip12
    clp = calibration * STRIP_K * dcz

    i20 = int(np.where(alpha == 20.0)[0][0])
    facts = dict(
        amp=amp,
        centre_off=centre_off,
        centre_on=centre_on,
        slope=slope,
        gain=gain,
        stall_on=STALL_OFF_DEG + STALL_SHIFT_DEG,
        dcz12=dcz12,
        clp_strip12=clp_strip12,
        moment_strip12=clp_strip12 * QBAR_PA * AREA_M2 * SPAN_M,
        moment_r1=moment_r1,
        clp_r1=clp_r1,
        calibration=calibration,
        gain_pct=100 * gain,
        a_ar3=helmbold(3.0),
        a_ar10=helmbold(10.0),
        dcz_peak_deg=float(alpha[np.argmax(dcz)]),
        clp20=float(clp[i20]),
        moment20=float(clp[i20]) * QBAR_PA * AREA_M2 * SPAN_M,
    )
    positive = (alpha >= 0) & (alpha <= 30)
    facts.update(
        factor=factor,
        slope_wing=factor * slope,
        stall_off_wing=float(alpha[positive][np.argmax(cz_off[positive])]),
        stall_on_wing=float(alpha[positive][np.argmax(cz_on[positive])]),
        czmax_wing=float(cz_off[positive].max()),
        cz12_off=float(cz_off[i12]),
        cz12_on=float(cz_on[i12]),
    )
    out, physical = (OUT_AR10, PHYSICAL_AR10) if wing == "ar10" else (OUT, PHYSICAL)
    out.parent.mkdir(parents=True, exist_ok=True)
    physical.parent.mkdir(parents=True, exist_ok=True)
    systems = "../../plasma_wing/Systems/" if wing == "ar10" else ""
    out.write_text(
        TEMPLATE.format(
            aircraft=out.stem,
            systems=systems,
            aspect=aspect,
            wing_note=(AR10_NOTE if wing == "ar10" else AR3_NOTE).format(**facts),
            ixx=IXX,
            iyy=IYY,
            izz=IZZ,
            mass=MASS_KG,
            ixx_e=IXX / KGM2_PER_SLUGFT2,
            nm_per_lbfft=KGM2_PER_SLUGFT2,
            area_ft2=AREA_M2 / 0.3048**2,
            span_ft=SPAN_M / 0.3048,
            chord_ft=CHORD_M / 0.3048,
            iyy_e=IYY / KGM2_PER_SLUGFT2,
            izz_e=IZZ / KGM2_PER_SLUGFT2,
            mass_e=MASS_KG / KG_PER_LBM,
            span=SPAN_M,
            chord=CHORD_M,
            area=AREA_M2,
            strip_span=STRIP_SPAN_M,
            strip_inner=STRIP_INNER_M,
            strip_outer=STRIP_INNER_M + STRIP_SPAN_M,
            strip_arm=STRIP_ARM_M,
            strip_area=STRIP_AREA_M2,
            strip_k=STRIP_K,
            width=STALL_WIDTH_DEG,
            strip_fraction=STRIP_AREA_M2 / AREA_M2,
            qbar=QBAR_PA,
            cz_off=table_1d(alpha, cz_off),
            cz_on=table_1d(alpha, cz_on),
            cd=table_1d(alpha, cd),
            clp=table_1d(alpha, clp, "{:.7f}"),
            cmu_block=cmu_scaling_xml(),
            **facts,
        )
    )
    physical.write_text(physical_system(alpha, cz_off, dcz, calibration))
    lines = [f"wrote {out.relative_to(ROOT)} and {physical.relative_to(ROOT)}"]
    lines += [f"  {key:15s} {value:.6g}" for key, value in facts.items()]
    print("\n".join(lines))


#: The property every plasma increment of a model is multiplied by (g of `cmu_scaling_xml`).
INCREMENT_SCALE = "aero/plasma/increment-scale"


def cmu_scaling_xml(
    reference_speed_m_s: float = CMU_REFERENCE_SPEED_M_S,
    saturation_ratio: float = CMU_SATURATION_RATIO,
    indent: str = "    ",
) -> str:
    """The C_mu scaling of the plasma increment, as JSBSim ``<aerodynamics>`` children.

    Returns a ``<property>`` and three ``<function>`` elements, to be placed inside
    ``<aerodynamics>`` before its first ``<axis>`` (JSBSim.xsd wants them there, and the
    aerodynamics evaluate them before the axes with this frame's dynamic pressure):

    * ``plasma/cmu-scaling`` (input, default 1): 1 scales the increment with C_mu, 0 keeps the
      tables' constant coefficient (the moment then grows as qbar);
    * ``aero/plasma/cmu-ratio``: r = C_mu / C_mu,ref = qbar_ref / qbar, qbar_ref = rho V_ref^2 / 2
      at the air's own density;
    * ``aero/plasma/increment-scale``: g = min(r, saturation_ratio), or 1 with the switch at 0.

    Every plasma increment (lift, C_lp, the strips of the physical dynamics, the laws' nominal
    authority) is multiplied by ``aero/plasma/increment-scale``. A second aircraft applies the
    same scaling by inserting this block into its own aerodynamics and multiplying its plasma
    terms by that property.

    Parameters
    ----------
    reference_speed_m_s : float
        Airspeed of the data the increment tables hold, m/s.
    saturation_ratio : float
        C_mu ratio beyond which the increment no longer grows (> 1).
    indent : str
        Indentation of the elements.

    Examples
    --------
    >>> "aero/plasma/increment-scale" in cmu_scaling_xml(15.0, 4.0)
    True
    """
    ft = 0.3048
    text = CMU_TEMPLATE.format(
        v_ref=reference_speed_m_s,
        v_ref_fps=reference_speed_m_s / ft,
        r_sat=saturation_ratio,
        v_sat=reference_speed_m_s / math.sqrt(saturation_ratio),
    )
    return "\n".join(indent + line if line else line for line in text.splitlines())


CMU_TEMPLATE = """<!--
  Plasma authority against airspeed: C_mu scaling of the plasma lift increment.
  GENERATED by tools/build_aircraft.py (cmu_scaling_xml).

  A DBD actuator's body force per unit span, F', is set by its voltage and frequency, not by the
  flow (Corke, Enloe & Wilkinson 2010, Annu. Rev. Fluid Mech. 42:505). Its momentum coefficient
  C_mu = F' / (qbar c) therefore falls as 1/qbar. The increments in the tables were measured at
  {v_ref:g} m/s, at one C_mu. Lift increments bought by flow control grow about linearly with
  C_mu at low C_mu and then saturate (Greenblatt & Wygnanski 2000, Prog. Aerosp. Sci. 36:487,
  their survey of dC_L against C_mu; Post & Corke 2004, AIAA J. 42:2177, for DBD actuators on an
  airfoil near stall). The model takes the simplest form consistent with that:
      dC(alpha, U) = dC(alpha, {v_ref:g} m/s) g(r),   r = C_mu / C_mu,ref = qbar_ref / qbar,
      g(r) = min(r, {r_sat:g}),
  linear below a saturation at r = {r_sat:g} (U = {v_sat:g} m/s; ASSUMPTION: no data beyond the one
  measured C_mu, the extrapolation is capped at four-fold). In the linear range the plasma MOMENT
  q S b C_lp g = qbar_ref S b C_lp is independent of airspeed, while the wing's roll damping grows
  as U: tau_R falls as 1/U and the steady roll rate under full plasma as 1/U. qbar_ref is the
  dynamic pressure at {v_ref:g} m/s at the air's own density (ASSUMPTION: the body force scales with
  density as qbar does, so r = (U_ref / U)^2; the rig is at sea level, where this is exact).
  plasma/cmu-scaling = 0 keeps the tables' coefficient at every speed (g = 1): the moment then
  grows as qbar, U^2. The max() guards the division on the reset pass, where qbar is still 0.
-->
<property value="1"> plasma/cmu-scaling </property>
<function name="aero/plasma/qbar-ref-psf">
  <description>Dynamic pressure of the increment data, {v_ref:g} m/s, at the air's density</description>
  <product>
    <value>0.5</value>
    <property>atmosphere/rho-slugs_ft3</property>
    <value> {v_ref_fps:.17g} </value>
    <value> {v_ref_fps:.17g} </value>
  </product>
</function>
<function name="aero/plasma/cmu-ratio">
  <description>C_mu / C_mu,ref = qbar_ref / qbar</description>
  <quotient>
    <property>aero/plasma/qbar-ref-psf</property>
    <max><property>aero/qbar-psf</property><value>1e-12</value></max>
  </quotient>
</function>
<function name="aero/plasma/increment-scale">
  <description>g: factor on every plasma increment (1 with plasma/cmu-scaling 0)</description>
  <ifthen>
    <ge><property>plasma/cmu-scaling</property><value>0.5</value></ge>
    <min>
      <property>aero/plasma/cmu-ratio</property>
      <value> {r_sat:g} </value>
    </min>
    <value>1</value>
  </ifthen>
</function>"""


def physical_system(alpha, cz_off, dcz, calibration) -> str:
    """Systems/physical_roll.xml: strip theory across the span, with roll damping."""
    ft = 0.3048
    n_half = int(round(SPAN_M / 2 / STRIP_WIDTH_M))
    centres = [(i + 0.5) * STRIP_WIDTH_M for i in range(n_half)]
    strips = [-y for y in reversed(centres)] + centres
    off_rows = table_1d(alpha, cz_off, "{:.6f}").replace("            ", "                ")
    dcz_rows = table_1d(alpha, dcz, "{:.6f}").replace("            ", "                ")
    alpha_fns, terms = [], []
    for i, y in enumerate(strips):
        name = f"physical/strip-{i:02d}-alpha-deg"
        alpha_fns.append(f"""    <fcs_function name="{name}">
      <function>
        <sum>
          <property>rig/alpha-effective-deg</property>
          <product>
            <property>velocities/p-rad_sec</property>
            <value> {y / ft:.10f} </value>
            <quotient>
              <value>57.29577951308232</value>
              <max><property>physical/speed-fps</property><value>1e-9</value></max>
            </quotient>
          </product>
        </sum>
      </function>
    </fcs_function>""")
        in_bank = STRIP_INNER_M - 1e-9 <= abs(y) <= STRIP_INNER_M + STRIP_SPAN_M + 1e-9
        lift = [
            f"""            <table>
              <independentVar lookup="row">{name}</independentVar>
              <tableData>
{off_rows}
              </tableData>
            </table>"""
        ]
        if in_bank:
            state = (
                "<property>fcs/plasma-state</property>"
                if y < 0
                else "<product><value>-1</value><property>fcs/plasma-state</property></product>"
            )
            lift.append(f"""            <product>
              <value> {calibration:.6f} </value>
              <property>plasma/authority</property>
              <property>{INCREMENT_SCALE}</property>
              <max>{state}<value>0</value></max>
              <table>
                <independentVar lookup="row">{name}</independentVar>
                <tableData>
{dcz_rows}
                </tableData>
              </table>
            </product>""")
        body = (
            lift[0]
            if len(lift) == 1
            else "          <sum>\n" + "\n".join(lift) + "\n          </sum>"
        )
        terms.append(f"""        <product>
          <value> {y / ft:.10f} </value>
{body}
        </product>""")
    n_strips = len(strips)
    return PHYSICAL_TEMPLATE.format(
        n=n_strips,
        width=STRIP_WIDTH_M,
        width_ft=STRIP_WIDTH_M / ft,
        chord_ft=CHORD_M / ft,
        calibration=calibration,
        nm_per_lbfft=KGM2_PER_SLUGFT2,
        alpha_fns="\n".join(alpha_fns),
        terms="\n".join(terms),
        inner=STRIP_INNER_M,
        outer=STRIP_INNER_M + STRIP_SPAN_M,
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
  The max() in each strip's p y / U keeps the division finite should the speed ever be 0 on a
  reset pass; at any real speed it is the speed itself.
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


TEMPLATE = """<?xml version="1.0"?>
<!--
  plasma_wing: the NACA 0015 wing of Wei, Niu, Chen & Huang, "Airfoil Roll Control by Bang-Bang
  Optimal Control Method with Plasma Actuators" (arXiv 1204.2491), on a roll rig.

  GENERATED by tools/build_aircraft.py - edit that script, not this file. Every table below is a
  reconstruction: the paper's C_z and C_lp figures are lost, only the facts in its text survive.

  Units: SI in the metrics and mass balance; JSBSim converts. Tables are indexed by
  rig/alpha-effective-deg (Systems/roll_rig.xml): in wind-axis roll (the default, the paper's
  assumption q = r = 0, theta = psi = 0, alpha fixed) the body x-axis lies along the freestream and
  this is the case's rig/alpha-deg, constant while rolling; in body-axis roll it is the wing's
  actual angle of attack, which trades into sideslip as it rolls.
-->
<fdm_config name="{aircraft}" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>plasma-fcs</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>NACA 0015 wing, 3 m span, 0.3 m chord, rolled by two banks of DBD plasma
      actuators, on a roll rig (translation frozen, non-rotating planet).</description>
    <reference refID="arXiv:1204.2491" author="Q. Wei, Z. Niu, B. Chen, X. Huang"
               title="Airfoil Roll Control by Bang-Bang Optimal Control Method with Plasma Actuators"
               date="2012"/>
    <reference refID="SAND80-2114" author="R. E. Sheldahl, P. C. Klimas"
               title="Aerodynamic Characteristics of Seven Symmetrical Airfoil Sections Through
                      180-Degree Angle of Attack" date="1981"/>
  </fileheader>

  <!-- The rig does not turn with the Earth: without this, phi drifts about 0.25 deg/min. -->
  <planet name="non-rotating WGS84 Earth (roll rig)">
    <rotation_rate unit="RAD/SEC">0</rotation_rate>
  </planet>

  <metrics>
    <!-- {area:.2f} m^2, {span:.2f} m, {chord:.2f} m, in feet with the exact factor (JSBSim's own M
         factor is rounded to 8 digits). -->
    <wingarea unit="FT2"> {area_ft2:.10f} </wingarea>
    <wingspan unit="FT"> {span_ft:.10f} </wingspan>
    <chord unit="FT"> {chord_ft:.10f} </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <!-- Aerodynamic reference point at the CG: the wing's forces make no moment about it. -->
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <!-- Uniform thin slab, 5.4 kg over 3 m x 0.3 m: Ixx = m b^2/12 = 4.05 kg m^2 (the paper's value),
       Iyy = m c^2/12, Izz = Ixx + Iyy. Symmetric about the x-z plane: no products of inertia. -->
  <mass_balance>
    <!-- Given in slug ft^2 and lbm with exact factors: JSBSim's own KG*M2 factor is rounded
         (4.05 kg m^2 would load as 4.04964). {ixx:.4f} / {iyy:.4f} / {izz:.4f} kg m^2, {mass:.2f} kg. -->
    <ixx unit="SLUG*FT2"> {ixx_e:.10f} </ixx>
    <iyy unit="SLUG*FT2"> {iyy_e:.10f} </iyy>
    <izz unit="SLUG*FT2"> {izz_e:.10f} </izz>
    <ixy unit="SLUG*FT2"> 0 </ixy>
    <ixz unit="SLUG*FT2"> 0 </ixz>
    <iyz unit="SLUG*FT2"> 0 </iyz>
    <emptywt unit="LBS"> {mass_e:.10f} </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <!-- A wing on a rig: no contact with the ground. -->
  <ground_reactions/>

  <!-- No propulsion: a null engine (zero power, engine/plasma_fcs_null.xml), only so that
       JSBSim's linearisation, which dereferences engine 0, can be used on this model. -->
  <propulsion>
    <engine file="plasma_fcs_null">
      <feed> 0 </feed>
      <thruster file="plasma_fcs_direct">
        <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
        <orient unit="DEG"> <pitch> 0 </pitch> <roll> 0 </roll> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>

  <system file="{systems}roll_rig"/>
  <!-- The law before the actuator: the actuator must see the command of the same frame. -->
  <system file="{systems}bang_bang_law"/>
  <system file="{systems}compensated_law"/>
  <system file="{systems}plasma_actuator"/>
  <!-- After the actuator: the strips need this frame's plasma state. -->
  <system file="physical_roll"/>
  <!-- Last: the sensors read the state this frame ends with (Systems/sensors.xml). -->
  <system file="{systems}sensors"/>

  <aerodynamics>

{cmu_block}

    <!--
      C_z(alpha), plasma off and on: force coefficient F_z / (qbar S) of the paper's wind-tunnel
      model (0.9 m x 0.3 m, aspect ratio 3) at 15 m/s, used here as the lift coefficient.

      Reconstruction. Each table is attached linear lift blended into a post-stall branch by a
      separation sigmoid of width {width:.1f} deg:
          C_z = s(alpha) * a * alpha + (1 - s(alpha)) * A * sin(2 alpha),
          s = 1 / (1 + exp((|alpha| - alpha_c) / {width:.1f} deg)),
      odd in alpha by construction. A = {amp:.4f} is the least-squares fit of A sin(2 alpha) to the
      measured NACA 0015 section data from 30 to 150 deg (Sheldahl & Klimas, Re 1e6). The other
      constants are solved so that the tables hold every fact the paper states:
        * C_z(12 deg) = 0.705 plasma off, 0.73 plasma on (+3.56 %);
        * near-linear below stall: a = {slope:.4f} /rad, the Helmbold slope of an aspect-ratio-3
          wing with the section slope a0 = 6.3 /rad is {a_ar3:.3f} /rad;
        * baseline stall (maximum C_z) at 17 deg: the 2-D section stalls at 12-13 deg (Re 3.6e5-1e6)
          and the AR-3 model sees an induced angle of about 4 deg there (alpha_c = {centre_off:.4f} deg);
        * plasma stall 3 deg later, at {stall_on:.0f} deg (alpha_c = {centre_on:.4f} deg), and plasma
          raises the attached slope by {gain_pct:.3f} % - the only low-alpha fact, the 12-deg point;
        * the increment C_z,on - C_z,off is largest at {dcz_peak_deg:.0f} deg (paper: large near 20 deg).
{wing_note}
    -->
    <function name="aero/coefficient/Cz-off">
      <description>C_z plasma off (reconstructed, see above)</description>
      <table>
        <independentVar lookup="row">rig/alpha-effective-deg</independentVar>
        <tableData>
{cz_off}
        </tableData>
      </table>
    </function>

    <function name="aero/coefficient/Cz-on">
      <description>C_z with a plasma bank on (reconstructed, see above)</description>
      <table>
        <independentVar lookup="row">rig/alpha-effective-deg</independentVar>
        <tableData>
{cz_on}
        </tableData>
      </table>
    </function>

    <!--
      C_lp(alpha): plasma roll-moment coefficient L_p / (qbar S b) with the LEFT bank on (right wing
      down, positive body roll). The right bank gives -C_lp. Both banks on is not used.

      Derived from the lift increment by strip theory: the left bank raises the lift of its own strip,
      C_lp = k * (C_z,on - C_z,off),  k = S_strip * y_strip / (S b).
      Assumed geometry: each bank spans {strip_span:.2f} m ("evenly covering the left and right wings")
      centred on its semi-span, y = {strip_inner:.3f}..{strip_outer:.3f} m, arm {strip_arm:.3f} m, area
      {strip_area:.3f} m^2:  k = {strip_area:.3f} * {strip_arm:.3f} / ({area:.1f} * {span:.1f}) = {strip_k:.5f}.
      Strip theory at 12 deg: C_lp = {strip_k:.5f} * {dcz12:.4f} = {clp_strip12:.6f}, M = {moment_strip12:.3f} N m.

      CALIBRATION TO R1. The paper's nominal case (0 -> 10 deg at 12 deg in about 1.5 s, no damping)
      needs M = 4 dphi Ix / T*^2 = {moment_r1:.4f} N m, C_lp(12 deg) = {clp_r1:.6f} with
      qbar S b = {qbar:.1f} * {area:.1f} * {span:.1f} N m. The table below is the strip-theory value times
      the calibration factor {calibration:.4f}. The paper gives no way to tell which of its unstated
      choices (strip position, reference area of the tunnel C_z, conversion to the simulation wing)
      accounts for the factor; it is kept visible here and in the report.
      At 20 deg: C_lp = {clp20:.5f}, M = {moment20:.2f} N m.
    -->
    <function name="aero/coefficient/Clp-plasma">
      <description>C_lp(alpha), left bank on, calibrated (factor {calibration:.4f} over strip theory)</description>
      <table>
        <independentVar lookup="row">rig/alpha-effective-deg</independentVar>
        <tableData>
{clp}
        </tableData>
      </table>
    </function>

    <!-- The same table at the case's angle of attack (rig/alpha-deg): the NOMINAL moment that the
         laws assume. Identical to the one above in wind-axis roll; in body-axis roll the wing's
         angle of attack changes as it rolls, and the laws do not know it. -->
    <function name="aero/coefficient/Clp-nominal">
      <description>C_lp at the case's angle of attack, for the laws</description>
      <table>
        <independentVar lookup="row">rig/alpha-deg</independentVar>
        <tableData>
{clp}
        </tableData>
      </table>
    </function>

    <!-- Constants of the reconstruction, readable by the report. -->
    <function name="aero/plasma/strip-theory-k">
      <value> {strip_k:.6f} </value>
    </function>
    <function name="aero/plasma/calibration-factor">
      <value> {calibration:.6f} </value>
    </function>

    <!-- Paper dynamics: the plasma moment is the only roll moment (no aerodynamic roll damping).
         fcs/plasma-state is -1 (right bank on), 0 (off) or +1 (left bank on); plasma/authority
         scales the moment (Monte Carlo scale, sinusoidal variation), aero/plasma/increment-scale
         is the C_mu scaling g with airspeed (above; 1 at 15 m/s). Computed in N m, the unit of
         the histories and CSV outputs, and handed to JSBSim in lbf ft. -->
    <function name="aero/moment/roll-plasma-Nm">
      <description>Paper dynamics roll moment, N m: qbar S b C_lp(alpha) state authority g</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/coefficient/Clp-plasma</property>
        <property>fcs/plasma-state</property>
        <property>plasma/authority</property>
        <property>aero/plasma/increment-scale</property>
        <value> {nm_per_lbfft:.17g} </value>
      </product>
    </function>

    <!-- The roll moment of the dynamics in use: rig/dynamics 0 = paper (above), 1 = physical
         (strip theory with roll damping, Systems/physical_roll.xml). -->
    <function name="aero/moment/roll-Nm">
      <description>Roll moment of the selected dynamics, N m</description>
      <ifthen>
        <ge><property>rig/dynamics</property><value>0.5</value></ge>
        <property>physical/roll-moment-Nm</property>
        <property>aero/moment/roll-plasma-Nm</property>
      </ifthen>
    </function>

    <axis name="LIFT">
      <!-- Each bank raises the lift of its own strip ({strip_fraction:.2f} of the wing area). -->
      <function name="aero/force/lift">
        <description>Lift: qbar S (C_z,off + strip fraction |state| g (C_z,on - C_z,off))</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/Cz-off</property>
            <product>
              <value> {strip_fraction:.4f} </value>
              <abs><property>fcs/plasma-state</property></abs>
              <property>aero/plasma/increment-scale</property>
              <difference>
                <property>aero/coefficient/Cz-on</property>
                <property>aero/coefficient/Cz-off</property>
              </difference>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Section cd (Sheldahl & Klimas, Re 1e6) plus the attached-flow induced drag of the wing,
           C_z^2 / (pi 0.9 A), A = {aspect:g}. The paper gives no drag data; plasma on is assumed not
           to change drag. Drag does not act on the rig (translation is frozen). -->
      <function name="aero/force/drag">
        <description>Drag: qbar S C_D(alpha)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">rig/alpha-effective-deg</independentVar>
            <tableData>
{cd}
            </tableData>
          </table>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/roll">
        <description>Roll moment, lbf ft</description>
        <quotient>
          <property>aero/moment/roll-Nm</property>
          <value> {nm_per_lbfft:.17g} </value>
        </quotient>
      </function>
    </axis>

  </aerodynamics>

</fdm_config>
"""


AR3_NOTE = """      Tunnel model vs simulation wing: the 3 m x 0.3 m simulation wing has aspect ratio 10, for
      which the same Helmbold formula gives {a_ar10:.2f} /rad. The paper says it converted the
      coefficients "taking geometry difference into account" without saying how. This model keeps
      the measured (AR-3) coefficients unchanged for the simulation wing - the reading under which
      the paper's quoted 0.705 / 0.73 are the simulation's own values - and says so (the AR-10
      reading is the second aircraft, plasma_wing_ar10)."""

AR10_NOTE = """      THE AR-10 READING (aircraft plasma_wing_ar10; the paper-faithful one is plasma_wing).
      Tunnel model vs simulation wing: the tables above describe the AR-3 tunnel model. The 3 m x
      0.3 m simulation wing has aspect ratio 10, for which Helmbold's formula with the section slope
      6.3 /rad gives {a_ar10:.4f} /rad (DATCOM and lifting line agree within a few per cent). This
      file converts the tunnel data to that wing: the attached slope is multiplied by
      F = {a_ar10:.4f} / {slope:.4f} = {factor:.4f}, the plasma's relative slope gain (+{gain_pct:.3f} %)
      and both separation sigmoids are kept, so wherever the flow is attached the plasma increment
      is F times the tunnel's as well: C_z,off = {slope_wing:.4f} alpha, and at 12 deg
      C_z = {cz12_off:.4f} off, {cz12_on:.4f} on. ASSUMPTION: the stall angles stay the tunnel's
      (maximum C_z at {stall_off_wing:.0f} deg off, {stall_on_wing:.0f} deg on), so C_z,max = {czmax_wing:.3f}; a wing of
      smaller induced angle would stall earlier and lower (the section reaches 1.10 at 12 deg), which
      this reading does not model - it changes the slope, and with it the roll damping, only.
      The C_lp table below is recalibrated to R1 on these increments (factor {calibration:.4f} over strip
      theory instead of the tunnel reading's), so both readings fly the paper's nominal case in
      1.5 s and differ in roll damping."""


if __name__ == "__main__":
    main("ar3")
    main("ar10")
