"""Free flight of the plasma UAV: trim envelope, modes, their cross-check and their grading.

Everything here flies `plasma_fcs.fdm.free_flight.FreeFlight` (JSBSim's FGTrim and FGLinearization) and
returns result objects; nothing prints. The nonlinear cross-checks fly the full 6-DOF model:

* roll subsidence: a full plasma command held from trim and released, elevator and throttle
  held; the roll root from Prony's method on the free response (`fitted_roll_tau_s`);
* Dutch roll and spiral: a rudder doublet from trim; zeta_d, omega_nd and the spiral root from
  the free response after it (sideslip, roll rate and bank angle together), by Prony's method
  (`plasma_fcs.grading.modes.response_roots`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from plasma_fcs.errors import JSBSimError, check_range
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.fdm.history import history_frame
from plasma_fcs.fdm.trim import TrimPoint
from plasma_fcs.grading import milspec
from plasma_fcs.grading.flying_qualities import Criterion, evaluate
from plasma_fcs.grading.modes import (
    Modes,
    Oscillation,
    classify,
    dutch_roll_from_roots,
    response_roots,
)
from plasma_fcs.grading.scaling import UNSCALED, CriteriaScaling
from plasma_fcs.runs.case import airspeed_range_m_s
from plasma_fcs.units import DEG_PER_RAD
from plasma_fcs.vehicles.builtin import choose, plasma_uav
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "AIRSPEED_RANGE_M_S",
    "DOUBLET_AMPLITUDE",
    "DOUBLET_HALF_S",
    "DUTCH_FIT_S",
    "fitted_lateral",
    "fitted_roll_tau_s",
    "FREE_FLIGHT_DT_S",
    "grade_free_flight",
    "grade_modes",
    "held_roll_history",
    "linear_modes",
    "modes",
    "modes_check",
    "ModesCheck",
    "ROLL_FIT_SAMPLE_S",
    "ROLL_FREE_FIT_S",
    "ROLL_HOLD_FIT_S",
    "ROLL_HOLD_S",
    "trim",
    "trim_sweep",
    "uav",
]

#: Trim airspeeds the model is built for, m/s: below 10 the wing's C_z table cannot carry the
#: weight, above 40 the tables leave the tunnel data's speed range far behind.
AIRSPEED_RANGE_M_S = (5.0, 40.0)
#: Step of the free-flight runs, s (the short period, 9 rad/s, is resolved 140 times a period).
FREE_FLIGHT_DT_S = 0.005
#: Roll fit: full command held for this long, s, then the free response fitted for this long, s,
#: sampled every ROLL_FIT_SAMPLE_S (the roll root, about 5/s, spans 20 samples).
ROLL_HOLD_FIT_S = 0.5
ROLL_FREE_FIT_S = 8.0
ROLL_FIT_SAMPLE_S = 0.01
#: Rudder doublet of the Dutch roll fit: +-amplitude (normalised) for half_s each, then free.
DOUBLET_AMPLITUDE = 0.1
DOUBLET_HALF_S = 0.4
#: Length of the free response fitted after the doublet, s (twenty Dutch roll periods, and long
#: enough for the slow spiral, 1/lambda_S about 25 s, to show in the bank angle).
DUTCH_FIT_S = 20.0
#: Held full command of the free-flight roll performance, s (longer than Table IXa's 3.4 s).
ROLL_HOLD_S = 6.0


@dataclass(frozen=True)
class ModesCheck:
    """The linearised modes and their nonlinear cross-checks at one airspeed."""

    trim: TrimPoint
    linear: Modes
    fitted_roll_tau_s: float
    fitted_dutch_roll: Oscillation
    fitted_spiral_root_1_s: float

    def to_dict(self) -> dict:
        return {
            "trim": self.trim.to_dict(),
            "linear": self.linear.to_dict(),
            "nonlinear": {
                "roll_tau_s": self.fitted_roll_tau_s,
                "spiral_root_1_s": self.fitted_spiral_root_1_s,
                "dutch_roll": {
                    "zeta": self.fitted_dutch_roll.zeta,
                    "omega_rad_s": self.fitted_dutch_roll.omega_rad_s,
                    "zeta_omega_rad_s": self.fitted_dutch_roll.zeta_omega_rad_s,
                },
            },
        }


def uav(
    airspeed_m_s: float | None = None,
    *,
    aircraft: str | Vehicle | None = None,
    tail: bool | None = None,
    verbose: bool = False,
    altitude_m: float = 100.0,
) -> FreeFlight:
    """A trimmed free-flight vehicle (default plasma_uav; ``tail=False``: the old spelling of
    plasma_uav_tailless) at ``airspeed_m_s`` (default the vehicle's reference airspeed;
    validated) and ``altitude_m`` (m, default 100); a trim failure raises `JSBSimError`."""
    chosen = choose(aircraft, tail=tail, default=plasma_uav)
    chosen.check_kind("free_flight", "aircraft")
    if airspeed_m_s is None:
        airspeed_m_s = chosen.reference_airspeed_m_s
    # the vehicle's own range: the UAVs' tunnel-data speeds, a retrofit's whatever it trims at
    check_range("airspeed_m_s", airspeed_m_s, *airspeed_range_m_s(chosen))
    return FreeFlight(
        airspeed_m_s=airspeed_m_s,
        dt_s=FREE_FLIGHT_DT_S,
        aircraft=chosen,
        verbose=verbose,
        altitude_m=check_range("altitude_m", altitude_m, 0.0, 30000.0),
    )


def trim(
    aircraft: str | Vehicle | None = None,
    airspeed_m_s: float | None = None,
    *,
    verbose: bool = False,
) -> TrimPoint:
    """JSBSim's level-flight trim (FGTrim, longitudinal) of a free-flight vehicle.

    Parameters
    ----------
    aircraft : str or Vehicle, optional
        A free-flight vehicle (`plasma_fcs.vehicles.builtin`: plasma_uav, the default, or
        plasma_uav_tailless) or its name.
    airspeed_m_s : float, optional
        Trim airspeed, m/s, in [5, 40]; default the vehicle's reference airspeed.
    verbose : bool
        Echo JSBSim's console output.

    Returns
    -------
    TrimPoint
        Alpha, theta, elevator, throttle and the residual accelerations.

    Raises
    ------
    InputError
        For a vehicle that does not fly free or an airspeed out of range.
    JSBSimError
        If the trim does not converge (the message names what did not).

    Examples
    --------
    >>> point = trim("plasma_uav")
    >>> round(point.alpha_deg, 1), round(point.airspeed_m_s, 6)
    (5.5, 15.0)
    """
    return uav(airspeed_m_s, aircraft=aircraft, verbose=verbose).trim


def modes(
    aircraft: str | Vehicle | None = None,
    airspeed_m_s: float | None = None,
    *,
    verbose: bool = False,
) -> Modes:
    """The classical modes of a free-flight vehicle from JSBSim's linearisation at its trim.

    The nonlinear cross-checks of the same modes (Prony fits of flown responses) are
    `modes_check`'s; the MIL-F-8785C Levels of these are `grade_modes`'.

    Parameters
    ----------
    aircraft : str or Vehicle, optional
        A free-flight vehicle or its name (default plasma_uav).
    airspeed_m_s : float, optional
        Trim airspeed, m/s, in [5, 40]; default the vehicle's reference airspeed.
    verbose : bool
        Echo JSBSim's console output.

    Returns
    -------
    Modes

    Examples
    --------
    >>> m = modes("plasma_uav")
    >>> round(float(m.roll_tau_s), 2), m.dutch_roll is not None
    (0.18, True)
    """
    return linear_modes(uav(airspeed_m_s, aircraft=aircraft, verbose=verbose))


def trim_sweep(
    speeds_m_s,
    *,
    aircraft: str | Vehicle | None = None,
    verbose: bool = False,
    altitude_m: float = 100.0,
) -> pd.DataFrame:
    """Trim at each speed: one row per speed; a speed that does not trim has NaNs and the reason.

    Examples
    --------
    >>> table = trim_sweep([8.0, 15])                           # doctest: +SKIP
    >>> list(table["trimmed"])                                    # doctest: +SKIP
    [False, True]
    """
    rows = []
    for v in speeds_m_s:
        try:
            row = uav(
                float(v), aircraft=aircraft, verbose=verbose, altitude_m=altitude_m
            ).trim.to_dict()
            row["trimmed"], row["reason"] = True, ""
        except JSBSimError as exc:
            row = {"airspeed_m_s": float(v), "trimmed": False, "reason": str(exc)}
        rows.append(row)
    return pd.DataFrame(rows)


def linear_modes(vehicle: FreeFlight) -> Modes:
    """The classical modes of JSBSim's linearisation at the vehicle's trim."""
    system, names = vehicle.state_space()
    return classify(system, names)


def fitted_roll_tau_s(vehicle: FreeFlight) -> float:
    """tau_R from the nonlinear response to a held full plasma command from trim.

    In free flight the held-command roll rate is not first order: the roll drives sideslip and
    the Dutch roll shows in it within a tenth of a second, so a first-order fit of the held
    response mixes the modes. The command is therefore held for `ROLL_HOLD_FIT_S` and released,
    and the free response after the release (roll rate and sideslip, a sum of the lateral modes'
    exponentials about the trim) is fitted by Prony's method; the roll root is -1/tau_R.
    """
    n_on = int(round(ROLL_HOLD_FIT_S / vehicle.dt_s))
    n_off = int(round(ROLL_FREE_FIT_S / vehicle.dt_s))
    plasma = np.concatenate([np.ones(n_on), np.zeros(n_off + 1)])
    trace = vehicle.fly_open_loop(plasma, np.zeros_like(plasma))
    stride = max(1, int(round(ROLL_FIT_SAMPLE_S / vehicle.dt_s)))
    start = n_on + 1
    signals = np.vstack(
        [trace.p_rad_s[start::stride] * DEG_PER_RAD, trace.extra["beta_deg"][start::stride]]
    )
    roots = response_roots(trace.time_s[start::stride], signals, order=5)
    # real roots the sampling resolves (|s| dt < 0.5), faster than the spiral's
    real = [r.real for r in roots if abs(r.imag) < 1e-6 and -0.5 / ROLL_FIT_SAMPLE_S < r.real < -1]
    if not real:
        raise ValueError(f"the response shows no roll subsidence root (roots {roots})")
    return -1.0 / min(real)


def fitted_lateral(vehicle: FreeFlight) -> tuple[Oscillation, float]:
    """Dutch roll (zeta_d, omega_nd) and spiral root (1/s) of the free response after a rudder
    doublet from trim: sideslip, roll rate and bank angle fitted together by Prony's method (the
    bank angle carries the slow spiral, the sideslip the Dutch roll)."""
    half = int(round(DOUBLET_HALF_S / vehicle.dt_s))
    free = int(round(DUTCH_FIT_S / vehicle.dt_s))
    rudder = np.concatenate(
        [np.full(half, DOUBLET_AMPLITUDE), np.full(half, -DOUBLET_AMPLITUDE), np.zeros(free + 1)]
    )
    trace = vehicle.fly_open_loop(np.zeros_like(rudder), rudder)
    start = 2 * half + 1
    # decimate to 20 Hz: the recurrence then spans the Dutch roll period with few coefficients
    stride = max(1, int(round(0.05 / vehicle.dt_s)))
    time = trace.time_s[start::stride]
    # the trim has beta = p = phi = 0: the free response is the sum of the lateral modes alone
    signals = np.vstack(
        [
            trace.extra["beta_deg"][start::stride],
            trace.p_rad_s[start::stride] * DEG_PER_RAD,
            trace.phi_rad[start::stride] * DEG_PER_RAD,
        ]
    )
    roots = response_roots(time, signals, order=5)
    dutch = dutch_roll_from_roots(roots)
    real = [r.real for r in roots if abs(r.imag) < 1e-6]
    if not real:
        raise ValueError(f"the response shows no spiral root (roots {roots})")
    return dutch, min(real, key=abs)


def modes_check(
    airspeed_m_s: float | None = None,
    *,
    aircraft: str | Vehicle | None = None,
    tail: bool | None = None,
    verbose: bool = False,
    altitude_m: float = 100.0,
) -> ModesCheck:
    """Linearised modes at ``airspeed_m_s`` with their nonlinear cross-checks.

    Examples
    --------
    >>> check = modes_check()                                     # doctest: +SKIP
    >>> round(check.linear.roll_tau_s, 2), round(check.fitted_roll_tau_s, 2)  # doctest: +SKIP
    (0.19, 0.18)
    """
    vehicle = uav(
        airspeed_m_s, aircraft=aircraft, tail=tail, verbose=verbose, altitude_m=altitude_m
    )
    linear = linear_modes(vehicle)
    dutch, spiral = fitted_lateral(vehicle)
    return ModesCheck(
        trim=vehicle.trim,
        linear=linear,
        fitted_roll_tau_s=fitted_roll_tau_s(vehicle),
        fitted_dutch_roll=dutch,
        fitted_spiral_root_1_s=spiral,
    )


def held_roll_history(
    vehicle: FreeFlight, command: float = 1.0, duration_s: float = ROLL_HOLD_S
) -> pd.DataFrame:
    """A held plasma command from trim in free flight (elevator and throttle at trim)."""
    trace = vehicle.hold(command, int(round(duration_s / vehicle.dt_s)))
    return history_frame(trace, vehicle.trim.alpha_deg)


def _criterion(
    name: str,
    value: float | None,
    requirement: milspec.Requirement,
    reason: str,
    unit: str | None = None,
) -> Criterion:
    limits = {
        f"level_{i}": v for i, v in enumerate(requirement.limits, start=1) if math.isfinite(v)
    }
    limits["sense"] = "no greater than" if requirement.sense == "max" else "at least"
    level = requirement.level(value) if value is not None else None
    return Criterion(
        name, value, unit or requirement.unit, level, limits, requirement.reference, reason
    )


def grade_modes(
    modes: Modes, flight_class: str, category: str, scaling: CriteriaScaling = UNSCALED
) -> list[Criterion]:
    """MIL-F-8785C Levels of the linearised lateral-directional modes (Tables VII, VIII, VI).

    Parameters
    ----------
    modes : Modes
        The modes (`modes`, or any linearisation's, `plasma_fcs.grading.modes.classify`).
    flight_class : str
        MIL-F-8785C aircraft class, "I" to "IV".
    category : str
        Flight phase category, "A", "B" or "C".
    scaling : CriteriaScaling
        The limits as written (default) or Froude-scaled (`plasma_fcs.grading.scaling`).

    Returns
    -------
    list of Criterion
        tau_R, the spiral, the Dutch roll's zeta, zeta omega and omega, and the roll-spiral
        oscillation (not evaluated: two real roots).

    Examples
    --------
    >>> m = Modes(roll_tau_s=0.19, spiral_root_1_s=-0.02, dutch_roll=Oscillation(0.2, 3.0),
    ...           short_period=None, phugoid=None, lateral_roots=(), longitudinal_roots=())
    >>> [(c.criterion, c.level) for c in grade_modes(m, "I", "B")][:2]
    [('tau_R', 1), ('spiral_time_to_double', 1)]
    """
    out = [
        _criterion(
            "tau_R",
            modes.roll_tau_s,
            scaling.apply(milspec.roll_mode_time_constant(flight_class, category)),
            "-1 / lambda_R of JSBSim's linearisation at trim",
        )
    ]
    spiral = scaling.apply(milspec.spiral_stability(category))
    t2 = modes.spiral_time_to_double_s
    out.append(
        _criterion(
            "spiral_time_to_double",
            None if math.isinf(t2) else t2,
            spiral,
            "ln 2 / lambda_S"
            if math.isfinite(t2)
            else "the spiral is stable (time to half "
            f"{modes.spiral_time_to_half_s:.3g} s): no divergence to grade",
        )
    )
    if math.isinf(t2):  # a stable spiral meets every Level of Table VIII
        out[-1] = Criterion(
            out[-1].criterion, None, "s", 1, out[-1].limits, out[-1].reference, out[-1].reason
        )
    zeta_r, zw_r, omega_r = (scaling.apply(r) for r in milspec.dutch_roll(flight_class, category))
    dr = modes.dutch_roll
    if dr is None:
        for name, req in (
            ("dutch_roll_zeta", zeta_r),
            ("dutch_roll_zeta_omega", zw_r),
            ("dutch_roll_omega", omega_r),
        ):
            out.append(
                Criterion(
                    name,
                    None,
                    req.unit,
                    None,
                    {},
                    req.reference,
                    "no lateral oscillatory pair: beyond Level 3",
                )
            )
    else:
        # Table VI's rise of the zeta_d omega_nd minimum with omega_nd^2 |phi/beta|_d above 20
        # (|phi/beta|_d from the Dutch roll's eigenvector; the plasma UAV stays below 20)
        phi_beta = modes.dutch_roll_phi_beta or 0.0
        rise = milspec.dutch_roll_phi_beta_increment(dr.omega_rad_s, phi_beta)
        zw_r = milspec.Requirement(
            tuple(lim + d for lim, d in zip(zw_r.limits, rise)),
            zw_r.unit,
            zw_r.sense,
            zw_r.reference,
        )
        product = dr.omega_rad_s**2 * phi_beta
        out += [
            _criterion("dutch_roll_zeta", dr.zeta, zeta_r, "zeta_d of the linearisation"),
            _criterion(
                "dutch_roll_zeta_omega",
                dr.zeta_omega_rad_s,
                zw_r,
                "zeta_d omega_nd of the linearisation; omega_nd^2 |phi/beta|_d = "
                f"{product:.3g} rad^2/s^2"
                + (f", minimum raised by {rise[0]:.3g}" if rise[0] else " (no rise below 20)"),
            ),
            _criterion(
                "dutch_roll_omega", dr.omega_rad_s, omega_r, "omega_nd of the linearisation"
            ),
        ]
    rs = scaling.apply(milspec.roll_spiral_oscillation())
    out.append(
        Criterion(
            "roll_spiral_oscillation",
            None,
            rs.unit,
            None,
            {},
            rs.reference,
            "not evaluated: roll and spiral are two real roots, no coupled "
            "roll-spiral oscillation (the requirement does not apply)",
        )
    )
    return out


def grade_free_flight(
    vehicle: FreeFlight,
    flight_class: str = "I",
    categories=milspec.CATEGORIES,
    scaling: CriteriaScaling = UNSCALED,
    speed_range: str | None = None,
) -> pd.DataFrame:
    """Every criterion for each Category: the modes, and the held-command roll in free flight
    (``scaling``: the limits as written or Froude-scaled).

    ``speed_range`` is MIL-F-8785C's for Classes III and IV (L, M, H; IV also VL): their roll
    performance in Categories A and B has one row per speed range (Tables IXb, IXf), so it is
    passed to the roll performance's grading; the modes' tables have none."""
    modes = linear_modes(vehicle)
    history = held_roll_history(vehicle)
    rows = []
    for category in categories:
        criteria = grade_modes(modes, flight_class, category, scaling)
        # roll performance flown; tau_R is the linearisation's (the held response in free flight
        # mixes the roll with the Dutch roll and the turn: no first-order fit describes it)
        criteria += [
            c
            for c in evaluate(history, flight_class, category, speed_range, scaling)
            if c.criterion == "roll_performance"
        ]
        for c in criteria:
            row = c.to_dict()
            row.update({"class": flight_class, "category": category, "level": c.level_label})
            rows.append(row)
    return pd.DataFrame(rows)
