"""What a run and a study may cost, checked before anything is allocated or written.

A single run holds its whole history in memory (about `BYTES_PER_STEP` bytes a step, measured
with tracemalloc on a 100 000-step `simulate`: 136 B, rounded up), so a tiny step or a tiny
authority (whose default run length grows as 1 / sqrt(scale)) could ask for tens of GB. A study
adds its run descriptions and assembled tables. The bounds:

* a run: at most `MAX_RUN_STEPS` = 4 000 000 steps (an hour of flight at 1 ms; about 0.64 GB);
* a study: at most `MAX_STUDY_STEPS` = 1e9 steps over all its runs (the closed loop flies about
  160 000 steps a second a core: about an hour on two cores), and at most `MAX_STUDY_BYTES`
  = 4 GiB of estimated memory for its run descriptions and results.

The errors use keyword names (``dt_s``, ``runs``); the CLI turns them into flags.
"""

from __future__ import annotations

import math

from plasma_fcs.errors import InputError

__all__ = [
    "BYTES_PER_STEP",
    "check_study",
    "HISTORY_ROW_BYTES",
    "MAX_RUN_STEPS",
    "MAX_STUDY_BYTES",
    "MAX_STUDY_STEPS",
    "METRICS_ROW_BYTES",
    "run_steps",
    "SPEC_BYTES",
]

MAX_RUN_STEPS = 4_000_000
#: Memory of one step of a run: its history arrays, the DataFrame and the metrics' temporaries.
BYTES_PER_STEP = 160
MAX_STUDY_STEPS = 1_000_000_000
MAX_STUDY_BYTES = 4 * 2**30
#: One run description (RunSpec, Case, Authority): 488 B measured on 20 000 Monte Carlo specs.
SPEC_BYTES = 500
#: One run's metrics row in the assembled table, its chunk copy and its CSV row.
METRICS_ROW_BYTES = 1_000
#: One kept history row (7 float columns) times its copies: chunk, concatenation, DataFrame.
HISTORY_ROW_BYTES = 7 * 8 * 3


def _gib(n_bytes: float) -> str:
    return f"{n_bytes / 2**30:.3g} GiB"


def run_steps(duration_s: float, dt_s: float, *, advice: str | None = None) -> int:
    """The number of steps of a run of ``duration_s`` at ``dt_s``, if within `MAX_RUN_STEPS`.

    Raises
    ------
    InputError
        If the run would take more steps (or an infinite number), naming what to change.

    Examples
    --------
    >>> run_steps(4.0, 0.001)
    4000
    """
    steps = duration_s / dt_s if dt_s > 0 else math.inf
    if not math.isfinite(steps) or steps > MAX_RUN_STEPS:
        cost = (
            f"{steps:.3g} steps ({duration_s:.4g} s at dt_s = {dt_s:g} s, about "
            f"{_gib(steps * BYTES_PER_STEP)} of memory)"
            if math.isfinite(steps)
            else f"an unbounded number of steps ({duration_s:.4g} s at dt_s = {dt_s:g} s)"
        )
        raise InputError(
            f"the run would take {cost}, more than the {MAX_RUN_STEPS:,} steps a "
            f"run may take; raise dt_s" + (" or shorten duration_s" if advice is None else advice)
        )
    return max(1, int(round(steps)))


def check_study(
    total_steps: float, n_runs: int, kept_rows: float, *, advice: str, at_least: bool = False
) -> None:
    """Refuse a study whose steps or estimated memory exceed the bounds.

    Parameters
    ----------
    total_steps : float
        Steps over all runs (an upper bound).
    n_runs : int
        Number of runs.
    kept_rows : float
        History rows kept in the study's output over all runs.
    advice : str
        What to change, in keyword names (e.g. ``"lower runs or raise dt_s"``).
    at_least : bool
        ``total_steps`` is a lower bound (the study's runs end when their search does): the
        message says "at least".
    """
    memory = n_runs * (SPEC_BYTES + METRICS_ROW_BYTES) + kept_rows * HISTORY_ROW_BYTES
    if total_steps > MAX_STUDY_STEPS:
        raise InputError(
            f"the study would fly {n_runs:,} runs and {'at least ' if at_least else ''}"
            f"{total_steps:.3g} steps, more "
            f"than the {MAX_STUDY_STEPS:.0e} a study may take (about an hour on two "
            f"cores); {advice}"
        )
    if memory > MAX_STUDY_BYTES:
        raise InputError(
            f"the study would need about {_gib(memory)} of memory for its {n_runs:,} "
            f"runs and {kept_rows:.3g} kept history rows, more than the "
            f"{_gib(MAX_STUDY_BYTES)} a study may take; {advice}"
        )
