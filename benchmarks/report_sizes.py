"""Do the default report's smaller sizes move its answers? Measured on a full report's own runs.

Run i of a Monte Carlo study draws from (seed, i) and gust field k is seed + k, so the first R
runs (the first S fields) of a full report are a smaller study's runs; the law scenarios'
sensor-noise runs draw from (seed, the law), the same at every R, and their other runs are
deterministic. Not so for the sweep (its run draws from its place among every point's runs):
there a smaller study is flown. For each candidate size this prints what the report shows
against the full size:

* ``runs R``: over the sweep's points, the largest relative change of the t63 mean (also in
  standard errors of the full size's mean), 5th and 95th percentiles, min and max of the
  sweep's first R runs per point (in distribution a smaller sweep's, but three quarters of the
  draws shared at 75: a flattering test), whether every Level 3 verdict and claim R3's figures
  are unchanged, and the Monte Carlo's t63 mean; the tolerance: mean and percentiles within
  1 %, verdicts and R3 unchanged;
* ``sweep flown at R`` (``--flown-sweep R``): the same for a sweep flown at R (its own draws:
  what the report at that size shows), and for the full size flown at the next seed (what
  another draw of the same size does);
* ``scenarios runs R``: the law scenarios' table (`plasma_fcs.studies.law_scenarios`) of the
  R-run study exactly (every run the full study's, handed over; any other would be flown and
  is counted): the Monte Carlo row's worst-run figures within 1 % (a figure the report prints
  as 0 to 4 decimals held to 1e-4), its mean energies within 1 % or one standard error of the
  full size's mean, the deterministic rows and the sensor-noise row identical (within 1 %
  before their draws were per law), and every law order (the section's comparisons) unchanged;
* ``gust_seeds S`` (a report folder only): the intensity limit's median and range against the
  full size's seed range (the tolerance: the median within it), whether every hold's verdict
  (the share of fields held being 0, partial or 1) is unchanged, and how many holds' median RMS
  error lies within the full size's 10th-90th percentile range over its fields (the seed
  spread);
* ``hold climb`` (a report folder only): the default report's hold search
  (`plasma_fcs.runs.gust_searches`) on the full folder's runs at every level: the hold runs it
  leaves out, and whether every law hold it counts as failing fails when flown (the tolerance:
  all of them, so that every hold verdict is unchanged).

::

    python benchmarks/report_sizes.py REPORT_FOLDER   # a report flown with --full
    python benchmarks/report_sizes.py --fly           # flies one (minutes) into a temporary folder
    python benchmarks/report_sizes.py --fly-studies DIR --flown-sweep 75   # the sweep, Monte
                                      # Carlo and law scenarios at the full size only (~45 CPU-s)
    python benchmarks/report_sizes.py --time-scenarios 50 --repeats 3   # the scenarios' CPU-s
                                      # at 100 runs and at 50, interleaved, as the report flies them
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.execution.shared import SharedRuns
from plasma_fcs.studies.definitions import MonteCarloStudy, SweepStudy
from plasma_fcs.studies.gusts import hold_table, intensity_limit
from plasma_fcs.studies.law_scenarios import SCENARIOS, ScenarioComparisonStudy, result_table
from plasma_fcs.studies.results import StudyResult, run_study
from plasma_fcs.studies.sizes import FULL_RUNS

#: The tolerance on the t63 statistics, relative.
T63_TOLERANCE = 0.01
#: The tolerance on every figure of the law scenarios' table, relative: the t63's 1 %. A figure
#: whose full-size value is below what the report prints of it (the text's 4 decimals of a
#: percentage, 1e-4) is held to that instead: 1 % of 0.00003 % is not a number the report shows.
SCENARIO_TOLERANCE = 0.01
SCENARIO_FLOOR = 1e-4
#: The scenarios table's figures (`plasma_fcs.studies.law_scenarios.TABLE_COLUMNS` but the
#: run count, which is the size itself).
SCENARIO_FIGURES = (
    "overshoot_pct",
    "arrival_over_minimum",
    "switch_rate_after_arrival_hz",
    "error_after_arrival_deg",
    "plasma_energy_J",
)
#: The candidate sizes.
CANDIDATES = (10, 25, 50, 75)


def _quiet(resume: bool, workers: int | None = None) -> Execution:
    return Execution(workers=workers, resume=resume, progress=False)


def _full_studies(seed: int = 0) -> dict:
    """The report's sweep, Monte Carlo and law scenarios at the full size
    (`plasma_fcs.report.build._studies`)."""
    return {
        "montecarlo": MonteCarloStudy(runs=FULL_RUNS, spread=0.2, seed=seed),
        "sweep": SweepStudy(runs=FULL_RUNS, spread=0.2, seed=seed),
        "scenarios": ScenarioComparisonStudy(runs=FULL_RUNS, seed=seed),
    }


def fly_studies(folder: Path, workers: int | None = None) -> None:
    """Fly just the report's sweep, Monte Carlo and law scenarios at the full size into
    ``folder/studies/KIND`` (the report's own layout; what exists there already is kept)."""
    (folder / "studies").mkdir(parents=True, exist_ok=True)
    for kind, study in _full_studies().items():
        run_study(study, folder / "studies" / kind, _quiet(True, workers))


def _read(folder: Path, kind: str) -> StudyResult:
    """The full-size study kept in ``folder/studies/KIND`` (a --full report's, or
    `fly_studies`'), read back (flown if it is missing): a study of another size there is
    refused, not read."""
    return run_study(_full_studies()[kind], folder / "studies" / kind, _quiet(True, 1))


def _first_runs(result: StudyResult, runs: int) -> StudyResult:
    rows = result.metrics
    rows = rows[(rows["label"] != "mc") | (rows["run"] < runs)]
    return StudyResult(None, rows.reset_index(drop=True), None, None, {})


def _sweep_answer(table: pd.DataFrame, alpha_target_deg: float) -> tuple:
    """What the report reads from the sweep table besides its numbers: each point's Level 3
    verdict, and claim R3's figures (`plasma_fcs.report.tables.claims_table`): the largest t63
    as printed (2 decimals) and the angle of the shortest mean t63."""
    by_alpha = table[table["target_deg"] == alpha_target_deg]
    best = float(by_alpha.loc[by_alpha["t63_mean_s"].idxmin(), "alpha_deg"])
    return tuple(table["below_level3"]), f"{table['t63_max_s'].max():.2f}", best


def _sweep_line(label: str, sweep: pd.DataFrame, full: pd.DataFrame, alpha_target: float) -> str:
    worst = {
        column: float((sweep[column] / full[column] - 1.0).abs().max())
        for column in ("t63_mean_s", "t63_p5_s", "t63_p95_s", "t63_min_s", "t63_max_s")
    }
    # the mean's change in the full size's standard errors of the mean, largest over the points
    se = full["t63_std_s"] / full["runs"] ** 0.5
    in_se = float(((sweep["t63_mean_s"] - full["t63_mean_s"]).abs() / se).max())
    same = _sweep_answer(sweep, alpha_target) == _sweep_answer(full, alpha_target)
    within = max(worst[c] for c in ("t63_mean_s", "t63_p5_s", "t63_p95_s")) <= T63_TOLERANCE
    return (
        f"{label}: sweep t63 mean {100 * worst['t63_mean_s']:.2f} % ({in_se:.2f} standard "
        f"errors), p5 {100 * worst['t63_p5_s']:.2f} %, p95 {100 * worst['t63_p95_s']:.2f} %, "
        f"min {100 * worst['t63_min_s']:.2f} %, max {100 * worst['t63_max_s']:.2f} % (largest "
        f"over the points); Level 3 verdicts and R3 unchanged: {'yes' if same else 'no'}; "
        f"within {100 * T63_TOLERANCE:g} %: {'yes' if within and same else 'no'}"
    )


def runs_lines(folder: Path) -> list[str]:
    """Per candidate size, the sweep's first R runs per point (in distribution a smaller
    sweep's) and the Monte Carlo's first R (exactly a smaller one's) against the full size."""
    sweep_full, mc_full = _read(folder, "sweep"), _read(folder, "montecarlo")
    full_sweep = _first_runs(sweep_full, FULL_RUNS).sweep_table()
    full_mc = _first_runs(mc_full, FULL_RUNS).summary().set_index("metric")
    alpha_target = sweep_full.study.alpha_target_deg
    lines = []
    for runs in (*CANDIDATES, FULL_RUNS):
        sweep = _first_runs(sweep_full, runs).sweep_table()
        mc = _first_runs(mc_full, runs).summary().set_index("metric")
        mc_mean = abs(mc.loc["t63_s", "mean"] / full_mc.loc["t63_s", "mean"] - 1.0)
        lines.append(
            _sweep_line(f"runs {runs}", sweep, full_sweep, alpha_target)
            + f"; Monte Carlo t63 mean {100 * mc_mean:.2f} %"
        )
    return lines


def flown_sweep_lines(folder: Path, runs: int, workers: int | None = None) -> list[str]:
    """The sweep flown at ``runs`` per point (its own draws: what the report at that size
    shows) against the full size's, and beside it the full size flown at the next seed: how
    far another draw of the same size moves the same statistics (the reference for the first,
    since two independent samples differ by their sampling noise, even at the full size)."""
    full = _read(folder, "sweep")
    shared = SharedRuns()  # the nominal runs are the full sweep's
    shared.record(full.study.specs(), {"metrics": full.metrics})
    lines = []
    for size, seed in ((runs, full.study.seed), (FULL_RUNS, full.study.seed + 1)):
        study = SweepStudy(runs=size, spread=0.2, seed=seed)
        flown = run_study(study, None, _quiet(False, workers), shared=shared)
        label = f"sweep flown at {size}, seed {seed}"
        table, alpha = flown.sweep_table(), study.alpha_target_deg
        lines.append(_sweep_line(label, table, full.sweep_table(), alpha))
    return lines


def _orders(table: pd.DataFrame) -> dict:
    """Per scenario and figure, the laws from smallest to largest: what the section's
    comparisons ("paper against compensated", "... (adaptive)") read."""
    return {
        (scenario, column): tuple(group.sort_values(column, kind="stable")["law"])
        for scenario, group in table.groupby("scenario", sort=False)
        for column in SCENARIO_FIGURES
    }


def scenario_tables(folder: Path, workers: int | None = None) -> tuple[dict, pd.Series]:
    """The law scenarios' table at each candidate size, as that size's study gives it, the
    full size's standard error of each law's Monte Carlo mean energy, J, and per size the runs
    that had to be flown (none: every run is the full study's).

    The R-run study's Monte Carlo runs are the full one's first R exactly (run i draws
    (seed, i)), its nominal, sinusoid and physical runs are the same deterministic runs, and its
    sensor-noise runs the same draws (seed, the law; `law_scenarios.noise_sensors`): each is
    handed over from the full study (`SharedRuns`, by content), so the table is the one the
    R-run study gives, exactly. A run that is not the full study's is flown, and counted."""
    full = _read(folder, "scenarios")
    shared = SharedRuns()
    shared.record(full.study.specs(), {"metrics": full.metrics})
    tables, flown = {FULL_RUNS: result_table(full)}, {}
    for runs in CANDIDATES:
        study = ScenarioComparisonStudy(runs=runs, seed=full.study.seed)
        before = shared.reused
        tables[runs] = result_table(run_study(study, None, _quiet(False, workers), shared=shared))
        flown[runs] = len(study.specs()) - (shared.reused - before)
    mc = full.metrics[full.metrics["label"] == SCENARIOS[1]]
    energy = mc.groupby("law")["plasma_energy_J"]
    return tables, energy.std(ddof=1) / energy.count() ** 0.5, flown


def _changes(full: pd.DataFrame, part: pd.DataFrame, scenario: str, columns) -> dict:
    """(law, column) -> relative change of the figure; 0 where the full size's value is below
    `SCENARIO_FLOOR` and the smaller one stays below it too, inf where it does not."""
    out = {}
    for law in full.loc[scenario].index:
        for column in columns:
            a = float(full.loc[(scenario, law), column])
            b = float(part.loc[(scenario, law), column])
            if abs(a) > SCENARIO_FLOOR:
                out[(law, column)] = abs(b / a - 1.0)
            else:
                out[(law, column)] = 0.0 if abs(b - a) <= SCENARIO_FLOOR else float("inf")
    return out


def _largest(changes: dict) -> str:
    (law, column), value = max(changes.items(), key=lambda kv: kv[1])
    return f"{100 * value:.2f} % ({column}, {law})"


def scenario_lines(tables: dict, energy_se: pd.Series, flown: dict) -> list[str]:
    """Per candidate size: the scenarios' table against the full size's (module docstring);
    ``flown``: per size, its runs that are not the full study's."""
    full = tables[FULL_RUNS].set_index(["scenario", "law"])
    worst_run = [c for c in SCENARIO_FIGURES if c != "plasma_energy_J"]
    lines = []
    for runs in CANDIDATES:
        part = tables[runs].set_index(["scenario", "law"]).loc[full.index]
        mc_worst = _changes(full, part, SCENARIOS[1], worst_run)
        mc_mean = _changes(full, part, SCENARIOS[1], ["plasma_energy_J"])
        # the mean energy's change in standard errors of the full size's mean
        mc_full, mc_part = full.loc[SCENARIOS[1]], part.loc[SCENARIOS[1]]
        change_j = (mc_part["plasma_energy_J"] - mc_full["plasma_energy_J"]).abs()
        in_se = (change_j / energy_se.reindex(change_j.index)).fillna(0.0).to_dict()
        mean_ok = all(
            mc_mean[(law, "plasma_energy_J")] <= SCENARIO_TOLERANCE or in_se[law] <= 1.0
            for law in in_se
        )
        fixed = [SCENARIOS[0], *SCENARIOS[2:]]  # the sensor noise too: the same draws
        fixed_same = all(
            part.loc[s, list(SCENARIO_FIGURES)].equals(full.loc[s, list(SCENARIO_FIGURES)])
            for s in fixed
        )
        noise = _changes(full, part, SCENARIOS[5], SCENARIO_FIGURES)
        orders_full, orders = _orders(tables[FULL_RUNS]), _orders(tables[runs])
        moved = sorted({s for (s, _c), laws in orders.items() if laws != orders_full[(s, _c)]})
        passed = (
            max(mc_worst.values()) <= SCENARIO_TOLERANCE
            and mean_ok
            and fixed_same
            and max(noise.values()) <= SCENARIO_TOLERANCE
            and not moved
        )
        law_se = max(in_se, key=in_se.get)
        lines.append(
            f"scenarios runs {runs}: MC worst-run figures {_largest(mc_worst)}, mean energy "
            f"{_largest(mc_mean)}, at most {in_se[law_se]:.2f} standard errors ({law_se}); "
            f"nominal, sinusoids, physical, sensor noise identical: "
            f"{'yes' if fixed_same else 'no'} (sensor noise {_largest(noise)}); runs not the "
            f"full study's: {flown[runs]}; law orders moved in: {', '.join(moved) or 'none'}; "
            f"within tolerance: {'yes' if passed else 'no'}"
        )
    return lines


def _verdicts(holds: pd.DataFrame) -> list[str]:
    return ["none" if f == 0.0 else "all" if f == 1.0 else "some" for f in holds["hold_fraction"]]


def gust_lines(folder: Path) -> list[str]:
    runs = pd.read_csv(folder / "gust_runs.csv")
    runs["label"] = runs["label"].astype(str)
    seeds = sorted(set(runs["seed"]))
    full_limit, full_holds = intensity_limit(runs), hold_table(runs)
    lines = [
        f"gust_seeds {len(seeds)} (full): limit median {full_limit['median_kt']:g} kt, range "
        f"{full_limit['min_kt']:g}-{full_limit['max_kt']:g} kt"
    ]
    for count in range(1, len(seeds)):
        part = runs[runs["seed"].isin(seeds[:count])]
        limit, holds = intensity_limit(part), hold_table(part)
        inside = full_limit["min_kt"] <= limit["median_kt"] <= full_limit["max_kt"]
        same = _verdicts(holds) == _verdicts(full_holds)
        median = holds["rms_error_median_deg"]
        # a hold with a diverged run has no error figures (NaN) at either size: not compared
        figured = median.notna() & full_holds["rms_error_median_deg"].notna()
        spread = (median >= full_holds["rms_error_p10_deg"]) & (
            median <= full_holds["rms_error_p90_deg"]
        )
        spread = spread[figured]
        lines.append(
            f"gust_seeds {count}: limit median {limit['median_kt']:g} kt, range "
            f"{limit['min_kt']:g}-{limit['max_kt']:g} kt, median within the full range: "
            f"{'yes' if inside else 'no'}; every hold verdict unchanged: "
            f"{'yes' if same else 'no'}; median RMS errors within the full size's p10-p90: "
            f"{int(spread.sum())} of {len(spread)} holds with figures at both sizes"
        )
    return lines


def climb_lines(runs: pd.DataFrame) -> list[str]:
    """The default report's hold search (`plasma_fcs.runs.gust_searches`) read from a full
    folder's runs at every level: which runs it would not fly, and whether each law hold it
    would count as failing does fail when flown."""
    holds = runs[runs["label"].str.startswith("hold")]
    law = holds[holds["control"] != "none"]
    left_out, wrong = [], 0
    for (_, _), rows in law.groupby(["target_deg", "seed"]):
        failed = rows.loc[~rows["holds"].astype(bool), "w20_kt"]
        if len(failed):
            above = rows[rows["w20_kt"] > failed.min()]
            left_out.append(len(above))
            wrong += int(above["holds"].astype(bool).sum())
    saved = 2 * sum(left_out)  # each with its plasma-off run
    # the limit's bisection takes each field to hold up to its limit and fail above it
    limit = runs[runs["label"] == "limit"]
    monotone = [
        bool((np.diff(rows.sort_values("w20_kt")["holds"].astype(int).to_numpy()) <= 0).all())
        for _, rows in limit.groupby("seed")
    ]
    return [
        f"hold climb: {saved} of {len(holds)} hold runs not flown; of the {sum(left_out)} law "
        f"holds counted as failing, {wrong} hold when flown; every verdict unchanged: "
        f"{'yes' if wrong == 0 else 'no'}",
        f"limit bisection: {sum(monotone)} of {len(monotone)} fields hold up to their limit and "
        f"fail above it on the grid flown (the bisection's limit is the climb's: "
        f"{'yes' if all(monotone) else 'no'}; a whole grid needs --full)",
    ]


def _cpu_s() -> float:
    """CPU seconds of this process and of its ended children (a campaign's workers end with
    their study), as the report's cost table counts a stage (`plasma_fcs.report.cost`)."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def time_scenarios(runs: int, repeats: int, workers: int | None = None) -> list[str]:
    """The law scenarios at the full size and at ``runs``, flown in memory one after the other
    ``repeats`` times (interleaved, so the machine's load falls on both alike): each flight's
    CPU-s, wall s and runs flown, and the ratios of the sums.

    As the report flies them: after its Monte Carlo study (flown once, first), whose runs the
    scenarios are handed where they are the same runs (`SharedRuns`, a fresh one per flight, so
    that no flight is handed the last one's runs). The law comparison's three physical nominal
    runs, which the report hands over too, are flown here."""
    montecarlo = MonteCarloStudy(runs=FULL_RUNS, spread=0.2, seed=0)
    mc_metrics = run_study(montecarlo, None, _quiet(False, workers)).metrics
    sums: dict[int, list[float]] = {FULL_RUNS: [0.0, 0.0], runs: [0.0, 0.0]}
    lines = [f"load average at the start: {os.getloadavg()[0]:.2f}"]
    for repeat in range(repeats):
        for size in (FULL_RUNS, runs):
            study = ScenarioComparisonStudy(runs=size)
            shared = SharedRuns()
            shared.record(montecarlo.specs(), {"metrics": mc_metrics})
            cpu, wall = _cpu_s(), time.perf_counter()
            run_study(study, None, _quiet(False, workers), shared=shared)
            cpu, wall = _cpu_s() - cpu, time.perf_counter() - wall
            sums[size][0] += cpu
            sums[size][1] += wall
            lines.append(
                f"scenarios at {size} runs ({len(study.specs())} runs, "
                f"{len(study.specs()) - shared.reused} flown), repeat {repeat + 1}: "
                f"{cpu:.2f} CPU-s, {wall:.2f} s wall"
            )
    lines.append(
        f"scenarios {runs} / {FULL_RUNS} runs: CPU {sums[runs][0] / sums[FULL_RUNS][0]:.2f}, "
        f"wall {sums[runs][1] / sums[FULL_RUNS][1]:.2f}; load average at the end: "
        f"{os.getloadavg()[0]:.2f}"
    )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?", type=Path, help="a report flown with --full")
    parser.add_argument("--fly", action="store_true", help="fly a --full report first")
    parser.add_argument(
        "--fly-studies",
        type=Path,
        metavar="DIR",
        help="fly just the sweep, Monte Carlo and law scenarios at the full size into "
        "DIR/studies (kept; resumed if there) and read them (no gust lines)",
    )
    parser.add_argument(
        "--flown-sweep",
        type=int,
        default=None,
        metavar="R",
        help="also fly the sweep at R runs per point (its own draws) against the full one",
    )
    parser.add_argument(
        "--time-scenarios",
        type=int,
        default=None,
        metavar="R",
        help="only time the law scenarios at the full size and at R runs, interleaved",
    )
    parser.add_argument("--repeats", type=int, default=3, help="--time-scenarios' repeats")
    parser.add_argument("--workers", type=int, default=None, help="worker processes")
    args = parser.parse_args()
    if args.time_scenarios is not None:
        for line in time_scenarios(args.time_scenarios, args.repeats, args.workers):
            print(line, flush=True)
        return
    if sum((args.folder is not None, args.fly, args.fly_studies is not None)) != 1:
        parser.error("give a report folder, --fly or --fly-studies DIR")
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.folder
        if args.fly:
            folder = Path(tmp) / "report"
            command = [sys.executable, "-m", "plasma_fcs", "report", "--full", "--json"]
            subprocess.run([*command, "--out", str(folder)], check=True, capture_output=True)
        if args.fly_studies is not None:
            folder = args.fly_studies
            fly_studies(folder, args.workers)
        lines = [*runs_lines(folder)]
        if args.flown_sweep:
            lines += flown_sweep_lines(folder, args.flown_sweep, args.workers)
        lines += scenario_lines(*scenario_tables(folder, args.workers))
        if (folder / "gust_runs.csv").exists():
            lines += gust_lines(folder)
            gusts = pd.read_csv(folder / "gust_runs.csv")
            lines += climb_lines(gusts.assign(label=gusts["label"].astype(str)))
        for line in lines:
            print(line)


if __name__ == "__main__":
    main()
