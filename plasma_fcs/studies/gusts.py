"""The gust study (``plasma-fcs gusts``): bank holds in turbulence, plasma against no roll control,
the intensity limit of plasma alone, and a command series in gusts; a campaign over seeds.

Parts (each run a `plasma_fcs.runs.gusts.GustSpec`, flown by `plasma_fcs.execution.campaign`: parallel, seeded,
resumable, local processes or Dask):

* ``hold``: wings-level and 20 deg bank holds at each intensity (light, moderate, severe by
  default), with the law and with the plasma off, one run per seed;
* ``limit``: wings-level holds with the law on a grid of W20 (1..15 kt by default), one run per
  seed; the intensity limit of a seed is the largest grid W20 up to which every run holds
  (|error| <= 5 deg, RMS <= 2 deg over the window): its spread over the seeds is the answer's.
  Each seed's search climbs the grid and stops at its first failure, where its limit is decided
  (``limit_search="first_failure"``, one `plasma_fcs.runs.gust_searches.GustSearchSpec` per seed;
  issue 22): the limit and every number the report shows of the runs flown are those of the
  whole grid (tests/test_gusts.py), only the runs above a failure are not flown.
  ``"whole_grid"`` flies them all;
* ``series``: a command series (R5 in free flight) in the series intensity, one run per seed.

With ``hold_search="first_failure"`` (the report's default; ``"every_level"`` is the study's and
``--full``'s) the holds of each gust field and target climb the intensities weakest first and stop
after the first at which the law fails (`plasma_fcs.runs.gust_searches`): a stronger intensity is
that field's gusts scaled up, counted as failing too (`hold_table`'s ``fields_decided``).

Seed k of the study flies JSBSim's gust field ``seed + k`` in every part, so the parts see the
same gusts (common random numbers: the plasma/no-plasma difference is not seed noise).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.budget import check_study
from plasma_fcs.errors import InputError, check_choice, check_range
from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.outputs import replace_atomically
from plasma_fcs.runs.gust_searches import SEARCHED_TABLE, GustSearchSpec, fields_decided
from plasma_fcs.runs.gusts import (
    GUST_HISTORY_COLUMNS,
    HOLD_PEAK_DEG,
    HOLD_RMS_DEG,
    NO_INNER_LOOPS,
    GustCase,
    GustSpec,
    check_gust_vehicle,
    flies_inner_loops,
    trimmed_vehicle,
)
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.runs.turbulence import LEVELS, Turbulence, parse_turbulence, turbulence_from_w20
from plasma_fcs.vehicles.builtin import plasma_uav
from plasma_fcs.vehicles.vehicle import Vehicle

#: Default intensity grid of the limit search, kt (below light: light already defeats plasma).
LIMIT_GRID_KT = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0)
#: R5 in free flight: the paper's series is seconds apart; the UAV rolls at about 2 deg/s under
#: full plasma, so its commands are 20 s apart and 10 deg in size (times from the window start).
FREE_FLIGHT_SERIES = "0:10,20:-10,40:5"
#: History rows kept for seed 0 (every 10th: 100 Hz at dt = 1 ms).
HISTORY_STRIDE = 10
#: How the limit search flies the grid: each seed up to its first failure (where its limit is
#: decided), the whole grid, or a bisection of the grid (the report's: a field that holds at a
#: W20 taken to hold at every weaker one, `plasma_fcs.runs.gust_searches`).
LIMIT_SEARCHES = ("first_failure", "whole_grid", "bisection")
#: How the holds fly the intensities: every level, or each field and target up to the first level
#: at which the law fails (the stronger ones counted as failing, `plasma_fcs.runs.gust_searches`).
HOLD_SEARCHES = ("every_level", "first_failure")


@dataclass(frozen=True)
class GustStudy:
    """What ``plasma-fcs gusts`` flies (every field is recorded in the study's manifest).

    ``aircraft`` is any free-flight `Vehicle` with plasma (default the built-in plasma_uav);
    ``airspeed_m_s`` None is its reference airspeed; ``limit_search`` one of `LIMIT_SEARCHES`;
    ``coordination`` the rudder turn coordinator of the UAV's inner loops, recorded False for a
    vehicle that flies none of them (`flies_inner_loops`: a retrofit).
    """

    kind = "gusts"
    levels: tuple[str, ...] = ("light", "moderate", "severe")
    bank_deg: float = 20.0
    law: str = "compensated"
    seeds: int = 10
    seed: int = 0
    limit_grid_kt: tuple[float, ...] = LIMIT_GRID_KT
    series: str = FREE_FLIGHT_SERIES
    series_level: str = "light"
    window_s: float = 60.0
    dt_s: float = 0.001
    airspeed_m_s: float | None = None
    coordination: bool = True
    limit_search: str = "first_failure"
    aircraft: Vehicle = plasma_uav
    hold_search: str = "every_level"

    def __post_init__(self) -> None:
        check_gust_vehicle(self.aircraft)
        if not flies_inner_loops(self.aircraft):
            # no inner loops, so no turn coordinator: the manifest records what flies
            object.__setattr__(self, "coordination", False)
        if self.airspeed_m_s is None:
            object.__setattr__(self, "airspeed_m_s", self.aircraft.reference_airspeed_m_s)
        check_choice("limit_search", self.limit_search, LIMIT_SEARCHES)
        check_choice("hold_search", self.hold_search, HOLD_SEARCHES)
        check_range("seeds", self.seeds, 1, 100_000)
        if not self.levels:  # an empty list would fly the limit search and the series alone
            raise InputError(
                "levels must name at least one turbulence level (light, moderate, severe, or "
                "W20 in kt), got none"
            )
        check_range("seed", self.seed, 0, 2**31 - 2 - self.seeds)
        for level in self.levels:
            parse_turbulence(level)
        for w20 in self.limit_grid_kt:
            turbulence_from_w20(w20)
        if list(self.limit_grid_kt) != sorted(set(self.limit_grid_kt)):
            raise InputError("limit_grid_kt must be strictly increasing")
        if self.hold_search == "first_failure" and self.bank_deg == 0.0:
            raise InputError(
                "hold_search='first_failure' climbs each target's holds: bank_deg must not be 0 "
                "(the wings-level target), got 0"
            )
        w20s = [parse_turbulence(level).w20_kt for level in self.levels]
        if self.hold_search == "first_failure" and len(set(w20s)) != len(w20s):
            raise InputError(
                "hold_search='first_failure' climbs the levels by W20: each level must have its "
                f"own W20, got {', '.join(f'{w:g}' for w in w20s)} kt"
            )
        if self.law == "none":
            raise InputError("law must be a plasma law (none is flown beside it anyway)")
        CommandSeries.parse(self.series)
        case = self.nominal_case()  # one case validates window, dt, airspeed, law and bank
        # the cost, from the counts alone, before a run is described: every run flies the same
        # lead-in and window; seed 0 of each group keeps every HISTORY_STRIDE-th row
        groups = 4 * len(self.levels) + len(self.limit_grid_kt) + 1
        check_study(
            groups * self.seeds * case.n_steps,
            groups * self.seeds,
            groups * math.ceil((case.n_steps + 1) / HISTORY_STRIDE),
            advice="lower seeds, shorten window_s, raise dt_s, or fewer levels or limit_grid_kt",
        )

    def nominal_case(self) -> GustCase:
        """The study's still-air hold at its bank, law, window, step and airspeed: what every
        run shares (the trim, the step, the plasma lag)."""
        return GustCase(
            control=self.law,
            target_deg=self.bank_deg,
            window_s=self.window_s,
            dt_s=self.dt_s,
            airspeed_m_s=self.airspeed_m_s,
            aircraft=self.aircraft,
        )

    def _case(
        self,
        turbulence: Turbulence,
        k: int,
        target: float,
        control: str,
        series: CommandSeries | None = None,
    ) -> GustCase:
        return GustCase(
            turbulence=turbulence,
            seed=self.seed + k,
            target_deg=target,
            control=control,
            window_s=self.window_s,
            dt_s=self.dt_s,
            airspeed_m_s=self.airspeed_m_s,
            coordination=self.coordination,
            series=series,
            aircraft=self.aircraft,
        )

    def specs(self) -> list[GustSpec | GustSearchSpec]:
        """The campaign's runs. Each run's ``index`` in the tables is its place in the whole
        layout (`layout`: the holds, the limit grid W20 by W20, the series), whichever search
        flies. The searches (`plasma_fcs.runs.gust_searches`: each seed's limit with
        ``limit_search="first_failure"`` or ``"bisection"``, each seed's and target's holds with
        ``hold_search="first_failure"``) come first, the limit's (the longest specs: started
        first, they share out best among the workers), then the other runs."""
        layout = self.layout()
        searches: dict[tuple[str, int], list[tuple[int, GustCase, bool]]] = {}
        others = []
        for i, (label, case) in enumerate(layout):
            if label == "limit" and self.limit_search != "whole_grid":
                searches.setdefault((label, case.seed), []).append((i, case, True))
            elif label.startswith("hold") and self.hold_search == "first_failure":
                # the plasma-off run decides nothing: flown beside the law's, before it
                searches.setdefault((label, case.seed), []).append(
                    (i, case, case.control != "none")
                )
            else:
                others.append((i, label, case))
        specs: list[GustSpec | GustSearchSpec] = []
        for (label, _), runs in sorted(searches.items(), key=lambda item: item[0][0] != "limit"):
            runs.sort(key=lambda run: (run[1].turbulence.w20_kt, run[2]))  # weakest first
            specs.append(
                GustSearchSpec(
                    index=len(specs),
                    cases=tuple(case for _, case, _ in runs),
                    row_indices=tuple(i for i, _, _ in runs),
                    label=label,
                    history_stride=self._stride(runs[0][1]),
                    deciding=tuple(decides for _, _, decides in runs),
                    bisect=label == "limit" and self.limit_search == "bisection",
                )
            )
        return specs + [
            GustSpec(
                index=len(specs) + n,
                case=case,
                label=label,
                history_stride=self._stride(case),
                row_index=i,
            )
            for n, (i, label, case) in enumerate(others)
        ]

    def _stride(self, case: GustCase) -> int:
        return HISTORY_STRIDE if case.seed == self.seed else 0

    def layout(self) -> list[tuple[str, GustCase]]:
        """Every run of the whole study, (label, case), in the tables' order: the holds (level,
        target, control, seed), the limit grid (W20, seed), the series (seed)."""
        cases: list[tuple[str, GustCase]] = []
        for level in self.levels:
            turbulence = parse_turbulence(level)
            for target in (0.0, self.bank_deg):
                for control in (self.law, "none"):
                    for k in range(self.seeds):
                        cases.append(
                            (f"hold {target:g}", self._case(turbulence, k, target, control))
                        )
        for w20 in self.limit_grid_kt:
            for k in range(self.seeds):
                cases.append(("limit", self._case(turbulence_from_w20(w20), k, 0.0, self.law)))
        series = CommandSeries.parse(self.series)
        for k in range(self.seeds):
            cases.append(
                (
                    "series",
                    self._case(
                        parse_turbulence(self.series_level),
                        k,
                        series.targets_deg[0],
                        self.law,
                        series,
                    ),
                )
            )
        return cases

    def parameters(self) -> dict:
        values = asdict(self)
        values["levels"] = list(self.levels)
        values["limit_grid_kt"] = list(self.limit_grid_kt)
        # the vehicle as plain values (its root a string): the manifest is JSON
        values["aircraft"] = self.aircraft.to_dict()
        if self.hold_search == "every_level":
            # the runs of a study begun before the field: its folder resumes as it was
            del values["hold_search"]
        return values


@dataclass(frozen=True)
class GustResult:
    """The study's tables: one metrics row per run, the kept histories (seed 0), and summaries."""

    study: GustStudy
    runs: pd.DataFrame
    histories: pd.DataFrame | None
    holds: pd.DataFrame = field(default=None)
    limit: dict = field(default=None)

    def history_of(self, index: int) -> pd.DataFrame:
        if self.histories is None:
            raise ValueError("this study kept no histories")
        return self.histories[self.histories["index"] == index].reset_index(drop=True)


#: The hold table's columns that a diverged run leaves undefined (`diverged_rows`).
_DIVERGED_UNDEFINED = (
    "rms_error_median_deg",
    "rms_error_p10_deg",
    "rms_error_p90_deg",
    "peak_error_median_deg",
    "peak_error_max_deg",
    "rms_beta_mean_deg",
    "airspeed_error_max_m_s",
    "pitch_error_max_deg",
)


def _diverged(runs: pd.DataFrame) -> pd.Series:
    """Whether each run diverged (`plasma_fcs.runs.gusts.GustMetrics.diverged_s` a time); a
    table without the column (a study begun before it) has none."""
    if "diverged_s" not in runs:
        return pd.Series(False, index=runs.index)
    return runs["diverged_s"].notna()


def hold_table(runs: pd.DataFrame) -> pd.DataFrame:
    """Per intensity, target and control: the bank-error distribution over seeds and the plasma
    cost (means), the fraction of seeds that hold, the largest airspeed and pitch drifts, and
    how many runs diverged. A group with a diverged run has no error statistics (NaN: the
    summary's null, the command's "n/a"): a median of the runs that survived would flatter it."""
    parts = runs[runs["label"].str.startswith("hold")].copy()
    parts["diverged"] = _diverged(parts)
    if "pitch_error_deg" not in parts:  # a study begun before the column
        parts["pitch_error_deg"] = np.nan
    grouped = parts.groupby(["turbulence", "w20_kt", "target_deg", "control"], sort=False)
    table = grouped.agg(
        seeds=("seed", "size"),
        rms_error_median_deg=("rms_error_deg", "median"),
        rms_error_p10_deg=("rms_error_deg", lambda x: float(np.percentile(x, 10))),
        rms_error_p90_deg=("rms_error_deg", lambda x: float(np.percentile(x, 90))),
        peak_error_median_deg=("peak_error_deg", "median"),
        peak_error_max_deg=("peak_error_deg", "max"),
        duty_mean=("duty", "mean"),
        plasma_energy_mean_J=("plasma_energy_J", "mean"),
        switches_per_s_mean=("switches_per_s", "mean"),
        hold_fraction=("holds", "mean"),
        rms_beta_mean_deg=("rms_beta_deg", "mean"),
        airspeed_error_max_m_s=("airspeed_error_m_s", "max"),
        pitch_error_max_deg=("pitch_error_deg", "max"),
        diverged_runs=("diverged", "sum"),
    )
    table.loc[table["diverged_runs"] > 0, list(_DIVERGED_UNDEFINED)] = np.nan
    table = table.reset_index()
    # hold_search="first_failure": a field whose law hold failed at a weaker intensity is not
    # flown at this one and counts as failing here (`plasma_fcs.runs.gust_searches`); the error
    # statistics are those of the fields flown
    decided = fields_decided(parts, table)
    table.insert(table.columns.get_loc("seeds") + 1, "fields_decided", decided)
    some = table["fields_decided"] > 0  # elsewhere the mean as it is, to the bit
    held = table.loc[some, "hold_fraction"] * table.loc[some, "seeds"]
    table.loc[some, "hold_fraction"] = held / (
        table.loc[some, "seeds"] + table.loc[some, "fields_decided"]
    )
    return table


def intensity_limit(runs: pd.DataFrame) -> dict:
    """The largest W20 (kt) of the limit grid up to which every run of a seed holds, per seed,
    and its spread over the seeds (0 when even the smallest grid value fails)."""
    parts = runs[runs["label"] == "limit"]
    per_seed = {}
    for seed, rows in parts.groupby("seed"):
        rows = rows.sort_values("w20_kt")
        limit = 0.0
        for w20, holds in zip(rows["w20_kt"], rows["holds"]):
            if not bool(holds):
                break
            limit = float(w20)
        per_seed[int(seed)] = limit
    values = np.array(list(per_seed.values()), dtype=float)
    if values.size == 0:
        return {"per_seed_kt": {}, "median_kt": math.nan}
    return {
        "per_seed_kt": per_seed,
        "median_kt": float(np.median(values)),
        "mean_kt": float(values.mean()),
        "std_kt": float(values.std(ddof=1)) if values.size > 1 else 0.0,
        "min_kt": float(values.min()),
        "max_kt": float(values.max()),
        "p10_kt": float(np.percentile(values, 10)),
        "p90_kt": float(np.percentile(values, 90)),
        "seeds": int(values.size),
    }


def check_trims(study: GustStudy) -> None:
    """Trim the study's vehicle once, as its runs start (`vehicle_for`: the airspeed, step and
    plasma lag of its first case), so that an airspeed it cannot trim at (a Cessna at 5 m/s) is
    refused in one line before the campaign makes the study's folder; every run would fail the
    same way inside it, leaving the folder behind.

    Raises
    ------
    JSBSimError
        FGTrim's reason, as the runs would say it.
    """
    trimmed_vehicle(study.nominal_case())


def run_gust_study(
    study: GustStudy, out_dir: Path, execution: Execution = Execution()
) -> GustResult:
    """Fly the study (the missing runs on resume) and summarise it.

    Raises
    ------
    JSBSimError
        If the vehicle does not trim at the study's airspeed: before ``out_dir`` is made.
    """
    check_trims(study)
    tables = run_campaign(out_dir, study.kind, study.parameters(), study.specs(), execution)
    runs = tables["metrics"]
    if SEARCHED_TABLE in tables:  # the searches' runs before their last (first_failure)
        runs = pd.concat([runs, tables[SEARCHED_TABLE]], ignore_index=True)
    # in the whole layout's order, whichever search flew (`GustStudy.layout`)
    runs = runs.sort_values("index", kind="stable").reset_index(drop=True)
    histories = tables.get("history")
    if histories is not None:
        histories = histories.sort_values("index", kind="stable").reset_index(drop=True)
    for column in ("label", "turbulence", "control"):
        runs[column] = runs[column].astype(str)
    runs["holds"] = runs["holds"].astype(bool)
    return GustResult(
        study=study,
        runs=runs,
        histories=histories,
        holds=hold_table(runs),
        limit=intensity_limit(runs),
    )


def study_levels(study: GustStudy) -> dict[str, float]:
    """The study's hold intensities, name -> W20 (kt), as its runs name them."""
    return {t.name: t.w20_kt for t in map(parse_turbulence, study.levels)}


def _level_words(name: str, w20_kt: float) -> str:
    """How the verdict names one flown intensity: a MIL-F-8785C level, still air or a W20."""
    if w20_kt == 0.0:
        return "still air"
    return f"{name} turbulence" if name in LEVELS else f"{w20_kt:g} kt turbulence"


def _listed(words: list[str], conjunction: str) -> str:
    """``a, b or c`` (``and`` with ``conjunction="and"``)."""
    return ", ".join(words[:-1]) + f" {conjunction} " + words[-1] if len(words) > 1 else words[0]


def verdict(result: GustResult) -> str:
    """The report's first sentence: does plasma alone hold the bank in the intensities flown
    (light, moderate, severe by default)? It names only the intensities the study flew."""
    holds, study = result.holds, result.study
    law = study.law
    rows = holds[holds["control"] == law]
    flown = rows.drop_duplicates("turbulence").sort_values("w20_kt", kind="stable")
    flown = list(zip(flown["turbulence"], flown["w20_kt"]))
    # hold_search="first_failure": a level not flown at a target is one at which every field
    # had failed at a weaker intensity, counted as failing (`plasma_fcs.runs.gust_searches`)
    climbed = study.hold_search == "first_failure"
    if climbed:
        flown = sorted({**dict(flown), **study_levels(study)}.items(), key=lambda item: item[1])
    parts, fractions = [], []
    for target in sorted(set(rows["target_deg"])):
        words, decided = [], []
        for level, w20 in flown:
            row = rows[(rows["turbulence"] == level) & (rows["target_deg"] == target)]
            if len(row):
                fraction = float(row["hold_fraction"].iloc[0])
                fractions.append(fraction)
                words.append(f"{_level_words(level, w20)}: {100 * fraction:.0f} %")
            elif climbed:
                fractions.append(0.0)
                decided.append(_level_words(level, w20))
        if decided:
            words.append(f"{_listed(decided, 'and')}: 0 % (failed at a weaker intensity)")
        what = "wings level" if target == 0 else f"a {target:g} deg bank"
        parts.append(f"{what} in " + ", ".join(words))
    answer = (
        "does"
        if fractions and min(fractions) == 1.0
        else "does not"
        if not fractions or max(fractions) == 0.0
        else "does not reliably"
    )

    def where(conjunction: str) -> str:
        named = [level for level, w20 in flown if level in LEVELS and w20 > 0.0]
        others = [_level_words(level, w20) for level, w20 in flown if level not in named]
        groups = ([f"MIL-F-8785C {_listed(named, conjunction)} turbulence"] if named else []) + [
            words for words in dict.fromkeys(others)
        ]
        return _listed(groups, conjunction) if groups else "no turbulence flown"

    limit = result.limit
    # a retrofit is no UAV (and flies none of the UAV's inner loops)
    noun = "UAV" if flies_inner_loops(study.aircraft) else "aircraft"
    return (
        f"No: plasma alone ({law} law) {answer} hold this {noun}'s bank within "
        f"+-{HOLD_PEAK_DEG:g} deg (RMS <= {HOLD_RMS_DEG:g} deg) for {study.window_s:g} s in "
        + where("or")
        if answer != "does"
        else f"Yes: plasma alone ({law} law) holds this {noun}'s bank within +-{HOLD_PEAK_DEG:g} deg "
        f"(RMS <= {HOLD_RMS_DEG:g} deg) for {study.window_s:g} s in " + where("and")
    ) + (
        (
            f" (share of {study.seeds} gust field{'s' if study.seeds != 1 else ''} held: "
            + "; ".join(parts)
            + ")"
            if parts
            else ""
        )
        + "; it holds wings "
        f"level in every gust field only up to a wind speed at 20 ft of about "
        f"{limit['median_kt']:g} kt (median over {limit.get('seeds', 0)} seeds, range "
        f"{limit.get('min_kt', math.nan):g}-{limit.get('max_kt', math.nan):g} kt), against "
        f"{LEVELS['light'][0]:g} kt for light turbulence."
    )


def _clean(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return _clean(value.item())
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def inner_loops_summary(aircraft: Vehicle) -> dict:
    """What held the pitch and airspeed of the study's runs (`flies_inner_loops`).

    >>> from plasma_fcs.vehicles.builtin import plasma_uav
    >>> inner_loops_summary(plasma_uav)["flown"]
    True
    """
    if flies_inner_loops(aircraft):
        return {
            "flown": True,
            "note": "pitch by the elevator, airspeed by the throttle, the rudder coordinating "
            "(aircraft/plasma_uav/Systems/uav_autopilot.xml)",
        }
    return {"flown": False, "note": NO_INNER_LOOPS}


def write_gust_outputs(result: GustResult, out_dir: Path) -> dict:
    """runs.csv, holds.csv, histories.csv (seed 0), summary.json; returns the summary."""
    out_dir = Path(out_dir)
    replace_atomically(out_dir / "runs.csv", result.runs.to_csv(index=False))
    replace_atomically(out_dir / "holds.csv", result.holds.to_csv(index=False))
    if result.histories is not None:
        replace_atomically(out_dir / "histories.csv", result.histories.to_csv(index=False))
    series = result.runs[result.runs["label"] == "series"]
    # a diverged run leaves the series' statistics undefined (None), as a hold's
    defined = len(series) and not _diverged(series).any()
    summary = {
        "study": "gusts",
        "parameters": result.study.parameters(),
        "verdict": verdict(result),
        "inner_loops": inner_loops_summary(result.study.aircraft),
        "intensity_limit": result.limit,
        "holds": result.holds.to_dict(orient="records"),
        "series": {
            "rms_error_median_deg": float(series["rms_error_deg"].median()) if defined else None,
            "peak_error_max_deg": float(series["peak_error_deg"].max()) if defined else None,
            "diverged_runs": int(_diverged(series).sum()),
        },
    }
    summary = _clean(summary)
    replace_atomically(
        out_dir / "summary.json", json.dumps(summary, indent=1, allow_nan=False) + "\n"
    )
    return summary


__all__ = [
    "GustStudy",
    "GustResult",
    "run_gust_study",
    "write_gust_outputs",
    "intensity_limit",
    "hold_table",
    "inner_loops_summary",
    "study_levels",
    "verdict",
    "GUST_HISTORY_COLUMNS",
]
