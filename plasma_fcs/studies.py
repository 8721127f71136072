"""The paper's studies: Monte Carlo (R2), sweeps of t63 over target and alpha (R3), sinusoidal
disturbances (R4) and a command series (R5).

Each study is a frozen, validated description that expands into `RunSpec`s; `run_study` flies them
through `plasma_fcs.campaign` (parallel, seeded, resumable) and returns a result object of
DataFrames. `write_outputs` writes the tables and figures of a result into the study's folder,
each file whole or not at all.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np
import pandas as pd

from .authority import Authority, AuthorityModel
from .campaign import Execution, run_campaign
from .case import Case
from .errors import InputError, check_range
from .flying_qualities import PAPER_T63_BOUND_S
from .metrics import response_change
from .outputs import OutputFiles
from .runner import RunSpec
from .series import PAPER_DELAY_BOUND_S, CommandSeries
from .metrics import minimum_time_damped_s
from .simulate import default_duration_s, nominal_authority_rad_s2, physical_roll_time_constant_s

#: Metrics summarised over a Monte Carlo.
SUMMARY_METRICS = ("t63_s", "arrival_time_s", "overshoot_pct", "switches", "plasma_energy_J")
PAPER_LEVEL3_T63_S = PAPER_T63_BOUND_S
MAX_RUNS = 10_000_000
HISTORY_FORMATS = ("auto", "csv", "parquet")


def _check_count(name: str, value: int, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not low <= value <= high:
        raise InputError(f"{name} must be an integer in [{low}, {high}], got {value!r}")
    return int(value)


def parse_range(text: str, name: str) -> tuple[float, ...]:
    """Parse ``START:STOP:STEP`` (inclusive) or a single value into a tuple of floats.

    Examples
    --------
    >>> parse_range("10:30:10", "--targets")
    (10.0, 20.0, 30.0)
    """
    parts = str(text).split(":")
    try:
        numbers = [float(x) for x in parts]
    except ValueError:
        raise InputError(f"{name} must be START:STOP:STEP or a number, got {text!r}") from None
    if len(numbers) == 1:
        numbers = [numbers[0], numbers[0], 1.0]
    if len(numbers) != 3 or not all(math.isfinite(x) for x in numbers):
        raise InputError(f"{name} must be START:STOP:STEP or a number, got {text!r}")
    start, stop, step = numbers
    if step <= 0 or stop < start:
        raise InputError(f"{name} needs STEP > 0 and START <= STOP, got {text!r}")
    count = int(math.floor((stop - start) / step + 1e-9)) + 1
    if count > 1000:
        raise InputError(f"{name} gives {count} values; at most 1000")
    return tuple(round(start + i * step, 10) for i in range(count))


def summarize(metrics: pd.DataFrame, columns=SUMMARY_METRICS) -> pd.DataFrame:
    """Mean, std, min, max and 5/50/95 % percentiles of each metric column (NaN-aware)."""
    rows = []
    for name in columns:
        values = metrics[name].to_numpy(dtype=float)
        finite = values[np.isfinite(values)]
        stats = {"metric": name, "count": int(finite.size)}
        if finite.size:
            stats.update(mean=finite.mean(), std=finite.std(ddof=1) if finite.size > 1 else 0.0,
                         min=finite.min(), max=finite.max(),
                         p5=np.percentile(finite, 5), p50=np.percentile(finite, 50),
                         p95=np.percentile(finite, 95))
        rows.append(stats)
    return pd.DataFrame(rows, columns=["metric", "count", "mean", "std", "min", "max", "p5",
                                       "p50", "p95"])


# --- study descriptions -------------------------------------------------------------------

def _freeze_lines(study) -> None:
    """Targets and alphas of a two-line study (sweep, law comparison) as tuples of floats."""
    object.__setattr__(study, "targets_deg", tuple(float(x) for x in study.targets_deg))
    object.__setattr__(study, "alphas_deg", tuple(float(x) for x in study.alphas_deg))
    if not study.targets_deg and not study.alphas_deg:
        raise InputError("--targets and --alphas cannot both be empty")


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
    """

    runs: int = 100
    spread: float = 0.2
    seed: int = 0
    alpha_deg: float = 12.0
    target_deg: float = 10.0
    dt_s: float = 0.001
    history_stride: int = 10
    kind: str = field(default="montecarlo", init=False)

    def __post_init__(self) -> None:
        _check_count("--runs", self.runs, 1, MAX_RUNS)
        _check_count("--seed", self.seed, 0, 2**63 - 1)
        _check_count("--history-stride", self.history_stride, 0, 1_000_000)
        AuthorityModel(spread=self.spread)
        self.case()

    def case(self, authority: Authority = Authority()) -> Case:
        return Case(alpha_deg=self.alpha_deg, target_deg=self.target_deg, dt_s=self.dt_s,
                    authority=authority)

    def specs(self) -> list[RunSpec]:
        model = AuthorityModel(spread=self.spread)
        specs = [RunSpec(0, self.case(), "nominal", 0, history_stride=self.history_stride)]
        for run in range(self.runs):
            specs.append(RunSpec(run + 1, self.case(model.draw(self.seed, run)), "mc", run,
                                 history_stride=self.history_stride))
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
    """

    targets_deg: tuple[float, ...] = tuple(float(x) for x in range(10, 91, 10))
    alphas_deg: tuple[float, ...] = tuple(float(x) for x in range(4, 25, 2))
    runs: int = 100
    spread: float = 0.2
    seed: int = 0
    target_alpha_deg: float = 12.0
    alpha_target_deg: float = 10.0
    dt_s: float = 0.001
    kind: str = field(default="sweep", init=False)

    def __post_init__(self) -> None:
        _freeze_lines(self)
        _check_count("--runs", self.runs, 1, MAX_RUNS)
        _check_count("--seed", self.seed, 0, 2**63 - 1)
        AuthorityModel(spread=self.spread)
        for alpha, target in self.points():
            Case(alpha_deg=alpha, target_deg=target, dt_s=self.dt_s)

    def points(self) -> list[tuple[float, float]]:
        """Unique (alpha, target) points: the target line first, then the alpha line."""
        return _line_points(self)

    def specs(self) -> list[RunSpec]:
        model = AuthorityModel(spread=self.spread)
        specs: list[RunSpec] = []
        for alpha, target in self.points():
            specs.append(RunSpec(len(specs), Case(alpha_deg=alpha, target_deg=target,
                                                  dt_s=self.dt_s), "nominal", 0, history_stride=0))
            for run in range(self.runs):
                index = len(specs)
                specs.append(RunSpec(index, Case(alpha_deg=alpha, target_deg=target, dt_s=self.dt_s,
                                                 authority=model.draw(self.seed, index)),
                                     "mc", run, history_stride=0))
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
    """

    freqs_hz: tuple[float, ...] = (1.0, 30.0)
    amplitude: float = 0.2
    alpha_deg: float = 12.0
    target_deg: float = 10.0
    dt_s: float = 0.001
    kind: str = field(default="disturbance", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "freqs_hz", tuple(float(f) for f in self.freqs_hz))
        if not self.freqs_hz:
            raise InputError("--freq needs at least one frequency")
        for f in self.freqs_hz:
            check_range("--freq", f, 0.0, 1000.0, low_open=True)
        check_range("--amplitude", self.amplitude, 0.0, 1.0, low_open=True, high_open=True)
        Case(alpha_deg=self.alpha_deg, target_deg=self.target_deg, dt_s=self.dt_s)

    def specs(self) -> list[RunSpec]:
        nominal = Case(alpha_deg=self.alpha_deg, target_deg=self.target_deg, dt_s=self.dt_s)
        duration = nominal_duration(nominal)
        specs = [RunSpec(0, replace(nominal, duration_s=duration), "nominal")]
        for i, f in enumerate(self.freqs_hz):
            case = replace(nominal, duration_s=duration,
                         authority=Authority(1.0, self.amplitude, f))
            specs.append(RunSpec(i + 1, case, f"{f:g} Hz", i))
        return specs


@dataclass(frozen=True)
class SeriesStudy:
    """R5: a series of roll commands, nominal and (if ``amplitude`` > 0) perturbed at ``freq_hz``."""

    series: CommandSeries
    amplitude: float = 0.2
    freq_hz: float = 1.0
    alpha_deg: float = 12.0
    dt_s: float = 0.001
    kind: str = field(default="series", init=False)

    def __post_init__(self) -> None:
        check_range("--amplitude", self.amplitude, 0.0, 1.0, high_open=True)
        check_range("--freq", self.freq_hz, 0.0, 1000.0, low_open=self.amplitude > 0)
        Case(alpha_deg=self.alpha_deg, target_deg=self.series.targets_deg[0], dt_s=self.dt_s)

    def specs(self) -> list[RunSpec]:
        base = Case(alpha_deg=self.alpha_deg, target_deg=self.series.targets_deg[0], dt_s=self.dt_s)
        specs = [RunSpec(0, base, "nominal", series=self.series)]
        if self.amplitude > 0:
            perturbed = replace(base, authority=Authority(1.0, self.amplitude, self.freq_hz))
            specs.append(RunSpec(1, perturbed, f"{self.amplitude:g} at {self.freq_hz:g} Hz",
                                 series=self.series))
        return specs


@dataclass(frozen=True)
class LawComparisonStudy:
    """Beyond the paper: each law on the physical dynamics (roll damping), for targets at one
    alpha and a target over alpha, with the plasma lag at zero (the laws' own model) and at its
    default, against the true minimum time of the damped model.

    Parameters
    ----------
    targets_deg, alphas_deg : tuple of float
        As in `SweepStudy` (the issue: 10..90 deg at 12 deg, and 10 deg at 4..24 deg).
    laws : tuple of str
        Laws to compare (`plasma_fcs.law.LAW_NAMES`).
    lags_s : tuple of float or None
        Plasma lags; None is the physical default 2 c / U.
    hold_band_deg : float
        The hold law's band.
    """

    targets_deg: tuple[float, ...] = tuple(float(x) for x in range(10, 91, 10))
    alphas_deg: tuple[float, ...] = tuple(float(x) for x in range(4, 25, 2))
    laws: tuple[str, ...] = ("paper", "damped", "hold")
    lags_s: tuple[float | None, ...] = (0.0, None)
    target_alpha_deg: float = 12.0
    alpha_target_deg: float = 10.0
    hold_band_deg: float = 0.05
    dt_s: float = 0.001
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
                    yield Case(alpha_deg=alpha, target_deg=target, dt_s=self.dt_s, law=law,
                               dynamics="physical", plasma_lag_s=lag,
                               hold_band_deg=self.hold_band_deg)

    def specs(self) -> list[RunSpec]:
        return [RunSpec(i, case, f"{case.law}, lag {case.lag_s:g} s", 0, history_stride=0)
                for i, case in enumerate(self._cases())]


def nominal_duration(case: Case) -> float:
    """2 T* + 1 s at the case's nominal authority."""
    return default_duration_s(case, nominal_authority_rad_s2(case.alpha_deg, case.airspeed_m_s))


def parameters(study) -> dict:
    """The study's defining numbers, JSON-able (recorded in study.json, compared on resume)."""
    values = asdict(study)
    if isinstance(study, SeriesStudy):
        values["series"] = {"times_s": list(study.series.times_s),
                            "targets_deg": list(study.series.targets_deg)}
    return json.loads(json.dumps(values))


# --- running and results ------------------------------------------------------------------

@dataclass(frozen=True)
class StudyResult:
    """The tables of a flown study.

    Attributes
    ----------
    study : the study description
    metrics : pandas.DataFrame
        One row per run: index, label, run, alpha_deg, target_deg, authority, step metrics.
    histories : pandas.DataFrame or None
        Long format: index (the run's row in ``metrics``) and the history columns.
    tracking : pandas.DataFrame or None
        Series studies: one row per command and run.
    authority_rad_s2 : dict
        The law's nominal roll acceleration at each alpha flown, rad/s^2.
    roll_time_constant_s : dict
        Law comparisons: the physical model's roll-mode time constant at each alpha, s.
    """

    study: object
    metrics: pd.DataFrame
    histories: pd.DataFrame | None
    tracking: pd.DataFrame | None
    authority_rad_s2: dict
    roll_time_constant_s: dict = field(default_factory=dict)

    def summary(self) -> pd.DataFrame:
        """Monte Carlo: statistics of the random runs' metrics."""
        return summarize(self.metrics[self.metrics["label"] == "mc"])

    def sweep_table(self) -> pd.DataFrame:
        """Sweep: t63 statistics per (alpha, target), with the nominal run's t63."""
        rows = []
        for (alpha, target), group in self.metrics.groupby(["alpha_deg", "target_deg"], sort=False):
            t63 = group[group["label"] == "mc"]["t63_s"].to_numpy(dtype=float)
            reached = t63[np.isfinite(t63)]  # a run may never reach 63 % (a very weak moment)
            nominal = group[group["label"] == "nominal"]["t63_s"].to_numpy()
            stats = ({"t63_mean_s": reached.mean(), "t63_min_s": reached.min(),
                      "t63_max_s": reached.max(), "t63_p5_s": np.percentile(reached, 5),
                      "t63_p95_s": np.percentile(reached, 95),
                      "t63_std_s": reached.std(ddof=1) if reached.size > 1 else 0.0}
                     if reached.size else dict.fromkeys(("t63_mean_s", "t63_min_s", "t63_max_s",
                                                         "t63_p5_s", "t63_p95_s", "t63_std_s"),
                                                        math.nan))
            rows.append({"alpha_deg": alpha, "target_deg": target, "runs": len(t63),
                         "runs_not_reaching_63pct": int(len(t63) - reached.size),
                         "t63_nominal_s": nominal[0] if nominal.size else math.nan, **stats,
                         "below_level3": bool(reached.size == len(t63) and len(t63) > 0
                                              and reached.max() < PAPER_LEVEL3_T63_S)})
        columns = ["alpha_deg", "target_deg", "runs", "runs_not_reaching_63pct", "t63_nominal_s",
                   "t63_mean_s", "t63_std_s", "t63_min_s", "t63_max_s", "t63_p5_s",
                   "t63_p95_s", "below_level3"]
        return pd.DataFrame(rows, columns=columns)

    def disturbance_table(self) -> pd.DataFrame:
        """Disturbance: the change of each perturbed run against the nominal one."""
        nominal = self.history_of(0)
        rows = []
        for _, row in self.metrics[self.metrics["label"] != "nominal"].iterrows():
            change = response_change(nominal, self.history_of(int(row["index"])))
            rows.append({"freq_hz": row["sine_freq_hz"], "amplitude": row["sine_amplitude"],
                         "max_dphi_pct": change.max_dphi_pct,
                         "max_dphase_pct": change.max_dphase_pct,
                         "arrival_time_s": row["arrival_time_s"],
                         "arrival_change_s": change.arrival_change_s,
                         "overshoot_pct": row["overshoot_pct"], "switches": int(row["switches"])})
        return pd.DataFrame(rows)

    def law_table(self) -> pd.DataFrame:
        """Law comparison: each run against the true minimum time of the damped model.

        T_min is the rest-to-rest minimum time of phi'' = -phi'/tau + a u with the model's own a
        and tau at that alpha (`metrics.minimum_time_damped_s`, closed form); NaN where the roll
        mode diverges (stalled wing, tau < 0), which has no such form.
        """
        rows = []
        for _, row in self.metrics.iterrows():
            alpha = float(row["alpha_deg"])
            tau = self.roll_time_constant_s[alpha]
            t_min = (minimum_time_damped_s(math.radians(row["target_deg"]),
                                           self.authority_rad_s2[alpha], tau)
                     if 0 < tau < math.inf else math.nan)
            rows.append({"alpha_deg": alpha, "target_deg": row["target_deg"], "law": row["law"],
                         "plasma_lag_s": row["plasma_lag_s"], "tau_R_s": tau,
                         "minimum_time_s": t_min, "arrival_time_s": row["arrival_time_s"],
                         "arrival_over_minimum": row["arrival_time_s"] / t_min,
                         "overshoot_pct": row["overshoot_pct"], "switches": int(row["switches"]),
                         "plasma_energy_J": row["plasma_energy_J"],
                         "switch_rate_after_arrival_hz": row["switch_rate_after_arrival_hz"],
                         "error_after_arrival_deg": row["error_after_arrival_deg"]})
        return pd.DataFrame(rows)

    def history_of(self, index: int) -> pd.DataFrame:
        """The history of run ``index`` (with target_deg), as a DataFrame."""
        if self.histories is None:
            raise ValueError("this study kept no histories")
        return self.histories[self.histories["index"] == index].reset_index(drop=True)


def run_study(study, out_dir: Path, execution: Execution = Execution()) -> StudyResult:
    """Fly a study (the missing runs, on resume) and return its result.

    Parameters
    ----------
    study : MonteCarloStudy, SweepStudy, DisturbanceStudy, SeriesStudy or LawComparisonStudy
    out_dir : Path
        The study's folder: ``study.json`` and ``chunks/`` (the finished runs) go there.
    execution : Execution
        Workers, scheduler, resume, progress.
    """
    specs = study.specs()
    tables = run_campaign(out_dir, study.kind, parameters(study), specs, execution)
    metrics = tables["metrics"]
    metrics["label"] = metrics["label"].astype(str)
    alphas = sorted(set(float(a) for a in metrics["alpha_deg"]))
    taus = ({a: physical_roll_time_constant_s(a) for a in alphas} if study.kind == "laws" else {})
    return StudyResult(study=study, metrics=metrics, histories=tables.get("history"),
                       tracking=tables.get("tracking"),
                       authority_rad_s2={a: nominal_authority_rad_s2(a) for a in alphas},
                       roll_time_constant_s=taus)


def _history_format(requested: str) -> str:
    if requested not in HISTORY_FORMATS:
        raise InputError(f"--history-format must be one of {', '.join(HISTORY_FORMATS)}, "
                         f"got {requested!r}")
    if requested != "auto":
        if requested == "parquet":
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise InputError("--history-format parquet needs pyarrow (pip install pyarrow)"
                                 ) from None
        return requested
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return "csv"
    return "parquet"


def write_outputs(result: StudyResult, out_dir: Path, history_format: str = "auto") -> dict:
    """Write a study's tables, figures and JSON summary into ``out_dir``; return the summary.

    Files (each written whole or not at all):
    ``runs.csv`` (per-run metrics), ``histories.csv|parquet`` (long format, when kept), the study's
    own tables (``summary.csv``, ``sweep.csv``, ``disturbance.csv`` or ``tracking.csv``), its figure
    (``mc1.png``, ``mc2.png``, ``disturbance.png`` or ``tvphi.png``; a Monte Carlo that kept no
    histories has no figure) and ``summary.json``.
    """
    from . import study_plots

    fmt = _history_format(history_format)
    out_dir = Path(out_dir)
    study = result.study
    targets = {"runs.csv": out_dir / "runs.csv", "summary.json": out_dir / "summary.json"}
    if result.histories is not None:
        targets["histories"] = out_dir / f"histories.{fmt}"
    table_name, figure_name = {"montecarlo": ("summary.csv", "mc1.png"),
                               "sweep": ("sweep.csv", "mc2.png"),
                               "laws": ("laws.csv", "laws.png"),
                               "disturbance": ("disturbance.csv", "disturbance.png"),
                               "series": ("tracking.csv", "tvphi.png")}[study.kind]
    targets[table_name] = out_dir / table_name
    if study.kind == "montecarlo" and result.histories is None:
        figure_name = None  # no histories kept (--history-stride 0): nothing to draw
    else:
        targets[figure_name] = out_dir / figure_name
    if study.kind == "montecarlo":
        table = result.summary()
        summary = {"kind": study.kind, "runs": study.runs, "spread": study.spread,
                   "seed": study.seed, "nominal": json_records(result.metrics[
                       result.metrics["label"] == "nominal"].drop(columns=["index", "run"]))[0],
                   "summary": {r.pop("metric"): r for r in json_records(table)}}
        draw = study_plots.plot_montecarlo
    elif study.kind == "sweep":
        table = result.sweep_table()
        summary = {"kind": study.kind, "runs_per_point": study.runs, "spread": study.spread,
                   "seed": study.seed, "level3_t63_s": PAPER_LEVEL3_T63_S,
                   "points": json_records(table)}
        draw = study_plots.plot_sweep
    elif study.kind == "laws":
        table = result.law_table()
        summary = {"kind": study.kind, "laws": list(study.laws), "runs": json_records(table)}
        draw = study_plots.plot_laws
    elif study.kind == "disturbance":
        table = result.disturbance_table()
        summary = {"kind": study.kind, "amplitude": study.amplitude, "alpha_deg": study.alpha_deg,
                   "target_deg": study.target_deg, "frequencies": json_records(table)}
        draw = study_plots.plot_disturbance
    else:
        table = result.tracking.merge(result.metrics[["index", "label"]], on="index")
        table = table[["label"] + [c for c in table.columns if c not in ("label", "index")]]
        reached = table[table["reached"].astype(bool)]
        summary = {"kind": study.kind, "alpha_deg": study.alpha_deg,
                   "delay_bound_s": PAPER_DELAY_BOUND_S,
                   "max_abs_delay_s": (float(reached["delay_s"].abs().max()) if len(reached)
                                       else None),
                   "all_within_bound": bool(len(reached) and
                                            (reached["delay_s"].abs() < PAPER_DELAY_BOUND_S).all()),
                   "commands": json_records(table)}
        draw = study_plots.plot_series
    with OutputFiles(targets) as files:
        result.metrics.to_csv(files.temporary("runs.csv"), index=False)
        if result.histories is not None:
            path = files.temporary("histories")
            if fmt == "parquet":
                result.histories.to_parquet(path, index=False)
            else:
                result.histories.to_csv(path, index=False)
        table.to_csv(files.temporary(table_name), index=False)
        if figure_name is not None:
            draw(result, files.temporary(figure_name))
        files.temporary("summary.json").write_text(
            json.dumps(summary, indent=2, allow_nan=False) + "\n")
        files.commit()
    return summary


def json_records(frame: pd.DataFrame) -> list[dict]:
    """Rows as JSON-ready dicts: numpy scalars to Python, NaN and infinities to None."""
    out = []
    for row in frame.to_dict(orient="records"):
        clean = {}
        for key, value in row.items():
            if isinstance(value, (np.floating, float)):
                value = float(value) if math.isfinite(value) else None  # JSON has no NaN or inf
            elif isinstance(value, np.integer):
                value = int(value)
            elif isinstance(value, np.bool_):
                value = bool(value)
            clean[key] = value
        out.append(clean)
    return out
