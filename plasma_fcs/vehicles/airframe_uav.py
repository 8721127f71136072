"""A free-flying airframe description becomes its JSBSim files: the UAV and its tailless variant.

`uav_files` writes the four files of a free-flying airframe from its description: the wing's
tables at the wing's own aspect ratio (`plasma_fcs.vehicles.airframe_rig.wing_aero`, the same
derivation the rig's AR-10 reading uses), its strips re-pointed at free flight, the mass from the
description's components, and the whole configuration's stability derivatives from the
vortex-lattice document the description names (AVL as the source, AeroSandbox as the
cross-check: ``python tools/build_uav.py --vlm`` writes it, with the ``build`` extra). The
derivatives are non-dimensional, so a geometrically scaled copy of a description flies the same
document.

Axes: x aft from the wing's leading edge, y right, z up, metres; stability-axis derivatives per
rad and per non-dimensional rate (p b / 2V, q c / 2V, r b / 2V).
"""

from __future__ import annotations

import json
import math

import numpy as np

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.airframe import Airframe
from plasma_fcs.vehicles.airframe_estimates import estimate_derivatives
from plasma_fcs.vehicles.airframe_rig import geometry_of, wing_aero
from plasma_fcs.vehicles.airframe_rig_xml import FILE_NOTE
from plasma_fcs.vehicles.airframe_strips_xml import physical_system
from plasma_fcs.vehicles.airframe_uav_systems import (
    controls_system,
    initial_condition,
    strips_system,
)
from plasma_fcs.vehicles.airframe_uav_xml import UAV_TEMPLATE, derivative_sum_xml, wrap
from plasma_fcs.vehicles.airframe_vlm import asb_document, derivatives_method, run_vlm
from plasma_fcs.vehicles.airframe_xml import (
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
)
from plasma_fcs.vehicles.paper_tunnel import (
    CMU_SATURATION_RATIO,
    RHO_KG_M3,
)

__all__ = ["design_point", "uav_files"]

G_M_S2 = 9.80665
#: What the wing tables are looked up by in free flight.
ALPHA = "aero/alpha-deg"
AVL_REFERENCE = """<reference refID="AVL" author="M. Drela, H. Youngren" title="AVL, Athena Vortex Lattice"
               date="2022"/>"""
WING_NOTE = """  its section's tables are the paper's tunnel data read by "{reading}" (attached slope
  a = {slope_wing:.4f} /rad, F = {factor:.4f} times the tunnel's {slope:.4f} /rad; Helmbold gives
  {a_ar10:.4f} /rad, lifting line {a_ll:.4f} /rad; stall angles kept, C_z,max = {czmax_wing:.3f}),
  the plasma C_lp calibrated to the description's target on these increments (factor
  {calibration:.4f} over strip theory), induced drag at this aspect ratio."""


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def design_point(airframe: Airframe, cz_alpha: np.ndarray, cz: np.ndarray) -> tuple[float, float]:
    """The lift coefficient level flight needs at the reference airspeed, m g / (qbar S), and
    the angle of attack, deg, at which the wing's own C_z table gives it (the trim's guess)."""
    qbar = 0.5 * RHO_KG_M3 * airframe.reference_airspeed_m_s**2
    needed = airframe.mass.mass_kg * G_M_S2 / (qbar * airframe.wing.area_m2)
    attached = (cz_alpha >= 0) & (cz_alpha <= 16)
    if needed >= cz[attached].max():
        raise InputError(
            f"{airframe.path}: [mass] level flight at {airframe.reference_airspeed_m_s:g} m/s "
            f"needs C_L = {needed:.3f}, beyond the wing's C_z,max {cz[attached].max():.3f}"
        )
    return needed, float(np.interp(needed, cz[attached], cz_alpha[attached]))


def uav_files(airframe: Airframe, own_systems: bool = True) -> dict[str, str]:
    """The free-flying airframe's generated files, by path under the JSBSim root.

    Parameters
    ----------
    airframe : Airframe
        A description of kind ``free_flight``.
    own_systems : bool
        True: the hand-written systems in the aircraft's own ``Systems/``; False: the package's
        shared ones (``aircraft/plasma_wing/Systems`` and ``aircraft/plasma_uav/Systems``).
    """
    ff = airframe.free_flight
    aero = wing_aero(airframe)
    facts = aero.facts
    method = derivatives_method(airframe)
    if method == "avl":  # AVL on the description, cross-checked by AeroSandbox
        design_alpha = design_point(airframe, aero.alpha_deg, aero.cz_off)[1]
        data = run_vlm(airframe, design_alpha)
        src = "AVL"
    elif method != "file":  # no AVL run given: the textbook estimates, AeroSandbox's if asked
        cd0 = ff.parasite_cd + float(np.interp(0.0, aero.alpha_deg, aero.cd))
        data = estimate_derivatives(
            airframe, facts["slope_wing"], facts["clp_damping_lifting_line"], cd0
        )
        src = "the estimates"
        if method == "aerosandbox":  # the lateral-directional ones from its vortex lattice
            data = asb_document(data, airframe)
            src = "AeroSandbox"
    else:
        src = "AVL"
        try:
            data = json.loads(ff.derivatives_file.read_text())
        except (OSError, ValueError) as error:
            raise InputError(
                f"{airframe.path}: [free_flight] derivatives_file {ff.derivatives_file}: "
                f"not a vortex-lattice document ({error})"
            ) from None
    try:
        avl_full, avl_wing = data["avl"]["full"], data["avl"]["wing"]
        provenance, cross_check = data["provenance"], data["cross_check"]
        if method in ("file", "avl"):
            provenance = dict(provenance, avl=f"AVL ({provenance['avl']})")
    except (KeyError, TypeError) as error:
        raise InputError(
            f"{airframe.path}: [free_flight] derivatives_file {ff.derivatives_file}: not a "
            f"vortex-lattice document (no {error})"
        ) from None
    name, mass = airframe.name, airframe.mass
    lateral = avl_full if ff.tail else avl_wing
    design_cl, alpha_d = design_point(airframe, aero.alpha_deg, aero.cz_off)
    x_cg, z_cg = mass.x_m, mass.z_m
    d = {k: _fmt(v) for k, v in avl_full.items()}
    d_lat = {k: _fmt(v) for k, v in lateral.items()}
    tail_cla = avl_full["CLa"] - avl_wing["CLa"]
    tail_clp = lateral["Clp"] - avl_wing["Clp"]
    # the strips give strip theory's damping; AVL's wing alone is the reference it is brought to
    clp_strip = facts["clp_damping_strip"]
    clp_correction = avl_wing["Clp"] - clp_strip
    alpha_v = provenance["vlm_alpha_deg"]
    cm0 = avl_full["Cm"] - avl_full["Cma"] * math.radians(alpha_v)
    explained = cross_check["explained"]
    rows = cross_check["checks"]["design"]["rows"]
    cross = "\n".join(
        f"        {k:4s} AVL {r['avl']:+.4f}  AeroSandbox {r['aerosandbox']:+.4f}  "
        f"({100 * r['relative_difference']:.0f} %{', explained below' if k in explained else ''})"
        for k, r in rows.items()
    )
    notes = "\n".join(f"      * {k}: {v}" for k, v in explained.items())
    notes = "\n".join(wrap(notes, 96, "        "))
    comp_lines = "\n".join(
        f"         {c.name:34s} {c.mass_kg:5.2f} kg at x = {c.x_m:+.3f} m, z = {c.z_m:+.3f} m"
        for c in mass.components
    )
    htail, vtail = ff.htail, ff.vtail
    a_ll = wing_ll_slope(airframe)
    fields = dict(
        name=name,
        toml=airframe.path.name if airframe.path else "(in memory)",
        derivatives={
            "estimates": "(none: textbook estimates)",
            "aerosandbox": "(none: AeroSandbox's vortex lattice and textbook estimates)",
            "avl": "(none: AVL and AeroSandbox run on the description at build time)",
        }.get(method, ff.derivatives_file.name if ff.derivatives_file else ""),
        src=src,
        span=airframe.wing.span_m,
        chord=airframe.wing.chord_m,
        aspect_wing=facts["aspect_wing"],
        wing_note=(
            WING_NOTE.format(**facts, reading=airframe.wing.section.reading, a_ll=a_ll)
            if airframe.wing.section.source == "paper_tunnel"
            else FILE_NOTE.format(**facts)
        ),
        oswald=aero.oswald_e,
        oswald_source=aero.oswald_source,
        parasite=ff.parasite_cd,
        autopilot="" if own_systems else "../plasma_uav/Systems/",
        alpha_v=alpha_v,
        design_cl=design_cl,
        htail_area=htail["span_m"] * htail["chord_m"],
        htail_arm=htail["x_le_m"] + htail["chord_m"] / 4 - x_cg,
        vtail_area=vtail["height_m"] * (vtail["chord_root_m"] + vtail["chord_tip_m"]) / 2,
        vtail_arm=vtail["x_le_root_m"] + vtail["chord_root_m"] / 4 - x_cg,
        x_cg=x_cg,
        z_cg=z_cg,
        motor_x=ff.motor_x_m,
        x_cg_pc=100 * x_cg / airframe.wing.chord_m,
        a_CLa_wing=_fmt(avl_wing["CLa"]),
        a_Clp_wing=_fmt(avl_wing["Clp"]),
        ixx=mass.ixx_kg_m2,
        iyy=mass.iyy_kg_m2,
        izz=mass.izz_kg_m2,
        ixz=mass.ixz_kg_m2,
        ixz_pc=100 * abs(mass.ixz_kg_m2) / mass.ixx_kg_m2,
        mass=mass.mass_kg,
        components=comp_lines,
        thrust_lbf=ff.static_thrust_N / N_PER_LBF,
        thrust_n=ff.static_thrust_N,
        pitch_speed=ff.pitch_speed_m_s,
        pitch_speed_fps=ff.pitch_speed_m_s / FT,
        tail_cla=_fmt(tail_cla),
        tail_clp=_fmt(tail_clp),
        clp_strip=clp_strip,
        slope_wing=facts["slope_wing"],
        clp_ll=facts["clp_damping_lifting_line"],
        clp_correction=_fmt(clp_correction),
        clp_total=_fmt(clp_strip + clp_correction + tail_clp),
        roll_extra=_fmt(tail_clp + clp_correction),
        cm0=_fmt(cm0),
        cross=cross,
        notes=notes,
        pyavl=provenance["avl"],
        asb=provenance["aerosandbox"],
        lat_source="the full configuration"
        if ff.tail
        else "the WING ALONE (the tail's lateral-directional contribution removed, tail = false)",
        **{f"a_{k}": v for k, v in d.items()},
        **{f"l_{k}": v for k, v in d_lat.items()},
    )
    geo = geometry_of(airframe)
    rig_strips = physical_system(geo, aero.alpha_deg, aero.cz_off, aero.dcz, facts["calibration"])
    laws = "" if own_systems else "../plasma_wing/Systems/"
    return {
        f"aircraft/{name}/{name}.xml": UAV_TEMPLATE.format(
            **fields, **_elements(airframe, fields, aero, laws)
        ),
        f"aircraft/{name}/Systems/wing_strips.xml": strips_system(
            rig_strips, "full" if ff.tail else "none"
        ),
        f"aircraft/{name}/Systems/uav_controls.xml": controls_system(
            math.radians(ff.elevator_max_deg), math.radians(ff.rudder_max_deg)
        ),
        f"aircraft/{name}/uav_level_15.xml": initial_condition(
            alpha_d, airframe.reference_airspeed_m_s, ff.initial_altitude_m
        ),
    }


def wing_ll_slope(airframe: Airframe) -> float:
    """Lifting line's lift slope of the wing, /rad (for the provenance note)."""
    from plasma_fcs.vehicles.airframe_rig import wing_line
    from plasma_fcs.vehicles.paper_tunnel import SECTION_SLOPE_PER_RAD

    return wing_line(airframe, SECTION_SLOPE_PER_RAD, airframe.wing.aspect).lift_slope_per_rad


def _elements(airframe: Airframe, f: dict, aero, laws: str) -> dict[str, str]:
    """The aircraft file's elements that helpers write, by template field (``f``: the fields)."""
    ff = airframe.free_flight

    def rows(values, fmt: str = "{:.6f}") -> str:
        return table_rows(aero.alpha_deg, values, fmt)

    geo = geometry_of(airframe)
    strip_fraction = geo.strip_area_m2 / geo.area_m2
    calibration = aero.facts["calibration"]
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
            f"{i}  <value> {ff.parasite_cd:g} </value>",
            table_xml(ALPHA, rows(aero.cd), i + "  "),
            f"{i}</sum>",
        ]
    )
    drag_fn = qbar_product_xml(
        "aero/force/drag",
        f"Drag: qbar S (the wing's C_D(alpha) + {ff.parasite_cd:g} for the tails, boom and pod)",
        [],
        drag,
    )
    yaw_fn = qbar_product_xml(
        "aero/moment/yaw",
        "qbar S b (C_n_beta beta + C_n_p pb/2V + C_n_r rb/2V + C_n_dr dr)",
        ["metrics/bw-ft"],
        derivative_sum_xml(
            [(f["l_Cnb"], beta), (f["l_Cnp"], pb2v), (f["l_Cnr"], rb2v), (f["a_Cndr"], rudder)]
        ),
    )
    if aero.plasma_drag_note:
        note = "\n".join(wrap(aero.plasma_drag_note, 92, "           "))
        drag_fn = f"      <!-- {note.strip()} -->\n{drag_fn}"
    if aero.dcd is not None:
        drag_fn, yaw_fn = _plasma_drag_xml(drag_fn, yaw_fn, geo, aero, rows)
    return dict(
        head=fdm_config_head(
            f["name"], airframe.created, _description(airframe.description), AVL_REFERENCE
        ),
        wing_reference=(
            geo.planform_note()
            + f'    <wingarea unit="FT2"> {geo.area_m2 / FT**2:.10f} </wingarea>\n'
            f'    <wingspan unit="FT"> {geo.span_m / FT:.10f} </wingspan>\n'
            f'    <chord unit="FT"> {geo.mac_m / FT:.10f} </chord>'
        ),
        inertia=inertia_xml(f["ixx"], f["iyy"], f["izz"], f["mass"]),
        propulsion=null_propulsion_xml(f"{ff.motor_x_m:.3f}"),
        laws_and_actuator=law_and_actuator_systems_xml(laws),
        cmu_block=cmu_scaling_xml(airframe.reference_airspeed_m_s, CMU_SATURATION_RATIO),
        cz_off_function=table_function_xml(
            "aero/coefficient/Cz-off", "C_z plasma off (the wing's own)", ALPHA, rows(aero.cz_off)
        ),
        cz_on_function=table_function_xml(
            "aero/coefficient/Cz-on",
            "C_z with a plasma bank on (the wing's own)",
            ALPHA,
            rows(aero.cz_on),
        ),
        clp_function=table_function_xml(
            "aero/coefficient/Clp-nominal",
            f"C_lp at the trim alpha, for the laws (calibration {calibration:.4f})",
            "uav/alpha-trim-deg",
            rows(aero.clp, "{:.7f}"),
        ),
        lift_wing=qbar_product_xml(
            "aero/force/lift-wing",
            f"Wing lift: qbar S (C_z,off + {strip_fraction:g} g |state| (C_z,on - C_z,off))",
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
        drag=drag_fn,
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
            "The wing's strips (damping, stall and plasma, strip theory), lbf ft",
            "physical/roll-moment-Nm",
        ),
        roll_config=qbar_product_xml(
            "aero/moment/roll-config",
            "qbar S b (C_l_beta beta + (dC_l_p,lifting + dC_l_p,tail) pb/2V + C_l_r rb/2V "
            "+ C_l_dr dr)",
            ["metrics/bw-ft"],
            derivative_sum_xml(
                [
                    (f["l_Clb"], beta),
                    (f["roll_extra"], pb2v),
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
        yaw=yaw_fn,
    )


def _plasma_drag_xml(drag_fn: str, yaw_fn: str, geo, aero, rows) -> tuple[str, str]:
    """The DRAG and YAW axes with a section file's plasma-on drag increment added: the drag
    qbar S (S_bank / S) g |state| dc_d(alpha), and its yaw moment about the CG,
    -qbar S b (S_bank / S) (y_bank / b) g state dc_d(alpha) (state > 0: the left bank on, at
    y = -y_bank, its drag yaws the nose left)."""
    fraction = geo.strip_area_m2 / geo.area_m2
    arm = geo.strip_k * geo.span_m / fraction  # the banks' area centroid, m
    i = " " * 10
    table = table_xml(ALPHA, rows(aero.dcd, "{:.6f}"), i + "  ")
    drag_body = "\n".join(
        [
            f"{i}<product>",
            f"{i}  <value> {fraction:g} </value>",
            f"{i}  <property>{INCREMENT_SCALE}</property>",
            f"{i}  <abs><property>fcs/plasma-state</property></abs>",
            table,
            f"{i}</product>",
        ]
    )
    yaw_body = "\n".join(
        [
            f"{i}<product>",
            f"{i}  <value> {-fraction * arm / geo.span_m:.6g} </value>",
            f"{i}  <property>{INCREMENT_SCALE}</property>",
            f"{i}  <property>fcs/plasma-state</property>",
            table,
            f"{i}</product>",
        ]
    )
    drag_fn += "\n" + qbar_product_xml(
        "aero/force/drag-plasma",
        f"The banks' drag: qbar S ({fraction:g} g |state| dc_d(alpha), the section's "
        "plasma-on profile-drag increment)",
        [],
        drag_body,
    )
    yaw_fn += "\n" + qbar_product_xml(
        "aero/moment/yaw-plasma",
        f"The banks' drag yaw: -qbar S b ({fraction:g} x {arm:.4f} m / b) g state dc_d(alpha)",
        ["metrics/bw-ft"],
        yaw_body,
    )
    return drag_fn, yaw_fn


def _description(text: str) -> str:
    """The description wrapped for the file header (continuation lines indented six)."""
    return "\n      ".join(wrap(text, 82, ""))
