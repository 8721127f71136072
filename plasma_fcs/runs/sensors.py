"""Sensors on the bank angle and roll rate (beyond the paper): what a run's laws read.

The noise and quantisation are JSBSim components (aircraft/plasma_wing/Systems/sensors.xml), so
the stock runner sees them too; the delay, a whole number of steps, is applied by the rig. The
noise generator is JSBSim's, re-seeded from ``seed`` before every run: same seed, same noise,
serial or parallel.

Under noise the compensated and adaptive laws read the sensors through an observer (their own
model of the roll predicts each sample, the sensed values correct it with a small gain g;
`plasma_fcs.laws.compensated.CompensatedLaw.enable_observer`), and rest (u = 0) while the estimated error and
rate are within three standard deviations of the estimate's noise, sigma sqrt(g / (2 - g)) on
each channel, or within one quantisation step: a state the sensors cannot tell from the target at
rest does not make them switch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from plasma_fcs.errors import InputError, check_range

__all__ = [
    "BITS_RANGE",
    "DELAY_RANGE_S",
    "NOISE_P_RANGE_DEG_S",
    "NOISE_PHI_RANGE_DEG",
    "P_SPAN_RAD_S",
    "parse_noise",
    "PHI_SPAN_RAD",
    "Sensors",
]

#: Noise: 0 to 10 deg on phi, 0 to 100 deg/s on p.
NOISE_PHI_RANGE_DEG = (0.0, 10.0)
NOISE_P_RANGE_DEG_S = (0.0, 100.0)
#: Delay: 0 to 1 s (rounded to whole steps).
DELAY_RANGE_S = (0.0, 1.0)
#: Quantisation: 0 (none) or 4 to 32 bits.
BITS_RANGE = (0, 32)
#: Quantisation ranges of Systems/sensors.xml: phi over [-pi, pi] rad, p over [-2, 2] rad/s.
PHI_SPAN_RAD = 2.0 * math.pi
P_SPAN_RAD_S = 4.0


@dataclass(frozen=True)
class Sensors:
    """The sensors of a run.

    Parameters
    ----------
    noise_phi_deg : float
        Standard deviation of the Gaussian noise on phi, deg, in [0, 10].
    noise_p_deg_s : float
        Standard deviation of the Gaussian noise on p, deg/s, in [0, 100].
    delay_s : float
        Transport delay of both, s, in [0, 1] (a whole number of steps).
    bits : int
        Quantisation bits of both, 0 (none) or in [4, 32].
    seed : int
        Seed of the noise, in [0, 2^31 - 1].

    Examples
    --------
    >>> Sensors(noise_phi_deg=0.05, noise_p_deg_s=0.2).active
    True
    """

    noise_phi_deg: float = 0.0
    noise_p_deg_s: float = 0.0
    delay_s: float = 0.0
    bits: int = 0
    seed: int = 0

    def __post_init__(self) -> None:
        check_range("noise_phi_deg", self.noise_phi_deg, *NOISE_PHI_RANGE_DEG)
        check_range("noise_p_deg_s", self.noise_p_deg_s, *NOISE_P_RANGE_DEG_S)
        check_range("delay_s", self.delay_s, *DELAY_RANGE_S)
        if (
            isinstance(self.bits, bool)
            or not isinstance(self.bits, int)
            or not (self.bits == 0 or 4 <= self.bits <= BITS_RANGE[1])
        ):
            raise InputError(f"bits must be 0 or an integer in [4, 32], got {self.bits!r}")
        if (
            isinstance(self.seed, bool)
            or not isinstance(self.seed, int)
            or not (0 <= self.seed <= 2**31 - 1)
        ):
            raise InputError(f"seed must be an integer in [0, 2147483647], got {self.seed!r}")

    @property
    def active(self) -> bool:
        """True when the laws read anything but the true state."""
        return bool(self.noise_phi_deg or self.noise_p_deg_s or self.delay_s or self.bits)

    def delay_steps(self, dt_s: float) -> int:
        """The delay in whole steps of ``dt_s``."""
        return int(round(self.delay_s / dt_s))

    def quantisation_band(self) -> tuple[float, float]:
        """(phi step, rad; p step, rad/s) of the quantisation (0, 0 without)."""
        if not self.bits:
            return 0.0, 0.0
        return PHI_SPAN_RAD / 2**self.bits, P_SPAN_RAD_S / 2**self.bits


def parse_noise(text: str) -> tuple[float, float]:
    """Parse ``--sensor-noise PHI_DEG:P_DEG_S``.

    Examples
    --------
    >>> parse_noise("0.05:0.2")
    (0.05, 0.2)
    """
    parts = str(text).split(":")
    try:
        phi, p = (float(x) for x in parts)
    except ValueError:
        raise InputError(
            f"sensor noise must be PHI_DEG:P_DEG_S (two numbers), got {text!r}"
        ) from None
    return phi, p
