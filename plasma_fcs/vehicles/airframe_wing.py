"""A description's wing: its section record and its trapezoid (`Section`, `Wing`).

The geometry a trapezoidal wing's numbers come from, in closed form: area, mean aerodynamic
chord, aspect ratio and the local chord; a rectangular wing keeps the forms it always had (b c,
b / c), so that the built-ins regenerate byte for byte. Read by `plasma_fcs.vehicles.airframe`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["Section", "SWEEP_RANGE_DEG", "TAPER_RANGE", "Wing"]

#: Taper ratios c_tip / c_root taken: below 0.2 a trapezoid's tip stalls first and its strips'
#: lift curves are no longer the section's at one Reynolds number; above 1 (inverse taper) no
#: UAV wing is built so. 1: rectangular.
TAPER_RANGE = (0.2, 1.0)
#: Quarter-chord sweep taken, deg: Helmbold's slope with sweep (a0 cos(sweep)) and strip theory
#: hold for moderate sweep; beyond 30 deg the spanwise flow changes the section's lift curve.
SWEEP_RANGE_DEG = (-30.0, 30.0)


@dataclass(frozen=True)
class Section:
    """The wing's section and how its data are read onto the wing.

    Parameters
    ----------
    source : {"file", "paper_tunnel"}
        See `SOURCES`.
    file : Path
        The section-data CSV (`plasma_fcs.vehicles.airframe_section.read_section`); for
        ``paper_tunnel`` the 2-D section data the reconstruction rests on.
    reading : str
        One of `READINGS`.
    stall_deg : float or None
        A stated stall angle, deg, which must lie inside the data.
    oswald_e : float or None
        Oswald factor of the induced drag; None: lifting line's span efficiency for this wing.
    oswald_source : str
        Where ``oswald_e`` comes from.
    """

    source: str
    file: Path
    reading: str
    stall_deg: float | None = None
    oswald_e: float | None = None
    oswald_source: str = ""


@dataclass(frozen=True)
class Wing:
    """A trapezoidal wing: span, root chord, taper, sweep, dihedral, incidence, section (m, deg).

    ``chord_m`` is the root chord c_r; the chord falls linearly to the tip chord lambda c_r
    (``taper_ratio`` lambda, 1: rectangular), c(y) = c_r (1 - (1 - lambda) 2|y| / b), the
    quarter-chord line swept back by ``sweep_deg``. A rectangular wing's numbers are computed as
    they always were (b c, b / c), so that the built-ins regenerate byte for byte.
    """

    span_m: float
    chord_m: float
    section: Section
    dihedral_deg: float = 0.0
    incidence_deg: float = 0.0
    strips_per_semi_span: int = 12
    taper_ratio: float = 1.0
    sweep_deg: float = 0.0

    @property
    def tapered(self) -> bool:
        """Whether the chord varies along the span."""
        return self.taper_ratio != 1.0

    @property
    def tip_chord_m(self) -> float:
        """Tip chord lambda c_r, m."""
        return self.chord_m * self.taper_ratio

    @property
    def area_m2(self) -> float:
        """Wing area b c_r (1 + lambda) / 2, m^2 (the trapezoid's)."""
        if not self.tapered:
            return self.span_m * self.chord_m
        return self.span_m * self.chord_m * (1 + self.taper_ratio) / 2

    @property
    def mac_m(self) -> float:
        """Mean aerodynamic chord (2/3) c_r (1 + lambda + lambda^2) / (1 + lambda), m: the
        reference chord of the moments and of C_mu (the chord on a rectangular wing)."""
        if not self.tapered:
            return self.chord_m
        t = self.taper_ratio
        return 2 / 3 * self.chord_m * (1 + t + t * t) / (1 + t)

    @property
    def aspect(self) -> float:
        """Aspect ratio b^2 / S (b / c on a rectangular wing)."""
        if not self.tapered:
            return self.span_m / self.chord_m
        return self.span_m**2 / self.area_m2

    def chord_at(self, y_m: float) -> float:
        """The local chord at span station ``y_m`` (either side), m."""
        return self.chord_m * (1 - (1 - self.taper_ratio) * 2 * abs(y_m) / self.span_m)
