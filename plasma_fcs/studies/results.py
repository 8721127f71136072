"""Flown studies: run a study description through the campaign, get its tables, write its
outputs (tables, figure, JSON summary) into its folder, each file whole or not at all."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.errors import InputError, check_choice
from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.execution.runner import PlantMinimumTimeSpec
from plasma_fcs.grading.flying_qualities import PAPER_T63_BOUND_S as PAPER_LEVEL3_T63_S
from plasma_fcs.grading.metrics import minimum_time_damped_s, response_change
from plasma_fcs.outputs import OutputFiles, replace_atomically
from plasma_fcs.runs.plant_minimum_time import PlantMinimumTime
from plasma_fcs.runs.series import PAPER_DELAY_BOUND_S
from plasma_fcs.runs.simulate import (
    free_flight_trim_alpha_deg,
    nominal_authority_rad_s2,
    physical_roll_time_constant_s,
)
from plasma_fcs.studies.budget import check_study_budget
from plasma_fcs.studies.definitions import parameters, study_vehicle

__all__ = [
    "check_output_targets",
    "HISTORY_FORMATS",
    "json_records",
    "KIND_FILES",
    "run_study",
    "StudyResult",
    "summarize",
    "SUMMARY_METRICS",
    "write_outputs",
]

#: Metrics summarised over a Monte Carlo.
SUMMARY_METRICS = ("t63_s", "arrival_time_s", "overshoot_pct", "switches", "plasma_energy_J")
HISTORY_FORMATS = ("auto", "csv", "parquet")


def summarize(metrics: pd.DataFrame, columns=SUMMARY_METRICS) -> pd.DataFrame:
    """Mean, std, min, max and 5/50/95 % percentiles of each metric column (NaN-aware)."""
    rows = []
    for name in columns:
        values = metrics[name].to_numpy(dtype=float)
        finite = values[np.isfinite(values)]
        stats = {"metric": name, "count": int(finite.size)}
        if finite.size:
            stats.update(
                mean=finite.mean(),
                std=finite.std(ddof=1) if finite.size > 1 else 0.0,
                min=finite.min(),
                max=finite.max(),
                p5=np.percentile(finite, 5),
                p50=np.percentile(finite, 50),
                p95=np.percentile(finite, 95),
            )
        rows.append(stats)
    return pd.DataFrame(
        rows, columns=["metric", "count", "mean", "std", "min", "max", "p5", "p50", "p95"]
    )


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
    plant_minimum_time : dict
        Law comparisons: the plant's numerical minimum time (`plasma_fcs.runs.plant_minimum_time`)
        for each (alpha, |target|) flown, deg.
    """

    study: object
    metrics: pd.DataFrame
    histories: pd.DataFrame | None
    tracking: pd.DataFrame | None
    authority_rad_s2: dict
    roll_time_constant_s: dict = field(default_factory=dict)
    plant_minimum_time: dict = field(default_factory=dict)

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
            stats = (
                {
                    "t63_mean_s": reached.mean(),
                    "t63_min_s": reached.min(),
                    "t63_max_s": reached.max(),
                    "t63_p5_s": np.percentile(reached, 5),
                    "t63_p95_s": np.percentile(reached, 95),
                    "t63_std_s": reached.std(ddof=1) if reached.size > 1 else 0.0,
                }
                if reached.size
                else dict.fromkeys(
                    ("t63_mean_s", "t63_min_s", "t63_max_s", "t63_p5_s", "t63_p95_s", "t63_std_s"),
                    math.nan,
                )
            )
            rows.append(
                {
                    "alpha_deg": alpha,
                    "target_deg": target,
                    "runs": len(t63),
                    "runs_not_reaching_63pct": int(len(t63) - reached.size),
                    "t63_nominal_s": nominal[0] if nominal.size else math.nan,
                    **stats,
                    "below_level3": bool(
                        reached.size == len(t63)
                        and len(t63) > 0
                        and reached.max() < PAPER_LEVEL3_T63_S
                    ),
                }
            )
        columns = [
            "alpha_deg",
            "target_deg",
            "runs",
            "runs_not_reaching_63pct",
            "t63_nominal_s",
            "t63_mean_s",
            "t63_std_s",
            "t63_min_s",
            "t63_max_s",
            "t63_p5_s",
            "t63_p95_s",
            "below_level3",
        ]
        return pd.DataFrame(rows, columns=columns)

    def disturbance_table(self) -> pd.DataFrame:
        """Disturbance: the change of each perturbed run against the nominal one."""
        cached = self.__dict__.get("_disturbance_table")  # the phase distances are not free
        if cached is None:
            cached = self.__dict__["_disturbance_table"] = self._disturbance_table()
        return cached.copy()

    def _disturbance_table(self) -> pd.DataFrame:
        nominal = self.history_of(0)
        rows = []
        for _, row in self.metrics[self.metrics["label"] != "nominal"].iterrows():
            change = response_change(nominal, self.history_of(int(row["index"])))
            rows.append(
                {
                    "freq_hz": row["sine_freq_hz"],
                    "amplitude": row["sine_amplitude"],
                    "max_dphi_pct": change.max_dphi_pct,
                    "max_dphase_pct": change.max_dphase_pct,
                    "arrival_time_s": row["arrival_time_s"],
                    "arrival_change_s": change.arrival_change_s,
                    "overshoot_pct": row["overshoot_pct"],
                    "switches": int(row["switches"]),
                }
            )
        return pd.DataFrame(rows)

    def law_table(self) -> pd.DataFrame:
        """Law comparison: each run against the minimum time of the plant it flies.

        minimum_time_s is the plant's own rest-to-rest minimum, found numerically on JSBSim
        (bang-bang with one switch, `plasma_fcs.runs.plant_minimum_time`; wind-axis roll, no lag, so
        for the lagged runs it is a lower bound), and arrival_over_minimum is measured against
        it. minimum_time_linear_s is the cross-check: the closed form of the linear damped roll
        phi'' = -phi'/tau + a u with the model's own a and tau (`metrics.minimum_time_damped_s`;
        NaN where the roll mode diverges, tau < 0, which has no such form).
        """
        rows = []
        for _, row in self.metrics.iterrows():
            alpha = float(row["alpha_deg"])
            tau = self.roll_time_constant_s[alpha]
            linear = (
                minimum_time_damped_s(
                    math.radians(row["target_deg"]), self.authority_rad_s2[alpha], tau
                )
                if 0 < tau < math.inf
                else math.nan
            )
            t_min = self.plant_minimum_time[(alpha, abs(float(row["target_deg"])))].time_s
            rows.append(
                {
                    "alpha_deg": alpha,
                    "target_deg": row["target_deg"],
                    "law": row["law"],
                    "plasma_lag_s": row["plasma_lag_s"],
                    "tau_R_s": tau,
                    "minimum_time_s": t_min,
                    "minimum_time_linear_s": linear,
                    "arrival_time_s": row["arrival_time_s"],
                    "arrival_over_minimum": row["arrival_time_s"] / t_min,
                    "overshoot_pct": row["overshoot_pct"],
                    "switches": int(row["switches"]),
                    "plasma_energy_J": row["plasma_energy_J"],
                    "switch_rate_after_arrival_hz": row["switch_rate_after_arrival_hz"],
                    "error_after_arrival_deg": row["error_after_arrival_deg"],
                }
            )
        return pd.DataFrame(rows)

    def history_of(self, index: int) -> pd.DataFrame:
        """The history of run ``index`` (with target_deg), as a DataFrame."""
        if self.histories is None:
            raise ValueError("this study kept no histories")
        return self.histories[self.histories["index"] == index].reset_index(drop=True)


def run_study(
    study,
    out_dir: Path | str | None = None,
    execution: Execution = Execution(),
    *,
    resume: bool | None = None,
    force: bool | None = None,
    shared=None,
) -> StudyResult:
    """Fly a study (the missing runs, on resume) and return its result.

    Parameters
    ----------
    study : MonteCarloStudy, SweepStudy, DisturbanceStudy, SeriesStudy or LawComparisonStudy
    out_dir : path or None
        The study's folder: ``study.json`` and ``chunks/`` (the finished runs) go there, so an
        interrupted study can be continued with ``resume=True``. None (default): in memory only.
    execution : Execution
        Workers, scheduler, resume, force, progress.
    resume, force : bool or None
        Override ``execution.resume`` / ``execution.force``: continue the study already in
        ``out_dir``, or replace it.
    shared : SharedRuns or None
        Runs other studies flew (`plasma_fcs.execution.shared`): a run of this study identical
        to one of them takes its tables instead of flying, and this study's runs are recorded
        for the next (the report's studies).

    Returns
    -------
    StudyResult

    Raises
    ------
    InputError
        ``out_dir`` holds a study and neither ``resume=True`` nor ``force=True`` is given, or it
        holds a different study than the one resumed.
    Interrupted
        Ctrl-C; with an ``out_dir`` the finished runs are kept there.

    Examples
    --------
    >>> from plasma_fcs import MonteCarloStudy, run_study
    >>> result = run_study(MonteCarloStudy(runs=2, seed=1), execution=Execution(workers=1,
    ...                    progress=False))
    >>> result.metrics[["label", "run"]].values.tolist()
    [['nominal', -1], ['mc', 0], ['mc', 1]]
    """
    check_study_budget(study)  # before a run is described or a file written
    overrides = {k: v for k, v in (("resume", resume), ("force", force)) if v is not None}
    if overrides:
        execution = replace(execution, **overrides)
    specs = study.specs()
    if shared is not None:
        specs = shared.substitute(specs)
    tables = run_campaign(out_dir, study.kind, parameters(study), specs, execution)
    if shared is not None:
        shared.record(specs, tables)
    metrics = tables["metrics"]
    metrics["label"] = metrics["label"].astype(str)
    alphas = sorted(set(float(a) for a in metrics["alpha_deg"]))
    speed, scaling, wing = study.airspeed_m_s, study.plasma_scaling, study.wing
    # the vehicle flown: a study's own (a built-in's name, or the Vehicle), else its wing reading
    aircraft = getattr(study, "aircraft", None) or wing
    taus = (
        {a: physical_roll_time_constant_s(a, speed, wing) for a in alphas}
        if study.kind == "laws"
        else {}
    )
    plant = {}
    if study.kind == "laws":
        plant = _saved_plant_minimum_time(out_dir, execution.resume)
    if study.kind == "laws" and not plant:
        # one spec per (alpha, target), spread over the workers (issue 22: it was the law
        # comparison's serial tail, then one spec per alpha, whose 12-deg line of nine targets
        # was two thirds of the work, flown alone on one core at the end). Each flies on its
        # own fresh rig, as plant_minimum_time does given none: time_s and switch_time_s are
        # those of one rig flying an alpha's targets in order, bit for bit (a reused rig flies
        # as a fresh one); linear_time_s, the closed form saved beside them (the law table
        # computes its own), is now the fresh rig's, where a reused one read a and tau from
        # the state its last run left (1 ulp apart at 12 deg, 20 deg). The longest first (a
        # run's length grows with its target), so that no long one is left for the end.
        pairs = sorted(
            {
                (float(alpha), abs(float(target)))
                for alpha, target in zip(metrics["alpha_deg"], metrics["target_deg"])
            },
            key=lambda pair: (-pair[1], pair[0]),
        )
        plant_specs = [
            PlantMinimumTimeSpec(
                index=i,
                alpha_deg=alpha,
                targets_deg=(target,),
                airspeed_m_s=speed,
                dt_s=study.dt_s,
                plasma_scaling=scaling,
                wing=wing,
            )
            for i, (alpha, target) in enumerate(pairs)
        ]
        found = run_campaign(
            None,
            "plant minimum time",
            {},
            plant_specs,
            replace(execution, resume=False, force=False),
        )["plant"]
        # in (alpha, target) order, as the saved file and the serial computation have them
        plant = {
            (float(alpha), float(target)): PlantMinimumTime(float(t), float(switch), float(lin))
            for alpha, target, t, switch, lin in sorted(
                zip(
                    found["alpha_deg"],
                    found["target_deg"],
                    found["time_s"],
                    found["switch_time_s"],
                    found["linear_time_s"],
                )
            )
        }
        _save_plant_minimum_time(out_dir, plant)
    return StudyResult(
        study=study,
        metrics=metrics,
        histories=tables.get("history"),
        tracking=tables.get("tracking"),
        authority_rad_s2={a: nominal_authority_rad_s2(a, speed, scaling, aircraft) for a in alphas},
        roll_time_constant_s=taus,
        plant_minimum_time=plant,
    )


#: A law comparison's plant minimum times, kept beside its chunks so that a resume reads them back
#: instead of flying them again (the campaign has checked the folder holds the same study).
PLANT_MINIMUM_TIME_FILE = "plant_minimum_time.json"


def _saved_plant_minimum_time(out_dir, resume: bool) -> dict:
    """The plant minimum times saved in ``out_dir`` by this version, on resume; else {}."""
    from plasma_fcs.version import VERSION

    if out_dir is None or not resume:
        return {}
    try:
        saved = json.loads((Path(out_dir) / PLANT_MINIMUM_TIME_FILE).read_text())
        if saved["version"] != VERSION:
            return {}
        return {
            (float(alpha), float(target)): PlantMinimumTime(*map(float, values))
            for alpha, target, *values in saved["points"]
        }
    except (OSError, ValueError, KeyError, TypeError):
        return {}  # missing, unreadable or stale: fly them again


def _save_plant_minimum_time(out_dir, plant: dict) -> None:
    from plasma_fcs.version import VERSION

    if out_dir is None:
        return
    points = [
        [alpha, target, p.time_s, p.switch_time_s, p.linear_time_s]
        for (alpha, target), p in plant.items()
    ]
    text = json.dumps({"version": VERSION, "points": points})  # floats by repr: exact
    replace_atomically(Path(out_dir) / PLANT_MINIMUM_TIME_FILE, text + "\n")


def _history_format(requested: str) -> str:
    check_choice("history_format", requested, HISTORY_FORMATS)
    if requested != "auto":
        if requested == "parquet":
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise InputError(
                    "history_format='parquet' needs pyarrow (pip install pyarrow)"
                ) from None
        return requested
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return "csv"
    return "parquet"


#: Each study's own table and figure, beside runs.csv, histories.* and summary.json.
KIND_FILES = {
    "montecarlo": ("summary.csv", "mc1.png"),
    "sweep": ("sweep.csv", "mc2.png"),
    "laws": ("laws.csv", "laws.png"),
    "disturbance": ("disturbance.csv", "disturbance.png"),
    "series": ("tracking.csv", "tvphi.png"),
    "scenarios": ("scenarios.csv", "scenarios.png"),
}


def check_output_targets(study, out_dir: Path) -> None:
    """Refuse, before anything flies, an output of the study that a folder (or another
    non-file) stands in the way of: it would otherwise fail only after every run."""
    from plasma_fcs.outputs import OutputFiles

    names = (
        "runs.csv",
        "summary.json",
        "histories.csv",
        "histories.parquet",
        *KIND_FILES[study.kind],
    )
    try:
        exists = Path(out_dir).is_dir()
    except OSError:  # a name too long: prepare_out_dir says so, naming --out
        return
    if exists:
        OutputFiles({f"--out ({name})": Path(out_dir) / name for name in names}).discard()


def write_outputs(result: StudyResult, out_dir: Path, history_format: str = "auto") -> dict:
    """Write a study's tables, figures and JSON summary into ``out_dir``; return the summary.

    Files (each written whole or not at all):
    ``runs.csv`` (per-run metrics), ``histories.csv|parquet`` (long format, when kept), the study's
    own tables (``summary.csv``, ``sweep.csv``, ``disturbance.csv`` or ``tracking.csv``), its figure
    (``mc1.png``, ``mc2.png``, ``disturbance.png`` or ``tvphi.png``; a Monte Carlo that kept no
    histories has no figure) and ``summary.json``.

    Examples
    --------
    >>> import tempfile
    >>> from plasma_fcs import DisturbanceStudy
    >>> result = run_study(DisturbanceStudy(freqs_hz=(30.0,)),
    ...                    execution=Execution(workers=1, progress=False))
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     summary = write_outputs(result, folder, history_format="csv")
    ...     files = sorted(p.name for p in Path(folder).iterdir())
    >>> files
    ['disturbance.csv', 'disturbance.png', 'histories.csv', 'runs.csv', 'summary.json']
    """
    from plasma_fcs.plot import studies as study_plots
    from plasma_fcs.plot.runs import save_png

    fmt = _history_format(history_format)
    out_dir = Path(out_dir)
    study = result.study
    targets = {"runs.csv": out_dir / "runs.csv", "summary.json": out_dir / "summary.json"}
    if result.histories is not None:
        targets["histories"] = out_dir / f"histories.{fmt}"
    table_name, figure_name = KIND_FILES[study.kind]
    targets[table_name] = out_dir / table_name
    if study.kind == "montecarlo" and result.histories is None:
        figure_name = None  # no histories kept (--history-stride 0): nothing to draw
    else:
        targets[figure_name] = out_dir / figure_name
    if study.kind == "montecarlo":
        table = result.summary()
        summary = {
            "kind": study.kind,
            "runs": study.runs,
            "spread": study.spread,
            "seed": study.seed,
            "dynamics": study.dynamics,
            "nominal": json_records(
                result.metrics[result.metrics["label"] == "nominal"].drop(columns=["index", "run"])
            )[0],
            "summary": {r.pop("metric"): r for r in json_records(table)},
        }
        draw = study_plots.plot_montecarlo
    elif study.kind == "sweep":
        table = result.sweep_table()
        summary = {
            "kind": study.kind,
            "runs_per_point": study.runs,
            "spread": study.spread,
            "seed": study.seed,
            "level3_t63_s": PAPER_LEVEL3_T63_S,
            "points": json_records(table),
        }
        draw = study_plots.plot_sweep
    elif study.kind == "laws":
        table = result.law_table()
        summary = {"kind": study.kind, "laws": list(study.laws), "runs": json_records(table)}
        draw = study_plots.plot_laws
    elif study.kind == "scenarios":
        from plasma_fcs.plot.scenarios import plot_scenarios
        from plasma_fcs.studies.law_scenarios import result_table as scenario_table

        table = scenario_table(result)
        summary = {
            "kind": study.kind,
            "laws": list(study.laws),
            "runs": study.runs,
            "seed": study.seed,
            "rows": json_records(table),
        }

        def draw(_, table=table):
            return plot_scenarios(table)
    elif study.kind == "disturbance":
        table = result.disturbance_table()
        summary = {
            "kind": study.kind,
            "amplitude": study.amplitude,
            "alpha_deg": study.alpha_deg,
            "target_deg": study.target_deg,
            "frequencies": json_records(table),
        }
        draw = study_plots.plot_disturbance
    else:
        table = result.tracking.merge(result.metrics[["index", "label"]], on="index")
        table = table[["label"] + [c for c in table.columns if c not in ("label", "index")]]
        reached = table[table["reached"].astype(bool)]
        summary = {
            "kind": study.kind,
            "alpha_deg": study.alpha_deg,
            "delay_bound_s": PAPER_DELAY_BOUND_S,
            "max_abs_delay_s": (float(reached["delay_s"].abs().max()) if len(reached) else None),
            "all_within_bound": bool(
                len(reached) and (reached["delay_s"].abs() < PAPER_DELAY_BOUND_S).all()
            ),
            "commands": json_records(table),
        }
        draw = study_plots.plot_series
    vehicle = study_vehicle(study)
    if vehicle.kind == "free_flight":  # what the runs' alpha_deg column (the case's) is not
        summary["free_flight"] = {
            "aircraft": vehicle.name,
            "airspeed_m_s": study.airspeed_m_s,
            "trim_alpha_deg": free_flight_trim_alpha_deg(vehicle, study.airspeed_m_s),
        }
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
            save_png(draw(result), files.temporary(figure_name))
        files.temporary("summary.json").write_text(
            json.dumps(summary, indent=2, allow_nan=False) + "\n"
        )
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
