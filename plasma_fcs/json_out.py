"""JSON output that never fails on a non-finite number.

JSON has no NaN or infinity. `dumps` writes each as null and, beside it in the same object, says
why under ``"not_finite"`` (``{"t63_s": "inf"}``): a reader can tell "not reached" from a
number that overflowed, and the command does not crash after the work is done.
"""

from __future__ import annotations

import json
import math

__all__ = ["dumps", "finite", "NOT_FINITE"]

NOT_FINITE = "not_finite"


def finite(value):
    """``value`` with every non-finite float replaced by None, and the reasons recorded.

    Examples
    --------
    >>> finite({"a": float("inf"), "b": 1.0})
    {'a': None, 'b': 1.0, 'not_finite': {'a': 'inf'}}
    """
    if isinstance(value, dict):
        out, reasons = {}, {}
        for key, item in value.items():
            if isinstance(item, float) and not math.isfinite(item):
                out[key] = None
                reasons[key] = "nan" if math.isnan(item) else ("inf" if item > 0 else "-inf")
            else:
                out[key] = finite(item)
        if reasons:
            out[NOT_FINITE] = reasons
        return out
    if isinstance(value, (list, tuple)):
        return [None if isinstance(v, float) and not math.isfinite(v) else finite(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):  # numpy scalars
        try:
            return (
                finite({"_": value.item()})["_"]
                if isinstance(value.item(), float)
                else value.item()
            )
        except (TypeError, ValueError):
            return value
    return value


def dumps(value, **kwargs) -> str:
    """`json.dumps` of `finite` (``value``); never raises on NaN or infinity."""
    return json.dumps(finite(value), allow_nan=False, **kwargs)
