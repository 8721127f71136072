"""Control laws: pure functions of the measured state, no JSBSim.

A law is built for one case by a factory (which fixes its parameters) and then called once per
step as ``law(phi_rad, p_rad_s, target_rad) -> u`` with u in {-1, 0, +1}: +1 the left bank on
(positive roll moment), -1 the right bank on, 0 both off.
"""

from __future__ import annotations

from collections.abc import Callable

from .errors import check_range

Law = Callable[[float, float, float], float]

LAW_NAMES = ("paper",)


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
    >>> paper_switching_function(-0.1, 0.2, 0.2)   # on the switching curve: -0.1 + 0.04/0.4
    0.0
    """
    return error_rad + p_rad_s * abs(p_rad_s) / (2.0 * authority_rad_s2)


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
    check_range("authority_rad_s2", authority_rad_s2, 0.0, float("inf"), low_open=True,
                high_open=True)
    half_inverse = 0.5 / authority_rad_s2

    def law(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        # Inline form of paper_switching_function: this runs once per JSBSim step.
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
