"""The roll rig's JSBSim files: ``<name>.xml`` (either reading) and its strip dynamics.

`plasma_fcs.vehicles.airframe_rig` derives the tables from an airframe description and hands
them here. This module owns what only the rig's files say: their templates with the provenance
of every number, and the two readings' notes of the paper's tunnel data (AR-3 tunnel
coefficients, AR-10 conversion); its strip dynamics, ``Systems/physical_roll.xml``, which the
UAV's ``wing_strips.xml`` re-points at free flight, are `plasma_fcs.vehicles.airframe_strips_xml`'s. The pieces the UAV's file shares come from
`plasma_fcs.vehicles.airframe_xml`. The provenance lines name ``tools/build_aircraft.py``, the
script that wrote these files first and still writes them (through this module): the committed
files stay byte-identical.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from plasma_fcs.vehicles.airframe_strips_xml import RigGeometry, physical_system
from plasma_fcs.vehicles.airframe_xml import (
    INCREMENT_SCALE,
    NM_PER_LBFFT,
    cmu_scaling_xml,
    fdm_config_head,
    inertia_xml,
    law_and_actuator_systems_xml,
    lbf_ft_function_xml,
    null_propulsion_xml,
    plasma_lift_sum_xml,
    qbar_product_xml,
    table_function_xml,
    table_rows,
    table_xml,
    wing_reference_xml,
)
from plasma_fcs.vehicles.paper_tunnel import (
    CMU_SATURATION_RATIO,
    STALL_WIDTH_DEG,
)

__all__ = [
    "AR10_NOTE",
    "AR3_NOTE",
    "FILE_NOTE",
    "PAPER_CZ_NOTE",
    "physical_system",
    "RigGeometry",
    "wing_xml",
]

#: What the rig's tables are looked up by: the case's angle of attack in wind-axis roll, the
#: wing's own in body-axis roll (Systems/roll_rig.xml).
RIG_ALPHA = "rig/alpha-effective-deg"
SECTION_REFERENCE = """<reference refID="SAND80-2114" author="R. E. Sheldahl, P. C. Klimas"
               title="Aerodynamic Characteristics of Seven Symmetrical Airfoil Sections Through
                      180-Degree Angle of Attack" date="1981"/>"""


def wing_xml(
    geo: RigGeometry,
    systems: str,
    wing_note: str,
    alpha: np.ndarray,
    cz_off: np.ndarray,
    cz_on: np.ndarray,
    cd: np.ndarray,
    clp: np.ndarray,
    aspect: float,
    facts: Mapping[str, float],
) -> str:
    """The rig aircraft file ``<aircraft>.xml`` of one reading of the tunnel data.

    Parameters
    ----------
    geo : RigGeometry
        The description's numbers.
    systems : str
        Path of the hand-written systems' folder from this aircraft's, ending in ``/`` (``""``:
        its own ``Systems/``).
    wing_note : str
        The reading's note (the paper's AR-3 or AR-10 reading, or a section file's), with its
        numbers already in.
    alpha : numpy.ndarray
        The tables' breakpoints, deg.
    cz_off, cz_on, cd, clp : numpy.ndarray
        C_z plasma off and on, C_D, and the calibrated C_lp (left bank on) at ``alpha``,
        dimensionless.
    aspect : float
        Aspect ratio of the induced drag in ``cd``.
    facts : mapping of str to float
        The reconstruction's numbers that the comments quote (``build_aircraft.main``).

    Returns
    -------
    str
        The file's text.
    """
    calibration = facts["calibration"]
    strip_fraction = geo.strip_area_m2 / geo.area_m2
    inner, outer = geo.banks[0]
    lift = plasma_lift_sum_xml(
        [
            f"<value> {strip_fraction:.4f} </value>",
            "<abs><property>fcs/plasma-state</property></abs>",
            f"<property>{INCREMENT_SCALE}</property>",
        ]
    )
    roll_plasma = qbar_product_xml(
        "aero/moment/roll-plasma-Nm",
        "Paper dynamics roll moment, N m: qbar S b C_lp(alpha) state authority g",
        [
            "metrics/bw-ft",
            "aero/coefficient/Clp-plasma",
            "fcs/plasma-state",
            "plasma/authority",
            INCREMENT_SCALE,
        ],
        f"        <value> {NM_PER_LBFFT:.17g} </value>",
        indent="    ",
    )
    return TEMPLATE.format(
        systems=systems,
        aspect=aspect,
        wing_note=wing_note,
        title=geo.title,
        mass_note=geo.mass_note,
        target=geo.calibration_target_deg,
        cal_alpha=geo.calibration_alpha_deg,
        cal_time=geo.calibration_time_s,
        head=fdm_config_head(geo.name, geo.created, geo.description, SECTION_REFERENCE),
        wing_reference=geo.planform_note() + wing_reference_xml(geo.area_m2, geo.span_m, geo.mac_m),
        inertia=inertia_xml(geo.ixx_kg_m2, geo.iyy_kg_m2, geo.izz_kg_m2, geo.mass_kg),
        propulsion=null_propulsion_xml(),
        laws_and_actuator=law_and_actuator_systems_xml(systems),
        ixx=geo.ixx_kg_m2,
        iyy=geo.iyy_kg_m2,
        izz=geo.izz_kg_m2,
        mass=geo.mass_kg,
        span=geo.span_m,
        chord=geo.chord_m,
        area=geo.area_m2,
        strip_span=outer - inner,
        strip_inner=inner,
        strip_outer=outer,
        strip_arm=(inner + outer) / 2,
        strip_area=geo.strip_area_m2,
        strip_k=geo.strip_k,
        width=STALL_WIDTH_DEG,
        strip_fraction=strip_fraction,
        qbar=geo.qbar_pa,
        cmu_block=cmu_scaling_xml(geo.reference_airspeed_m_s, CMU_SATURATION_RATIO),
        cz_off_function=table_function_xml(
            "aero/coefficient/Cz-off",
            "C_z plasma off (reconstructed, see above)",
            RIG_ALPHA,
            table_rows(alpha, cz_off),
        ),
        cz_on_function=table_function_xml(
            "aero/coefficient/Cz-on",
            "C_z with a plasma bank on (reconstructed, see above)",
            RIG_ALPHA,
            table_rows(alpha, cz_on),
        ),
        clp_function=table_function_xml(
            "aero/coefficient/Clp-plasma",
            f"C_lp(alpha), left bank on, calibrated (factor {calibration:.4f} over strip theory)",
            RIG_ALPHA,
            table_rows(alpha, clp, "{:.7f}"),
        ),
        clp_nominal_function=table_function_xml(
            "aero/coefficient/Clp-nominal",
            "C_lp at the case's angle of attack, for the laws",
            "rig/alpha-deg",
            table_rows(alpha, clp, "{:.7f}"),
        ),
        roll_plasma=roll_plasma,
        lift=qbar_product_xml(
            "aero/force/lift",
            "Lift: qbar S (C_z,off + strip fraction |state| g (C_z,on - C_z,off))",
            [],
            lift,
        ),
        drag=qbar_product_xml(
            "aero/force/drag",
            "Drag: qbar S C_D(alpha)",
            [],
            table_xml(RIG_ALPHA, table_rows(alpha, cd), " " * 10),
        ),
        roll=lbf_ft_function_xml("aero/moment/roll", "Roll moment, lbf ft", "aero/moment/roll-Nm"),
        **facts,
    )


TEMPLATE = """<?xml version="1.0"?>
<!--
  {title}: the NACA 0015 wing of Wei, Niu, Chen & Huang, "Airfoil Roll Control by Bang-Bang
  Optimal Control Method with Plasma Actuators" (arXiv 1204.2491), on a roll rig.

  GENERATED by tools/build_aircraft.py - edit that script, not this file. Every table below is a
  reconstruction: the paper's C_z and C_lp figures are lost, only the facts in its text survive.

  Units: SI in the metrics and mass balance; JSBSim converts. Tables are indexed by
  rig/alpha-effective-deg (Systems/roll_rig.xml): in wind-axis roll (the default, the paper's
  assumption q = r = 0, theta = psi = 0, alpha fixed) the body x-axis lies along the freestream and
  this is the case's rig/alpha-deg, constant while rolling; in body-axis roll it is the wing's
  actual angle of attack, which trades into sideslip as it rolls.
-->
{head}

  <!-- The rig does not turn with the Earth: without this, phi drifts about 0.25 deg/min. -->
  <planet name="non-rotating WGS84 Earth (roll rig)">
    <rotation_rate unit="RAD/SEC">0</rotation_rate>
  </planet>

  <metrics>
    <!-- {area:.2f} m^2, {span:.2f} m, {chord:.2f} m, in feet with the exact factor (JSBSim's own M
         factor is rounded to 8 digits). -->
{wing_reference}
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <!-- Aerodynamic reference point at the CG: the wing's forces make no moment about it. -->
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <!-- {mass_note} -->
  <mass_balance>
    <!-- Given in slug ft^2 and lbm with exact factors: JSBSim's own KG*M2 factor is rounded
         (4.05 kg m^2 would load as 4.04964). {ixx:.4f} / {iyy:.4f} / {izz:.4f} kg m^2, {mass:.2f} kg. -->
{inertia}
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <!-- A wing on a rig: no contact with the ground. -->
  <ground_reactions/>

  <!-- No propulsion: a null engine (zero power, engine/plasma_fcs_null.xml), only so that
       JSBSim's linearisation, which dereferences engine 0, can be used on this model. -->
{propulsion}

  <system file="{systems}roll_rig"/>
  <!-- The law before the actuator: the actuator must see the command of the same frame. -->
{laws_and_actuator}
  <!-- After the actuator: the strips need this frame's plasma state. -->
  <system file="physical_roll"/>
  <!-- Last: the sensors read the state this frame ends with (Systems/sensors.xml). -->
  <system file="{systems}sensors"/>

  <aerodynamics>

{cmu_block}

    <!--
{wing_note}
    -->
{cz_off_function}

{cz_on_function}

    <!--
      C_lp(alpha): plasma roll-moment coefficient L_p / (qbar S b) with the LEFT bank on (right wing
      down, positive body roll). The right bank gives -C_lp. Both banks on is not used.

      Derived from the lift increment by strip theory: the left bank raises the lift of its own strip,
      C_lp = k * (C_z,on - C_z,off),  k = S_strip * y_strip / (S b).
      Assumed geometry: each bank spans {strip_span:.2f} m ("evenly covering the left and right wings")
      centred on its semi-span, y = {strip_inner:.3f}..{strip_outer:.3f} m, arm {strip_arm:.3f} m, area
      {strip_area:.3f} m^2:  k = {strip_area:.3f} * {strip_arm:.3f} / ({area:.1f} * {span:.1f}) = {strip_k:.5f}.
      Strip theory at {cal_alpha:g} deg: C_lp = {strip_k:.5f} * {dcz12:.4f} = {clp_strip12:.6f}, M = {moment_strip12:.3f} N m.

      CALIBRATION TO R1. The paper's nominal case (0 -> {target:g} deg at {cal_alpha:g} deg in about {cal_time:g} s, no damping)
      needs M = 4 dphi Ix / T*^2 = {moment_r1:.4f} N m, C_lp({cal_alpha:g} deg) = {clp_r1:.6f} with
      qbar S b = {qbar:.1f} * {area:.1f} * {span:.1f} N m. The table below is the strip-theory value times
      the calibration factor {calibration:.4f}. The paper gives no way to tell which of its unstated
      choices (strip position, reference area of the tunnel C_z, conversion to the simulation wing)
      accounts for the factor; it is kept visible here and in the report.
      At 20 deg: C_lp = {clp20:.5f}, M = {moment20:.2f} N m.
    -->
{clp_function}

    <!-- The same table at the case's angle of attack (rig/alpha-deg): the NOMINAL moment that the
         laws assume. Identical to the one above in wind-axis roll; in body-axis roll the wing's
         angle of attack changes as it rolls, and the laws do not know it. -->
{clp_nominal_function}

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
{roll_plasma}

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
{lift}
    </axis>

    <axis name="DRAG">
      <!-- Section cd (Sheldahl & Klimas, Re 1e6) plus the attached-flow induced drag of the wing,
           C_z^2 / (pi 0.9 A), A = {aspect:g}. The paper gives no drag data; plasma on is assumed not
           to change drag. Drag does not act on the rig (translation is frozen). -->
{drag}
    </axis>

    <axis name="ROLL">
{roll}
    </axis>

  </aerodynamics>

</fdm_config>
"""


#: The C_z comment of the paper's tunnel section (its reconstruction), before the reading's note.
PAPER_CZ_NOTE = """      C_z(alpha), plasma off and on: force coefficient F_z / (qbar S) of the paper's wind-tunnel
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
"""

AR3_NOTE = """      Tunnel model vs simulation wing: the {span:g} m x {chord:g} m simulation wing has aspect ratio {aspect_wing:g}, for
      which the same Helmbold formula gives {a_ar10:.2f} /rad. The paper says it converted the
      coefficients "taking geometry difference into account" without saying how. This model keeps
      the measured (AR-3) coefficients unchanged for the simulation wing - the reading under which
      the paper's quoted 0.705 / 0.73 are the simulation's own values - and says so (the AR-10
      reading is the second aircraft, plasma_wing_ar10)."""

AR10_NOTE = """      THE AR-10 READING (aircraft plasma_wing_ar10; the paper-faithful one is plasma_wing).
      Tunnel model vs simulation wing: the tables above describe the AR-3 tunnel model. The {span:g} m x
      {chord:g} m simulation wing has aspect ratio {aspect_wing:g}, for which Helmbold's formula with the section slope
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

#: The C_z comment of a section-data file's wing (no reconstruction: the data, read onto the wing).
FILE_NOTE = """      C_z(alpha), plasma off and on: the wing's lift coefficient from the section data of
      {file} (Re {reynolds:.3g}; source: {source}),
      read "{reading}": {reading_text}
      Section slope a0 = {a0:.4f} /rad (least squares over the attached rows), wing slope
      a = {slope_wing:.4f} /rad (Helmbold {a_helmbold:.4f}, lifting line {a_lifting_line:.4f}); section stall
      {stall_section:.1f} deg, the wing's {stall_off_wing:.0f} deg off and {stall_on_wing:.0f} deg on, C_z,max = {czmax_wing:.3f}.
      Outside the data the tables hold the last value (a section starting at 0 deg is mirrored as
      symmetric). Drag: the plasma-off c_d plus C_z^2 / (pi e A), A = {aspect_wing:.4g}, e = {oswald_e:.4f}
      ({oswald_source}), where the flow is attached (fading out over 5 deg past the stall); plasma
      on is assumed not to change drag. Roll damping of this wing: strip theory -a/6 =
      {clp_damping_strip:.4f}, lifting line {clp_damping_lifting_line:.4f}."""
