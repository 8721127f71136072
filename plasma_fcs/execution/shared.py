"""Runs that several studies of one report fly alike, flown once (issue 22: fly nothing twice).

Two studies may describe the same run: the law comparison and the law scenarios both fly the
paper's, the damped and the hold law on the physical dynamics at the nominal case with the
default plasma lag, and the scenarios' paper-law nominal and Monte Carlo runs are the Monte Carlo
study's (run i draws from (seed, i) in both; the Monte Carlo keeps every 10th history row, the
scenarios none, and a run's metrics do not depend on that). `SharedRuns` recognises such runs by their content (the `RunSpec` without
its place in its study: index, label and run number) and hands a later study the earlier one's
tables (`KnownRun`, a spec that returns them instead of flying), renumbered as its own. The same
spec flies to the same numbers wherever and whenever it flies (a run's random numbers come from
its own case, and a worker's reused rig flies as a fresh one), so the tables are those flying it
again would give; tests/test_shared_runs.py checks it on the real engine.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from plasma_fcs.execution.spec import RunSpec

__all__ = ["KnownRun", "SharedRuns"]


def _key(spec: RunSpec) -> str:
    """What a run flies, without where it sits in its study or how much of its history the
    study keeps (a run's metrics do not depend on its history stride)."""
    return repr(dataclasses.replace(spec, index=0, label="", run=0, history_stride=0))


def _tables_kept(spec: RunSpec, flown_stride: int) -> tuple[str, ...] | None:
    """The tables of a run flown with history stride ``flown_stride`` that ``spec`` takes over,
    or None when the flown run did not keep the history ``spec`` asks for."""
    if spec.history_stride == flown_stride:
        return ("metrics", "history", "tracking")
    if spec.history_stride == 0:
        return ("metrics", "tracking")  # a study that keeps no history takes none
    return None


@dataclass(frozen=True)
class KnownRun:
    """A run already flown by another study of the same report: ``execute()`` returns its
    tables with this study's index, label and run number.

    Attributes
    ----------
    index : int
    label : str
    run : int
    spec : RunSpec
        The run as this study describes it.
    tables : dict
        Its tables (``metrics`` one row; ``history``/``tracking`` when kept), plain arrays.
    """

    index: int
    label: str
    run: int
    spec: RunSpec
    tables: dict

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        out = {}
        for name, columns in self.tables.items():
            columns = dict(columns)
            n = len(next(iter(columns.values())))
            columns["index"] = np.full(n, self.index)
            if name == "metrics":
                columns["label"] = np.array([self.label])
                columns["run"] = np.array([self.run])
            out[name] = columns
        return out


def _row_arrays(frame: pd.DataFrame, index: int, columns) -> dict[str, np.ndarray]:
    """The rows of run ``index`` as the runner writes them: one array per column of
    ``columns`` (the campaign's), strings as numpy strings (a chunk holds no objects)."""
    rows = frame[frame["index"] == index]
    out = {}
    for column in columns:
        values = rows[column].to_numpy()
        out[column] = values.astype(str) if values.dtype == object else values.copy()
    return out


class SharedRuns:
    """The runs the report's studies have flown, by content, for the studies flown after them."""

    def __init__(self) -> None:
        self._known: dict[str, tuple[dict, int, dict, int]] = {}
        #: How many runs were handed over instead of flown.
        self.reused = 0

    def substitute(self, specs: list) -> list:
        """``specs`` with every `RunSpec` already flown replaced by its `KnownRun`."""
        out = []
        for spec in specs:
            found = self._known.get(_key(spec)) if isinstance(spec, RunSpec) else None
            kept = None if found is None else _tables_kept(spec, found[3])
            if kept is None:
                out.append(spec)
                continue
            tables, index, columns, _ = found
            # the flown run's rows, taken out only now: a study records thousands of runs and
            # another asks for a few (the report: 3 of the law comparison's 114)
            rows = {
                name: _row_arrays(frame, index, columns[name])
                for name, frame in tables.items()
                if name in kept and "index" in frame.columns and (frame["index"] == index).any()
            }
            out.append(KnownRun(spec.index, spec.label, spec.run, spec, rows))
            self.reused += 1
        return out

    def record(self, specs: list, tables: dict[str, pd.DataFrame]) -> None:
        """Remember the flown runs of a study (its specs and the campaign's assembled tables,
        kept by reference: nothing is copied until another study asks for a run)."""
        # the columns as the campaign returned them (a study's later additions are not its runs')
        columns = {name: tuple(frame.columns) for name, frame in tables.items()}
        for spec in specs:
            if isinstance(spec, RunSpec):
                self._known.setdefault(
                    _key(spec), (tables, spec.index, columns, spec.history_stride)
                )
