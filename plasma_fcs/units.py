"""Unit conversions: the only place where conversion factors live.

Everything inside the package is SI (m, kg, s, N, rad). JSBSim works in
English units (ft, slug, lbf); the CLI, CSV columns and JSON keys use degrees
and say so in their names. Conversions happen at those edges, through the
constants and helpers below.
"""

from __future__ import annotations

import math

__all__ = [
    "DEG_PER_RAD",
    "KGM2_PER_SLUGFT2",
    "M_PER_FT",
    "mps_to_fps",
    "N_PER_LBF",
    "NM_PER_LBFFT",
    "PA_PER_PSF",
    "RAD_PER_DEG",
]

#: metres per foot (exact, international foot).
M_PER_FT = 0.3048
#: newtons per pound-force (exact: 0.45359237 kg * 9.80665 m/s^2).
N_PER_LBF = 4.4482216152605
#: newton-metres per pound-force-foot.
NM_PER_LBFFT = N_PER_LBF * M_PER_FT
#: kg m^2 per slug ft^2 (1 slug = 1 lbf s^2 / ft).
KGM2_PER_SLUGFT2 = N_PER_LBF * M_PER_FT  # 1 slug ft^2 = 1 lbf s^2 ft
#: pascals per pound-force per square foot.
PA_PER_PSF = N_PER_LBF / M_PER_FT**2

DEG_PER_RAD = 180.0 / math.pi
RAD_PER_DEG = math.pi / 180.0


def mps_to_fps(speed_m_s: float) -> float:
    """Convert a speed from m/s to ft/s."""
    return speed_m_s / M_PER_FT
