"""What a report is made of: its options (`ReportOptions`) and the data its sections fill
(`ReportData`), apart from the code that builds it so that sections and tables need not import it."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from plasma_fcs.errors import InputError, check_choice
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.grading import milspec
from plasma_fcs.grading.scaling import CRITERIA_SCALINGS, REFERENCE_SPAN_M, CriteriaScaling
from plasma_fcs.studies.definitions import MAX_RUNS, MonteCarloStudy, _check_count
from plasma_fcs.studies.law_scenarios import MAX_RUNS as MAX_SCENARIO_RUNS
from plasma_fcs.studies.results import StudyResult, run_study
from plasma_fcs.studies.sizes import (
    DEFAULT_GUST_SEEDS,
    DEFAULT_RUNS,
    DEFAULT_SCENARIO_RUNS,
    DEFAULT_SWEEP_RUNS,
    FULL_GUST_SEEDS,
    FULL_RUNS,
    MAX_GUST_SEEDS,
)

__all__ = [
    "keep_frame",
    "OTHER_STUDY_FOLDERS",
    "ReportData",
    "ReportOptions",
    "TITLE",
]


TITLE = "plasma-fcs: plasma-actuator roll control of a NACA 0015 wing - flying-qualities report"


@dataclass(frozen=True)
class ReportOptions:
    """What the report covers and how it runs.

    Parameters
    ----------
    flight_class : str
        MIL-F-8785C Class (default I: a small, light airplane, as the paper assumes).
    categories : tuple of str
        Flight Phase Categories to evaluate (default all three).
    speed_range : str or None
        For Classes III and IV.
    runs : int or None
        Monte Carlo runs; None: `DEFAULT_RUNS`, or the paper's `FULL_RUNS` with ``full``. Given,
        it is also the runs per sweep point and per law scenario unless those are given.
    seed : int
    execution : Execution
    force : bool
        Write into a folder that is not empty (`plasma_fcs.report.folder` says what is removed).
    criteria : {"unscaled", "froude"}
        Which criteria the verdicts use (default unscaled: MIL-F-8785C as written, the paper's
        own reading); the tables show both columns.
    reference_span_m : float
        The Froude reference span, m (default 11, a Cessna 172).
    sweep_runs, scenario_runs : int or None
        Runs per sweep point and Monte Carlo runs per law of the law scenarios; None: ``runs``
        if given, else `DEFAULT_SWEEP_RUNS` / `DEFAULT_SCENARIO_RUNS`, or `FULL_RUNS` with
        ``full``.
    gust_seeds : int or None
        Gust fields per point of the turbulence section; None: `DEFAULT_GUST_SEEDS`, or
        `FULL_GUST_SEEDS` with ``full``.
    full : bool
        The full sizes (`FULL_RUNS`, `FULL_GUST_SEEDS`, the whole W20 grid of the intensity
        limit) for what the sizes given leave unset; docs/report-sizes.md shows what
        the smaller default sizes change, against a stated tolerance.

    Examples
    --------
    >>> ReportOptions(categories=("A",), runs=10).categories
    ('A',)
    >>> ReportOptions(full=True).runs, ReportOptions(full=True, runs=10).runs
    (100, 10)
    >>> options = ReportOptions()
    >>> options.runs, options.sweep_runs, options.scenario_runs
    (100, 100, 50)
    >>> ReportOptions(runs=10).sweep_runs, ReportOptions(runs=10, sweep_runs=20).sweep_runs
    (10, 20)
    """

    flight_class: str = "I"
    categories: tuple[str, ...] = ("A", "B", "C")
    speed_range: str | None = None
    runs: int | None = None
    seed: int = 0
    execution: Execution = Execution()
    force: bool = False
    criteria: str = "unscaled"
    reference_span_m: float = REFERENCE_SPAN_M
    gust_seeds: int | None = None
    full: bool = False
    sweep_runs: int | None = None
    scenario_runs: int | None = None

    def __post_init__(self) -> None:
        given = self.runs  # --runs N is every study's size, unless one is given its own
        # a size taken from ``runs`` is refused under that name (the CLI's --runs), not its own
        named = {"sweep_runs": "sweep_runs", "scenario_runs": "scenario_runs"}
        for name, default in (
            ("runs", DEFAULT_RUNS),
            ("sweep_runs", DEFAULT_SWEEP_RUNS),
            ("scenario_runs", DEFAULT_SCENARIO_RUNS),
        ):
            if getattr(self, name) is None:
                size = given if given is not None else FULL_RUNS if self.full else default
                object.__setattr__(self, name, size)
                named[name] = "runs" if given is not None else name
        if self.gust_seeds is None:
            seeds = FULL_GUST_SEEDS if self.full else DEFAULT_GUST_SEEDS
            object.__setattr__(self, "gust_seeds", seeds)
        seeds = self.gust_seeds
        if (
            isinstance(seeds, bool)
            or not isinstance(seeds, int)
            or not 1 <= seeds <= MAX_GUST_SEEDS
        ):
            raise InputError(
                f"gust_seeds must be an integer in [1, {MAX_GUST_SEEDS}], got {seeds!r}"
            )
        object.__setattr__(self, "categories", tuple(self.categories))
        if not self.categories:
            raise InputError(
                f"categories needs at least one Category, of {', '.join(milspec.CATEGORIES)}"
            )
        for category in self.categories:
            milspec.check_class(self.flight_class, category)
            milspec.roll_performance(self.flight_class, category, self.speed_range)
        MonteCarloStudy(runs=self.runs, seed=self.seed)
        # the bounds of `SweepStudy` and `ScenarioComparisonStudy`, refused before any folder
        _check_count(named["sweep_runs"], self.sweep_runs, 1, MAX_RUNS)
        _check_count(named["scenario_runs"], self.scenario_runs, 1, MAX_SCENARIO_RUNS)
        check_choice("criteria", self.criteria, CRITERIA_SCALINGS)
        self.froude_scaling()

    def froude_scaling(self) -> CriteriaScaling:
        """The Froude scaling of the criteria to the paper's 3 m wing."""
        from plasma_fcs.vehicles.builtin import plasma_wing

        return CriteriaScaling("froude", plasma_wing.span_m, self.reference_span_m)


OTHER_STUDY_FOLDERS = ("envelope", "sizing", "gusts", "single_runs")


@dataclass
class ReportData:
    """What the section builders read, and where they put their figures and tables.

    Attributes
    ----------
    options : ReportOptions
    out_dir : Path
    nominal, physical : RunResult
        The nominal roll with the paper's and with the physical dynamics.
    results : dict of StudyResult
        The flown studies by kind (montecarlo, sweep, disturbance, series, laws).
    holds, physical_holds : dict
        Held full commands (+1.0, -1.0) -> history, paper and physical dynamics.
    claims, milspec : pandas.DataFrame
        R1-R5, and the MIL-F-8785C long table (one row per dynamics, Category, criterion).
    figures, tables : dict
        name -> Figure / DataFrame, written as ``figures/NAME.png`` / ``NAME.csv``.
    summary : dict
        More key numbers for the report's return value (and ``--json``), by section.
    memo : RunMemo or None
        The report's single runs and flown sections, each flown once and kept for ``--resume``
        (`plasma_fcs.report.memo`); None: flown as asked.
    """

    options: ReportOptions
    out_dir: Path
    nominal: object
    physical: object
    results: dict
    holds: dict
    physical_holds: dict
    claims: pd.DataFrame
    milspec: pd.DataFrame
    cross_checks: pd.DataFrame
    figures: dict = field(default_factory=dict)
    tables: dict = field(default_factory=dict)
    #: More key numbers for `build_report`'s return value, by section (e.g. ``free_flight``).
    summary: dict = field(default_factory=dict)
    memo: object = None

    def simulate(self, case):
        """`plasma_fcs.runs.simulate.simulate` of ``case``, through the report's memo: flown at
        most once per report, read back on ``--resume``."""
        if self.memo is not None:
            return self.memo.simulate(case)
        from plasma_fcs.runs.simulate import simulate

        return simulate(case)

    def add_figure(self, name: str, figure) -> str:
        """Keep a figure for writing; return its path relative to the report.

        ``figure`` is a matplotlib ``Figure`` or a callable that draws one: a callable is
        called only when the figures are written, so that a resume that keeps them builds no
        figure object at all (issue 22: about 0.1 s a figure). A fresh report may draw it in
        the background as soon as the section that added it returns, while the later sections
        fly (`plasma_fcs.report.drawing`): what it draws must be final by then."""
        self.figures[name] = figure
        return f"figures/{name}.png"

    def add_table(self, name: str, frame: pd.DataFrame) -> str:
        """Keep a table for writing as NAME.csv; return its file name."""
        self.tables[name] = frame
        return f"{name}.csv"

    def study(self, kind: str, study) -> StudyResult:
        """Fly (or, on resume, read back) another study in the report's working folder."""
        return run_study(study, self.out_dir / "studies" / kind, self.options.execution)

    def kept(self, name: str, compute) -> pd.DataFrame:
        """A section's flown table, kept under ``studies/`` (`keep_frame`): on resume the saved
        one is read back instead of flying it again."""
        return keep_frame(
            self.out_dir / "studies" / f"{name}.npz", compute, self.options.execution.resume
        )

    def criterion(self, dynamics: str, criterion: str, category: str | None = None) -> dict:
        """One row of the MIL-F-8785C long table (the first Category by default)."""
        category = category or self.options.categories[0]
        table = self.milspec
        rows = table[
            (table["dynamics"] == dynamics)
            & (table["criterion"] == criterion)
            & (table["category"] == category)
        ]
        return rows.iloc[0].to_dict()


def keep_frame(path: Path, compute, resume: bool) -> pd.DataFrame:
    """``compute()``'s DataFrame, saved at ``path`` (an .npz of its columns, exact, stamped with
    the package's version); with ``resume`` a saved one of this version is read back instead.

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> keep_frame(folder / "t.npz", lambda: pd.DataFrame({"x": [0.1], "w": ["ar3"]}), False)
         x    w
    0  0.1  ar3
    >>> keep_frame(folder / "t.npz", lambda: 1 / 0, True)["x"].tolist()   # read back, not run
    [0.1]
    """
    import io

    import numpy as np

    from plasma_fcs.outputs import replace_atomically
    from plasma_fcs.version import VERSION

    if resume and path.is_file():
        try:
            with np.load(path, allow_pickle=False) as saved:
                if str(saved["__version__"]) == VERSION:
                    columns = [str(c) for c in saved["__columns__"]]
                    return pd.DataFrame({c: saved[f"column:{c}"] for c in columns})
        except (OSError, ValueError, KeyError):
            pass  # unreadable or stale: compute it again
    frame = compute()
    arrays = {}
    for column in frame.columns:
        values = frame[column].to_numpy()
        arrays[f"column:{column}"] = values.astype(str) if values.dtype == object else values
    buffer = io.BytesIO()
    np.savez(
        buffer,
        __version__=np.array(VERSION),
        __columns__=np.array([str(c) for c in frame.columns]),
        **arrays,
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    replace_atomically(path, buffer.getvalue())
    return frame
