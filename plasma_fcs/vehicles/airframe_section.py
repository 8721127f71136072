"""A wing's aerodynamics from its section: the data file, Helmbold, lifting line, induced drag.

Owns the section-data file of an airframe description (`read_section`: a CSV of angle of attack
and section lift and drag, plasma off and on, with its Reynolds number and source in ``#`` header
lines) and the conversion of section data to a wing of aspect ratio A:

* `helmbold`: the 3-D lift slope a = a0 / (sqrt(1 + (a0 / (pi A))^2) + a0 / (pi A));
* `lifting_line`: Prandtl's lifting line for a rectangular wing (Glauert's Fourier solution),
  giving the lift slope, the span efficiency e (the Oswald factor of the induced drag
  C_Di = C_L^2 / (pi e A)) and the roll damping C_l_p, against which strip theory's -a/6 is
  cross-checked;
* `wing_tables`: each point of the section's lift curve moved by its induced angle,
  alpha_wing = alpha_section + c_l (1/a - 1/a0), so that the wing's attached slope is a and its
  stall the section's plus the induced angle there; the drag gains the induced drag where the
  flow is attached.

Numpy only. Section data are angles in degrees and dimensionless coefficients.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from plasma_fcs.errors import InputError

__all__ = [
    "COLUMNS",
    "helmbold",
    "LiftingLine",
    "lifting_line",
    "MIN_ROWS",
    "read_section",
    "SectionData",
    "wing_tables",
]

#: The columns of a section-data file, in order.
COLUMNS = ("alpha_deg", "cl_off", "cd_off", "cl_on", "cd_on")
#: Bounds of a section coefficient (ASSUMPTION, generous): c_d of a flat plate broadside is
#: about 2 (Hoerner, Fluid-Dynamic Drag, ch. 3), c_l,max of a multi-element high-lift section
#: about 4 to 5; beyond them a number is a unit or a column slip (a plasma-on c_d of 1e6 flew).
MAX_SECTION_CD = 3.0
MAX_SECTION_CL = 6.0
#: Fewest rows a section file may have: a slope, a stall and the flow beyond it need at least 5.
MIN_ROWS = 5
#: Largest section file read, bytes.
MAX_BYTES = 1_000_000


@dataclass(frozen=True)
class SectionData:
    """A section's measured or computed coefficients, plasma off and on.

    Parameters
    ----------
    alpha_deg : numpy.ndarray
        Angles of attack, deg, strictly increasing.
    cl_off, cd_off, cl_on, cd_on : numpy.ndarray
        Section lift and drag coefficients, plasma off and on, dimensionless.
    reynolds : float
        Reynolds number of the data.
    source : str
        Where the data come from.
    path : Path
        The file.
    cmu : float or None
        Momentum coefficient of the plasma-on data (``# cmu: ...``), if stated.
    """

    alpha_deg: np.ndarray
    cl_off: np.ndarray
    cd_off: np.ndarray
    cl_on: np.ndarray
    cd_on: np.ndarray
    reynolds: float
    source: str
    path: Path
    cmu: float | None = None

    @property
    def stall_deg(self) -> float:
        """Angle of the largest positive c_l plasma off, deg."""
        return float(self.alpha_deg[int(np.argmax(self.cl_off))])

    def slope_per_rad(self) -> float:
        """Least-squares section lift slope through the origin, /rad, over the attached rows
        (0 < alpha <= half the stall angle)."""
        a = np.radians(self.alpha_deg)
        mask = (self.alpha_deg > 0) & (self.alpha_deg <= 0.5 * self.stall_deg)
        if mask.sum() < 1:
            mask = (self.alpha_deg > 0) & (self.alpha_deg <= self.stall_deg)
        return float(a[mask] @ self.cl_off[mask] / (a[mask] @ a[mask]))


def read_section(
    path: Path, where: str, stall_deg: float | None = None, stall_where: str | None = None
) -> SectionData:
    """Read and check a section-data file.

    The file is CSV: ``#`` lines first (``# reynolds: 1e6`` and ``# source: ...`` are
    required), then a header row naming `COLUMNS`, then one row per angle of attack.

    Parameters
    ----------
    path : Path
        The file.
    where : str
        Where the description names it, for messages (``"uav.toml:12: [wing.section] file"``).
    stall_deg : float, optional
        A stall angle the description states: it must lie inside the data.
    stall_where : str, optional
        Where the description states it, for its message (default ``where``).

    Raises
    ------
    InputError
        One line naming the file (and the row) for: a file that cannot be read, a missing
        header, a malformed row, too few rows (< `MIN_ROWS`), angles not increasing, a non-finite
        or negative drag, a stall at the edge of the data or outside it.
    """
    try:
        if path.stat().st_size > MAX_BYTES:
            raise InputError(f"{where}: {path} is larger than {MAX_BYTES} bytes")
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{where}: cannot read the section file {path} ({error})") from None
    meta, rows, header = {}, [], None
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not text:
            continue
        if text.startswith("#"):
            key, sep, value = text[1:].partition(":")
            if sep and header is None:
                meta[key.strip().lower()] = value.strip()
            continue
        cells = [c.strip() for c in text.split(",")]
        if header is None:
            header = tuple(cells)
            if header != COLUMNS:
                raise InputError(
                    f"{path}:{number}: the header row must be {','.join(COLUMNS)}, got {text!r}"
                )
            continue
        try:
            values = [float(c) for c in cells]
        except ValueError:
            raise InputError(f"{path}:{number}: not a row of numbers: {text!r}") from None
        if len(values) != len(COLUMNS) or not all(math.isfinite(v) for v in values):
            raise InputError(
                f"{path}:{number}: a row holds {len(COLUMNS)} finite numbers, got {text!r}"
            )
        rows.append((number, values))
    if header is None:
        raise InputError(f"{path}: no header row {','.join(COLUMNS)}")
    for key in ("reynolds", "source"):
        if key not in meta:
            raise InputError(f"{path}: missing the header line '# {key}: ...'")
    try:
        reynolds = float(meta["reynolds"])
    except ValueError:
        raise InputError(f"{path}: reynolds must be a number, got {meta['reynolds']!r}") from None
    if not (math.isfinite(reynolds) and reynolds > 0):
        raise InputError(f"{path}: reynolds must be positive, got {meta['reynolds']!r}")
    if len(rows) < MIN_ROWS:
        raise InputError(f"{path}: too few rows: {len(rows)} (at least {MIN_ROWS})")
    for (_, previous), (number, row) in zip(rows, rows[1:]):
        if row[0] <= previous[0]:
            raise InputError(
                f"{path}:{number}: alpha_deg must increase, {row[0]:g} follows {previous[0]:g}"
            )
    for number, row in rows:
        if row[2] < 0 or row[4] < 0:
            raise InputError(f"{path}:{number}: a drag coefficient is negative: {row}")
        if max(row[2], row[4]) > MAX_SECTION_CD or max(abs(row[1]), abs(row[3])) > MAX_SECTION_CL:
            raise InputError(
                f"{path}:{number}: a section's c_l must be in [-{MAX_SECTION_CL:g}, "
                f"{MAX_SECTION_CL:g}] and its c_d in [0, {MAX_SECTION_CD:g}], got {row}"
            )
    cmu = None
    if "cmu" in meta:
        try:
            cmu = float(meta["cmu"])
        except ValueError:
            cmu = -1.0
        if not (math.isfinite(cmu) and cmu > 0):
            raise InputError(f"{path}: cmu must be a positive number, got {meta['cmu']!r}")
    table = np.array([r for _, r in rows])
    data = SectionData(*table.T, reynolds=reynolds, source=meta["source"], path=path, cmu=cmu)
    alpha = data.alpha_deg
    peak = int(np.argmax(data.cl_off))
    if peak in (0, len(alpha) - 1) or alpha[peak] <= 0:
        raise InputError(
            f"{path}: the stall (largest c_l, at {alpha[peak]:g} deg) is at the edge of the "
            f"data ({alpha[0]:g}..{alpha[-1]:g} deg): give rows beyond it"
        )
    if stall_deg is not None and not alpha[0] < stall_deg < alpha[-1]:
        raise InputError(
            f"{stall_where or where}: stall_deg {stall_deg:g} lies outside the section data "
            f"({alpha[0]:g}..{alpha[-1]:g} deg)"
        )
    return data


def helmbold(aspect: float, a0: float, sweep_deg: float = 0.0) -> float:
    """Helmbold's lift slope of a wing, /rad, with sweep by Kuchemann's cosine rule.

    a = a0' / (sqrt(1 + (a0' / (pi A))^2) + a0' / (pi A)), a0' = a0 cos(sweep) (the section
    normal to the quarter-chord line sees the normal component of the flow); a straight wing
    has a0' = a0.

    Parameters
    ----------
    aspect : float
        Aspect ratio A.
    a0 : float
        Section lift slope, /rad.
    sweep_deg : float
        Quarter-chord sweep, deg.

    Examples
    --------
    >>> round(helmbold(10.0, 6.3), 3), round(helmbold(10.0, 6.3, 30.0), 3)
    (5.162, 4.59)
    """
    if sweep_deg:
        a0 = a0 * math.cos(math.radians(sweep_deg))
    k = a0 / (math.pi * aspect)
    return a0 / (math.sqrt(1 + k * k) + k)


@dataclass(frozen=True)
class LiftingLine:
    """Lifting-line answers for a rectangular wing (`lifting_line`).

    Parameters
    ----------
    lift_slope_per_rad : float
        C_L_alpha, /rad.
    span_efficiency : float
        e, the Oswald factor of the induced drag (inviscid), dimensionless.
    roll_damping : float
        C_l_p per non-dimensional roll rate p b / 2V (negative).
    terms : int
        Fourier terms used.
    """

    lift_slope_per_rad: float
    span_efficiency: float
    roll_damping: float
    terms: int


def lifting_line(aspect: float, a0: float, terms: int = 40, taper: float = 1.0) -> LiftingLine:
    """Prandtl's lifting line for a straight trapezoidal wing, by Glauert's Fourier series.

    The circulation is Gamma = 2 b U sum A_n sin(n theta), y = -(b/2) cos(theta), and at each
    of ``terms`` stations alpha(theta) = (4 b / (a0 c(theta))) sum A_n sin(n theta)
    + sum n A_n sin(n theta) / sin(theta), with c(theta) / c_mean = 2 (1 - (1 - lambda)
    |cos theta|) / (1 + lambda) (1 on a rectangular wing). A uniform alpha gives C_L = pi A A_1
    and e = 1 / (1 + sum_{n>1} n (A_n / A_1)^2); the roll alpha = p y / U gives
    C_l = pi A A_2 / 4 per p b / 2U. Sweep is not in it (a straight lifting line).

    Parameters
    ----------
    aspect : float
        Aspect ratio A = b / c.
    a0 : float
        Section lift slope, /rad.
    terms : int
        Fourier terms (and stations).
    taper : float
        Taper ratio lambda = c_tip / c_root.

    Examples
    --------
    >>> ll = lifting_line(10.0, 2 * math.pi)
    >>> round(ll.lift_slope_per_rad, 2), round(ll.roll_damping, 3)
    (5.05, -0.642)
    """
    theta = (np.arange(terms) + 0.5) * math.pi / terms
    n = np.arange(1, terms + 1)
    sin_nt = np.sin(np.outer(theta, n))
    # with b = A and c = 1: 4 b / (a0 c) = 4 A / a0
    matrix = (4 * aspect / a0) * sin_nt + sin_nt * n / np.sin(theta)[:, None]
    if taper != 1.0:  # the local chord over the mean one, c(theta) / (S / b)
        chord = 2 * (1 - (1 - taper) * np.abs(np.cos(theta))) / (1 + taper)
        matrix = (4 * aspect / a0) * sin_nt / chord[:, None] + sin_nt * n / np.sin(theta)[:, None]
    uniform = np.linalg.solve(matrix, np.ones(terms))
    roll = np.linalg.solve(matrix, -np.cos(theta))  # alpha = (p b / 2U) (2 y / b)
    slope = math.pi * aspect * uniform[0]
    delta = float(np.sum(n[1:] * (uniform[1:] / uniform[0]) ** 2))
    return LiftingLine(
        lift_slope_per_rad=float(slope),
        span_efficiency=1.0 / (1.0 + delta),
        roll_damping=float(math.pi * aspect * roll[1] / 4),
        terms=terms,
    )


def _symmetric(alpha: np.ndarray, values: np.ndarray, odd: bool) -> tuple[np.ndarray, np.ndarray]:
    """Data from 0 deg up, mirrored to negative angles (odd for lift, even for drag)."""
    if alpha[0] < 0:
        return alpha, values
    keep = alpha > 0
    return (
        np.concatenate([-alpha[keep][::-1], alpha]),
        np.concatenate([(-1 if odd else 1) * values[keep][::-1], values]),
    )


def wing_tables(
    data: SectionData,
    breakpoints_deg: np.ndarray,
    slope_per_rad: float | None,
    aspect: float,
    oswald_e: float,
) -> dict[str, np.ndarray]:
    """The wing's C_L and C_D plasma off and on at ``breakpoints_deg``, from the section.

    Parameters
    ----------
    data : SectionData
        The section.
    breakpoints_deg : numpy.ndarray
        The tables' angles of attack, deg (clipped to the data's range).
    slope_per_rad : float or None
        The wing's lift slope a (Helmbold or lifting line); None: "as measured", the data are
        the wing's own coefficients and are used as they are.
    aspect : float
        The wing's aspect ratio, for the induced drag.
    oswald_e : float
        The Oswald factor of the induced drag.

    Returns
    -------
    dict of str to numpy.ndarray
        ``cl_off``, ``cl_on``, ``cd_off``, ``cd_on``, dimensionless, and ``dcd_profile``, the
        section's plasma-on profile-drag increment c_d,on - c_d,off at each section angle,
        placed at the wing angle of the plasma-off curve. A section starting at 0 deg is taken
        as symmetric and mirrored.
    """
    a0 = data.slope_per_rad()
    out = {}
    stall = data.stall_deg
    for side in ("off", "on"):
        alpha, cl = _symmetric(data.alpha_deg, getattr(data, f"cl_{side}"), odd=True)
        _, cd = _symmetric(data.alpha_deg, getattr(data, f"cd_{side}"), odd=False)
        if slope_per_rad is None:
            wing_alpha, induced = alpha, np.zeros_like(cl)
        else:
            shift = np.degrees(cl * (1 / slope_per_rad - 1 / a0))
            wing_alpha = np.maximum.accumulate(alpha + shift)
            # induced drag where the flow is attached, fading out over 5 deg beyond the stall
            attached = np.clip(1 - (np.abs(alpha) - stall) / 5.0, 0.0, 1.0)
            induced = attached * cl**2 / (math.pi * oswald_e * aspect)
        grid = np.clip(breakpoints_deg, wing_alpha[0], wing_alpha[-1])
        out[f"cl_{side}"] = np.interp(grid, wing_alpha, cl)
        out[f"cd_{side}"] = np.interp(grid, wing_alpha, cd + induced)
        if side == "off":
            off_alpha = wing_alpha
    # the plasma-on profile-drag increment at the section's angle, placed at the wing's angle of
    # the plasma-off curve: the banks' partial span does not set the wing's induced angle
    alpha, cd_off = _symmetric(data.alpha_deg, data.cd_off, odd=False)
    _, cd_on = _symmetric(data.alpha_deg, data.cd_on, odd=False)
    grid = np.clip(breakpoints_deg, off_alpha[0], off_alpha[-1])
    out["dcd_profile"] = np.interp(grid, off_alpha, cd_on - cd_off)
    return out
