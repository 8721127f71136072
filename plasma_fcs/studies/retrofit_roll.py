"""Can plasma roll this aircraft? Its roll with plasma alone, and the authority Level 1 needs.

For a free-flight vehicle with plasma (a JSBSim aircraft with plasma retrofitted,
`plasma_fcs.vehicles.retrofit`, or the project's UAV), trimmed level at an airspeed and altitude:

* the plasma moment at the trim and the roll acceleration it gives (M / I_x, the model's own
  numbers, ``law/authority-rad_sec2``) and the roll-mode time constant of JSBSim's linearisation;
* the time to MIL-F-8785C's bank-angle change (Tables IXa/IXb/IXf, 3.3.4) for the aircraft's
  Class and each Category, FLOWN: full plasma command held from the trim (one side firing, the
  bang-bang law's first arc), the aircraft's own controls held at trim, the bank measured from
  the trim's bank; `math.inf` when it is not reached within the Level 3 time;
* the authority multiplier the Level 1 time needs, FLOWN: bisection on the model's authority
  scale (``plasma/authority-scale``, a factor on the moment) with a held-command run per step,
  started from the first-order closed form (`plasma_fcs.studies.sizing_physics
  .closed_form_multiplier`: I p' = k M - D p, D = I / tau_R), which is reported beside it.

The multiplier is on the MOMENT. Whether a body force could give it is said too: a body force
k F' keeps the C_mu model's linear range only while k C_mu / C_mu_ref <= 4
(`plasma_fcs.vehicles.retrofit_model`); beyond that no body force gives it in the model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.grading import milspec
from plasma_fcs.grading.milspec_longitudinal import class_from_weight
from plasma_fcs.studies.flown_multiplier import (
    flown_multiplier,
    physical_bound,
    time_to_bank_s,
)
from plasma_fcs.studies.sizing_physics import closed_form_multiplier
from plasma_fcs.vehicles.paper_tunnel import CMU_SATURATION_RATIO

__all__ = ["CategoryRoll", "RetrofitRoll", "retrofit_roll", "time_to_bank_s"]

#: Standard gravity, m/s^2 (a trim's weight to its mass).
G_M_S2 = 9.80665


@dataclass(frozen=True)
class CategoryRoll:
    """Roll performance in one Category.

    Attributes
    ----------
    category : str
        MIL-F-8785C Flight Phase Category, A, B or C.
    bank_change_deg : float
        The bank-angle change the times are for, deg.
    limits_s : tuple of float
        The Level 1, 2 and 3 times, s.
    time_s : float
        Time to the bank change with plasma alone at today's authority, s (inf: not within the
        Level 3 time).
    bank_at_level1_time_deg : float
        The bank change plasma alone reaches in the Level 1 time, deg.
    level : int or None
        The Level it meets (None: beyond Level 3).
    multiplier_closed_form : float
        The first-order closed form of the Level 1 multiplier.
    multiplier_flown : float
        The flown Level 1 multiplier (`plasma_fcs.studies.flown_multiplier`, to
        `MULTIPLIER_REL_TOL`); NaN beyond the vehicle's physical bound (`RetrofitRoll
        .multiplier_bound`).
    """

    category: str
    bank_change_deg: float
    limits_s: tuple[float, float, float]
    time_s: float
    bank_at_level1_time_deg: float
    level: int | None
    multiplier_closed_form: float
    multiplier_flown: float


@dataclass(frozen=True)
class RetrofitRoll:
    """The answer for one aircraft at one trim (see the module docstring).

    Attributes
    ----------
    vehicle : str
        Its name.
    airspeed_m_s, altitude_m : float
        The trim's true airspeed, m/s, and altitude, m.
    flight_class : str
        The MIL-F-8785C Class graded (from the weight unless given).
    weight_kg : float
        Its mass at the trim, kg.
    moment_Nm : float
        Plasma moment at the trim, one side firing, today's authority, N m.
    ixx_kg_m2 : float
        Roll inertia, kg m^2.
    roll_acceleration_rad_s2 : float
        M / I_x, rad/s^2.
    roll_tau_s : float
        Roll-mode time constant, s.
    cmu_ratio : float
        C_mu / C_mu_ref of the banks at the trim (the C_mu model's linear range ends at 4).
    categories : tuple of CategoryRoll
    multiplier_bound : float
        The physical bound the flown search goes up to
        (`plasma_fcs.studies.flown_multiplier.physical_bound`: the wing's whole section lift
        range over a half span at this trim).
    """

    vehicle: str
    airspeed_m_s: float
    altitude_m: float
    flight_class: str
    weight_kg: float
    moment_Nm: float
    ixx_kg_m2: float
    roll_acceleration_rad_s2: float
    roll_tau_s: float
    cmu_ratio: float
    categories: tuple[CategoryRoll, ...]
    multiplier_bound: float = math.inf

    def body_force_reachable(self, multiplier: float) -> bool:
        """Whether a body force ``multiplier`` times today's gives the moment ``multiplier``
        times today's within the C_mu model's linear range."""
        return multiplier * self.cmu_ratio <= CMU_SATURATION_RATIO


def retrofit_roll(
    vehicle,
    airspeed_m_s: float,
    altitude_m: float,
    *,
    flight_class: str | None = None,
    categories: tuple[str, ...] = ("A", "B", "C"),
    dt_s: float = 0.005,
) -> RetrofitRoll:
    """Trim ``vehicle`` and answer the module's questions (see the module docstring).

    Parameters
    ----------
    vehicle : Vehicle
        A free-flight vehicle with plasma.
    airspeed_m_s, altitude_m : float
        The trim, m/s and m.
    flight_class : str, optional
        MIL-F-8785C Class; default from the weight
        (`plasma_fcs.grading.milspec_longitudinal.class_from_weight`).
    categories : tuple of str
        Flight Phase Categories graded.
    dt_s : float
        JSBSim step of the flown rolls, s.

    The plasma lag is the vehicle's (`Vehicle.default_plasma_lag_s`: a retrofit's from its
    ``--plasma`` file).
    """
    check_range("dt_s", dt_s, 0.0, 0.05, low_open=True)
    if getattr(vehicle, "kind", None) == "free_flight" and not getattr(vehicle, "plasma", True):
        # a JSBSim aircraft as the wheel ships it: no plasma to roll with (FreeFlight would
        # refuse it as an engine error, not as the caller's choice of vehicle)
        raise InputError(
            f"vehicle: {getattr(vehicle, 'name', vehicle)} has no plasma banks; retrofit them "
            "first (plasma_fcs.vehicles.retrofit.retrofit(vehicle, plasma_file).vehicle)"
        )
    flight = FreeFlight(
        aircraft=vehicle,
        airspeed_m_s=airspeed_m_s,
        altitude_m=altitude_m,
        dt_s=dt_s,
        plasma_lag_s=vehicle.default_plasma_lag_s(airspeed_m_s),
    )
    bound = physical_bound(flight, vehicle.span_m, vehicle.chord_m)  # at the trim, unflown
    start_rad = float(flight.fly(lambda phi, p, target: 0.0, np.zeros(2)).phi_rad[0])
    moment = flight.nominal_moment_Nm
    ixx = flight.ixx_kg_m2
    accel = flight.nominal_authority_rad_s2
    cmu_ratio = flight.cmu_ratio
    # a JSBSim aircraft's trim carries its weight (the UAV's does not: give its Class)
    weight_kg = getattr(flight.trim, "weight_N", math.nan) / G_M_S2
    if flight_class is None and not math.isfinite(weight_kg):
        raise InputError(f"flight_class: {vehicle.name}'s trim gives no weight; name its Class")
    tau = float(flight.roll_time_constant_s())
    chosen = flight_class or class_from_weight(weight_kg)
    rows = []
    for category in categories:
        need = milspec.roll_performance(chosen, category)
        bank, limits = need.bank_change_deg, need.limits
        time = time_to_bank_s(flight, 1.0, bank, limits[2], start_rad)
        reached: list[float] = []
        time_to_bank_s(flight, 1.0, 180.0, limits[0], start_rad, reached)
        closed = float(closed_form_multiplier(moment, ixx, ixx / tau, limits[0], bank))
        flown = flown_multiplier(
            flight, bank, limits[0], bound=bound, guess=closed, start_rad=start_rad
        ).multiplier
        rows.append(
            CategoryRoll(category, bank, limits, time, reached[0], need.level(time), closed, flown)
        )
    return RetrofitRoll(
        vehicle=vehicle.name,
        airspeed_m_s=float(airspeed_m_s),
        altitude_m=float(altitude_m),
        flight_class=chosen,
        weight_kg=weight_kg,
        moment_Nm=moment,
        ixx_kg_m2=ixx,
        roll_acceleration_rad_s2=accel,
        roll_tau_s=tau,
        cmu_ratio=cmu_ratio,
        categories=tuple(rows),
        multiplier_bound=bound,
    )
