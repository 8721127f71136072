"""The paper's DBD actuator in physical units, and what DBD actuators reach in the literature.

**The paper's actuator** (shared/reference/000_7733fd9a2f74b81f.txt, "Experimental Apparatus"):
22 kV, 180 W at 4.7 kHz; each plasma area is nineteen consecutive actuators in parallel circuits
(exposed electrode 1 mm, insulated 4 mm, no gap between them, 6 mm between actuators: an 11 mm
pitch, 19 x 11 - 6 = 203 mm of the 300 mm chord); dielectric epoxy 1.5 mm; on the tunnel model
only the central 0.2 m of span carries actuators; the induced velocity's maximum "rapidly varies
between 6 m/s and 8 m/s" (from the authors' earlier work). The paper states no body force.

**Its body force, estimated here** (no measured number exists): the thrust of a wall jet is its
momentum flux, F'_1 = rho int u^2 dy = rho u_max^2 theta, with theta the jet's momentum thickness
int (u/u_max)^2 dy. With the paper's rho = 1.225 kg/m^3, u_max = 7 m/s (the middle of 6-8) and
theta = 1 mm (ASSUMPTION: DBD wall jets are about 1-2 mm thick, the velocity maximum within
0.5 mm of the wall, Moreau 2007's abstract; theta not checked against a measured profile),
F'_1 = 0.060 N/m per electrode.

**How the 19 are counted**: the jet measured is taken as one actuator's, and the 19 actuators in
series chordwise are counted as adding their thrusts, F' = 19 F'_1 = 1.14 N/m of span (the
favourable count: a downstream actuator acts on air already moving and adds less). The other
reading, that 6-8 m/s is the whole array's jet, gives F' = F'_1 = 0.060 N/m of span, 19 times
less. Per electrode the two readings differ by the same factor; every comparison with single
actuators below is made per electrode, where the favourable count applies.

**Its power**: the 180 W is read as the tunnel model's supply (the sentence is in the tunnel
paragraph), driving 0.2 m of span: 900 W per metre of span, 47 W per metre of electrode
(ASSUMPTION: the other reading, 180 W for a 0.75 m bank, gives 240 W/m of span).

Every number is overridable where it is used (``plasma-fcs size --body-force``, ``--power``).
"""

from __future__ import annotations

from dataclasses import dataclass

from plasma_fcs.vehicles.actuator import Calibration, PlasmaActuator, PlasmaBank

__all__ = [
    "AIR_DENSITY_KG_M3",
    "BEST_SINGLE_AC_DBD_N_PER_M",
    "DbdReport",
    "ELECTRODE_PITCH_M",
    "LITERATURE",
    "paper_actuator",
    "PAPER_BODY_FORCE_N_PER_M",
    "PAPER_BODY_FORCE_PER_ELECTRODE_N_PER_M",
    "PAPER_ELECTRODES_IN_SERIES",
    "PAPER_INDUCED_VELOCITY_M_S",
    "PAPER_POWER_W",
    "PAPER_POWER_W_PER_M",
    "PAPER_TUNNEL_PLASMA_SPAN_M",
    "side_power_W",
    "WALL_JET_MOMENTUM_THICKNESS_M",
]

#: Air density of the paper's nomenclature, kg/m^3.
AIR_DENSITY_KG_M3 = 1.225
#: The paper: induced velocity maximum between 6 and 8 m/s; the middle, m/s.
PAPER_INDUCED_VELOCITY_M_S = 7.0
#: ASSUMPTION: momentum thickness int (u/u_max)^2 dy of a DBD wall jet, m (order 1 mm; not
#: checked against a measured profile of the paper's actuator).
WALL_JET_MOMENTUM_THICKNESS_M = 1.0e-3
#: The paper: nineteen consecutive actuators make one plasma area.
PAPER_ELECTRODES_IN_SERIES = 19
#: The paper: exposed 1 mm + clearance 0 + insulated 4 mm + 6 mm to the next actuator, m.
ELECTRODE_PITCH_M = (1.0 + 0.0 + 4.0 + 6.0) * 1e-3
#: Body force of one of the paper's actuators, N/m: rho u^2 theta (ESTIMATE, see the module).
PAPER_BODY_FORCE_PER_ELECTRODE_N_PER_M = (
    AIR_DENSITY_KG_M3 * PAPER_INDUCED_VELOCITY_M_S**2 * WALL_JET_MOMENTUM_THICKNESS_M
)
#: Body force of one plasma area per metre of span, N/m: the 19 counted as adding (favourable).
PAPER_BODY_FORCE_N_PER_M = PAPER_ELECTRODES_IN_SERIES * PAPER_BODY_FORCE_PER_ELECTRODE_N_PER_M
#: The paper: 22 kV, 180 W at 4.7 kHz.
PAPER_POWER_W = 180.0
#: The paper: only the tunnel model's central 0.2 m of span carries actuators, m.
PAPER_TUNNEL_PLASMA_SPAN_M = 0.2
#: Electrical power per metre of span, W/m (ASSUMPTION: 180 W over the tunnel's 0.2 m).
PAPER_POWER_W_PER_M = PAPER_POWER_W / PAPER_TUNNEL_PLASMA_SPAN_M
#: The strongest single AC-DBD body force the planning range quotes, N/m (about 100 mN/m;
#: NOT CHECKED against a source here: see `LITERATURE`, its first row).
BEST_SINGLE_AC_DBD_N_PER_M = 0.1


def paper_actuator(calibrated: bool = False, calibration_factor: float = 1.0) -> PlasmaActuator:
    """The paper's actuator as a `PlasmaActuator`: 0.75 m banks centred on each semi-span.

    Parameters
    ----------
    calibrated : bool
        False: the body force estimated from the paper's numbers (`PAPER_BODY_FORCE_N_PER_M`).
        True: that times ``calibration_factor``, the reading "calibrated to R1" (the simulated
        wing needs that factor on the tunnel increment to roll 0 -> 10 deg in 1.5 s; with an
        increment linear in C_mu it is a body force that many times larger).
    calibration_factor : float
        The rig's calibration factor (plasma_wing.xml, aero/plasma/calibration-factor).

    Examples
    --------
    >>> act = paper_actuator()
    >>> round(act.body_force_N_per_m, 3), act.electrodes_in_series, act.power_W_per_m
    (1.14, 19, 900.0)
    >>> round(act.body_force_per_electrode_N_per_m, 4)
    0.06
    """
    factor = calibration_factor if calibrated else 1.0
    return PlasmaActuator(
        banks=(PlasmaBank(0.375, 1.125),),
        x_over_c=0.0,  # not stated in the text (the layout figure is lost); see the module
        power_W_per_m=PAPER_POWER_W_PER_M * factor,
        body_force_N_per_m=PAPER_BODY_FORCE_N_PER_M * factor,
        electrodes_in_series=PAPER_ELECTRODES_IN_SERIES,
        source="the paper's 22 kV, 180 W, 4.7 kHz, 6-8 m/s; body force rho u^2 theta x 19 "
        "(estimated, plasma_fcs.vehicles.dbd)"
        + (f", calibrated to R1 (x{calibration_factor:.4g})" if calibrated else ""),
    )


def side_power_W(actuator: PlasmaActuator, side: str = "left") -> float:
    """Electrical power while the banks of ``side`` ("left" or "right") are on, W: power per
    metre of span x that side's bank length (the same both sides for mirrored banks).

    An actuator that states no power per metre is taken at the paper's (`PAPER_POWER_W_PER_M`,
    900 W/m: ASSUMPTION, the 180 W read as the tunnel's 0.2 m), so that a description written
    for the paper's banks costs what the paper's actuator would on that span.

    Examples
    --------
    >>> round(side_power_W(paper_actuator()), 6)             # 900 W/m x 0.75 m
    675.0
    >>> one_sided = PlasmaActuator(banks=(PlasmaBank(1.0, 3.0, side="right"),),
    ...                            body_force_N_per_m=0.1, power_W_per_m=50.0)
    >>> side_power_W(one_sided, "left"), side_power_W(one_sided, "right")
    (0.0, 100.0)
    """
    per_m = PAPER_POWER_W_PER_M if actuator.power_W_per_m is None else actuator.power_W_per_m
    return per_m * actuator.side_length_m(side)


#: The paper's calibration target, for the record.
PAPER_CALIBRATION = Calibration(time_s=1.5, target_deg=10.0, alpha_deg=12.0)


@dataclass(frozen=True)
class DbdReport:
    """One row of the table of what DBD actuators reach.

    Attributes
    ----------
    kind : str
        The actuator family.
    body_force : str
        Body force per metre, mN/m (text: ranges and qualifiers).
    induced_velocity : str
        Induced (wall-jet) velocity, m/s.
    power : str
        Electrical power per metre, W/m, and efficiency where reported.
    citation : str
        The source the numbers are attributed to.
    checked : str
        What was actually found, and where; "not checked here" for a number not seen in a
        source's text in this project.
    """

    kind: str
    body_force: str
    induced_velocity: str
    power: str
    citation: str
    checked: str


#: What DBD actuators reach. A number is "checked" only where its source's text was read (the
#: search tool reached abstracts and chapter openings, not the full papers).
LITERATURE = (
    DbdReport(
        "the paper's actuator (19 AC-DBD in series, 22 kV, 4.7 kHz)",
        "not stated; estimated 60 per electrode (rho u^2 theta, theta = 1 mm assumed), "
        "1140 per metre of span with the 19 counted as adding",
        "6-8 (maximum, rapidly varying)",
        "180 W in all; 900 W/m of span, 47 W/m per electrode if the 180 W drove the tunnel's "
        "0.2 m (reading assumed)",
        "the paper (shared/reference/000_7733fd9a2f74b81f.txt)",
        "checked: 22 kV, 180 W, 4.7 kHz, 6-8 m/s, 19 actuators, 1/4/6 mm, 0.2 m tunnel span "
        "read in the paper's text; the body force and W/m are derived here, not stated",
    ),
    DbdReport(
        "single AC-DBD (thin dielectric, sinusoidal kV, kHz)",
        "tens, up to about 100: not checked here",
        "up to about 8, 0.5 mm from the wall",
        "tens to about 100 W/m: not checked here",
        "Moreau 2007, J. Phys. D 40:605",
        "checked: the abstract's 'typically, it can reach 8 m/s at a distance of 0.5 mm "
        "from the wall' (pages corpus: scribd copy of J. Phys. D 40 605 and paperexplained.cn); "
        "body force and power not found in the text reached",
    ),
    DbdReport(
        "single AC-DBD, review of the body-force view",
        "not checked here",
        "not checked here",
        "not checked here",
        "Corke, Enloe & Wilkinson 2010, Annu. Rev. Fluid Mech. 42:505",
        "found: the abstract (scribd copies) describes the SDBD's body-force vector field; no "
        "number in the text reached",
    ),
    DbdReport(
        "thick dielectric, optimised (Teflon/quartz, tens of kV)",
        "a few hundred: not checked here",
        "not checked here",
        "not checked here",
        "Thomas, Corke, Iqbal, Kozlov & Schatzman 2009, AIAA J. 47(9):2169",
        "not found: no text of the paper reached by the search tool",
    ),
    DbdReport(
        "multi-electrode and sliding discharges",
        "not checked here",
        "not checked here",
        "not checked here (one source: thrust-to-power above a typical AC-DBD's with three "
        "or more electrodes)",
        "Benard & Moreau 2014, Exp. Fluids 55:1846; Sci. Rep. 9 (2019), s41598-019-42284-w",
        "Benard & Moreau 2014 not found; found: Sci. Rep. s41598-019-42284-w Fig. 7 caption "
        "(thrust grows with the number of electrodes; thrust-to-power above a typical AC-DBD "
        "with three or more), no number in the caption",
    ),
    DbdReport(
        "AC-DBD, review (5-50 kV peak, 1-100 kHz)",
        "not checked here",
        "up to 10",
        "not checked here",
        "Neretti 2016, in Recent Progress in Some Aircraft Technologies (InTech), "
        "doi:10.5772/62720",
        "checked: the chapter abstract (intechopen.com) gives 5-50 kV peak, 1-100 kHz and "
        "'induced speeds up to 10 m/s'",
    ),
    DbdReport(
        "nanosecond-pulsed DBD",
        "little momentum (works by rapid local heating)",
        "little",
        "not checked here",
        "Adamovich, Little, Nishihara, Takashima & Samimy, nanosecond pulse surface discharges "
        "for high-speed flow control (AIAA)",
        "checked: the abstract (experts.arizona.edu) says ns-pulse discharges 'transfer little "
        "momentum to quiescent air', localized heating being the dominant mechanism",
    ),
)
