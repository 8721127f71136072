"""What to fly: a frozen, validated description of one run.

Every range below is checked when a `Case` is built, and the error names the parameter and its
allowed range. Angles are in degrees at this edge (the user's unit), converted to radians inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from plasma_fcs.errors import InputError, check_choice, check_range
from plasma_fcs.laws.bang_bang import LAW_NAMES
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.vehicles.actuator import PLASMA_SCALINGS
from plasma_fcs.vehicles.builtin import BUILTIN, DEFAULT, WING_OF_VEHICLE, choose
from plasma_fcs.vehicles.resources import WINGS
from plasma_fcs.vehicles.vehicle import LAG_CONVECTIVE_TIMES, Vehicle

__all__ = [
    "AIRSPEED_RANGE_M_S",
    "airspeed_range_m_s",
    "ALPHA_RANGE_DEG",
    "Case",
    "CHORD_M",
    "DT_RANGE_S",
    "DURATION_RANGE_S",
    "DYNAMICS",
    "HOLD_BAND_RANGE_DEG",
    "LAG_CONVECTIVE_TIMES",
    "LAG_RANGE_S",
    "MAX_SINE_CYCLES_PER_STEP",
    "MIN_ABS_TARGET_DEG",
    "ROLL_AXES",
    "TARGET_RANGE_DEG",
    "WHOLE_STEP_TOLERANCE",
    "WINGS",
]

#: Angle of attack: the plasma moment must be positive (it vanishes at 0 deg and changes sign
#: below, where a law that assumes a = M / I_x > 0 is meaningless) and the tables end at +-180 deg;
#: the paper's data reach 24 deg, the reconstruction is trusted to 30 deg.
ALPHA_RANGE_DEG = (1.0, 30.0)
#: Target bank angle, from wings level. Phi is JSBSim's Euler angle, which wraps at +-180 deg.
TARGET_RANGE_DEG = (-90.0, 90.0)
#: Smallest target magnitude, deg: the metrics' bands are fractions of the commanded change (the
#: arrival band is 0.1 % of it), and below 0.01 deg (a 1e-5 deg band) they drown in the
#: integration's rounding; a target of 1e-310 deg made them infinite.
MIN_ABS_TARGET_DEG = 0.01
#: How far from a whole number of steps a sensor delay may be, in steps: the delay is flown in
#: whole steps (`Sensors.delay_steps`), and decimal delays and steps (0.003 / 0.001) are not
#: exact in binary floating point, by far less than this.
WHOLE_STEP_TOLERANCE = 1e-6
#: The paper's case is 15 m/s and the tables are the 15 m/s tunnel data; the plasma increment
#: follows the airspeed through its C_mu (`plasma_scaling`), saturating below 7.5 m/s. Outside
#: 5-40 m/s the Reynolds number (1e5-8e5 on the 0.3 m chord) leaves the tunnel data's regime.
AIRSPEED_RANGE_M_S = (5.0, 40.0)


def airspeed_range_m_s(vehicle=None) -> tuple[float, float]:
    """The airspeeds a case may fly on ``vehicle``, m/s: `AIRSPEED_RANGE_M_S` on the project's
    own aircraft (their tunnel data's regime); on a JSBSim aircraft with plasma retrofitted,
    whatever its trim takes (`plasma_fcs.fdm.aircraft.AIRSPEED_RANGE_M_S`: its own
    aerodynamics, and the retrofit's C_mu model, hold at its speeds)."""
    from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

    if isinstance(vehicle, JSBSimVehicle):
        from plasma_fcs.fdm.aircraft import AIRSPEED_RANGE_M_S as AIRCRAFT_RANGE_M_S

        return AIRCRAFT_RANGE_M_S
    return AIRSPEED_RANGE_M_S


#: Step: 0 < dt <= 0.05 s (50 ms is already coarse against a 1.5 s manoeuvre).
DT_RANGE_S = (0.0, 0.05)
#: Duration: 0 < T <= 3600 s.
DURATION_RANGE_S = (0.0, 3600.0)
DYNAMICS = ("paper", "physical")
#: Plasma authority against airspeed. "cmu" (default): the increment scales with the actuator's
#: momentum coefficient C_mu ~ 1/qbar, linear below a saturation (aircraft XML, before the axes),
#: so the moment stays about constant; "constant": the 15 m/s coefficient at every speed, moment
#: ~ qbar. Identical at 15 m/s.
#: Reading of the tunnel data: "ar3" (default) the AR-3 tunnel model's coefficients as measured,
#: the paper's own reading; "ar10" converted to the AR-10 simulation wing by Helmbold's slope
#: (5.16 against 3.37 /rad, the plasma increment by the same factor, C_lp recalibrated to R1).
ROLL_AXES = ("wind", "body")
#: Plasma on/off lag: 0 (instantaneous, the paper) to 1 s.
LAG_RANGE_S = (0.0, 1.0)
#: Default plasma lag of the physical dynamics, in convective times c / U
#: (`plasma_fcs.vehicles.vehicle.LAG_CONVECTIVE_TIMES`, with its reason): the vehicle's
#: `Vehicle.default_plasma_lag_s`.
#: Hold band of the "hold" law: (0, 5] deg; default 0.05 deg.
HOLD_BAND_RANGE_DEG = (0.0, 5.0)
#: The paper's chord, m (the default vehicle's; a case's own is ``case.vehicle.chord_m``).
CHORD_M = DEFAULT.chord_m
#: The sinusoidal authority is sampled once per step (at mid-step): at least ten steps a period.
MAX_SINE_CYCLES_PER_STEP = 0.1


@dataclass(frozen=True)
class Case:
    """One roll manoeuvre from wings level at rest.

    Parameters
    ----------
    alpha_deg : float
        Angle of attack, deg, in [1, 30].
    target_deg : float
        Commanded bank angle, deg, in [-90, 90], at least 0.01 deg from 0.
    airspeed_m_s : float or None
        Freestream speed, m/s, in [5, 40]; None (default): the vehicle's reference airspeed
        (15 m/s on every built-in). A float after construction.
    dt_s : float
        JSBSim step and law period, s, in (0, 0.05].
    duration_s : float or None
        Length of the run, s, in (0, 3600] and at least ``dt_s``; None picks 2 T* + 1 s from the nominal
        minimum time T* of the model (long enough to settle).
    law : str
        Control law, one of `LAW_NAMES`.
    authority : Authority
        True plasma authority of the run (the law assumes the nominal one).
    dynamics : {"paper", "physical"}
        The paper's dynamics (no roll damping) or strip theory with roll damping.
    roll_axis : {"wind", "body"}
        Roll about the freestream (alpha constant, the paper) or the body axis (alpha into beta).
    plasma_lag_s : float or None
        First-order plasma lag, s, in [0, 1]; None: 0 for the paper dynamics, the vehicle's 2 c / U
        (0.04 s at 15 m/s) for the physical ones.
    hold_band_deg : float
        Half-width of the hold law's band, deg, in (0, 5].
    plasma_scaling : {"cmu", "constant"}
        The plasma increment against airspeed: scaled with C_mu (default; the moment stays about
        constant) or the 15 m/s coefficient held (moment ~ qbar). The same at 15 m/s.
    wing : {"ar3", "ar10"} or None
        The old spelling of ``aircraft``: the tunnel data as measured on the AR-3 model (ar3,
        plasma_wing) or converted to the AR-10 simulation wing by Helmbold's slope (ar10,
        plasma_wing_ar10). After construction: the vehicle's reading (`WING_OF_VEHICLE`).
    sensors : Sensors
        What the law reads (`plasma_fcs.runs.sensors`); default: the true state.
    aircraft : str or Vehicle or None
        The vehicle (`plasma_fcs.vehicles.builtin`); None (default): from ``wing``, else the
        paper's rig, plasma_wing. After construction: a built-in's name, or the `Vehicle`.

    Raises
    ------
    InputError
        For a value out of its range (the message names the field and the range), or
        ``aircraft`` and ``wing`` naming different vehicles.

    Examples
    --------
    >>> Case(alpha_deg=12.0, target_deg=10.0).dt_s
    0.001
    >>> Case(aircraft="plasma_wing_ar10") == Case(wing="ar10")
    True
    """

    alpha_deg: float = 12.0
    target_deg: float = 10.0
    airspeed_m_s: float | None = None
    dt_s: float = 0.001
    duration_s: float | None = None
    law: str = "paper"
    authority: Authority = Authority()
    dynamics: str = "paper"
    roll_axis: str = "wind"
    plasma_lag_s: float | None = None
    hold_band_deg: float = 0.05
    plasma_scaling: str = "cmu"
    wing: str | None = None
    sensors: Sensors = Sensors()
    aircraft: str | Vehicle | None = None

    def __post_init__(self) -> None:
        chosen = choose(self.aircraft, wing=self.wing)
        # one spelling after construction, whichever was given: equal cases compare equal
        builtin = BUILTIN.get(chosen.name) == chosen
        object.__setattr__(self, "aircraft", chosen.name if builtin else chosen)
        object.__setattr__(self, "wing", WING_OF_VEHICLE.get(chosen.name) if builtin else None)
        if self.airspeed_m_s is None:
            object.__setattr__(self, "airspeed_m_s", chosen.reference_airspeed_m_s)
        check_range("alpha_deg", self.alpha_deg, *ALPHA_RANGE_DEG)
        check_range("target_deg", self.target_deg, *TARGET_RANGE_DEG)
        if abs(float(self.target_deg)) < MIN_ABS_TARGET_DEG:
            raise InputError(
                f"target_deg must be at least {MIN_ABS_TARGET_DEG:g} deg away from 0, "
                f"in [-90, 90] (the roll starts at 0), got {self.target_deg!r}"
            )
        check_range("airspeed_m_s", self.airspeed_m_s, *airspeed_range_m_s(chosen))
        check_range("dt_s", self.dt_s, *DT_RANGE_S, low_open=True)
        if self.duration_s is not None:
            check_range("duration_s", self.duration_s, *DURATION_RANGE_S, low_open=True)
            if float(self.duration_s) < float(self.dt_s):
                raise InputError(
                    f"duration_s must be at least one step, dt_s = {self.dt_s:g} s; "
                    f"got {self.duration_s:g} s"
                )
        check_choice("law", self.law, LAW_NAMES)
        if not isinstance(self.authority, Authority):
            raise InputError("authority must be an Authority")
        if self.authority.sine_freq_hz * self.dt_s > MAX_SINE_CYCLES_PER_STEP:
            raise InputError(
                f"authority sine frequency must be at most "
                f"{MAX_SINE_CYCLES_PER_STEP:g} / dt_s = "
                f"{MAX_SINE_CYCLES_PER_STEP / self.dt_s:g} Hz at dt_s = {self.dt_s:g} s "
                f"(ten steps per period), got {self.authority.sine_freq_hz:g} Hz"
            )
        check_choice("dynamics", self.dynamics, DYNAMICS)
        check_choice("roll_axis", self.roll_axis, ROLL_AXES)
        if self.plasma_lag_s is not None:
            check_range("plasma_lag_s", self.plasma_lag_s, *LAG_RANGE_S)
        check_range("hold_band_deg", self.hold_band_deg, *HOLD_BAND_RANGE_DEG, low_open=True)
        check_choice("plasma_scaling", self.plasma_scaling, PLASMA_SCALINGS)
        if not isinstance(self.sensors, Sensors):
            raise InputError("sensors must be a Sensors")
        steps = self.sensors.delay_s / self.dt_s
        if abs(steps - round(steps)) > WHOLE_STEP_TOLERANCE:
            raise InputError(
                f"delay_s must be a whole number of steps of dt_s = {self.dt_s:g} s, got "
                f"{self.sensors.delay_s:g} s ({steps:g} steps)"
            )

    @property
    def lag_s(self) -> float:
        """The plasma lag in force, s (the default of the dynamics when none is given)."""
        if self.plasma_lag_s is not None:
            return float(self.plasma_lag_s)
        return (
            self.vehicle.default_plasma_lag_s(self.airspeed_m_s)
            if self.dynamics == "physical"
            else 0.0
        )

    @property
    def vehicle(self) -> Vehicle:
        """The vehicle the case flies."""
        return choose(self.aircraft)

    @property
    def target_rad(self) -> float:
        """Commanded bank angle, rad."""
        return math.radians(self.target_deg)

    def steps(self, duration_s: float) -> int:
        """Number of JSBSim steps that cover ``duration_s``."""
        return max(1, int(round(duration_s / self.dt_s)))
