"""Control laws: functions of the measured state, no JSBSim.

A law is built for one case by a factory (which fixes its parameters) and then called once per
step as ``law(phi_rad, p_rad_s, target_rad) -> u`` with u in {-1, 0, +1}: +1 the left bank on
(positive roll moment), -1 the right bank on, 0 both off.

The paper, damped and hold laws are stateless. The compensated law (and the adaptive one in
`plasma_fcs.laws.adaptive`) remembers the command it issued last and the previous roll rate: such a
law is an object with a ``reset()`` method, which the rig calls before every run, and its first
call after ``reset()`` is the command set before ``run_ic`` (it acts from t = 0).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from plasma_fcs.errors import check_range

__all__ = [
    "bang",
    "damped_law",
    "damped_switching_function",
    "hold_law",
    "Law",
    "LAW_NAMES",
    "paper_law",
    "paper_switching_function",
]

Law = Callable[[float, float, float], float]

LAW_NAMES = ("paper", "damped", "hold", "compensated", "adaptive")


def paper_switching_function(error_rad: float, p_rad_s: float, authority_rad_s2: float) -> float:
    """The paper's switching function s = e + p |p| / (2a), rad.

    Parameters
    ----------
    error_rad : float
        Bank-angle error phi - phi_T, rad.
    p_rad_s : float
        Roll rate, rad/s.
    authority_rad_s2 : float
        Roll acceleration of the plasma moment that the law assumes, a = M / I_x, rad/s^2.

    Examples
    --------
    >>> round(paper_switching_function(-0.1, 0.2, 0.2), 12)  # on the curve: -0.1 + 0.04/0.4
    0.0
    """
    return error_rad + p_rad_s * abs(p_rad_s) / (2.0 * authority_rad_s2)


def bang(switching: float, p_rad_s: float) -> float:
    """The bang-bang command of a switching function value: -sgn(s), and -sgn(p) on s = 0
    (0 at the target at rest)."""
    if switching < 0.0:
        return 1.0
    if switching > 0.0:
        return -1.0
    if p_rad_s < 0.0:
        return 1.0
    if p_rad_s > 0.0:
        return -1.0
    return 0.0


def paper_law(authority_rad_s2: float) -> Law:
    """The paper's time-optimal bang-bang law, its Eq. (criterion), for the double integrator.

    With s = phi + phi_dot |phi_dot| / (2a) - phi_T:
    u = +1 if s < 0, or s = 0 and phi_dot < 0;
    u = -1 if s > 0, or s = 0 and phi_dot > 0.
    The paper leaves s = 0 with phi_dot = 0 open: that state is the target at rest, and the law
    returns 0 (both banks off) there.

    Parameters
    ----------
    authority_rad_s2 : float
        The nominal roll acceleration a = M / I_x the law assumes, rad/s^2 (> 0).

    Returns
    -------
    callable
        ``law(phi_rad, p_rad_s, target_rad) -> u``.

    Examples
    --------
    >>> law = paper_law(0.31)
    >>> law(0.0, 0.0, 0.1745), law(0.2, 0.0, 0.1745)
    (1.0, -1.0)
    """
    check_range(
        "authority_rad_s2", authority_rad_s2, 0.0, float("inf"), low_open=True, high_open=True
    )
    half_inverse = 0.5 / authority_rad_s2

    def law(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        # Inline form of paper_switching_function and bang: this runs once per JSBSim step, and
        # the two calls would cost a tenth of a step (benchmarks/throughput.py).
        s = phi_rad + p_rad_s * abs(p_rad_s) * half_inverse - target_rad
        if s < 0.0:
            return 1.0
        if s > 0.0:
            return -1.0
        if p_rad_s < 0.0:
            return 1.0
        if p_rad_s > 0.0:
            return -1.0
        return 0.0

    return law


def damped_switching_function(
    error_rad: float, p_rad_s: float, authority_rad_s2: float, tau_s: float
) -> float:
    """Switching function of the time-optimal law for phi'' = -phi'/tau + a u, |u| <= 1, rad.

    sigma = e + tau p - a tau^2 sgn(p) ln(1 + |p| / (a tau)): the final arcs into the target at
    rest (u = -1 arriving with p > 0, u = +1 with p < 0) are sigma = 0; as tau -> inf it becomes
    the paper's e + p |p| / (2a).

    Examples
    --------
    >>> round(damped_switching_function(0.0, 0.0, 0.3, 0.2), 12)
    0.0
    """
    a, tau = authority_rad_s2, tau_s
    sign = 1.0 if p_rad_s > 0 else -1.0 if p_rad_s < 0 else 0.0
    return error_rad + tau * p_rad_s - a * tau * tau * sign * math.log1p(abs(p_rad_s) / (a * tau))


def damped_law(authority_rad_s2: float, tau_s: float) -> Law:
    """Time-optimal bang-bang law for the damped roll phi'' = -phi'/tau + a u.

    u = -sgn(sigma), and u = -sgn(p) on sigma = 0 (0 at the target at rest); see
    `damped_switching_function`.

    Parameters
    ----------
    authority_rad_s2 : float
        Nominal plasma roll acceleration a = M / I_x, rad/s^2 (> 0).
    tau_s : float
        Roll-mode time constant I_x / (-L_p), s (> 0; infinity gives the paper's law).

    Examples
    --------
    >>> law = damped_law(0.31, 0.2)
    >>> law(0.0, 0.0, 0.1745), law(0.1745, 0.05, 0.1745)
    (1.0, -1.0)
    """
    check_range("authority_rad_s2", authority_rad_s2, 0.0, math.inf, low_open=True, high_open=True)
    if tau_s == math.inf:
        return paper_law(authority_rad_s2)
    check_range("tau_s", tau_s, 0.0, math.inf, low_open=True, high_open=True)
    a, tau = authority_rad_s2, tau_s
    scale, inverse = a * tau * tau, 1.0 / (a * tau)
    log1p = math.log1p

    def law(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        if p_rad_s > 0.0:
            s = phi_rad - target_rad + tau * p_rad_s - scale * log1p(p_rad_s * inverse)
        elif p_rad_s < 0.0:
            s = phi_rad - target_rad + tau * p_rad_s + scale * log1p(-p_rad_s * inverse)
        else:
            s = phi_rad - target_rad
        return bang(s, p_rad_s)

    return law


def hold_law(authority_rad_s2: float, band_rad: float) -> Law:
    """The paper's law with a hold band: both banks off while |phi - phi_T| <= band.

    Inside the band the actuators rest instead of chattering; outside it the paper's law acts.

    Parameters
    ----------
    authority_rad_s2 : float
        Nominal plasma roll acceleration a = M / I_x, rad/s^2.
    band_rad : float
        Half-width of the hold band, rad (> 0).

    Examples
    --------
    >>> law = hold_law(0.31, 0.001)
    >>> law(0.1745, 0.0, 0.1745), law(0.0, 0.0, 0.1745)
    (0.0, 1.0)
    """
    check_range("band_rad", band_rad, 0.0, math.pi, low_open=True)
    paper = paper_law(authority_rad_s2)

    def law(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        if -band_rad <= phi_rad - target_rad <= band_rad:
            return 0.0
        return paper(phi_rad, p_rad_s, target_rad)

    return law
