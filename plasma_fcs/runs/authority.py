"""The true plasma authority of a run, and the models that draw it.

The law always assumes the nominal moment M(alpha); the rig applies M times the authority of the
run. An `Authority` is what one run gets: a constant scale times an optional sinusoidal variation,
``scale * (1 + sine_amplitude * sin(2 pi sine_freq_hz t))`` from t = 0 (the JSBSim actuator,
Systems/plasma_actuator.xml, evaluates exactly this). An `AuthorityModel` draws one per run: its
scale is ``scale`` times, when ``spread`` s > 0, a uniform random factor in [1 - s, 1 + s] (the
paper's Monte Carlo: s = 0.2). Random numbers come from `run_rng`, seeded by (seed, run index)
only, so a run's draw does not depend on which worker flies it or in which order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from plasma_fcs.errors import check_range

__all__ = [
    "AMPLITUDE_RANGE",
    "Authority",
    "AuthorityModel",
    "FREQ_RANGE_HZ",
    "run_rng",
    "run_seed_sequence",
    "SCALE_RANGE",
    "SPREAD_RANGE",
]

#: Up to 1000 times nominal: actuator sizing (plasma_fcs.studies.sizing) searches multipliers far beyond
#: today's actuators to find where a Level becomes reachable, or show that none does.
SCALE_RANGE = (0.0, 1000.0)
SPREAD_RANGE = (0.0, 1.0)
AMPLITUDE_RANGE = (0.0, 1.0)
FREQ_RANGE_HZ = (0.0, 1000.0)


@dataclass(frozen=True)
class Authority:
    """The authority applied in one run (the law does not know it).

    Parameters
    ----------
    scale : float
        Constant factor on the plasma moment, in (0, 1000].
    sine_amplitude : float
        Relative amplitude A of the sinusoidal variation, in [0, 1).
    sine_freq_hz : float
        Its frequency f, Hz, in [0, 1000].

    Examples
    --------
    >>> Authority(scale=0.9, sine_amplitude=0.2, sine_freq_hz=1.0).sine_amplitude
    0.2
    """

    scale: float = 1.0
    sine_amplitude: float = 0.0
    sine_freq_hz: float = 0.0

    def __post_init__(self) -> None:
        check_range("authority scale", self.scale, *SCALE_RANGE, low_open=True)
        check_range("sine amplitude", self.sine_amplitude, *AMPLITUDE_RANGE, high_open=True)
        check_range("sine frequency (Hz)", self.sine_freq_hz, *FREQ_RANGE_HZ)


@dataclass(frozen=True)
class AuthorityModel:
    """Draws the `Authority` of each run: constant x uniform random x sinusoid.

    Parameters
    ----------
    scale : float
        Constant factor, in (0, 1000].
    spread : float
        Half-width s of the uniform random factor U[1 - s, 1 + s], in [0, 1); 0: no randomness.
    sine_amplitude, sine_freq_hz : float
        The sinusoidal variation, as in `Authority`.

    Examples
    --------
    >>> model = AuthorityModel(spread=0.2)
    >>> model.draw(seed=0, run_index=3) == model.draw(seed=0, run_index=3)  # (seed, run) only
    True
    >>> 0.8 <= model.draw(seed=0, run_index=3).scale <= 1.2
    True
    """

    scale: float = 1.0
    spread: float = 0.0
    sine_amplitude: float = 0.0
    sine_freq_hz: float = 0.0

    def __post_init__(self) -> None:
        check_range("spread", self.spread, *SPREAD_RANGE, high_open=True)
        Authority(self.scale, self.sine_amplitude, self.sine_freq_hz)  # validates the rest

    def draw(self, seed: int, run_index: int, point: int | None = None) -> Authority:
        """The authority of run ``run_index`` of a study seeded with ``seed`` (of its point
        ``point``, for a study of several points: a sweep)."""
        factor = 1.0
        if self.spread > 0.0:
            rng = run_rng(seed, run_index, point)
            factor = float(rng.uniform(1.0 - self.spread, 1.0 + self.spread))
        return Authority(self.scale * factor, self.sine_amplitude, self.sine_freq_hz)


#: The spawn key of a draw of one of a study's points (`run_seed_sequence`). numpy's SeedSequence
#: pads a short entropy list with zeros, so (seed, k, 0) would be (seed, k), the Monte Carlo's run
#: k: the key puts every per-point draw beyond the padding, apart from every other draw.
_PER_POINT = (1,)


def run_seed_sequence(
    seed: int, run_index: int, point: int | None = None, *more: int
) -> np.random.SeedSequence:
    """The seed sequence of one run's draw: (seed, run index, *more) and nothing else, or
    (seed, point, run index, *more), keyed apart, for run ``run_index`` of a study's point
    ``point``: then the first R runs of a point are the same in a study of R runs as in a larger
    one. ``more`` tells apart draws of one run (its sensor noise's seed,
    `plasma_fcs.studies.definitions.run_sensors`)."""
    if point is None:
        return np.random.SeedSequence([int(seed), int(run_index), *map(int, more)])
    entropy = [int(seed), int(point), int(run_index), *map(int, more)]
    return np.random.SeedSequence(entropy, spawn_key=_PER_POINT)


def run_rng(seed: int, run_index: int, point: int | None = None) -> np.random.Generator:
    """The random generator of one run's authority draw (`run_seed_sequence`)."""
    return np.random.default_rng(run_seed_sequence(seed, run_index, point))
