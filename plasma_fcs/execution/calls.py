"""Independent single computations spread over a campaign's workers (issue 22).

Some of the report's tables are rows computed one after the other, each from its own fresh rig
(the model-choices section's airspeed and AR-10 rows): serial beside the parallel studies.
`map_rows` flies them through `plasma_fcs.execution.campaign.run_campaign` in memory, one
`CallSpec` per row, on the same workers (local processes or Dask), and returns the rows in
order. Each row depends on its argument only, so the numbers are those of the serial loop, bit
for bit, for any worker count.

`map_calls` is the same for a few calls whose results are not rows (a run's whole history): the
report's nominal rolls and held commands, flown in forked local processes instead of one after
the other while the other core idles.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from plasma_fcs import tally
from plasma_fcs.execution.campaign import Execution, end_workers, local_pool, run_campaign

__all__ = ["CallSpec", "map_calls", "map_rows"]


@dataclass(frozen=True)
class CallSpec:
    """One row: ``function(argument)``, a dict of scalars, as a campaign worker computes it.

    ``function`` is a module-level function (it pickles by name); every row of one map gives
    the same keys.
    """

    index: int
    function: Callable
    argument: object
    label: str = "row"

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        row = self.function(self.argument)
        return {
            "metrics": {
                "index": np.array([self.index]),
                **{key: np.array([value]) for key, value in row.items()},
            }
        }


def map_rows(
    function: Callable, arguments: Sequence, execution: Execution, kind: str = "rows"
) -> list[dict]:
    """``[function(a) for a in arguments]`` (dicts of scalars), flown by the workers of
    ``execution`` (in memory: nothing is kept for a resume; the caller keeps the table)."""
    specs = [CallSpec(i, function, argument) for i, argument in enumerate(arguments)]
    if not specs:
        return []
    tables = run_campaign(None, kind, {}, specs, replace(execution, resume=False, force=False))
    return [
        {key: value for key, value in row.items() if key != "index"}
        for row in tables["metrics"].to_dict("records")
    ]


def _counted_call(call: Callable):
    """``call()`` in a worker, with the steps and flights it cost (the parent counts them, as
    the campaign counts its chunks': `plasma_fcs.tally`)."""
    before = tally.snapshot()
    result = call()
    return result, tally.since(before)


def map_calls(calls: Sequence[Callable], execution: Execution) -> list:
    """``[call() for call in calls]``, spread over up to ``execution.workers`` forked local
    processes (None: one per core) where the platform forks and there is more than one call;
    else here, one after the other.

    Each call is a picklable callable of no argument (a `functools.partial` of a module-level
    function) whose result pickles; each must depend on nothing but its own arguments (a run on
    its own fresh rig), so that the results are those of the serial loop, bit for bit. The
    steps and flights the workers count are added to this process's tally. A dead worker ends
    the map with `concurrent.futures.process.BrokenProcessPool`, not a hang.
    """
    calls = list(calls)
    workers = min(execution.workers or os.cpu_count() or 1, len(calls))
    if workers <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        return [call() for call in calls]
    executor = local_pool(workers)
    try:
        done = list(executor.map(_counted_call, calls))
    except BaseException:
        end_workers(executor)  # an error or an interrupt: the campaign's way
        raise
    executor.shutdown(wait=True)
    results = []
    for result, (steps, runs) in done:  # flown in a worker: counted here
        tally.add(steps, runs)
        results.append(result)
    return results
