"""The `Vehicle` record: what an aircraft is, to the rest of the package.

A vehicle is a value: the JSBSim files that fly it, its reference numbers (airspeed, span,
chord) and what it can do (plasma banks, sensors, a tail). Everything that depends on which
aircraft is flown asks the vehicle, never a module constant: the default plasma lag comes from
its chord and airspeed, and a setting that does not apply is refused by asking it
(`Vehicle.check_supports`), in the package's keyword wording (the command line translates the
keyword into its flag, `plasma_fcs.cli.errors`). The built-in four live in
`plasma_fcs.vehicles.builtin`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.vehicles.actuator import BODY_FORCE_RANGE_N_PER_M, POWER_RANGE_W_PER_M
from plasma_fcs.vehicles.dbd import PAPER_BODY_FORCE_N_PER_M, PAPER_POWER_W_PER_M

__all__ = [
    "CHORD_RANGE_M",
    "FEATURES",
    "KINDS",
    "LAG_CONVECTIVE_TIMES",
    "PAPER_PLASMA_POWER_W",
    "PLASMA_POWER_RANGE_W",
    "REFERENCE_AIRSPEED_RANGE_M_S",
    "SPAN_RANGE_M",
    "Vehicle",
]

#: How a vehicle flies: on the roll rig (the wing rolls about one axis in a fixed freestream) or
#: in 6-DOF free flight from a JSBSim trim.
KINDS = ("rig", "free_flight")
#: What a vehicle may be able to do, each with the words of a refusal ("has no ...").
FEATURES = {"plasma": "plasma banks", "sensors": "sensor system", "tail": "tail"}
#: Reference airspeed, m/s: positive, and at most 1000 m/s (about Mach 3 at sea level), beyond
#: which nothing this package grades (MIL-F-8785C's classes) flies.
REFERENCE_AIRSPEED_RANGE_M_S = (0.0, 1000.0)
#: Span, m: positive, at most 100 m (the largest aircraft built span under 120 m; 100 m keeps a
#: typo of a factor ten from a 11 m Cessna out).
SPAN_RANGE_M = (0.0, 100.0)
#: Mean aerodynamic chord, m: positive, at most 30 m (the longest of the airplanes the jsbsim
#: wheel ships: Concorde 27.7 m, XB-70 23.9 m; its airships, ZLT-NT 75 m, are no airplanes
#: MIL-F-8785C grades).
CHORD_RANGE_M = (0.0, 30.0)
#: Default plasma lag of the physical dynamics, in convective times c / U. ASSUMPTION: the paper
#: gives none. A DBD actuator's body force follows its voltage within a few AC cycles (4.7 kHz:
#: well under a millisecond); what lags is the flow, the separated shear layer reattaching or
#: separating again, which takes the order of a few convective times c / U (0.02 s at 15 m/s).
LAG_CONVECTIVE_TIMES = 2.0
#: The paper's electrical power while plasma is on, W (22 kV, 180 W, 4.7 kHz; read as the tunnel
#: model's supply for its 0.2 m of span, `plasma_fcs.vehicles.dbd`): the built-in vehicles', so
#: that the paper reproduction's energies are the paper's.
PAPER_PLASMA_POWER_W = 180.0
#: Electrical power of one side's banks while on, W: positive, at most 10 MW (100 kW/m, the
#: actuator record's ceiling, over a 100 m span).
PLASMA_POWER_RANGE_W = (0.0, 1.0e7)


@dataclass(frozen=True)
class Vehicle:
    """One aircraft the package can fly: frozen, validated at construction.

    Parameters
    ----------
    name : str
        The vehicle's name, as ``--aircraft`` takes it (e.g. ``"plasma_wing"``).
    model : str
        JSBSim model name: the folder and file stem under ``aircraft/``.
    initial_condition : str
        The initial-condition file, ``"<aircraft folder>/<file stem>"`` under ``aircraft/``
        (a vehicle may fly another model's, e.g. ``"plasma_wing/rig_wings_level"``).
    kind : {"rig", "free_flight"}
        On the roll rig or in 6-DOF free flight.
    reference_airspeed_m_s : float
        The airspeed its data were taken at and its runs default to, m/s, in (0, 1000].
    span_m : float
        Wing span, m, in (0, 100].
    chord_m : float
        Mean aerodynamic chord, m, in (0, 30].
    plasma : bool
        Whether it carries plasma banks (the roll effector).
    sensors : bool
        Whether its model carries the sensor system (noise, quantisation, delay).
    tail : bool
        Whether it has a tail (a fin's lateral-directional contribution).
    root : Path or None
        JSBSim root folder holding ``aircraft/``; None: the package's own.
    description : str
        One line for people.
    plasma_power_W : float
        Electrical power while one side's banks are on, W, in (0, 1e7]: the actuator's power
        per metre of span times one side's bank length (`plasma_fcs.vehicles.dbd.side_power_W`);
        default the paper's 180 W (`PAPER_PLASMA_POWER_W`). The law fires one side at a time,
        so a run's plasma energy is this times its time with plasma on. With banks that differ
        by side (a retrofit's ``side`` key) it is the left side's (positive command).
    plasma_power_right_W : float or None
        The right side's (negative command), W, where it differs; None: the same as the left.
    plasma_body_force_N_per_m, plasma_power_W_per_m : float
        The actuator's body force, N/m, and electrical power, W/m, per metre of span, in
        (0, 1e7]: a retrofit's from its ``--plasma`` file; default the paper's
        (`plasma_fcs.vehicles.dbd.PAPER_BODY_FORCE_N_PER_M`, an ESTIMATE, and
        `PAPER_POWER_W_PER_M`, 900 W/m, an ASSUMPTION), which the project's own airframes'
        plasma coefficients were read at. ``size`` turns its multiplier into these.

    Raises
    ------
    InputError
        If a field is out of its range; the message names the field and the range.

    Examples
    --------
    >>> wing = Vehicle(name="w", model="plasma_wing", initial_condition="plasma_wing/rig_wings_level",
    ...                kind="rig", reference_airspeed_m_s=20.0, span_m=4.0, chord_m=0.4)
    >>> round(wing.default_plasma_lag_s(), 3)          # 2 c / U
    0.04
    >>> wing.supports("sensors")
    False
    """

    name: str
    model: str
    initial_condition: str
    kind: str
    reference_airspeed_m_s: float
    span_m: float
    chord_m: float
    plasma: bool = True
    sensors: bool = False
    tail: bool = False
    root: Path | None = None
    description: str = ""
    plasma_power_W: float = PAPER_PLASMA_POWER_W
    plasma_power_right_W: float | None = None
    plasma_body_force_N_per_m: float = PAPER_BODY_FORCE_N_PER_M
    plasma_power_W_per_m: float = PAPER_POWER_W_PER_M

    def __post_init__(self) -> None:
        for field in ("name", "model"):
            value = getattr(self, field)
            if not isinstance(value, str) or not value or "/" in value or value != value.strip():
                raise InputError(f"{field} must be a non-empty name without '/', got {value!r}")
        folder, _, stem = str(self.initial_condition).partition("/")
        if not folder or not stem or "/" in stem:
            raise InputError(
                "initial_condition must be '<aircraft folder>/<file stem>', got "
                f"{self.initial_condition!r}"
            )
        if self.kind not in KINDS:
            raise InputError(f"kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        for field, bounds in (
            ("reference_airspeed_m_s", REFERENCE_AIRSPEED_RANGE_M_S),
            ("span_m", SPAN_RANGE_M),
            ("chord_m", CHORD_RANGE_M),
            ("plasma_power_W", PLASMA_POWER_RANGE_W),
            ("plasma_power_right_W", PLASMA_POWER_RANGE_W),
            # the actuator's own ranges (a body force was once checked against watts)
            ("plasma_body_force_N_per_m", BODY_FORCE_RANGE_N_PER_M),
            ("plasma_power_W_per_m", POWER_RANGE_W_PER_M),
        ):
            if getattr(self, field) is None and field == "plasma_power_right_W":
                continue
            object.__setattr__(
                self, field, check_range(field, getattr(self, field), *bounds, low_open=True)
            )
        for field in FEATURES:
            if not isinstance(getattr(self, field), bool):
                raise InputError(f"{field} must be True or False, got {getattr(self, field)!r}")
        if self.root is not None:
            object.__setattr__(self, "root", Path(self.root))

    # --- its files ----------------------------------------------------------------------------
    @property
    def ic_file(self) -> str:
        """The initial-condition file as JSBSim's ``load_ic`` takes it: relative to the model's
        own folder (``../<folder>/<stem>`` when it is another model's)."""
        folder, _, stem = self.initial_condition.partition("/")
        return stem if folder == self.model else f"../{folder}/{stem}"

    # --- what it can do -----------------------------------------------------------------------
    def supports(self, feature: str) -> bool:
        """Whether the vehicle has ``feature``, one of `FEATURES` ("plasma", "sensors", "tail")."""
        if feature not in FEATURES:
            raise InputError(f"feature must be one of {', '.join(FEATURES)}, got {feature!r}")
        return bool(getattr(self, feature))

    def check_supports(self, feature: str, keyword: str | None = None) -> None:
        """Refuse a setting that needs ``feature`` if the vehicle lacks it.

        Parameters
        ----------
        feature : str
            One of `FEATURES`.
        keyword : str, optional
            The setting's keyword, the subject of the message; default the feature's name.

        Raises
        ------
        InputError
            ``"<keyword>: the vehicle '<name>' has no <feature>"``.

        Examples
        --------
        >>> uav = Vehicle(name="u", model="plasma_uav", initial_condition="plasma_uav/uav_level_15",
        ...               kind="free_flight", reference_airspeed_m_s=20.0, span_m=4.0, chord_m=0.4)
        >>> uav.check_supports("sensors")
        Traceback (most recent call last):
        ...
        plasma_fcs.errors.InputError: sensors: the vehicle 'u' has no sensor system
        """
        if not self.supports(feature):
            self.refuse(keyword or feature, f"has no {FEATURES[feature]}")

    @property
    def flies_uav_inner_loops(self) -> bool:
        """Whether the plasma UAV's inner loops (``Systems/uav_autopilot.xml``: pitch by the
        elevator, airspeed by the throttle, the rudder coordinator), whose gains were designed
        for it, may fly this vehicle in turbulence: the project's own vehicles, built in or
        described by a TOML file, share them; a JSBSim aircraft's are not its own (False)."""
        return True

    def check_kind(self, kind: str, keyword: str) -> None:
        """Refuse the setting ``keyword`` unless the vehicle is of ``kind`` (one of `KINDS`).

        Examples
        --------
        >>> wing = Vehicle(name="w", model="plasma_wing",
        ...                initial_condition="plasma_wing/rig_wings_level", kind="rig",
        ...                reference_airspeed_m_s=20.0, span_m=4.0, chord_m=0.4)
        >>> wing.check_kind("rig", "roll_axis")          # applies: nothing happens
        """
        if kind not in KINDS:
            raise InputError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
        if self.kind != kind:
            what = "flies on the roll rig" if self.kind == "rig" else "flies free"
            self.refuse(keyword, f"{what} (it applies to {kind.replace('_', ' ')} vehicles)")

    def refuse(self, keyword: str, reason: str) -> None:
        """Raise `InputError` ``"<keyword>: the vehicle '<name>' <reason>"``: a setting that does
        not apply to this vehicle, in keyword wording."""
        raise InputError(f"{keyword}: the vehicle {self.name!r} {reason}")

    # --- the defaults that follow from it -----------------------------------------------------
    def default_plasma_lag_s(self, airspeed_m_s: float | None = None) -> float:
        """The physical dynamics' default plasma lag, s: `LAG_CONVECTIVE_TIMES` convective times
        c / U at ``airspeed_m_s`` (default the reference airspeed)."""
        airspeed = self.reference_airspeed_m_s if airspeed_m_s is None else airspeed_m_s
        return LAG_CONVECTIVE_TIMES * self.chord_m / airspeed

    def to_dict(self) -> dict:
        """The record as plain values (JSON-ready)."""
        return {
            "name": self.name,
            "model": self.model,
            "initial_condition": self.initial_condition,
            "kind": self.kind,
            "reference_airspeed_m_s": self.reference_airspeed_m_s,
            "span_m": self.span_m,
            "chord_m": self.chord_m,
            "plasma": self.plasma,
            "sensors": self.sensors,
            "tail": self.tail,
            "root": None if self.root is None else str(self.root),
            "description": self.description,
            "plasma_power_W": self.plasma_power_W,
            "plasma_power_right_W": self.plasma_power_right_W,
            "plasma_body_force_N_per_m": self.plasma_body_force_N_per_m,
            "plasma_power_W_per_m": self.plasma_power_W_per_m,
        }
