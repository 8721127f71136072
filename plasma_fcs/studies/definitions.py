"""The paper's studies, described: Monte Carlo (R2), sweeps of t63 over target and alpha (R3),
sinusoidal disturbances (R4), a command series (R5), and beyond the paper a comparison of laws on
the physical dynamics.

Each study is a frozen, validated description that expands into `RunSpec`s;
`plasma_fcs.studies.results.run_study` flies them through `plasma_fcs.execution.campaign` (parallel, seeded,
resumable) and returns a result object of DataFrames.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.execution.spec import NOMINAL_RUN, RunSpec
from plasma_fcs.runs.authority import Authority, AuthorityModel, run_seed_sequence
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.studies.flight import (
    check_flight,
    flight,
    flight_field,
    settle_vehicle,
    vehicle_parameters,
)
from plasma_fcs.vehicles.builtin import choose
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "DisturbanceStudy",
    "LawComparisonStudy",
    "MAX_RUNS",
    "MAX_RANGE_POINTS",
    "MonteCarloStudy",
    "parameters",
    "parse_range",
    "run_sensors",
    "SeriesStudy",
    "study_vehicle",
    "SweepStudy",
]
MAX_RUNS = 10_000_000
#: Values a range flag may give (each axis of a grid): more is a typo, not a study.
MAX_RANGE_POINTS = 1000


def _check_count(name: str, value: int, low: int, high: int) -> int:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, np.integer))
        or not low <= value <= high
    ):
        raise InputError(f"{name} must be an integer in [{low}, {high}], got {value!r}")
    return int(value)


def parse_range(text: str, name: str, max_points: int = MAX_RANGE_POINTS) -> tuple[float, ...]:
    """Parse ``START:STOP:STEP`` (inclusive) or a single value into a tuple of floats.

    The one parser of every range flag: it refuses non-finite values, a zero or negative step, a
    reversed range, a step too fine to tell the values apart, and more than ``max_points``
    values, counting them before any is made.

    Examples
    --------
    >>> parse_range("10:30:10", "--targets")
    (10.0, 20.0, 30.0)
    >>> parse_range("10:inf:1", "airspeeds_m_s")
    Traceback (most recent call last):
    ...
    plasma_fcs.errors.InputError: airspeeds_m_s must be finite numbers START:STOP:STEP or a number, got '10:inf:1'
    """
    parts = str(text).split(":")
    try:
        numbers = [float(x) for x in parts]
    except ValueError:
        raise InputError(f"{name} must be START:STOP:STEP or a number, got {text!r}") from None
    if len(numbers) == 1:
        numbers = [numbers[0], numbers[0], 1.0]
    if len(numbers) != 3:
        raise InputError(f"{name} must be START:STOP:STEP or a number, got {text!r}")
    if not all(math.isfinite(x) for x in numbers):
        raise InputError(f"{name} must be finite numbers START:STOP:STEP or a number, got {text!r}")
    start, stop, step = numbers
    if step <= 0 or stop < start:
        raise InputError(f"{name} needs STEP > 0 and START <= STOP, got {text!r}")
    span = (stop - start) / step  # may overflow to inf (-1e308:1e308:1): a float, never an int
    if not span < max_points or math.floor(span + 1e-9) + 1 > max_points:
        raise InputError(
            f"{name} gives {span + 1:.3g} values ({text!r}); at most {max_points}: "
            "raise STEP or narrow the range"
        )
    count = int(math.floor(span + 1e-9)) + 1
    values = tuple(round(start + i * step, 10) for i in range(count))
    if len(set(values)) != count:
        raise InputError(f"{name}: STEP {step:g} is too fine to tell the values apart ({text!r})")
    return values


# --- study descriptions -------------------------------------------------------------------


def run_sensors(sensors: Sensors, seed: int, index: int, point: int | None = None) -> Sensors:
    """The sensors of run ``index`` of a study seeded with ``seed``: the same noise levels, a
    noise seed drawn from (seed, index, sensors.seed) only (from (seed, point, index,
    sensors.seed) for run ``index`` of a study's point ``point``), so that it does not depend on
    the worker or the order."""
    if not sensors.active:
        return sensors
    state = run_seed_sequence(seed, index, point, sensors.seed).generate_state(1)
    return replace(sensors, seed=int(state[0]) & 0x7FFFFFFF)


def _flow(study) -> dict:
    """The freestream and the vehicle of every case of a study (`Case` fields).

    Every study carries ``airspeed_m_s`` (m/s, in [5, 40], default 15), ``plasma_scaling``
    ("cmu", the default, or "constant") and ``wing`` ("ar3", the default, or "ar10"), validated
    as `Case` validates them; the studies that fly any vehicle also ``aircraft`` (and, for a
    free-flight vehicle, the physical dynamics: `_free_flight`)."""
    flow = {
        "airspeed_m_s": study.airspeed_m_s,
        "plasma_scaling": study.plasma_scaling,
        "wing": study.wing,
    }
    if hasattr(study, "aircraft"):
        flow["aircraft"] = study.aircraft
        flow.update(_free_flight(study))
    return flow


def study_vehicle(study) -> Vehicle:
    """The vehicle ``study`` flies (the paper's rig for a study without an ``aircraft``)."""
    return choose(getattr(study, "aircraft", None), wing=study.wing)


def _free_flight(study) -> dict:
    """The `Case` fields a free-flight vehicle fixes that the study itself does not carry: the
    physical dynamics (free flight has no undamped counterpart)."""
    if study_vehicle(study).kind != "free_flight" or hasattr(study, "dynamics"):
        return {}
    return {"dynamics": "physical"}


def _check_vehicle(study) -> None:
    """``aircraft`` and ``wing`` in one spelling after construction, as `Case` has them (a
    built-in's name and its reading; a description's or a JSBSim aircraft's `Vehicle` and no
    reading), and what the vehicle must be able to do: carry plasma banks, read the sensors the
    study sets, and, flying free, the physical dynamics."""
    chosen = settle_vehicle(study)
    chosen.check_supports("plasma", "aircraft")
    if chosen.kind == "free_flight":
        if getattr(study, "dynamics", "physical") != "physical":
            chosen.refuse(
                "dynamics", "flies free (free flight is the physical dynamics: dynamics='physical')"
            )
        if study.sensors.active:  # the free-flight catalogue carries no sensor properties
            chosen.refuse("sensors", "flies free, where the laws read the true state")
    elif study.sensors.active:
        chosen.check_supports("sensors")


def _case(study, **changes) -> Case:
    """A case of ``study``'s flight (`plasma_fcs.studies.flight.flight`) with ``changes``, and the
    free-flight vehicle's own fields (`_free_flight`)."""
    return Case(**flight(study, **_free_flight(study), **changes))


def _freeze_lines(study) -> None:
    """Targets and alphas of a two-line study (sweep, law comparison) as tuples of floats."""
    object.__setattr__(study, "targets_deg", tuple(float(x) for x in study.targets_deg))
    object.__setattr__(study, "alphas_deg", tuple(float(x) for x in study.alphas_deg))
    if not study.targets_deg and not study.alphas_deg:
        raise InputError("targets_deg and alphas_deg cannot both be empty")


def _line_points(study) -> list[tuple[float, float]]:
    """(alpha, target) of a two-line study: targets at one alpha, then alphas at one target,
    each point once."""
    points = [(study.target_alpha_deg, t) for t in study.targets_deg]
    points += [(a, study.alpha_target_deg) for a in study.alphas_deg]
    return list(dict.fromkeys(points))


@dataclass(frozen=True)
class MonteCarloStudy:
    """R2: the plasma moment drawn uniformly in [1 - s, 1 + s] times nominal, per run.

    Parameters
    ----------
    runs : int
        Number of random runs, in [1, 1e7] (the paper: 100). A nominal run is flown besides.
    spread : float
        s, in [0, 1) (the paper: 0.2).
    seed : int
        Seed of the study, >= 0; run i draws from (seed, i).
    alpha_deg, target_deg, dt_s : float
        The case (validated as `Case`).
    history_stride : int
        Keep every n-th history sample in the histories file (0: none), in [0, 1e6].
    law : str
        The law flown (`plasma_fcs.laws.bang_bang.LAW_NAMES`; the paper's by default).
    sensors : Sensors
        What the law reads; each run's noise seed is drawn from (seed, run).
    dynamics : str
        ``"paper"`` (no roll damping, the paper's; default) or ``"physical"`` (strip-theory
        roll damping and the plasma lag), as in `Case`.
    airspeed_m_s, plasma_scaling, wing : float, str, str
        The freestream and the wing of every run, as in `Case` (every study has these).
    aircraft : str or Vehicle, optional
        The vehicle flown, as in `Case` (``wing`` is its old spelling; default the paper's rig):
        any rig, a description's `Vehicle`, or a free-flight vehicle with plasma banks, which
        rolls from its level trim on the physical dynamics (``dynamics="physical"``; no sensor
        settings). The same field on `SweepStudy`, `DisturbanceStudy` and `SeriesStudy` (a
        free-flight sweep has no alpha line: ``alphas_deg=()``).

    Examples
    --------
    >>> study = MonteCarloStudy(runs=3, seed=1)
    >>> [(spec.label, spec.run) for spec in study.specs()]  # the nominal run is flown besides
    [('nominal', -1), ('mc', 0), ('mc', 1), ('mc', 2)]
    """

    runs: int = 100
    spread: float = 0.2
    seed: int = 0
    alpha_deg: float = flight_field("alpha_deg")
    target_deg: float = flight_field("target_deg")
    dt_s: float = flight_field("dt_s")
    history_stride: int = 10
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    law: str = flight_field("law")
    sensors: Sensors = flight_field("sensors")
    aircraft: str | Vehicle | None = None
    dynamics: str = flight_field("dynamics")
    kind: str = field(default="montecarlo", init=False)

    def __post_init__(self) -> None:
        _check_vehicle(self)
        check_flight(self, **_free_flight(self))
        _check_count("runs", self.runs, 1, MAX_RUNS)
        _check_count("seed", self.seed, 0, 2**63 - 1)
        _check_count("history_stride", self.history_stride, 0, 1_000_000)
        AuthorityModel(spread=self.spread)

    def case(self, authority: Authority = Authority(), index: int = 0) -> Case:
        sensors = run_sensors(self.sensors, self.seed, index)
        return _case(self, authority=authority, sensors=sensors)

    def specs(self) -> list[RunSpec]:
        model = AuthorityModel(spread=self.spread)
        specs = [
            RunSpec(0, self.case(), "nominal", NOMINAL_RUN, history_stride=self.history_stride)
        ]
        for run in range(self.runs):
            specs.append(
                RunSpec(
                    run + 1,
                    self.case(model.draw(self.seed, run), run + 1),
                    "mc",
                    run,
                    history_stride=self.history_stride,
                )
            )
        return specs


@dataclass(frozen=True)
class SweepStudy:
    """R3: t63 over Monte Carlo runs, against target at one alpha and against alpha at one target.

    Parameters
    ----------
    targets_deg : tuple of float
        Targets flown at ``target_alpha_deg`` (the paper: 10..90 deg at 12 deg).
    alphas_deg : tuple of float
        Angles of attack flown with ``alpha_target_deg`` (the paper: 4..24 deg for 10 deg).
    runs, spread, seed : as in `MonteCarloStudy` (runs per point).

    Examples
    --------
    >>> study = SweepStudy(targets_deg=(10, 20), alphas_deg=(8,), runs=2)
    >>> study.points(), len(study.specs())  # a nominal run and 2 random runs per point
    ([(12.0, 10.0), (12.0, 20.0), (8.0, 10.0)], 9)
    """

    targets_deg: tuple[float, ...] = tuple(float(x) for x in range(10, 91, 10))
    alphas_deg: tuple[float, ...] = tuple(float(x) for x in range(4, 25, 2))
    runs: int = 100
    spread: float = 0.2
    seed: int = 0
    target_alpha_deg: float = flight_field("alpha_deg")
    alpha_target_deg: float = flight_field("target_deg")
    dt_s: float = flight_field("dt_s")
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    law: str = flight_field("law")
    sensors: Sensors = flight_field("sensors")
    aircraft: str | Vehicle | None = None
    kind: str = field(default="sweep", init=False)

    def __post_init__(self) -> None:
        _check_vehicle(self)
        check_flight(self, **_free_flight(self))
        _freeze_lines(self)
        _check_count("runs", self.runs, 1, MAX_RUNS)
        _check_count("seed", self.seed, 0, 2**63 - 1)
        AuthorityModel(spread=self.spread)
        if self.alphas_deg and study_vehicle(self).kind == "free_flight":
            study_vehicle(self).refuse(
                "alphas_deg", "flies free (it trims its own angle of attack): sweep targets_deg"
            )
        for alpha, target in self.points():
            check_flight(self, alpha_deg=alpha, target_deg=target, **_free_flight(self))

    def points(self) -> list[tuple[float, float]]:
        """Unique (alpha, target) points: the target line first, then the alpha line."""
        return _line_points(self)

    def specs(self) -> list[RunSpec]:
        """The runs, point by point: each point's nominal run, then its random ones. Run j of
        point k draws its authority (and its sensor noise) from (seed, k, j), so that a sweep of
        R runs per point flies the first R runs of a larger one (docs/report-sizes.md)."""
        model = AuthorityModel(spread=self.spread)
        specs: list[RunSpec] = []
        for point, (alpha, target) in enumerate(self.points()):
            index = len(specs)
            specs.append(
                RunSpec(
                    index,
                    _case(
                        self,
                        alpha_deg=alpha,
                        target_deg=target,
                        sensors=run_sensors(self.sensors, self.seed, 0, point),
                    ),
                    "nominal",
                    NOMINAL_RUN,
                    history_stride=0,
                    until_t63=True,  # the sweep grades t63 alone
                )
            )
            for run in range(self.runs):
                index = len(specs)
                specs.append(
                    RunSpec(
                        index,
                        _case(
                            self,
                            alpha_deg=alpha,
                            target_deg=target,
                            authority=model.draw(self.seed, run, point),
                            sensors=run_sensors(self.sensors, self.seed, run + 1, point),
                        ),
                        "mc",
                        run,
                        history_stride=0,
                        until_t63=True,
                    )
                )
        return specs


@dataclass(frozen=True)
class DisturbanceStudy:
    """R4: the plasma moment varied as 1 + A sin(2 pi f t) from t = 0, one run per frequency.

    Parameters
    ----------
    freqs_hz : tuple of float
        Frequencies, Hz, each in (0, 1000] (the paper: 1 and 30).
    amplitude : float
        A, in (0, 1) (the paper: 0.2).

    Examples
    --------
    >>> [spec.label for spec in DisturbanceStudy(freqs_hz=(1.0, 30.0)).specs()]
    ['nominal', '1 Hz', '30 Hz']
    """

    freqs_hz: tuple[float, ...] = (1.0, 30.0)
    amplitude: float = 0.2
    alpha_deg: float = flight_field("alpha_deg")
    target_deg: float = flight_field("target_deg")
    dt_s: float = flight_field("dt_s")
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    law: str = flight_field("law")
    sensors: Sensors = flight_field("sensors")
    aircraft: str | Vehicle | None = None
    kind: str = field(default="disturbance", init=False)

    def __post_init__(self) -> None:
        _check_vehicle(self)
        check_flight(self, **_free_flight(self))
        object.__setattr__(self, "freqs_hz", tuple(float(f) for f in self.freqs_hz))
        if not self.freqs_hz:
            raise InputError("freqs_hz needs at least one frequency")
        for f in self.freqs_hz:
            check_range("freqs_hz", f, 0.0, 1000.0, low_open=True)
        check_range("amplitude", self.amplitude, 0.0, 1.0, low_open=True, high_open=True)

    def specs(self) -> list[RunSpec]:
        # every run gets the nominal case's default length (a unit scale; the sine alone does not
        # lengthen it), so all share one time grid
        nominal = _case(self)
        specs = [RunSpec(0, nominal, "nominal", NOMINAL_RUN)]
        for i, f in enumerate(self.freqs_hz):
            case = replace(nominal, authority=Authority(1.0, self.amplitude, f))
            specs.append(RunSpec(i + 1, case, f"{f:g} Hz", i))
        return specs


@dataclass(frozen=True)
class SeriesStudy:
    """R5: a series of roll commands, nominal and (if ``amplitude`` > 0) perturbed at ``freq_hz``.

    Examples
    --------
    >>> study = SeriesStudy(CommandSeries.parse("0:10,3:-20"), amplitude=0.2, freq_hz=1.0)
    >>> [spec.label for spec in study.specs()]
    ['nominal', '0.2 at 1 Hz']
    """

    series: CommandSeries
    amplitude: float = 0.2
    freq_hz: float = 1.0
    alpha_deg: float = flight_field("alpha_deg")
    dt_s: float = flight_field("dt_s")
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    law: str = flight_field("law")
    sensors: Sensors = flight_field("sensors")
    aircraft: str | Vehicle | None = None
    kind: str = field(default="series", init=False)

    def __post_init__(self) -> None:
        _check_vehicle(self)
        check_flight(self, target_deg=self.series.targets_deg[0], **_free_flight(self))
        check_range("amplitude", self.amplitude, 0.0, 1.0, high_open=True)
        check_range("freq_hz", self.freq_hz, 0.0, 1000.0, low_open=self.amplitude > 0)

    def specs(self) -> list[RunSpec]:
        base = _case(self, target_deg=self.series.targets_deg[0])
        specs = [RunSpec(0, base, "nominal", NOMINAL_RUN, series=self.series)]
        if self.amplitude > 0:
            perturbed = replace(base, authority=Authority(1.0, self.amplitude, self.freq_hz))
            specs.append(
                RunSpec(
                    1, perturbed, f"{self.amplitude:g} at {self.freq_hz:g} Hz", series=self.series
                )
            )
        return specs


@dataclass(frozen=True)
class LawComparisonStudy:
    """Beyond the paper: each law on the physical dynamics (roll damping), for targets at one
    alpha and a target over alpha, with the plasma lag at zero (the laws' own model) and at its
    default, against the plant's own minimum time (`plasma_fcs.runs.plant_minimum_time`).

    Parameters
    ----------
    targets_deg, alphas_deg : tuple of float
        As in `SweepStudy` (the issue: 10..90 deg at 12 deg, and 10 deg at 4..24 deg).
    laws : tuple of str
        Laws to compare (`plasma_fcs.laws.bang_bang.LAW_NAMES`).
    lags_s : tuple of float or None
        Plasma lags; None is the physical default 2 c / U.
    hold_band_deg : float
        The hold law's band.

    Examples
    --------
    >>> study = LawComparisonStudy(targets_deg=(10,), alphas_deg=(), laws=("paper", "hold"))
    >>> [spec.label for spec in study.specs()]
    ['paper, lag 0 s', 'paper, lag 0.04 s', 'hold, lag 0 s', 'hold, lag 0.04 s']
    """

    targets_deg: tuple[float, ...] = tuple(float(x) for x in range(10, 91, 10))
    alphas_deg: tuple[float, ...] = tuple(float(x) for x in range(4, 25, 2))
    laws: tuple[str, ...] = ("paper", "damped", "hold")
    lags_s: tuple[float | None, ...] = (0.0, None)
    target_alpha_deg: float = flight_field("alpha_deg")
    alpha_target_deg: float = flight_field("target_deg")
    hold_band_deg: float = flight_field("hold_band_deg")
    dt_s: float = flight_field("dt_s")
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str = flight_field("wing")
    kind: str = field(default="laws", init=False)

    def __post_init__(self) -> None:
        _freeze_lines(self)
        if not self.laws or not self.lags_s:
            raise InputError("the comparison needs at least one law and one lag")
        list(self._cases())  # builds, and so validates, every case

    def points(self) -> list[tuple[float, float]]:
        """Unique (alpha, target) points: the target line first, then the alpha line."""
        return _line_points(self)

    def _cases(self):
        for alpha, target in self.points():
            for law in self.laws:
                for lag in self.lags_s:
                    yield Case(
                        **flight(
                            self,
                            alpha_deg=alpha,
                            target_deg=target,
                            law=law,
                            dynamics="physical",
                            plasma_lag_s=lag,
                        )
                    )

    def specs(self) -> list[RunSpec]:
        return [
            RunSpec(i, case, f"{case.law}, lag {case.lag_s:g} s", 0, history_stride=0)
            for i, case in enumerate(self._cases())
        ]


def parameters(study) -> dict:
    """The study's defining numbers, JSON-able (recorded in study.json, compared on resume)."""
    values = vehicle_parameters(asdict(study), study)
    # what their runs draw from (since round 6 of issue 22): a folder of the older draws, from
    # each run's place in the study, is another study, not one to resume
    if isinstance(study, SweepStudy):
        values["draws"] = "seed, point, run"
    if study.kind == "scenarios":
        values["noise_draws"] = "seed, law"
    if isinstance(study, SeriesStudy):
        values["series"] = {
            "times_s": list(study.series.times_s),
            "targets_deg": list(study.series.targets_deg),
        }
    return json.loads(json.dumps(values))
