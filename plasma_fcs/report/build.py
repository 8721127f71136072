"""``plasma-fcs report``: the paper's whole study, its claims R1-R5 checked, and the MIL-F-8785C
roll verdict, as one folder (index.html, report.md, PNG figures, CSV tables).

The report flies its runs through `plasma_fcs.studies.definitions` (parallel, seeded, resumable: the study
folders live under ``OUT/studies/``) and draws everything from the results.

This module flies and assembles; `plasma_fcs.report.tables` computes the tables,
`plasma_fcs.report.sections` writes the prose, `plasma_fcs.plot.model` and the plotting
modules draw, `plasma_fcs.report.render` renders. The page is a list of sections, each built by
one function of a `ReportData` (the flown results, and where to put figures and tables):
`SECTION_BUILDERS`. A new section - another study, another analysis - is a function
``build(data) -> Section | None`` in its own module, passed to `build_report` as
``extra_sections`` (placed before the assumptions) or added to that list.
"""

from __future__ import annotations

import io
import os
import sys
from collections.abc import Sequence
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.execution.calls import map_calls
from plasma_fcs.execution.campaign import (
    Execution,
    folder_lock,
    prepare_out_dir,
)
from plasma_fcs.execution.shared import SharedRuns
from plasma_fcs.fdm.model_check import ensure_model_loads
from plasma_fcs.outputs import OutputFiles, replace_atomically
from plasma_fcs.report import laws as report_laws
from plasma_fcs.report.cost import COST_FILE, CostMeter, cost_section
from plasma_fcs.report.data import OTHER_STUDY_FOLDERS, TITLE, ReportData, ReportOptions
from plasma_fcs.report.drawing import EarlyFigures, draw_figures
from plasma_fcs.report.folder import claim_report_folder
from plasma_fcs.report.memo import MEMO_FOLDER, RunMemo
from plasma_fcs.report.render import to_html, to_markdown
from plasma_fcs.report.sections import SECTION_BUILDERS, SectionBuilder, assumptions_section
from plasma_fcs.report.tables import (
    HOLD_S,
    LAG_FREE_HOLD_S,
    PHYSICAL_HOLD_S,
    SERIES_COMMANDS,
    claims_table,
    milspec_table,
    tau_cross_checks,
    tracking_table,
)
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.runs.simulate import simulate, simulate_hold
from plasma_fcs.studies.budget import check_study_budget
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    LawComparisonStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
)
from plasma_fcs.studies.results import json_records, run_study

__all__ = ["build_report", "HOLDS_FILE"]


def _studies(options: ReportOptions) -> dict:
    return {
        "montecarlo": MonteCarloStudy(runs=options.runs, spread=0.2, seed=options.seed),
        "sweep": SweepStudy(runs=options.sweep_runs, spread=0.2, seed=options.seed),
        "disturbance": DisturbanceStudy(freqs_hz=(1.0, 30.0), amplitude=0.2),
        "series": SeriesStudy(CommandSeries.parse(SERIES_COMMANDS), amplitude=0.2, freq_hz=1.0),
        "laws": LawComparisonStudy(),
        "scenarios": report_laws.study(options.scenario_runs, options.seed),  # issue 9
    }


#: The report's other working folders under ``studies/``, flown by section builders (the
#: envelope section's, `plasma_fcs.report.envelope`, and the gust section's,
#: `plasma_fcs.report.gusts`): recorded as the report's own.
HOLDS_FILE = "held_commands.npz"
#: The report's stages as its progress and its cost table name them (`plasma_fcs.report.cost`):
#: the nominal runs, each study by its kind, the tables, each section that flies, the rest.
NOMINAL_STAGE = "nominal and held commands"
TABLES_STAGE = "MIL-F-8785C criteria and tables"
SECTIONS_STAGE = "other sections and figures"
FLYING_SECTIONS = ("model_choices", "envelope", "free_flight", "free_flight_gusts")


#: The held full commands the report flies: (dynamics, command) -> (case, duration in s), for
#: "paper", "physical" and "lag-free" (physical with the plasma lag at 0, the tau_R cross-check).
HELD_PLAN = {
    ("paper", 1.0): (Case(), HOLD_S),
    ("paper", -1.0): (Case(), HOLD_S),
    ("physical", 1.0): (Case(dynamics="physical"), PHYSICAL_HOLD_S),
    ("physical", -1.0): (Case(dynamics="physical"), PHYSICAL_HOLD_S),
    ("lag-free", 1.0): (Case(dynamics="physical", plasma_lag_s=0.0), LAG_FREE_HOLD_S),
}


def _held_stamp() -> str:
    from plasma_fcs.version import VERSION as __version__

    return repr((__version__, sorted((k, repr(c), s) for k, (c, s) in HELD_PLAN.items())))


def _kept_held_commands(work: Path, resume: bool) -> dict | None:
    """The held full commands saved in ``work/HOLDS_FILE`` with the parameters they were flown
    with (`HELD_PLAN`), on a resume: (dynamics, command) -> history; None if they are to be flown
    (a fresh report, or a file unreadable or stamped otherwise)."""
    path = work / HOLDS_FILE
    if not (resume and path.exists()):
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            if str(data["stamp"]) == _held_stamp():
                return {
                    key: pd.DataFrame(
                        {
                            name.split("|", 2)[2]: data[name]
                            for name in data.files
                            if name.startswith(f"{key[0]}|{key[1]:+g}|")
                        }
                    )
                    for key in HELD_PLAN
                }
    except (OSError, ValueError, KeyError):
        pass  # unreadable or stale: fly them again
    return None


def _save_held_commands(work: Path, holds: dict) -> None:
    buffer = io.BytesIO()
    columns = {
        f"{k[0]}|{k[1]:+g}|{column}": frame[column].to_numpy()
        for k, frame in holds.items()
        for column in frame
    }
    np.savez(buffer, stamp=np.array(_held_stamp()), **columns)
    replace_atomically(work / HOLDS_FILE, buffer.getvalue())


def _nominal_runs(memo: RunMemo, work: Path, execution: Execution) -> tuple:
    """The nominal rolls of both dynamics (through ``memo``) and the held full commands
    (`HELD_PLAN`, kept in ``work/HOLDS_FILE``): (nominal, physical, holds), holds mapping
    (dynamics, command) -> history.

    What is not kept already is flown at once, spread over ``execution``'s workers
    (`plasma_fcs.execution.calls.map_calls`; issue 22: these seven flights were a serial stage
    while the other core idled). Each is flown on its own fresh rig, so the numbers are those of
    flying them one after the other here, bit for bit.
    """
    cases = (Case(), Case(dynamics="physical"))
    runs = {case: memo.known(case) for case in cases}
    missing = [case for case, run in runs.items() if run is None]
    holds = _kept_held_commands(work, execution.resume)
    calls = [partial(simulate, case) for case in missing]
    if holds is None:
        calls += [
            partial(simulate_hold, case, key[1], duration)
            for key, (case, duration) in HELD_PLAN.items()
        ]
    if calls:
        # checked here, once, before the workers fork (they, and every later campaign's,
        # inherit the check instead of each forking one of its own; a resume flies nothing)
        ensure_model_loads(cases[0].aircraft)
    flown = map_calls(calls, execution)
    for case, result in zip(missing, flown):
        memo.keep(case, result)
        runs[case] = result
    if holds is None:
        holds = dict(zip(HELD_PLAN, flown[len(missing) :]))
        _save_held_commands(work, holds)
    return runs[cases[0]], runs[cases[1]], holds


def _say(options: ReportOptions, text: str) -> None:
    """A stage of the report on stderr (where the progress goes), unless progress is off."""
    if options.execution.progress is not False:
        print(f"report: {text}", file=sys.stderr, flush=True)


def build_report(
    out_dir: Path | str,
    options: ReportOptions = ReportOptions(),
    *,
    extra_sections: Sequence[SectionBuilder] = (),
) -> dict:
    """Fly the paper's studies and write the report into ``out_dir``; return its key numbers.

    Parameters
    ----------
    out_dir : path
        The report folder (created if needed; its ``studies/`` keep the finished runs).
    options : ReportOptions
    extra_sections : sequence of callables
        More section builders ``build(data: ReportData) -> Section | None``, placed before the
        assumptions.

    Returns
    -------
    dict
        ``claims`` (the R1-R5 table as records), ``milspec`` (the MIL-F-8785C table), and what
        the sections add (``free_flight``: the UAV's trim, modes and Levels).
    """
    for study in _studies(options).values():  # every study's cost, before anything is written
        check_study_budget(study)
    folder = prepare_out_dir(out_dir)  # "" refused, not read as "."
    with folder_lock(folder, what="this report"):  # before --force removes anything
        return _build(folder, options, extra_sections)


def _report_data(options, out_dir, nominal, physical, flown, results) -> ReportData:
    """The report's data from its flown runs: claims, the MIL-F-8785C table and the tables."""
    holds = {c: flown["paper", c] for c in (1.0, -1.0)}
    physical_holds = {c: flown["physical", c] for c in (1.0, -1.0)}
    claims = claims_table(nominal, results)
    fq_table = pd.concat(
        [
            milspec_table(nominal.history, holds, options).assign(dynamics="paper"),
            milspec_table(physical.history, physical_holds, options).assign(dynamics="physical"),
        ],
        ignore_index=True,
    )
    fq_table = fq_table[["dynamics"] + [c for c in fq_table.columns if c != "dynamics"]]
    metrics = pd.concat([r.metrics.assign(study=k) for k, r in results.items()], ignore_index=True)
    metrics = metrics[["study"] + [c for c in metrics.columns if c != "study"]]
    data = ReportData(
        options=options,
        out_dir=out_dir,
        nominal=nominal,
        physical=physical,
        results=results,
        holds=holds,
        physical_holds=physical_holds,
        claims=claims,
        milspec=fq_table,
        cross_checks=tau_cross_checks(physical, fq_table, options, flown["lag-free", 1.0]),
    )
    for name, frame in (
        ("claims", claims),
        ("milspec", fq_table),
        ("metrics", metrics),
        ("sweep", results["sweep"].sweep_table()),
        ("disturbance", results["disturbance"].disturbance_table()),
        ("tracking", tracking_table(results["series"])),
        ("laws", results["laws"].law_table()),
        ("montecarlo_summary", results["montecarlo"].summary()),
        ("tau_R", data.cross_checks),
    ):
        data.add_table(name, frame)
    return data


#: What the figures were drawn from (`_figures_stamp`), beside them.
FIGURES_STAMP = ".drawn-from"


def _figures_stamp(options: ReportOptions, work: Path) -> str:
    """A digest of everything the figures are drawn from: the package's and matplotlib's
    versions, the report's options (not how it runs), the aircraft's JSBSim files, and every file
    the report keeps under ``studies/`` (its flown runs and saved tables). What the report
    computes again on a resume (the nominal rolls, the free-flight section) follows from these:
    same seed, same numbers."""
    import dataclasses
    import hashlib

    import matplotlib

    from plasma_fcs.vehicles.resources import jsbsim_root
    from plasma_fcs.version import VERSION

    what = dataclasses.replace(options, execution=Execution(), force=False)
    digest = hashlib.sha256(repr((VERSION, matplotlib.__version__, what)).encode())
    for folder in (work, jsbsim_root() / "aircraft"):
        for path in sorted(p for p in folder.rglob("*") if p.is_file() and not p.is_symlink()):
            digest.update(str(path.relative_to(folder)).encode() + b"\0")
            digest.update(path.read_bytes())
    return digest.hexdigest() + "\n"


def _read_text(path: Path) -> str | None:
    try:
        return path.read_text()
    except (OSError, UnicodeDecodeError):
        return None


def _stage_of(build) -> str:
    """The stage a section builder is measured in: its own if it flies, else the shared one."""
    name = getattr(build, "__name__", "")
    return name if name in FLYING_SECTIONS else SECTIONS_STAGE


def _build(out_dir: Path, options: ReportOptions, extra_sections) -> dict:
    studies = _studies(options)
    builders = list(SECTION_BUILDERS)
    at = builders.index(assumptions_section)
    builders[at:at] = list(extra_sections)
    section_stages = [_stage_of(build) for build in builders]
    meter = CostMeter(
        [NOMINAL_STAGE, *studies, TABLES_STAGE, *dict.fromkeys(section_stages)],
        enabled=options.execution.progress is not False,
        previous=out_dir / COST_FILE,  # before --force removes it
    )
    out_dir, work = claim_report_folder(
        out_dir,
        [*studies, *OTHER_STUDY_FOLDERS],
        resume=options.execution.resume,
        force=options.force,
    )

    memo = RunMemo(work / MEMO_FOLDER, options.execution.resume)
    with meter.stage(NOMINAL_STAGE):
        nominal, physical, flown = _nominal_runs(memo, work, options.execution)
    results = {}
    shared = SharedRuns()  # a run two studies fly alike is flown once (the laws and scenarios)
    for kind, study in studies.items():
        with meter.stage(kind):
            results[kind] = run_study(study, work / kind, options.execution, shared=shared)

    with meter.stage(TABLES_STAGE):
        data = _report_data(options, out_dir, nominal, physical, flown, results)
        data.memo = memo
    figures_dir = out_dir / "figures"
    figures_dir.mkdir(exist_ok=True)
    workers = options.execution.workers or os.cpu_count() or 1
    # a fresh report draws every figure: those of the sections written so far are drawn in the
    # background while the later sections fly (`plasma_fcs.report.drawing`); a resume may keep
    # them all, and one worker asks for one core
    with EarlyFigures(figures_dir, enabled=not options.execution.resume and workers > 1) as early:
        _write(out_dir, work, options, data, builders, section_stages, meter, early, workers)
    return {
        "claims": json_records(data.claims),
        "milspec": json_records(data.milspec),
        **data.summary,
    }


def _write(out_dir, work, options, data, builders, section_stages, meter, early, workers):
    """Build the sections (the flying ones after starting a drawer for the figures so far),
    then write the figures, the tables and the pages."""
    sections = []
    for build, stage in zip(builders, section_stages):
        if stage in FLYING_SECTIONS:
            early.start(data.figures)
        with meter.stage(stage):
            section = build(data)
        if section is not None:
            sections.append(section)
    cost = meter.table()
    sections.append(cost_section(cost, resumed=options.execution.resume))
    data.add_table(COST_FILE.removesuffix(".csv"), cost)

    figures_dir = out_dir / "figures"
    stamp = _figures_stamp(options, work)
    drawn = {k: figures_dir / f"{k}.png" for k in data.figures}
    # a resume that flew nothing new draws the same figures: those on disk are kept
    kept = (
        options.execution.resume
        and all(path.is_file() for path in drawn.values())
        and _read_text(figures_dir / FIGURES_STAMP) == stamp
    )
    targets = {} if kept else {f"fig:{k}": path for k, path in drawn.items()}
    if not kept:
        targets["fig-stamp"] = figures_dir / FIGURES_STAMP
    targets.update({f"csv:{k}": out_dir / f"{k}.csv" for k in data.tables})
    targets.update({"index.html": out_dir / "index.html", "report.md": out_dir / "report.md"})
    what = "keeping" if kept else "writing"
    _say(
        options,
        f"{what} {len(data.figures)} figures, writing {len(data.tables)} tables and the pages",
    )
    figures = dict(data.figures)  # those left to draw here
    with OutputFiles(targets) as files:
        if not kept:
            for name, path in early.collect().items():  # the same PNG as drawn below
                os.replace(path, files.temporary(f"fig:{name}"))
                del figures[name]
            draw_figures(
                figures, {name: files.temporary(f"fig:{name}") for name in figures}, workers
            )
            files.temporary("fig-stamp").write_text(stamp)
        for name, frame in data.tables.items():
            frame.to_csv(files.temporary(f"csv:{name}"), index=False)
        files.temporary("report.md").write_text(to_markdown(TITLE, sections))
        files.temporary("index.html").write_text(to_html(TITLE, sections))
        files.commit()  # where it was written is the caller's to say (the CLI's result line)
