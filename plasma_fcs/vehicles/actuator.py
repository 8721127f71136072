"""The plasma actuator described physically: banks on the span, body force and power per metre.

One record serves every way a plasma actuator enters the package: the built-in rig's banks, an
airframe description's ``[plasma]`` table, and a ``--plasma`` file retrofitted onto a JSBSim
aircraft. The record is geometry and electrical/momentum facts only; how a body force becomes a
section lift increment (the C_mu model) belongs to whoever builds the aerodynamics from it.

Conventions (SI):

* A bank is a spanwise strip of electrodes on the upper surface, given by its inboard and outboard
  span stations measured from the aircraft's plane of symmetry, m. Roll control needs one bank per
  semi-span: each bank listed is mirrored on the other side, and the law fires one side or the
  other (the paper's arrangement: 0.75 m per side, centred on each semi-span of a 3 m wing).
* ``x_over_c`` is the chordwise station of the exposed electrode's edge, as a fraction of the local
  chord from the leading edge.
* ``body_force_N_per_m`` is the actuator's wall-jet thrust per metre of span, N/m (the quantity DBD
  papers report in mN/m), so that C_mu = F' / (qbar c).
* ``electrodes_in_series`` counts the actuators one after another along the chord (the paper's
  plasma area is nineteen): the body force per metre of span is the array's, so one electrode
  gives ``body_force_N_per_m / electrodes_in_series`` if the array's thrusts add (the favourable
  count; the number to set beside single-actuator data).
* Either a body force is given, or a calibration target (the paper's reading: 0 -> 10 deg in
  1.5 s at alpha 12 deg, R1), from which the body force is implied by whoever calibrates.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from dataclasses import dataclass

from plasma_fcs.errors import InputError, check_range

#: Plasma authority against airspeed: the increment scaled with the actuator's momentum
#: coefficient C_mu ~ 1/qbar ("cmu"), or the 15 m/s coefficient at every speed ("constant").
PLASMA_SCALINGS = ("cmu", "constant")

__all__ = [
    "ACTUATOR_KEYS",
    "PLASMA_SCALINGS",
    "BANK_KEYS",
    "Calibration",
    "check_keys",
    "PlasmaActuator",
    "PlasmaBank",
    "SIDES",
]

#: Keys of a bank table (``[[plasma.banks]]``).
BANK_KEYS = ("inner_m", "outer_m")
#: Which semi-span a bank is on: "both" (the default) is one bank mirrored on each side; "left"
#: and "right" a bank on that side only (a retrofit's ``side`` key: asymmetric banks). The law
#: fires one side at a time: the left bank on rolls right (positive command).
SIDES = ("left", "right", "both")
#: Keys of an actuator table (``[plasma]``).
ACTUATOR_KEYS = (
    "banks",
    "x_over_c",
    "lag_s",
    "power_W_per_m",
    "body_force_N_per_m",
    "calibration_time_s",
    "calibration_target_deg",
    "calibration_alpha_deg",
    "source",
    "electrodes_in_series",
)
#: Body force per metre, N/m: positive, at most 10 N/m (two orders of magnitude above the
#: strongest DBD actuators reported; a larger number is a unit slip, e.g. mN/m written as N/m).
BODY_FORCE_RANGE_N_PER_M = (0.0, 10.0)
#: Electrical power per metre, W/m: positive, at most 100 kW/m.
POWER_RANGE_W_PER_M = (0.0, 1.0e5)
#: Actuator lag, s: [0, 1] (a DBD's force follows its voltage within AC cycles; the flow's
#: reattachment takes a few convective times, well under a second on any wing flown here).
LAG_RANGE_S = (0.0, 1.0)


def check_keys(table: Mapping, allowed: tuple[str, ...], where: str) -> None:
    """Refuse a key of ``table`` that is not in ``allowed``, suggesting the nearest valid one.

    Parameters
    ----------
    table : Mapping
        A parsed TOML table.
    allowed : tuple of str
        The valid keys.
    where : str
        Where the table is, for the message (e.g. ``"uav.toml [plasma]"``).

    Raises
    ------
    InputError
        Naming the key, the table and the nearest valid key (or all of them).

    Examples
    --------
    >>> check_keys({"lag": 0.02}, ACTUATOR_KEYS, "w.toml [plasma]")
    Traceback (most recent call last):
    ...
    plasma_fcs.errors.InputError: w.toml [plasma]: unknown key 'lag' (did you mean 'lag_s'?)
    """
    for key in table:
        if key in allowed:
            continue
        near = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.5)
        hint = f"did you mean {near[0]!r}?" if near else f"valid keys: {', '.join(allowed)}"
        raise InputError(f"{where}: unknown key {key!r} ({hint})")


@dataclass(frozen=True)
class PlasmaBank:
    """One bank of electrodes on a semi-span, mirrored on the other.

    Parameters
    ----------
    inner_m, outer_m : float
        Inboard and outboard span stations from the plane of symmetry, m; 0 <= inner < outer.
    side : {"both", "left", "right"}
        The semi-span it is on; "both" (default): mirrored, one bank on each side.

    Examples
    --------
    >>> bank = PlasmaBank(0.375, 1.125)
    >>> bank.length_m, bank.centroid_m
    (0.75, 0.75)
    >>> PlasmaBank(1.0, 2.0, side="left").on("right")
    False
    """

    inner_m: float
    outer_m: float
    side: str = "both"

    def __post_init__(self) -> None:
        inner = check_range("inner_m", self.inner_m, 0.0, 100.0)
        outer = check_range("outer_m", self.outer_m, 0.0, 100.0, low_open=True)
        if outer <= inner:
            raise InputError(f"outer_m must be greater than inner_m ({inner:g} m), got {outer:g}")
        if self.side not in SIDES:
            raise InputError(f"side must be one of {', '.join(SIDES)}, got {self.side!r}")
        object.__setattr__(self, "inner_m", inner)
        object.__setattr__(self, "outer_m", outer)

    def on(self, side: str) -> bool:
        """Whether the bank is on the semi-span ``side`` ("left" or "right")."""
        return self.side in (side, "both")

    @property
    def length_m(self) -> float:
        """Electrode length along the span of this bank (one side), m."""
        return self.outer_m - self.inner_m

    @property
    def centroid_m(self) -> float:
        """Span station of the bank's centroid, m (the arm of a uniform load)."""
        return 0.5 * (self.inner_m + self.outer_m)


@dataclass(frozen=True)
class Calibration:
    """A calibration target instead of a body force: the rest-to-rest roll the actuator must give.

    Parameters
    ----------
    time_s : float
        Time to the target, s (the paper's R1: 1.5).
    target_deg : float
        Roll angle commanded, deg (R1: 10).
    alpha_deg : float
        Angle of attack of the calibration, deg (R1: 12).
    """

    time_s: float = 1.5
    target_deg: float = 10.0
    alpha_deg: float = 12.0

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "time_s", check_range("calibration_time_s", self.time_s, 0.0, 60.0, low_open=True)
        )
        object.__setattr__(
            self,
            "target_deg",
            check_range("calibration_target_deg", self.target_deg, 0.0, 90.0, low_open=True),
        )
        object.__setattr__(
            self,
            "alpha_deg",
            check_range("calibration_alpha_deg", self.alpha_deg, -30.0, 30.0),
        )


@dataclass(frozen=True)
class PlasmaActuator:
    """The plasma actuator of an aircraft: its banks and their physical ratings.

    Parameters
    ----------
    banks : tuple of PlasmaBank
        Banks on one semi-span (each mirrored), not overlapping, in any order (kept sorted).
    x_over_c : float
        Chordwise station of the electrodes, fraction of the chord from the leading edge, [0, 1).
    lag_s : float or None
        First-order lag of the plasma increment, s, in [0, 1]; None: the vehicle's default.
    power_W_per_m : float or None
        Electrical power per metre of electrode along the span, W/m (with several electrodes
        in series, the whole array's per metre of span, as the body force); None: not stated.
    body_force_N_per_m : float or None
        Body force per metre, N/m, in (0, 10]; None: implied by ``calibration``.
    calibration : Calibration or None
        The target that implies the body force when none is given.
    source : str
        Where the numbers come from, for the generated files and the report.
    electrodes_in_series : int
        Actuators one after another along the chord, >= 1 (the paper's: 19).

    Raises
    ------
    InputError
        A value out of range, overlapping banks, or neither/both of a body force and a calibration.

    Examples
    --------
    >>> act = PlasmaActuator(banks=(PlasmaBank(0.375, 1.125),), body_force_N_per_m=0.05,
    ...                      power_W_per_m=100.0)
    >>> round(act.cmu(qbar_pa=137.8, chord_m=0.3), 5)
    0.00121
    >>> act.electrode_length_m, act.power_W
    (1.5, 75.0)
    """

    banks: tuple[PlasmaBank, ...]
    x_over_c: float = 0.0
    lag_s: float | None = None
    power_W_per_m: float | None = None
    body_force_N_per_m: float | None = None
    calibration: Calibration | None = None
    source: str = ""
    electrodes_in_series: int = 1

    def __post_init__(self) -> None:
        banks = tuple(self.banks)
        if not banks or not all(isinstance(b, PlasmaBank) for b in banks):
            raise InputError("banks must be a non-empty list of banks (inner_m, outer_m)")
        banks = tuple(sorted(banks, key=lambda b: b.inner_m))
        mirrored = all(b.side == "both" for b in banks)
        for side in ("left", "right"):  # per side: a left bank may sit where a right one does
            on = [b for b in banks if b.on(side)]
            for first, then in zip(on, on[1:]):
                if then.inner_m < first.outer_m:
                    raise InputError(
                        f"banks overlap: [{first.inner_m:g}, {first.outer_m:g}] m and "
                        f"[{then.inner_m:g}, {then.outer_m:g}] m"
                        + ("" if mirrored else f" on the {side}")
                    )
        object.__setattr__(self, "banks", banks)
        object.__setattr__(
            self, "x_over_c", check_range("x_over_c", self.x_over_c, 0.0, 1.0, high_open=True)
        )
        if self.lag_s is not None:
            object.__setattr__(self, "lag_s", check_range("lag_s", self.lag_s, *LAG_RANGE_S))
        if self.power_W_per_m is not None:
            object.__setattr__(
                self,
                "power_W_per_m",
                check_range(
                    "power_W_per_m", self.power_W_per_m, *POWER_RANGE_W_PER_M, low_open=True
                ),
            )
        if self.body_force_N_per_m is not None:
            object.__setattr__(
                self,
                "body_force_N_per_m",
                check_range(
                    "body_force_N_per_m",
                    self.body_force_N_per_m,
                    *BODY_FORCE_RANGE_N_PER_M,
                    low_open=True,
                ),
            )
        n = self.electrodes_in_series
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 1000:
            raise InputError(f"electrodes_in_series must be an integer in [1, 1000], got {n!r}")
        if (self.body_force_N_per_m is None) == (self.calibration is None):
            raise InputError(
                "give either body_force_N_per_m or a calibration target (calibration_time_s), "
                "not both and not neither"
            )

    # --- derived numbers ----------------------------------------------------------------------
    def side_banks(self, side: str) -> tuple[PlasmaBank, ...]:
        """The banks on the semi-span ``side`` ("left" or "right"), inboard first."""
        if side not in ("left", "right"):
            raise InputError(f"side must be left or right, got {side!r}")
        return tuple(b for b in self.banks if b.on(side))

    def side_length_m(self, side: str) -> float:
        """Electrode length along the span on the semi-span ``side``, m."""
        return sum(b.length_m for b in self.side_banks(side))

    @property
    def mirrored(self) -> bool:
        """Whether both sides carry the same banks (every bank "both", or matched pairs)."""
        return _stations(self.side_banks("left")) == _stations(self.side_banks("right"))

    @property
    def electrode_length_m(self) -> float:
        """Total electrode length along the span, both sides, m."""
        return self.side_length_m("left") + self.side_length_m("right")

    @property
    def power_W(self) -> float:
        """Electrical power of one side's banks firing, W (the law fires one side at a time;
        with unequal sides, the larger: the supply's rating); NaN when no power per metre is
        stated."""
        if self.power_W_per_m is None:
            return math.nan
        return self.power_W_per_m * max(self.side_length_m(s) for s in ("left", "right"))

    @property
    def body_force_per_electrode_N_per_m(self) -> float:
        """Body force of one electrode of the chordwise array, N/m, if the array's thrusts add
        (NaN when the actuator is given by calibration)."""
        if self.body_force_N_per_m is None:
            return math.nan
        return self.body_force_N_per_m / self.electrodes_in_series

    def cmu(self, qbar_pa: float, chord_m: float) -> float:
        """Momentum coefficient C_mu = F' / (qbar c) of a bank, dimensionless.

        Parameters
        ----------
        qbar_pa : float
            Dynamic pressure, Pa.
        chord_m : float
            Local chord, m.
        """
        if self.body_force_N_per_m is None:
            raise InputError("cmu needs body_force_N_per_m (this actuator is given by calibration)")
        qbar = check_range("qbar_pa", qbar_pa, 0.0, math.inf, low_open=True, high_open=True)
        chord = check_range("chord_m", chord_m, 0.0, 100.0, low_open=True)
        return self.body_force_N_per_m / (qbar * chord)

    def check_within(self, semi_span_m: float, where: str = "plasma") -> None:
        """Refuse a bank that reaches beyond a semi-span of ``semi_span_m``, m."""
        for bank in self.banks:
            if bank.outer_m > semi_span_m + 1e-12:
                raise InputError(
                    f"{where}: bank [{bank.inner_m:g}, {bank.outer_m:g}] m reaches beyond the "
                    f"semi-span of {semi_span_m:g} m"
                )

    # --- from a TOML table --------------------------------------------------------------------
    @classmethod
    def from_table(
        cls, table: Mapping, where: str = "[plasma]", bank_keys: tuple[str, ...] = BANK_KEYS
    ) -> PlasmaActuator:
        """Build from a parsed TOML table, refusing unknown keys with the nearest valid one.

        Parameters
        ----------
        table : Mapping
            E.g. ``{"banks": [{"inner_m": 0.375, "outer_m": 1.125}], "x_over_c": 0.05,
            "body_force_N_per_m": 0.05, "power_W_per_m": 120.0}``.
        where : str
            The file and table, for messages (``"uav.toml [plasma]"``).
        bank_keys : tuple of str
            A bank's valid keys: `BANK_KEYS`, and ``"side"`` where the reader flies one-sided
            banks (a retrofit; an airframe description's generators mirror every bank).

        Examples
        --------
        >>> act = PlasmaActuator.from_table({"banks": [{"inner_m": 0.375, "outer_m": 1.125}],
        ...                                  "calibration_time_s": 1.5})
        >>> act.calibration.time_s, act.calibration.target_deg
        (1.5, 10.0)
        """
        if not isinstance(table, Mapping):
            raise InputError(f"{where} must be a table")
        check_keys(table, ACTUATOR_KEYS, where)
        raw_banks = table.get("banks")
        if not isinstance(raw_banks, list) or not raw_banks:
            raise InputError(f"{where}: banks must be a non-empty list of {{inner_m, outer_m}}")
        banks = []
        for k, raw in enumerate(raw_banks):
            here = f"{where} banks[{k}]"
            if not isinstance(raw, Mapping):
                raise InputError(f"{here} must be a table with inner_m and outer_m")
            check_keys(raw, bank_keys, here)
            missing = [key for key in BANK_KEYS if key not in raw]
            if missing:
                raise InputError(f"{here}: missing {', '.join(missing)}")
            banks.append(
                _within(
                    here,
                    lambda r=raw: PlasmaBank(r["inner_m"], r["outer_m"], r.get("side", "both")),
                )
            )
        calibration = None
        if any(key.startswith("calibration_") for key in table):
            calibration = _within(
                where,
                lambda: Calibration(
                    time_s=table.get("calibration_time_s", 1.5),
                    target_deg=table.get("calibration_target_deg", 10.0),
                    alpha_deg=table.get("calibration_alpha_deg", 12.0),
                ),
            )
        return _within(
            where,
            lambda: cls(
                banks=tuple(banks),
                x_over_c=table.get("x_over_c", 0.0),
                lag_s=table.get("lag_s"),
                power_W_per_m=table.get("power_W_per_m"),
                body_force_N_per_m=table.get("body_force_N_per_m"),
                calibration=calibration,
                source=str(table.get("source", "")),
                electrodes_in_series=table.get("electrodes_in_series", 1),
            ),
        )


def _stations(banks) -> list[tuple[float, float]]:
    """The (inner, outer) stations of ``banks``, m, sorted."""
    return sorted((b.inner_m, b.outer_m) for b in banks)


def _within(where: str, build):
    """Call ``build``, prefixing an `InputError`'s message with where the table is."""
    try:
        return build()
    except InputError as error:
        raise InputError(f"{where}: {error}") from None
