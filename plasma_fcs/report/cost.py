"""What the report cost, stage by stage, and the report's progress as a whole (issue 22).

`CostMeter` measures each stage of `plasma_fcs.report.build`: CPU seconds (this process and its
finished worker processes, which the campaign joins at the end of each study), wall seconds,
flights flown and JSBSim steps (`plasma_fcs.tally`, the workers' included). Before each stage it
prints ``report: stage k/N NAME`` with the time so far and an estimate of the time left, on
stderr like the studies' own progress. The estimate scales the expected shares of the stages
left (the last report's ``cost.csv`` in the same folder, else `TYPICAL_SHARES`) by the pace of
the stages done.

The table ends the report ("What this report cost") and is written as ``cost.csv``;
``benchmarks/report.py`` prints it with the CPU seconds per million steps of bare JSBSim stepping
beside it, so the overhead outside JSBSim shows.
"""

from __future__ import annotations

import contextlib
import resource
import sys
import time
from pathlib import Path

import pandas as pd

from plasma_fcs import tally
from plasma_fcs.report.render import Section

__all__ = ["COST_FILE", "CostMeter", "cost_section", "TYPICAL_SHARES"]

COST_FILE = "cost.csv"
#: Expected share of the report's wall time per stage, when no earlier ``cost.csv`` says better:
#: the default report as benchmarks/report.py measured it after round 6 of issue 22 (2026-12-25,
#: the stages' wall seconds over their sum, 29.1 s; docs/report-sizes.md); a stage not named here
#: counts as 1 %.
TYPICAL_SHARES = {
    "nominal and held commands": 0.023,
    "montecarlo": 0.033,
    "sweep": 0.185,
    "disturbance": 0.004,
    "series": 0.005,
    "laws": 0.285,
    "scenarios": 0.072,
    "MIL-F-8785C criteria and tables": 0.018,
    "other sections and figures": 0.008,
    "model_choices": 0.044,
    "envelope": 0.076,
    "free_flight": 0.019,
    "free_flight_gusts": 0.228,
}


def _cpu_s() -> float:
    """CPU seconds of this process and of its children that have ended (the campaign's workers
    end with their study)."""
    own = time.process_time()
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own + children.ru_utime + children.ru_stime


class CostMeter:
    """Measures the report's stages and prints its progress.

    Parameters
    ----------
    stages : list of str
        Every stage's name, in order (for ``k/N`` and the estimate).
    enabled : bool
        Print the progress lines (stderr).
    previous : path or None
        An earlier ``cost.csv`` whose wall times give the expected shares.
    stream : file-like or None

    Examples
    --------
    >>> import io
    >>> out = io.StringIO()
    >>> meter = CostMeter(["a", "b"], stream=out)
    >>> with meter.stage("a"):
    ...     pass
    >>> with meter.stage("b"):
    ...     pass
    >>> list(meter.table()["stage"])
    ['a', 'b', 'total']
    >>> out.getvalue().splitlines()[0]
    'report: stage 1/2 a'
    """

    def __init__(
        self,
        stages: list[str],
        *,
        enabled: bool = True,
        previous: Path | None = None,
        stream=None,
    ) -> None:
        self.stages = list(stages)
        self.enabled = enabled
        self.stream = sys.stderr if stream is None else stream
        self.rows: list[dict] = []
        self._start = time.perf_counter()
        self._cpu0 = _cpu_s()
        self._tally0 = tally.snapshot()
        shares = dict(TYPICAL_SHARES)
        if previous is not None and Path(previous).is_file():
            try:
                old = pd.read_csv(previous)
                measured = dict(zip(old["stage"], old["wall_s"]))
                measured.pop("total", None)
                if sum(measured.values()) > 0:
                    shares = measured
            except (OSError, ValueError, KeyError, pd.errors.ParserError):
                pass  # an unreadable earlier table: the typical shares
        self._expected = [max(float(shares.get(name, 0.01)), 1e-6) for name in self.stages]

    def _eta(self, k: int) -> str:
        elapsed = time.perf_counter() - self._start
        done = sum(self._expected[:k])
        if k == 0 or done <= 0.0 or elapsed < 1.0:
            return ""
        left = elapsed * sum(self._expected[k:]) / done
        return f", about {left:.0f} s left"

    @contextlib.contextmanager
    def stage(self, name: str):
        """Measure one stage (its name one of ``stages``; an unknown one is appended). A stage
        entered again adds to its row (the sections that fly nothing share one) and prints no
        second progress line."""
        if name not in self.stages:
            self.stages.append(name)
            self._expected.append(0.01)
        k = self.stages.index(name)
        again = any(row["stage"] == name for row in self.rows)
        if self.enabled and not again:
            elapsed = time.perf_counter() - self._start
            so_far = f" ({elapsed:.0f} s so far{self._eta(k)})" if k else ""
            print(
                f"report: stage {k + 1}/{len(self.stages)} {name}{so_far}",
                file=self.stream,
                flush=True,
            )
        cpu, wall, counted = _cpu_s(), time.perf_counter(), tally.snapshot()
        try:
            yield
        finally:
            steps, runs = tally.since(counted)
            cost = {
                "cpu_s": _cpu_s() - cpu,
                "wall_s": time.perf_counter() - wall,
                "runs_flown": runs,
                "steps": steps,
            }
            row = next((row for row in self.rows if row["stage"] == name), None)
            if row is None:
                self.rows.append({"stage": name, **cost})
            else:
                for key, value in cost.items():
                    row[key] += value

    def table(self) -> pd.DataFrame:
        """One row per stage and a total: CPU s, wall s, flights flown, JSBSim steps, and CPU
        microseconds per step (NaN where nothing was stepped)."""
        steps, runs = tally.since(self._tally0)
        rows = [
            *self.rows,
            {
                "stage": "total",
                "cpu_s": _cpu_s() - self._cpu0,
                "wall_s": time.perf_counter() - self._start,
                "runs_flown": runs,
                "steps": steps,
            },
        ]
        frame = pd.DataFrame(rows, columns=["stage", "cpu_s", "wall_s", "runs_flown", "steps"])
        per_step = frame["cpu_s"] * 1e6 / frame["steps"].where(frame["steps"] > 0)
        return frame.assign(cpu_us_per_step=per_step)


def cost_section(table: pd.DataFrame, resumed: bool) -> Section:
    """The report's last section: what it cost, from `CostMeter.table`."""
    total = table[table["stage"] == "total"].iloc[0]
    shown = table.round({"cpu_s": 2, "wall_s": 2, "cpu_us_per_step": 1})
    return (
        Section("What this report cost")
        .p(
            f"This report took {total['wall_s']:.1f} s wall and {total['cpu_s']:.1f} CPU-s "
            f"(this process and its worker processes), {int(total['runs_flown'])} flights and "
            f"{int(total['steps']):,} JSBSim steps"
            + (" (a resume: what was flown before is read back, not flown)" if resumed else "")
            + ". Per stage (CPU microseconds per step: the whole stage's CPU time over its steps, "
            "JSBSim's own stepping included; benchmarks/report.py compares it with bare "
            "stepping); the table is also cost.csv. The page itself is written after the table "
            "is made, so its time is not in it."
        )
        .table(shown)
    )
