"""The UAV's JSBSim aircraft file, and the set of files `build_xml` writes for one build.

`build_xml` turns the derivatives document (``tools/data/plasma_uav_derivatives.json``, written
by ``uav_vlm.run_vlm``) and the committed rig aircraft into the four files of
``aircraft/plasma_uav/`` or ``aircraft/plasma_uav_tailless/``. This module owns the aircraft
file: its template with the provenance of every derivative, and the derivative sums of its
forces and moments (`derivative_sum_xml`). Its systems and initial condition are written by
``uav_systems.py``. The pieces the rig's file holds too (header, inertia, null engine, the rig's
laws and actuator, the wing's tables and lift, the C_mu scaling) come from ``aircraft_xml.py``,
so the wing is written as on the rig.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from aircraft_xml import (
    FT,
    INCREMENT_SCALE,
    N_PER_LBF,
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
from rig_wing import CMU_REFERENCE_SPEED_M_S, CMU_SATURATION_RATIO
from uav_design import (
    AREA_M2,
    CHORD_M,
    HTAIL,
    MOTOR_X_M,
    PARASITE_CD,
    PITCH_SPEED_M_S,
    SPAN_M,
    STATIC_THRUST_N,
    VTAIL,
    rig_constant,
    rig_tables,
)
from uav_systems import controls_system, initial_condition, strips_system

#: What the UAV's wing tables are looked up by: the aerodynamic angle of attack (the rig's are
#: looked up by rig/alpha-effective-deg).
ALPHA = "aero/alpha-deg"
DESCRIPTION = """The plasma-rolled NACA 0015 wing (3 m x 0.3 m) on a 6.6 kg UAV with boom, tails,
      elevator, rudder and a tractor motor; no ailerons."""
AVL_REFERENCE = """<reference refID="AVL" author="M. Drela, H. Youngren" title="AVL, Athena Vortex Lattice"
               date="2022"/>"""


def derivative_sum_xml(terms: Sequence[tuple[str, str | None]], indent: str = " " * 10) -> str:
    """A linear coefficient as a ``<sum>``: each derivative times its variable.

    Parameters
    ----------
    terms : sequence of (str, str or None)
        The derivative as it is to be written (per rad, or per non-dimensional rate) and the
        property it multiplies (rad, or a non-dimensional rate); ``None`` for a constant term.
    indent : str
        Indentation of ``<sum>``.

    Returns
    -------
    str
        The ``<sum>`` element, dimensionless.

    Examples
    --------
    >>> print(derivative_sum_xml([("0.01", None), ("-0.5", "aero/alpha-rad")], ""))
    <sum>
      <value> 0.01 </value>
      <product><value> -0.5 </value><property>aero/alpha-rad</property></product>
    </sum>
    """
    return "\n".join(
        [
            f"{indent}<sum>",
            *(
                f"{indent}  <value> {value} </value>"
                if prop is None
                else f"{indent}  <product><value> {value} </value><property>{prop}</property>"
                "</product>"
                for value, prop in terms
            ),
            f"{indent}</sum>",
        ]
    )


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def build_xml(data: dict, tail: str = "full") -> dict[str, str]:
    """The UAV's JSBSim files from the derivatives document.

    Parameters
    ----------
    data : dict
        The derivatives document (``tools/data/plasma_uav_derivatives.json``): stability-axis
        derivatives per rad and per non-dimensional rate, masses in kg, lengths in m.
    tail : str
        ``full`` (``plasma_uav``) or ``none`` (``plasma_uav_tailless``: the lateral-directional
        derivatives of the wing alone).

    Returns
    -------
    dict of str to str
        Text of each file by its path relative to the repository root.
    """
    name = "plasma_uav" if tail == "full" else "plasma_uav_tailless"
    mass = data["mass"]
    avl_full, avl_wing = data["avl"]["full"], data["avl"]["wing"]
    lateral = avl_full if tail == "full" else avl_wing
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
        for k, r in rows.items()
    )
    notes = "\n".join(f"      * {k}: {v}" for k, v in explained.items())
    notes = "\n".join(_wrap(notes, 96, "        "))
    comp_lines = "\n".join(
        f"         {c['name']:34s} {c['mass_kg']:5.2f} kg at x = {c['x_m']:+.3f} m, z = "
        f"{c['z_m']:+.3f} m"
        for c in data["components"]
    )
    fields = dict(
        name=name,
        alpha_v=alpha_v,
        design_cl=data["provenance"]["design_cl"],
        htail_area=HTAIL["span_m"] * HTAIL["chord_m"],
        htail_arm=HTAIL["x_le_m"] + HTAIL["chord_m"] / 4 - x_cg,
        vtail_area=VTAIL["height_m"] * (VTAIL["chord_root_m"] + VTAIL["chord_tip_m"]) / 2,
        vtail_arm=VTAIL["x_le_root_m"] + VTAIL["chord_root_m"] / 4 - x_cg,
        x_cg=x_cg,
        z_cg=z_cg,
        motor_x=MOTOR_X_M,
        x_cg_pc=100 * x_cg / CHORD_M,
        a_CLa_wing=_fmt(avl_wing["CLa"]),
        a_Clp_wing=_fmt(avl_wing["Clp"]),
        ixx=mass["ixx_kg_m2"],
        iyy=mass["iyy_kg_m2"],
        izz=mass["izz_kg_m2"],
        ixz=mass["ixz_kg_m2"],
        mass=mass["mass_kg"],
        components=comp_lines,
        thrust_lbf=STATIC_THRUST_N / N_PER_LBF,
        thrust_n=STATIC_THRUST_N,
        pitch_speed=PITCH_SPEED_M_S,
        pitch_speed_fps=PITCH_SPEED_M_S / FT,
        tail_cla=_fmt(tail_cla),
        tail_clp=_fmt(tail_clp),
        cm0=_fmt(cm0),
        cross=cross,
        notes=notes,
        pyavl=data["provenance"]["avl"],
        asb=data["provenance"]["aerosandbox"],
        lat_source="the full configuration"
        if tail == "full"
        else "the WING ALONE (the tail's lateral-directional contribution removed, build option tail = none)",
        **{f"a_{k}": v for k, v in d.items()},
        **{f"l_{k}": v for k, v in d_lat.items()},
    )
    files = {
        f"aircraft/{name}/{name}.xml": UAV_TEMPLATE.format(**fields, **_elements(fields)),
        f"aircraft/{name}/Systems/wing_strips.xml": strips_system(tail),
        f"aircraft/{name}/Systems/uav_controls.xml": controls_system(),
        f"aircraft/{name}/uav_level_15.xml": initial_condition(alpha_d),
    }
    return files


def _elements(f: dict) -> dict[str, str]:
    """The aircraft file's elements that helpers write, by template field (``f``: the fields)."""
    tables = rig_tables()

    def rows(key: str, fmt: str = "{:.6f}") -> str:
        return table_rows(*tables[key].T, fmt)

    strip_fraction = 0.25  # each bank covers 0.75 m of the 3 m span, as on the rig
    calibration = rig_constant("aero/plasma/calibration-factor")
    beta, pb2v, rb2v, qc2v = "aero/beta-rad", "uav/pb2v", "uav/rb2v", "uav/qc2v"
    rudder, elevator, alpha_rad = "fcs/rudder-pos-rad", "fcs/elevator-pos-rad", "aero/alpha-rad"
    lift = plasma_lift_sum_xml(
        [
            f"<value> {strip_fraction:g} </value>",
            f"<property>{INCREMENT_SCALE}</property>",
            "<abs><property>fcs/plasma-state</property></abs>",
        ]
    )
    i = " " * 10
    drag = "\n".join(
        [
            f"{i}<sum>",
            f"{i}  <value> {PARASITE_CD:g} </value>",
            table_xml(ALPHA, rows("drag"), i + "  "),
            f"{i}</sum>",
        ]
    )
    return dict(
        head=fdm_config_head(f["name"], "2026-12-15", DESCRIPTION, AVL_REFERENCE),
        wing_reference=wing_reference_xml(AREA_M2, SPAN_M, CHORD_M),
        inertia=inertia_xml(f["ixx"], f["iyy"], f["izz"], f["mass"]),
        propulsion=null_propulsion_xml(f"{MOTOR_X_M:.3f}"),
        laws_and_actuator=law_and_actuator_systems_xml("../plasma_wing/Systems/"),
        cmu_block=cmu_scaling_xml(CMU_REFERENCE_SPEED_M_S, CMU_SATURATION_RATIO),
        cz_off_function=table_function_xml(
            "aero/coefficient/Cz-off",
            "C_z plasma off (the rig's table)",
            ALPHA,
            rows("aero/coefficient/Cz-off"),
        ),
        cz_on_function=table_function_xml(
            "aero/coefficient/Cz-on",
            "C_z with a plasma bank on (the rig's table)",
            ALPHA,
            rows("aero/coefficient/Cz-on"),
        ),
        clp_function=table_function_xml(
            "aero/coefficient/Clp-nominal",
            f"C_lp at the trim alpha, for the laws (calibration {calibration:.4f} as on the rig)",
            "uav/alpha-trim-deg",
            rows("aero/coefficient/Clp-plasma", "{:.7f}"),
        ),
        lift_wing=qbar_product_xml(
            "aero/force/lift-wing",
            "Wing lift as on the rig: qbar S (C_z,off + "
            f"{strip_fraction:g} g |state| (C_z,on - C_z,off))",
            [],
            lift,
        ),
        lift_tail=qbar_product_xml(
            "aero/force/lift-tail",
            "Tail lift: qbar S (dC_L_alpha,tail alpha + C_L_q qc/2V + C_L_de de)",
            [],
            derivative_sum_xml(
                [(f["tail_cla"], alpha_rad), (f["a_CLq"], qc2v), (f["a_CLde"], elevator)]
            ),
        ),
        drag=qbar_product_xml(
            "aero/force/drag",
            f"Drag: qbar S (the rig's C_D(alpha) + {PARASITE_CD:g} for the tails, boom and pod)",
            [],
            drag,
        ),
        side=qbar_product_xml(
            "aero/force/side",
            "Side force: qbar S (C_Y_beta beta + C_Y_p pb/2V + C_Y_r rb/2V + C_Y_dr dr)",
            [],
            derivative_sum_xml(
                [(f["l_CYb"], beta), (f["l_CYp"], pb2v), (f["l_CYr"], rb2v), (f["a_CYdr"], rudder)]
            ),
        ),
        roll_wing=lbf_ft_function_xml(
            "aero/moment/roll-wing",
            "The wing's strips (damping and plasma, as on the rig's physical dynamics), lbf ft",
            "physical/roll-moment-Nm",
        ),
        roll_config=qbar_product_xml(
            "aero/moment/roll-config",
            "qbar S b (C_l_beta beta + dC_l_p,tail pb/2V + C_l_r rb/2V + C_l_dr dr)",
            ["metrics/bw-ft"],
            derivative_sum_xml(
                [
                    (f["l_Clb"], beta),
                    (f["tail_clp"], pb2v),
                    (f["l_Clr"], rb2v),
                    (f["a_Cldr"], rudder),
                ]
            ),
        ),
        pitch=qbar_product_xml(
            "aero/moment/pitch",
            "qbar S c (C_m0 + C_m_alpha alpha + C_m_q qc/2V + C_m_de de)",
            ["metrics/cbarw-ft"],
            derivative_sum_xml(
                [
                    (f["cm0"], None),
                    (f["a_Cma"], alpha_rad),
                    (f["a_Cmq"], qc2v),
                    (f["a_Cmde"], elevator),
                ]
            ),
        ),
        yaw=qbar_product_xml(
            "aero/moment/yaw",
            "qbar S b (C_n_beta beta + C_n_p pb/2V + C_n_r rb/2V + C_n_dr dr)",
            ["metrics/bw-ft"],
            derivative_sum_xml(
                [(f["l_Cnb"], beta), (f["l_Cnp"], pb2v), (f["l_Cnr"], rb2v), (f["a_Cndr"], rudder)]
            ),
        ),
    )


def _wrap(text: str, width: int, indent: str) -> list[str]:
    """Word-wrap each line of ``text`` to ``width`` characters, continuing with ``indent``."""
    out = []
    for paragraph in text.split("\n"):
        line = ""
        lead = paragraph[: len(paragraph) - len(paragraph.lstrip())]
        for word in paragraph.split():
            if len(lead + line + " " + word) > width:
                out.append(lead + line.strip())
                lead = indent
                line = ""
            line += " " + word
        out.append(lead + line.strip())
    return out


# The provenance lines name the scripts one runs (tools/build_uav.py, components() and
# build_aircraft.cmu_scaling_xml among them), not the modules that hold the code now: the
# generated files are to stay byte-identical through the split of the generators.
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
{head}

  <metrics>
{wing_reference}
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
{inertia}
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
{propulsion}

  <!-- The inner loops of the gust study (hand-written, off unless autopilot/enabled): pitch
       and airspeed holds, turn coordinator; before the controls, which read their commands. -->
  <system file="../plasma_uav/Systems/uav_autopilot"/>
  <system file="uav_controls"/>
  <!-- The rig's laws and actuator, shared (not copied): the laws before the actuator (the
       actuator reads compensated/enabled). -->
{laws_and_actuator}
  <system file="wing_strips"/>

  <aerodynamics>

{cmu_block}

    <!-- The wing's tables, as on the rig (aircraft/plasma_wing/plasma_wing.xml says how they are
         rebuilt from the paper), indexed by the aerodynamic angle of attack. -->
{cz_off_function}

{cz_on_function}

    <!-- The rig's C_lp(alpha) at the trim angle of attack: the nominal plasma moment the XML law
         assumes (law/authority-rad_sec2). The moment that acts comes from the strips. -->
{clp_function}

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
{lift_wing}
{lift_tail}
    </axis>

    <axis name="DRAG">
{drag}
    </axis>

    <axis name="SIDE">
{side}
    </axis>

    <axis name="ROLL" frame="STABILITY">
{roll_wing}
{roll_config}
    </axis>

    <axis name="PITCH" frame="STABILITY">
{pitch}
    </axis>

    <axis name="YAW" frame="STABILITY">
{yaw}
    </axis>

  </aerodynamics>

</fdm_config>
"""
