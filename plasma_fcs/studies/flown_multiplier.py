"""The flown search for the plasma authority a free-flight vehicle needs, and its physical bound.

One search serves ``size --aircraft FREE_FLIGHT_VEHICLE`` (`plasma_fcs.studies
.envelope_free_flight.size_free_flight`) and "can plasma roll this aircraft"
(`plasma_fcs.studies.retrofit_roll`): the least multiplier k on the trim's plasma moment
(``plasma/authority-scale``) whose held full command (one side firing, the aircraft's own controls
at trim) banks the vehicle by a bank change within a time, from its trim's bank, by bisection on
flown JSBSim runs (`time_to_bank_s`).

**The bound** (`physical_bound`): a multiplier on the moment is a multiplier on the section lift
increment the banks make (the moment is linear in it, strip theory). No section gives more than
its whole lift range, taken as ``SECTION_LIFT_RANGE`` = 2 (about C_l -0.5 to 1.5 of a wing
without flaps: an ASSUMPTION, a round number for "the wing's whole lift range"). The most a
one-sided lift change could roll the vehicle is that range over a whole half wing, at the
vehicle's own reference chord c and span b, at the trim's dynamic pressure:

    M_max = qbar c dC_l,max (b/2)^2 / 2,

and the bound is k_max = M_max / M, M today's moment at the trim. It is per vehicle (its own
span, chord, trim and plasma moment) and favourable to the plasma (banks over the whole half
span; real banks reach dC_l,max at a smaller k), so a multiplier beyond it is unreachable by any
body force, bank layout or actuator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "MULTIPLIER_REL_TOL",
    "SECTION_LIFT_RANGE",
    "FlownMultiplier",
    "flown_multiplier",
    "physical_bound",
    "time_to_bank_s",
]

#: Relative width the bisection stops at (the multiplier to 0.1 %; a flown answer is no better
#: than its time step).
MULTIPLIER_REL_TOL = 1e-3
#: A wing section's whole lift range, dC_l (ASSUMED, module docstring).
SECTION_LIFT_RANGE = 2.0
#: The smallest multiplier the search goes down to when today's authority already meets it.
MIN_MULTIPLIER = 1e-6


def physical_bound(flight, span_m: float, chord_m: float) -> float:
    """k_max = qbar c dC_l,max (b/2)^2 / (2 M) (module docstring) for ``flight`` at its trim;
    ``span_m`` b and ``chord_m`` c the vehicle's, m.

    Examples
    --------
    >>> class Trim:  # 1000 Pa, 1 N m today
    ...     qbar_Pa, nominal_moment_Nm = 1000.0, 1.0
    >>> physical_bound(Trim(), 10.0, 1.0)  # 1000 * 1 * 2 * 25 / 2
    25000.0
    """
    moment = abs(float(flight.nominal_moment_Nm))
    most = float(flight.qbar_Pa) * chord_m * SECTION_LIFT_RANGE * (span_m / 2.0) ** 2 / 2.0
    return most / moment if moment > 0 else math.inf


def time_to_bank_s(
    flight,
    scale: float,
    bank_deg: float,
    window_s: float,
    start_rad: float = 0.0,
    reached: list | None = None,
) -> float:
    """Time for full plasma (command +1, held) at authority ``scale`` to bank ``flight`` by
    ``bank_deg`` from the bank it starts at, ``start_rad`` (its trim's), s, linearly
    interpolated between steps; `math.inf` if not within ``window_s``. ``reached``: a list the
    bank change at the run's end (deg) is appended to."""
    flight.set_authority(scale)
    try:
        n = int(math.ceil(window_s / flight.dt_s))
        goal = start_rad + math.radians(bank_deg)
        trace = flight.fly(lambda phi, p, target: 1.0, np.zeros(n + 1), until_beyond_rad=goal)
    finally:
        flight.set_authority(1.0)
    phi = trace.phi_rad
    if reached is not None:
        reached.append(math.degrees(phi[-1] - start_rad))
    if phi[-1] < goal:
        return math.inf
    k = len(phi) - 1
    t = trace.time_s
    return float(t[k - 1] + (goal - phi[k - 1]) / (phi[k] - phi[k - 1]) * (t[k] - t[k - 1]))


@dataclass(frozen=True)
class FlownMultiplier:
    """The answer of `flown_multiplier`.

    Attributes
    ----------
    multiplier : float
        The least multiplier that reaches the bank change in time (NaN beyond ``bound``).
    bound : float
        The physical bound searched up to (`physical_bound`).
    flights : int
        Flown JSBSim runs.
    """

    multiplier: float
    bound: float
    flights: int

    @property
    def reachable(self) -> bool:
        return math.isfinite(self.multiplier)


def flown_multiplier(
    flight,
    bank_deg: float,
    limit_s: float,
    *,
    bound: float,
    guess: float = 1.0,
    start_rad: float = 0.0,
) -> FlownMultiplier:
    """The least authority scale whose held full command banks ``flight`` by ``bank_deg``
    within ``limit_s`` from ``start_rad``: bracketed around ``guess`` (e.g. the closed form),
    then bisected to `MULTIPLIER_REL_TOL`; NaN when even ``bound`` (`physical_bound`) does not
    reach it."""
    flights = 0

    def reaches(scale: float) -> bool:
        nonlocal flights
        flights += 1
        return time_to_bank_s(flight, scale, bank_deg, limit_s, start_rad) <= limit_s

    guess = min(max(float(guess), MIN_MULTIPLIER), bound) if math.isfinite(guess) else 1.0
    lo, hi = guess / 1.5, min(guess * 1.5, bound)
    while lo > MIN_MULTIPLIER and reaches(lo):
        hi, lo = lo, lo / 2.0
    while not reaches(hi):
        if hi >= bound:
            return FlownMultiplier(math.nan, bound, flights)
        lo, hi = hi, min(hi * 2.0, bound)
    while hi - lo > MULTIPLIER_REL_TOL * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if reaches(mid) else (mid, hi)
    return FlownMultiplier(hi, bound, flights)
