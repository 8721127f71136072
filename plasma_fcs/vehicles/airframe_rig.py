"""A roll-rig airframe description becomes its JSBSim files: tables, strips, provenance.

`rig_files` derives one rig aircraft from an `Airframe` of kind ``rig``: the C_z tables plasma
off and on (the paper's tunnel model reconstructed from its stated facts, as measured or
converted to the wing's own aspect ratio by Helmbold's slope), the drag with the induced drag of
the stated Oswald factor, the plasma roll-moment coefficient by strip theory calibrated to the
description's target (the paper's R1: 10 deg in 1.5 s at 12 deg), and the strip-theory roll
damping with its lifting-line cross-check. The text is written by
`plasma_fcs.vehicles.airframe_rig_xml`. `wing_aero` is the same derivation as numbers, for the
free-flight UAV whose wing is a rig wing flown free.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.airframe import Airframe
from plasma_fcs.vehicles.airframe_rig_xml import (
    AR3_NOTE,
    AR10_NOTE,
    FILE_NOTE,
    PAPER_CZ_NOTE,
    RigGeometry,
    wing_xml,
)
from plasma_fcs.vehicles.airframe_section import helmbold as helmbold_slope
from plasma_fcs.vehicles.airframe_section import lifting_line, read_section, wing_tables
from plasma_fcs.vehicles.airframe_strips_xml import physical_system
from plasma_fcs.vehicles.paper_tunnel import (
    RHO_KG_M3,
    SECTION_SLOPE_PER_RAD,
    STALL_OFF_DEG,
    STALL_SHIFT_DEG,
    STALL_WIDTH_DEG,
    TUNNEL_ASPECT,
    breakpoints,
    cz,
    fit,
    helmbold,
    post_stall_amplitude,
    section_data,
    sigmoid,
)

__all__ = ["geometry_of", "NEGLIGIBLE_DCD", "rig_files", "WingAero", "wing_aero"]

#: A section file's plasma-on drag increment is used only where it exceeds this anywhere in the
#: attached range: below it, it is below the last printed digit of section tables (4 decimals)
#: and is refused as negligible, with the number, in the XML.
NEGLIGIBLE_DCD = 1e-4
#: Dynamic viscosity of the ISA sea-level air, Pa s, for the wing's Reynolds number.
MU_PA_S = 1.789e-5

#: Oswald factor of the tunnel model's induced drag when a description states none for the
#: paper's tunnel section: 0.9 (ASSUMPTION of the first generator, kept for the rig's drag, which
#: does not act on the rig: translation is frozen).
PAPER_OSWALD_E = 0.9


@dataclass(frozen=True)
class WingAero:
    """A wing's tables and the numbers of their derivation (`wing_aero`).

    Parameters
    ----------
    alpha_deg : numpy.ndarray
        Breakpoints, deg.
    cz_off, cz_on, cd, clp : numpy.ndarray
        C_z plasma off and on, C_D (section plus induced), C_lp calibrated (left bank on).
    dcd : numpy.ndarray or None
        The section's plasma-on profile-drag increment c_d,on - c_d,off at the wing's angles
        (a section file's), or None: no plasma drag (the paper's tunnel section has no plasma-on
        drag; a file's increment below `NEGLIGIBLE_DCD` is refused, ``plasma_drag_note`` says
        why).
    aspect : float
        The aspect ratio of the induced drag.
    oswald_e : float
        Its Oswald factor; ``oswald_source`` says where it comes from.
    facts : dict
        The numbers the XML comments quote.
    """

    alpha_deg: np.ndarray
    cz_off: np.ndarray
    cz_on: np.ndarray
    cd: np.ndarray
    clp: np.ndarray
    aspect: float
    oswald_e: float
    oswald_source: str
    facts: dict
    dcd: np.ndarray | None = None
    plasma_drag_note: str = ""

    @property
    def dcz(self) -> np.ndarray:
        """The plasma lift increment C_z,on - C_z,off."""
        return self.cz_on - self.cz_off


def geometry_of(airframe: Airframe) -> RigGeometry:
    """The numbers the rig's templates take from a description."""
    cal = airframe.plasma.calibration
    if cal is None and airframe.wing.section.source == "paper_tunnel":
        raise InputError(
            f"{airframe.path}: [plasma] the paper's tunnel section is calibrated to a roll "
            "target: give calibration_time_s (a body force needs a section file measured with "
            "plasma, [wing.section] source = 'file')"
        )
    wing, mass = airframe.wing, airframe.mass
    description = airframe.description
    lines, line = [], ""
    for word in description.split():  # wrapped as the first generator's header was
        if line and len(line) + 1 + len(word) > 82:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    lines.append(line)
    return RigGeometry(
        name=airframe.name,
        description="\n      ".join(lines),
        created=airframe.created,
        title=airframe.systems_of or airframe.name,
        span_m=wing.span_m,
        chord_m=wing.chord_m,
        mass_kg=mass.mass_kg,
        ixx_kg_m2=mass.ixx_kg_m2,
        iyy_kg_m2=mass.iyy_kg_m2,
        izz_kg_m2=mass.izz_kg_m2,
        mass_note=mass.note or "Mass and inertia as the description gives them.",
        qbar_pa=0.5 * RHO_KG_M3 * airframe.reference_airspeed_m_s**2,
        # the plasma increment is calibrated at the reference airspeed: its C_mu is the one there
        reference_airspeed_m_s=airframe.reference_airspeed_m_s,
        banks=tuple((b.inner_m, b.outer_m) for b in airframe.plasma.banks),
        strip_width_m=wing.span_m / 2 / wing.strips_per_semi_span,
        calibration_time_s=cal.time_s if cal else 0.0,
        calibration_target_deg=cal.target_deg if cal else 0.0,
        calibration_alpha_deg=cal.alpha_deg if cal else 12.0,
        taper_ratio=wing.taper_ratio,
        sweep_deg=wing.sweep_deg,
    )


def wing_line(airframe: Airframe, a0: float, aspect: float):
    """Lifting line of the description's wing at ``aspect``: its taper, and its sweep by
    a0 cos(sweep) (a straight lifting line has no sweep of its own)."""
    wing = airframe.wing
    if wing.sweep_deg:
        a0 = a0 * math.cos(math.radians(wing.sweep_deg))
    return lifting_line(aspect, a0, taper=wing.taper_ratio)


def _oswald(airframe: Airframe, line, paper_measured: bool) -> tuple[float, str]:
    """The Oswald factor of the induced drag and its source."""
    section = airframe.wing.section
    if section.oswald_e is not None:
        return section.oswald_e, section.oswald_source or "stated in the description"
    if paper_measured:
        return PAPER_OSWALD_E, "ASSUMPTION of the first generator for the tunnel model"
    aspect = airframe.wing.aspect
    return (
        line.span_efficiency,
        f"lifting line's span efficiency of this rectangular wing (A = {aspect:.4g})",
    )


def _paper_tables(airframe: Airframe, alpha: np.ndarray) -> dict:
    """The paper's tunnel section: the reconstruction, as measured or converted (`wing_aero`)."""
    section = airframe.wing.section
    try:
        data = section_data(section.file)
        if data.ndim != 2 or data.shape[1] < 3 or data.shape[0] < 10:
            raise ValueError("not rows of alpha_deg, cl, cd")
    except (OSError, ValueError) as error:
        raise InputError(
            f"{airframe.path}: [wing.section] file {section.file}: the paper's tunnel model "
            f"needs the 2-D section data, three columns alpha_deg,cl,cd ({error})"
        ) from None
    amp = post_stall_amplitude(data)
    centre_off, centre_on, slope, gain = fit(amp)
    # the first generator wrote these aspect ratios as 0.9 / 0.3 and 10.0: round off the last
    # bit of b / c so that the built-ins' tables stay byte-identical
    aspect_wing = round(airframe.wing.aspect, 9)
    line = wing_line(airframe, SECTION_SLOPE_PER_RAD, aspect_wing)
    sweep = airframe.wing.sweep_deg
    target = {
        "as_measured": slope,
        "helmbold": helmbold_slope(aspect_wing, SECTION_SLOPE_PER_RAD, sweep),
        "lifting_line": line.lift_slope_per_rad,
    }[section.reading]
    factor = target / slope if section.reading != "as_measured" else 1.0
    cz_off = cz(alpha, factor * slope, centre_off, amp)
    cz_on = cz(alpha, factor * slope * (1 + gain), centre_on, amp)
    aspect = TUNNEL_ASPECT if section.reading == "as_measured" else aspect_wing
    oswald, oswald_source = _oswald(airframe, line, section.reading == "as_measured")
    cd_section = np.interp(np.abs(alpha), data[:, 0], data[:, 2])
    cd = cd_section + sigmoid(alpha, centre_off) * cz_off**2 / (math.pi * oswald * aspect)
    facts = dict(
        amp=amp,
        centre_off=centre_off,
        centre_on=centre_on,
        slope=slope,
        gain=gain,
        stall_on=STALL_OFF_DEG + STALL_SHIFT_DEG,
        gain_pct=100 * gain,
        a_ar3=helmbold(3.0),
        # the printed "Helmbold" beside the read slope is the swept one the reading used
        a_ar10=helmbold_slope(aspect_wing, SECTION_SLOPE_PER_RAD, sweep),
        factor=factor,
        slope_wing=factor * slope,
        aspect_wing=aspect_wing,
        clp_damping_lifting_line=line.roll_damping,
    )
    return dict(
        cz_off=cz_off,
        cz_on=cz_on,
        cd=cd,
        aspect=aspect,
        oswald=oswald,
        oswald_source=oswald_source,
        facts=facts,
        increment_scale=1.0,
    )


def _file_tables(airframe: Airframe, alpha: np.ndarray) -> dict:
    """A section-data file read onto the wing (`airframe_section.wing_tables`)."""
    section = airframe.wing.section
    where = f"{airframe.path}: [wing.section] file"
    data = read_section(section.file, where, section.stall_deg)
    a0 = data.slope_per_rad()
    aspect = airframe.wing.aspect
    line = wing_line(airframe, a0, aspect)
    a_helmbold = helmbold_slope(aspect, a0, airframe.wing.sweep_deg)
    slope = {"as_measured": None, "helmbold": a_helmbold, "lifting_line": line.lift_slope_per_rad}
    slope = slope[section.reading]
    oswald, oswald_source = _oswald(airframe, line, False)
    tables = wing_tables(data, alpha, slope, aspect, oswald)
    attached = (alpha > 0) & (alpha <= 0.5 * data.stall_deg)
    slope_wing = float(
        np.radians(alpha[attached])
        @ tables["cl_off"][attached]
        / (np.radians(alpha[attached]) @ np.radians(alpha[attached]))
    )
    reading_text = {
        "as_measured": "the data are the wing's own coefficients, used as they are (no\n"
        "      conversion; their induced drag is taken to be in them, so none is added).",
        "helmbold": "each point moved by its induced angle, alpha_wing = alpha + c_l (1/a - 1/a0),\n"
        "      a Helmbold's slope at the wing's aspect ratio.",
        "lifting_line": "each point moved by its induced angle, alpha_wing = alpha + c_l (1/a - 1/a0),\n"
        "      a lifting line's slope (Glauert's series) at the wing's aspect ratio.",
    }[section.reading]
    if section.reading == "as_measured":
        tables["cd_off"] = np.interp(alpha, *_mirrored(data))
    increment = 1.0
    plasma = airframe.plasma
    if plasma.calibration is None:  # a body force: the increment scales with C_mu (linear)
        if data.cmu is None:
            raise InputError(
                f"{section.file}: a body force needs the C_mu of the plasma-on data, the "
                "header line '# cmu: ...' (or give [plasma] calibration_time_s)"
            )
        qbar = 0.5 * RHO_KG_M3 * airframe.reference_airspeed_m_s**2
        increment = plasma.cmu(qbar, airframe.wing.mac_m) / data.cmu
    facts = dict(
        file=section.file.name,
        reynolds=data.reynolds,
        source=data.source,
        reading=section.reading,
        reading_text=reading_text,
        a0=a0,
        a_helmbold=a_helmbold,
        a_lifting_line=line.lift_slope_per_rad,
        a_ar10=a_helmbold,
        slope=a0,
        factor=1.0,
        stall_section=data.stall_deg,
        slope_wing=slope_wing,
        aspect_wing=aspect,
        clp_damping_lifting_line=line.roll_damping,
        oswald_source=oswald_source,
    )
    dcd = tables["dcd_profile"]
    attached = np.abs(alpha) <= data.stall_deg
    largest = float(np.max(np.abs(dcd[attached])))
    at = float(alpha[attached][np.argmax(np.abs(dcd[attached]))])
    reynolds_wing = RHO_KG_M3 * airframe.reference_airspeed_m_s * airframe.wing.mac_m / MU_PA_S
    said = (
        f"the section's plasma-on drag increment (data at Re = {data.reynolds:.3g}; this wing "
        f"flies Re = {reynolds_wing:.3g} at {airframe.reference_airspeed_m_s:g} m/s) is at most "
        f"{largest:.2e} in the attached range (at {at:g} deg)"
    )
    if largest < NEGLIGIBLE_DCD:
        dcd = None
        drag_note = (
            f"Plasma drag: NOT USED: {said}, below {NEGLIGIBLE_DCD:g}, the last printed digit "
            "of section tables: negligible, so the banks add no drag and no adverse yaw."
        )
    else:
        drag_note = (
            f"Plasma drag: USED: {said}. Reading: the section's profile-drag increment "
            "c_d,on - c_d,off at each section angle, placed at the wing's angle of the "
            "plasma-off curve (the banks' part span does not set the induced angle), on the "
            "banks' area of the side that is on, scaled as the lift "
            "increment (C_mu scaling g, |state|); its arm, the banks' centroid, gives the yaw "
            "moment (the bank on the rising wing drags it back: adverse yaw for a positive "
            "increment). The induced drag of the plasma's extra lift is not added (ASSUMPTION)."
        )
    return dict(
        dcd=dcd,
        drag_note=drag_note,
        cz_off=tables["cl_off"],
        cz_on=tables["cl_on"],
        cd=tables["cd_off"],
        aspect=aspect,
        oswald=oswald,
        oswald_source=oswald_source,
        facts=facts,
        increment_scale=increment,
    )


def _mirrored(data) -> tuple[np.ndarray, np.ndarray]:
    alpha, cd = data.alpha_deg, data.cd_off
    if alpha[0] >= 0:
        keep = alpha > 0
        return np.concatenate([-alpha[keep][::-1], alpha]), np.concatenate([cd[keep][::-1], cd])
    return alpha, cd


def wing_aero(airframe: Airframe) -> WingAero:
    """The wing's tables and their derivation.

    The paper's tunnel section: "as measured" keeps the AR-3 tunnel coefficients; "helmbold"
    multiplies the attached slope by F = a_Helmbold(A) / a_tunnel (A the wing's own aspect
    ratio), keeping the plasma's relative slope gain and both separation sigmoids;
    "lifting_line" does the same with lifting line's slope. A section-data file: each point
    moved by its induced angle (`plasma_fcs.vehicles.airframe_section.wing_tables`). The C_lp
    table is strip theory times the factor that meets the calibration target with the
    description's Ixx (or, for a body force, the C_mu ratio to the data's).
    """
    geo = geometry_of(airframe)
    alpha = breakpoints()
    paper = airframe.wing.section.source == "paper_tunnel"
    t = _paper_tables(airframe, alpha) if paper else _file_tables(airframe, alpha)
    cz_off, cz_on, cd = t["cz_off"], t["cz_on"], t["cd"]
    dcz = cz_on - cz_off
    qsb = geo.qbar_pa * geo.area_m2 * geo.span_m
    i_cal = int(np.argmin(np.abs(alpha - geo.calibration_alpha_deg)))
    if alpha[i_cal] != geo.calibration_alpha_deg:
        raise InputError(
            f"{airframe.path}: [plasma] calibration_alpha_deg must be a whole degree within "
            f"+-30 deg, got {geo.calibration_alpha_deg:g}"
        )
    dcz_cal = float(dcz[i_cal])
    clp_strip = geo.strip_k * dcz_cal
    if geo.calibration_time_s > 0:
        moment_r1 = 4 * math.radians(geo.calibration_target_deg) * geo.ixx_kg_m2
        moment_r1 /= geo.calibration_time_s**2
        if clp_strip <= 0:
            raise InputError(
                f"{airframe.path}: [plasma] the section's plasma increment at "
                f"{geo.calibration_alpha_deg:g} deg is not positive: nothing to calibrate"
            )
        calibration = moment_r1 / qsb / clp_strip
    else:  # a body force: the data's increment at the actuator's C_mu
        calibration = t["increment_scale"]
        moment_r1 = calibration * clp_strip * qsb
    clp = calibration * geo.strip_k * dcz
    i20 = int(np.where(alpha == 20.0)[0][0])
    positive = (alpha >= 0) & (alpha <= 30)
    i12 = int(np.where(alpha == 12.0)[0][0])
    facts = dict(
        t["facts"],
        dcz12=dcz_cal,
        clp_strip12=clp_strip,
        moment_strip12=clp_strip * qsb,
        moment_r1=moment_r1,
        clp_r1=moment_r1 / qsb,
        calibration=calibration,
        dcz_peak_deg=float(alpha[np.argmax(dcz)]),
        clp20=float(clp[i20]),
        moment20=float(clp[i20]) * qsb,
        stall_off_wing=float(alpha[positive][np.argmax(cz_off[positive])]),
        stall_on_wing=float(alpha[positive][np.argmax(cz_on[positive])]),
        czmax_wing=float(cz_off[positive].max()),
        cz12_off=float(cz_off[i12]),
        cz12_on=float(cz_on[i12]),
        # the roll damping, strip theory against lifting line (printed, and written in the XML)
        clp_damping_strip=_strip_damping(t["facts"]["slope_wing"], geo.taper_ratio),
        oswald_e=t["oswald"],
    )
    return WingAero(
        alpha,
        cz_off,
        cz_on,
        cd,
        clp,
        t["aspect"],
        t["oswald"],
        t["oswald_source"],
        facts,
        dcd=t.get("dcd"),
        plasma_drag_note=t.get("drag_note", ""),
    )


def _strip_damping(slope_per_rad: float, taper: float) -> float:
    """Strip theory's C_l_p = -(4 a / (S b^2)) integral of c(y) y^2 over the span, per p b / 2V:
    -a (1 + 3 lambda) / (12 (1 + lambda)), -a/6 on a rectangular wing."""
    if taper == 1.0:
        return -slope_per_rad / 6
    return -slope_per_rad * (1 + 3 * taper) / (12 * (1 + taper))


def rig_files(airframe: Airframe, systems: str = "") -> dict[str, str]:
    """The rig aircraft's generated files, by path under the JSBSim root.

    Parameters
    ----------
    airframe : Airframe
        A description of kind ``rig``.
    systems : str
        Path of the hand-written systems' folder from the aircraft's (``""``: its own
        ``Systems/``; the built-in AR-10 rig uses ``"../../plasma_wing/Systems/"``).

    Returns
    -------
    dict of str to str
        ``aircraft/<name>/<name>.xml`` and ``aircraft/<name>/Systems/physical_roll.xml``.
    """
    aero = wing_aero(airframe)
    geo = geometry_of(airframe)
    facts = dict(aero.facts, span=geo.span_m, chord=geo.chord_m)
    if airframe.wing.section.source == "paper_tunnel":
        reading = AR3_NOTE if airframe.wing.section.reading == "as_measured" else AR10_NOTE
        note = PAPER_CZ_NOTE.format(**facts, width=STALL_WIDTH_DEG) + reading.format(**facts)
    else:
        note = FILE_NOTE.format(**facts)
    name = airframe.name
    tables = (aero.alpha_deg, aero.cz_off, aero.cz_on, aero.cd, aero.clp, aero.aspect)
    wing = wing_xml(geo, systems, note, *tables, aero.facts)
    strips = physical_system(geo, aero.alpha_deg, aero.cz_off, aero.dcz, facts["calibration"])
    return {
        f"aircraft/{name}/{name}.xml": wing,
        f"aircraft/{name}/Systems/physical_roll.xml": strips,
    }
