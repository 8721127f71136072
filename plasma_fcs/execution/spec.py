"""What one run of a study flies (`RunSpec`): a light module (no pandas, no JSBSim), so that the
studies' definitions, and the CLI that reads their defaults, load without the engine."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import CommandSeries

__all__ = ["NOMINAL_RUN", "T63_STOP_FRACTION", "RunSpec"]

#: The ``run`` number of a study's nominal run: the random runs count from 0 (run i draws from
#: (seed, i)), so the nominal one needs a number of its own.
NOMINAL_RUN = -1
#: Where a run that needs only t63 ends: the first row at or beyond this fraction of the target,
#: past T63_FRACTION (0.632) so that the crossing and the row before it, all t63 is computed
#: from, are flown whatever the round-off.
T63_STOP_FRACTION = 0.7


@dataclass(frozen=True)
class RunSpec:
    """What one run of a study flies.

    Attributes
    ----------
    index : int
        Position in the study; results are assembled in this order.
    case : Case
        Angle of attack, target, step, duration and the run's true authority.
    label : str
        Which part of the study the run belongs to (e.g. "nominal", "mc", "1 Hz").
    run : int
        The run's number within its part (e.g. the Monte Carlo run number); `NOMINAL_RUN` (-1)
        for a nominal run.
    series : CommandSeries or None
        A command series to fly instead of the case's single target.
    history_stride : int
        Keep every n-th history row in the study output; 0 keeps none. Metrics are always
        computed from the full-rate history.
    hold_command : float or None
        Fly this constant plasma command open loop for the case's ``duration_s`` instead of the
        law (the held-command response the MIL-F-8785C roll criteria are defined on).
    until_t63 : bool
        The study needs only t63 (the sweep): the run ends once the bank angle is
        `T63_STOP_FRACTION` of the way to the target, and every step metric but t63 is NaN
        (t63 is the whole run's, bit for bit: tests/test_early_stop.py).
    evaluate : callable or None
        ``evaluate(rig, spec, columns) -> dict`` of extra scalar metric columns, computed in the
        worker from the full-rate history columns (and, for sizing, further flights of the same
        rig). A module-level function or a `functools.partial` of one, so that it pickles. Every
        spec of a study must give the same keys.
    """

    index: int
    case: Case
    label: str = ""
    run: int = 0
    series: CommandSeries | None = None
    history_stride: int = 1
    hold_command: float | None = None
    evaluate: Callable | None = None
    until_t63: bool = False
