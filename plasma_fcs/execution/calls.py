"""Independent single computations spread over a campaign's workers (issue 22).

Some of the report's tables are rows computed one after the other, each from its own fresh rig
(the model-choices section's airspeed and AR-10 rows): serial beside the parallel studies.
`map_rows` flies them through `plasma_fcs.execution.campaign.run_campaign` in memory, one
`CallSpec` per row, on the same workers (local processes or Dask), and returns the rows in
order. Each row depends on its argument only, so the numbers are those of the serial loop, bit
for bit, for any worker count.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from plasma_fcs.execution.campaign import Execution, run_campaign

__all__ = ["CallSpec", "map_rows"]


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
