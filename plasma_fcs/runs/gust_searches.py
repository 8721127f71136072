"""Gust runs flown as a search that ends where its answer is decided (issue 22: fly nothing that
is not needed): a campaign worker flies the runs of one `GustSearchSpec` in order and stops after
the first deciding run that fails to hold.

Two searches use it (`plasma_fcs.studies.gusts.GustStudy`):

* the intensity limit of one gust field: its wings-level holds on the W20 grid, weakest first.
  The field's limit is the largest grid W20 up to which every run holds, so it is decided at the
  first failure: the runs above it would change nothing the study reports. Its cheaper form, a
  bisection of the grid (the report's), takes a field that holds at a W20 to hold at every
  weaker one;
* the bank holds of one gust field and target (``hold_search="first_failure"``): the
  intensities weakest first, each flown with the law and with the plasma off. After the first
  intensity at which the law fails to hold, the stronger ones are not flown: that field's gusts
  at a stronger intensity are the same random numbers through the same filters, larger in
  proportion to W20, and a hold that fails at 5 deg of error in the weaker field is counted as
  failing in the stronger one (docs/report-sizes.md: on the full-size runs, every field that
  failed at light failed at moderate and severe too). What this costs is the stronger
  intensities' RMS figures of that field, with the law and without.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from plasma_fcs.errors import InputError
from plasma_fcs.runs.gusts import GustCase, run_tables

__all__ = ["fields_decided", "GustSearchSpec", "SEARCHED_TABLE"]

#: The table of a `GustSearchSpec`'s result holding the runs flown before its last one (the
#: name its chunks have had since the limit search began).
SEARCHED_TABLE = "limit_held"


@dataclass(frozen=True)
class GustSearchSpec:
    """One search, as a campaign worker runs it: ``cases`` in order, up to the first deciding
    case that does not hold, that one included.

    Attributes
    ----------
    index : int
        Position in the study (the campaign's).
    cases : tuple of GustCase
        The runs in the order flown, W20 never decreasing.
    row_indices : tuple of int
        Each run's ``index`` in the study's tables: the position it has in the whole study's
        layout, so that the runs flown are numbered as they would be if every run flew.
    label : str
        The runs' label in the study's tables ("limit", "hold 0", ...).
    history_stride : int
        Keep every n-th history row (0: none).
    deciding : tuple of bool
        Which cases end the search when they fail to hold (empty: every case). The hold search's
        runs with the plasma off decide nothing: they are flown beside the law's at each
        intensity, before it.
    bisect : bool
        Bisect the cases (every one deciding) instead of climbing them: fly the middle one of
        those not yet decided, and count every weaker case as holding when it holds and every
        stronger one as failing when it fails. The limit search's cheaper form, with the
        climb's answer wherever a field that holds at a W20 holds at every weaker one
        (docs/report-sizes.md: so in every field of the full-size runs). The runs flown are
        then in bisection order, not the grid's.

    ``execute()`` returns the campaign's one ``metrics`` row per spec, the search's last run (the
    first deciding failure, or the last case when none failed), and the runs before it in
    `SEARCHED_TABLE` (same columns).
    """

    #: A job of several runs (the campaign's progress counts it as one search).
    is_search = True

    index: int
    cases: tuple[GustCase, ...]
    row_indices: tuple[int, ...]
    label: str = "limit"
    history_stride: int = 0
    deciding: tuple[bool, ...] = ()
    bisect: bool = False

    def __post_init__(self) -> None:
        if not self.cases or len(self.cases) != len(self.row_indices):
            raise InputError("cases and row_indices must be non-empty and of the same length")
        if self.deciding and len(self.deciding) != len(self.cases):
            raise InputError("deciding must be empty or name every case")
        w20 = [case.turbulence.w20_kt for case in self.cases]
        decided = [w for w, d in zip(w20, self._decides()) if d]
        if w20 != sorted(w20) or decided != sorted(set(decided)):
            raise InputError(
                "the cases of a search must be in increasing W20 (one deciding case per W20)"
            )
        if self.bisect and not all(self._decides()):
            raise InputError("a bisection needs every case deciding")

    def _decides(self) -> tuple[bool, ...]:
        return self.deciding or (True,) * len(self.cases)

    def _fly(self, k: int) -> dict:
        return run_tables(self.row_indices[k], self.label, self.cases[k], self.history_stride)

    def _bisected(self) -> list[dict]:
        flown = []
        held, failed = -1, len(self.cases)  # below held every case holds, from failed none
        while failed - held > 1:
            middle = (held + failed) // 2
            flown.append(self._fly(middle))
            if bool(flown[-1]["metrics"]["holds"][0]):
                held = middle
            else:
                failed = middle
        return flown

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        if self.bisect:
            flown = self._bisected()
        else:
            flown = []
            for k, decides in enumerate(self._decides()):
                flown.append(self._fly(k))
                if decides and not bool(flown[-1]["metrics"]["holds"][0]):
                    break  # decided: the rest would change nothing the study reports
        *before, last = flown
        tables = {name: dict(columns) for name, columns in last.items()}
        if before:
            tables[SEARCHED_TABLE] = {
                name: np.concatenate([run["metrics"][name] for run in before])
                for name in last["metrics"]
            }
        histories = [run["history"] for run in flown if "history" in run]
        if histories:
            tables["history"] = {
                name: np.concatenate([h[name] for h in histories]) for name in histories[0]
            }
        return tables


def fields_decided(parts, table) -> list[int]:
    """Per row of a hold table (``table``, `plasma_fcs.studies.gusts.hold_table`, from the hold
    runs ``parts``, pandas DataFrames): the gust fields not flown there whose law hold at the
    same target failed at a weaker intensity, and so count as failing there (0 for the rows
    with the plasma off, which decide nothing)."""
    law = parts[parts["control"] != "none"]
    first_failure = (
        law[~law["holds"].astype(bool)].groupby(["target_deg", "seed"])["w20_kt"].min().to_dict()
    )
    out = []
    for row in table.itertuples(index=False):
        flown = set(
            parts.loc[
                (parts["turbulence"] == row.turbulence)
                & (parts["target_deg"] == row.target_deg)
                & (parts["control"] == row.control),
                "seed",
            ]
        )
        out.append(
            0
            if row.control == "none"
            else sum(
                1
                for (target, seed), w20 in first_failure.items()
                if target == row.target_deg and w20 < row.w20_kt and seed not in flown
            )
        )
    return out
