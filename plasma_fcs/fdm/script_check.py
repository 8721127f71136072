"""A JSBSim script's bounds before it runs, and its output files' completeness after.

JSBSim's own output writer ignores write errors: on a full disk or under a file-size limit
(``ulimit -f``) a script "succeeds" with a CSV cut mid-line. `check_output` reads the end of each
written file and compares its last record with the run's end time; `script_plan` reads the
script's ``<run>`` and ``<output>`` elements so that a step count beyond `budget.MAX_RUN_STEPS`
(a negative dt or an end time of 1e9 s would run forever) is refused before JSBSim starts, and
the output names are known (and reserved) before the run.
"""

from __future__ import annotations

import math
import os
import resource
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.budget import MAX_RUN_STEPS
from plasma_fcs.errors import EnvironmentFailure, InputError

__all__ = ["check_output", "script_plan", "ScriptPlan"]

#: Bytes read from the end of an output file to find its last record.
_TAIL_BYTES = 4096
#: A record's time may lag the end time by one output interval and one step, plus rounding.
_TIME_SLACK = 1e-9


@dataclass(frozen=True)
class ScriptPlan:
    """What a script will do: its time span and step, and its CSV outputs with their rates."""

    start_s: float
    end_s: float
    dt_s: float
    outputs: tuple[tuple[str, float], ...]  # (file name, rate in Hz)

    @property
    def steps(self) -> float:
        return (self.end_s - self.start_s) / self.dt_s


def script_plan(script: Path) -> ScriptPlan:
    """Read and bound a ``<runscript>``; raise `InputError` if it would not end in time.

    Examples
    --------
    >>> from plasma_fcs.vehicles.resources import script_file
    >>> script_plan(script_file("roll_10deg")).steps
    4000.0
    """
    try:
        root = ElementTree.parse(script).getroot()
    except (OSError, ElementTree.ParseError) as exc:
        raise InputError(f"cannot read the script {str(script)!r} ({exc})") from None
    run = root.find("run")
    if run is None:
        raise InputError(f"the script {str(script)!r} has no <run> element")
    try:
        start, end, dt = (
            float(run.get(key, default))
            for key, default in (("start", "0"), ("end", "nan"), ("dt", "nan"))
        )
    except ValueError:
        raise InputError(f"the script {str(script)!r} has a non-numeric start, end or dt") from None
    if not (math.isfinite(start) and math.isfinite(end) and math.isfinite(dt)) or dt <= 0:
        raise InputError(
            f"the script {str(script)!r} needs a finite start and end and a dt > 0, "
            f"got start={start:g}, end={end:g}, dt={dt:g}"
        )
    outputs = []
    for element in root.iter("output"):
        name = element.get("name")
        if name and element.get("type", "CSV").upper() == "CSV":
            outputs.append((name, float(element.get("rate", "1"))))
    plan = ScriptPlan(start, end, dt, tuple(outputs))
    if plan.steps > MAX_RUN_STEPS:
        raise InputError(
            f"the script {str(script)!r} would take {plan.steps:.3g} steps "
            f"({end - start:g} s at dt = {dt:g} s), more than the "
            f"{MAX_RUN_STEPS:,} a run may take"
        )
    return plan


def check_output(path: Path, end_time_s: float, rate_hz: float, dt_s: float) -> None:
    """Raise `EnvironmentFailure` unless ``path`` is a whole CSV that reaches ``end_time_s``.

    Whole: it ends with a newline, and the first field (JSBSim's Time) of its last record lies
    within one output interval and one step of the run's end.
    """
    size = path.stat().st_size
    with open(path, "rb") as handle:
        handle.seek(max(0, size - _TAIL_BYTES))
        tail = handle.read()
    complete = tail.endswith(b"\n")
    last_time = math.nan
    if complete:
        record = tail.rstrip(b"\n").rsplit(b"\n", 1)[-1]
        try:
            last_time = float(record.split(b",", 1)[0])
        except ValueError:
            last_time = math.nan
    interval = 1.0 / rate_hz if rate_hz > 0 else 0.0
    if complete and last_time >= end_time_s - interval - dt_s - _TIME_SLACK:
        return
    raise EnvironmentFailure(
        f"JSBSim could not write all of {path.name!r}: it stops after "
        f"{size:,} bytes, {_where(last_time)} of a run to t = "
        f"{end_time_s:g} s ({_cause(path, size)}); nothing was written"
    )


def _where(last_time: float) -> str:
    return "mid-record" if math.isnan(last_time) else f"at t = {last_time:g} s"


def _cause(path: Path, size: int) -> str:
    """The likely reason a file stopped growing: the file-size limit, else a full disk."""
    limit, _ = resource.getrlimit(resource.RLIMIT_FSIZE)
    if limit != resource.RLIM_INFINITY and size >= limit:
        return f"File too large: the file-size limit (ulimit -f) is {limit:,} bytes"
    try:
        free = os.statvfs(path.parent)
        if free.f_bavail * free.f_frsize < _TAIL_BYTES * 16:
            return "No space left on device"
    except OSError:
        pass
    return "a write failed"
