"""Atmospheric turbulence for free flight: MIL-F-8785C's low-altitude model and JSBSim's settings.

The gusts are JSBSim's own (FGWinds, ``atmosphere/turb-type`` 3, "ttMilspec": the discrete
Dryden form of MIL-STD-1797A as written by Yeager 1998, NASA CR-1998-206937). This module says
what the intensity levels mean, what the specification predicts for the UAV, and how JSBSim is
told; it never talks to JSBSim itself (`plasma_fcs.fdm.free_flight.FreeFlight.set_turbulence` does).

The specification (MIL-F-8785C, 5 Nov 1980, §3.7 "Atmospheric disturbances": the random
turbulence model; page and figure numbers as JSBSim's source cites them: high-altitude scale
length §3.7.2.1 p. 48, probability-of-exceedance curves Fig. 7 p. 49, low-altitude scale lengths
Fig. 10 p. 55, low-altitude intensities Fig. 11 p. 56):

* Intensity at low altitude, h < 1000 ft, is set by the wind speed at 20 ft, W20:
  light 15 kt, moderate 30 kt, severe 45 kt (Fig. 11); σ_w = 0.1 W20,
  σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4 (h in ft).
* Scale lengths: L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (Fig. 10).
* Roll gust (the specification's rotary-gust spectrum; paragraph not checked): Φ_p(Ω) = σ_w² / L_w · 0.8 (π L_w / 4b)^(1/3) / (1 + (4 b Ω / π)²),
  whose integral over Ω gives σ_p² = σ_w² · 0.8 π² (π L_w / 4b)^(1/3) / (8 L_w b).
* Above 1000 ft the intensity comes from the probability-of-exceedance curves (Fig. 7), the
  ``severity`` index of JSBSim: light 10⁻² (index 3), moderate 10⁻³ (4), severe 10⁻⁵ (6). Below
  1000 ft JSBSim ignores the index except that 0 switches turbulence off; the index set here is
  the level's, for completeness.

Sources actually read: JSBSim's FGWinds.cpp (master, 2025), whose comments cite the figures and
page numbers above, and the MathWorks Aerospace Blockset documentation of its MIL-F-8785C
Dryden block; no public copy of the specification's own text was reachable from this session,
so the paragraph numbers are those secondary sources' and should be checked against the
document (see the closing note of issue 13).

JSBSim's departures from the specification, and what the project does about them:

1. Altitude. FGWinds evaluates the model at the altitude above SEA LEVEL
   (``Turbulence(in.AltitudeASL)``), the specification at the height above ground. The UAV flies
   over JSBSim's default terrain at 0 ft, so the two are the same here; a run over raised
   terrain would get the scale lengths and σ_u of the wrong height.
2. Roll gust intensity. JSBSim uses MIL-STD-1797A's σ_p = 1.9 σ_w / √(L_w b) (Yeager eq. 8), not
   the integral of MIL-F-8785C's Φ_p above. At the UAV's 100 m and 3 m span the two differ by
   11 % (JSBSim's is larger: `spec_sigmas` gives both).
3. Spectrum shape. The u and p filters are first-order, as the Dryden u spectrum is; the v and w
   filters are first-order AR(1) stand-ins with τ = L/(2V) for the second-order Dryden v and w
   spectra: the variance is right, the high-frequency roll-off is not (-20 dB/decade either way,
   but the Dryden v, w spectra have their (1 + 3 (LΩ)²) numerator). The p filter's time constant
   is L_p / V with L_p = √(L_w b) / 2.6.
4. Axes. The u gust is along the mean wind's azimuth (north with no mean wind), not along the
   flight path: with the UAV heading north and wings level they coincide; in a steady turn the
   body sees u and v rotate (σ_u = σ_v at low altitude, so only the correlation times differ).
5. The spans and altitude enter in feet; a 0 span would be replaced by 30 ft (ours is 9.84 ft).

Examples
--------
>>> level = parse_turbulence("light")
>>> level.w20_kt, level.severity
(15.0, 3)
>>> round(spec_sigmas(level.w20_kt, 100.0, 3.0).sigma_w_m_s, 3)
0.772
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.units import M_PER_FT

__all__ = [
    "LEVELS",
    "LOW_ALTITUDE_CEILING_FT",
    "M_S_PER_KT",
    "MIN_HEIGHT_FT",
    "NONE",
    "parse_turbulence",
    "spec_sigmas",
    "SpecSigmas",
    "Turbulence",
    "turbulence_from_w20",
    "W20_RANGE_KT",
]

#: m/s per knot (exact: 1852 m / 3600 s).
M_S_PER_KT = 1852.0 / 3600.0

#: MIL-F-8785C Fig. 11: wind speed at 20 ft for each low-altitude intensity, kt; and the
#: probability-of-exceedance index of JSBSim's high-altitude table (Fig. 7) for the same level.
LEVELS = {"light": (15.0, 3), "moderate": (30.0, 4), "severe": (45.0, 6)}
#: Wind speeds at 20 ft accepted as numbers, kt: up to twice severe (the figure ends near 90 kt).
W20_RANGE_KT = (0.0, 90.0)
#: The low-altitude model's ceiling, ft (MIL-F-8785C: below 1000 ft).
LOW_ALTITUDE_CEILING_FT = 1000.0
#: FGWinds clips the height at 10 ft.
MIN_HEIGHT_FT = 10.0


@dataclass(frozen=True)
class Turbulence:
    """A turbulence intensity: the wind speed at 20 ft and the severity index JSBSim takes.

    Attributes
    ----------
    name : str
        "none", "light", "moderate", "severe" or the number given, kt.
    w20_kt : float
        Wind speed at 20 ft, kt (0: no turbulence).
    severity : int
        JSBSim's probability-of-exceedance index, 0 (off) .. 7.
    """

    name: str
    w20_kt: float
    severity: int

    @property
    def w20_fps(self) -> float:
        """Wind speed at 20 ft, ft/s (JSBSim's unit)."""
        return self.w20_kt * M_S_PER_KT / M_PER_FT

    @property
    def active(self) -> bool:
        return self.severity > 0 and self.w20_kt > 0


NONE = Turbulence("none", 0.0, 0)


def turbulence_from_w20(w20_kt: float, name: str | None = None) -> Turbulence:
    """A turbulence of wind speed ``w20_kt`` at 20 ft; its severity index is that of the named
    level it reaches (light below 30 kt, moderate below 45 kt, severe above; 0 for 0 kt).

    >>> turbulence_from_w20(20.0).severity
    3
    """
    check_range("w20_kt", w20_kt, *W20_RANGE_KT)
    if w20_kt == 0:
        return Turbulence(name or "none", 0.0, 0)
    severity = LEVELS["light"][1]
    for _, (level_kt, index) in LEVELS.items():
        if w20_kt >= level_kt:
            severity = index
    return Turbulence(name or f"{w20_kt:g}", float(w20_kt), severity)


def parse_turbulence(text: str) -> Turbulence:
    """``--turbulence`` text: none, light, moderate, severe, or W20 in kt (a number in [0, 90]).

    >>> parse_turbulence("22.5").w20_kt
    22.5
    """
    key = str(text).strip().lower()
    if key in ("none", "off"):
        return NONE
    if key in LEVELS:
        w20, severity = LEVELS[key]
        return Turbulence(key, w20, severity)
    try:
        value = float(key)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or not W20_RANGE_KT[0] <= value <= W20_RANGE_KT[1]:
        raise InputError(
            f"turbulence must be none, light, moderate, severe or a wind speed at "
            f"20 ft in kt in [0, 90], got {text!r}"
        )
    return turbulence_from_w20(value)


@dataclass(frozen=True)
class SpecSigmas:
    """MIL-F-8785C's low-altitude intensities and scales at one height and span (SI).

    ``sigma_p_jsbsim_rad_s`` is JSBSim's MIL-STD-1797A form 1.9 σ_w / √(L_w b), for comparison.
    """

    sigma_u_m_s: float
    sigma_v_m_s: float
    sigma_w_m_s: float
    sigma_p_rad_s: float
    sigma_p_jsbsim_rad_s: float
    length_u_m: float
    length_w_m: float


def spec_sigmas(w20_kt: float, height_m: float, span_m: float) -> SpecSigmas:
    """The specification's low-altitude σ_u, σ_v, σ_w, σ_p and L_u, L_w (module docstring).

    Parameters
    ----------
    w20_kt : float
        Wind speed at 20 ft, kt.
    height_m : float
        Height above ground, m, below 1000 ft (304.8 m).
    span_m : float
        Wing span, m.

    >>> s = spec_sigmas(15.0, 100.0, 3.0)
    >>> round(s.sigma_u_m_s / s.sigma_w_m_s, 3), round(s.length_w_m, 1)
    (1.38, 100.0)
    """
    h_ft = max(height_m / M_PER_FT, MIN_HEIGHT_FT)
    if h_ft > LOW_ALTITUDE_CEILING_FT:
        raise InputError(
            f"height_m must be below {LOW_ALTITUDE_CEILING_FT * M_PER_FT:g} m for the "
            f"low-altitude model, got {height_m!r}"
        )
    b_ft = span_m / M_PER_FT
    factor = 0.177 + 0.000823 * h_ft
    sigma_w_fps = 0.1 * w20_kt * M_S_PER_KT / M_PER_FT
    sigma_u_fps = sigma_w_fps / factor**0.4
    length_u_ft, length_w_ft = h_ft / factor**1.2, h_ft
    sigma_p = sigma_w_fps * math.sqrt(
        0.8
        * math.pi**2
        / (8.0 * length_w_ft * b_ft)
        * (math.pi * length_w_ft / (4.0 * b_ft)) ** (1.0 / 3.0)
    )
    sigma_p_jsbsim = 1.9 * sigma_w_fps / math.sqrt(length_w_ft * b_ft)
    return SpecSigmas(
        sigma_u_m_s=sigma_u_fps * M_PER_FT,
        sigma_v_m_s=sigma_u_fps * M_PER_FT,
        sigma_w_m_s=sigma_w_fps * M_PER_FT,
        sigma_p_rad_s=sigma_p,
        sigma_p_jsbsim_rad_s=sigma_p_jsbsim,
        length_u_m=length_u_ft * M_PER_FT,
        length_w_m=length_w_ft * M_PER_FT,
    )
