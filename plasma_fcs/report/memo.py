"""The report's single runs and flown sections, each flown once and kept (issue 22).

The report flies a few single cases beside its studies: the nominal rolls of both dynamics, the
laws' R4 pairs (whose paper-law nominal is the report's nominal again), and the free-flight
section's trims, modes and held rolls. `RunMemo` keeps each under the report's working folder,
keyed by its content (``repr`` of the frozen `Case`, or a section's own parameters, with the
package version and a digest of the packaged aircraft's JSBSim files), so that

* a case asked twice in one report is flown once (identical spec, identical result: the same
  numbers either way);
* ``report --resume`` reads every one of them back instead of flying it again.

A kept run is its history's columns and the scalar results, in one ``.npz`` (no pickle) whose
stamp is the key; a file that is unreadable or stamped otherwise is flown again.
"""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.grading.metrics import step_metrics
from plasma_fcs.outputs import replace_atomically
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import RunResult, simulate

__all__ = ["MEMO_FOLDER", "RunMemo", "frames_from_json", "frames_to_json"]

#: Where the kept runs live, under the report's working folder (``OUT/studies/``).
MEMO_FOLDER = "single_runs"
#: The scalar results of a `RunResult` kept beside its history (the rest is the case's, or
#: computed again from the history: its step metrics).
_SCALARS = (
    "authority_rad_s2",
    "nominal_moment_Nm",
    "minimum_time_s",
    "roll_time_constant_s",
    "increment_scale",
    "minimum_time_linear_s",
)


def _models_digest() -> str:
    """A digest of the packaged aircraft's JSBSim files: a kept run was flown on these models
    (a regenerated model without a new version is then seen, unlike by the version alone)."""
    from plasma_fcs.vehicles.resources import jsbsim_root

    digest = hashlib.sha256()
    folder = jsbsim_root() / "aircraft"
    for path in sorted(p for p in folder.rglob("*") if p.is_file() and not p.is_symlink()):
        digest.update(str(path.relative_to(folder)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def _stamp(what: str, models: str) -> str:
    from plasma_fcs.version import VERSION

    return repr((VERSION, models, what))


def _name(stamp: str, prefix: str) -> str:
    return f"{prefix}-{hashlib.sha256(stamp.encode()).hexdigest()[:20]}"


class RunMemo:
    """Single runs flown once per report and kept for ``--resume``.

    Parameters
    ----------
    folder : Path or None
        Where the runs are kept (created on first use); None keeps them in memory only.
    resume : bool
        Read the runs kept in ``folder`` back (a fresh report flies everything again).
    """

    def __init__(self, folder: Path | None, resume: bool) -> None:
        self.folder = None if folder is None else Path(folder)
        self.resume = bool(resume)
        self._runs: dict[str, RunResult] = {}
        self._parts: dict[str, dict] = {}
        #: How many asks were answered without flying (for tests and the cost's reading).
        self.reused = 0
        self._models: str | None = None

    def _stamp(self, what: str) -> str:
        if self._models is None:
            self._models = _models_digest()
        return _stamp(what, self._models)

    # --- single rig runs ------------------------------------------------------------------
    def simulate(self, case: Case) -> RunResult:
        """`plasma_fcs.runs.simulate.simulate` of ``case``, flown at most once per report."""
        result = self.known(case)
        if result is None:
            result = simulate(case)
            self.keep(case, result)
        return result

    def known(self, case: Case) -> RunResult | None:
        """``case``'s run if this report has it (flown already, or kept in the folder on a
        resume: counted in `reused`); None if it is still to be flown (then `keep` it)."""
        stamp = self._stamp(repr(case))
        result = self._runs.get(stamp)
        if result is None:
            result = self._read_run(stamp, case)
            if result is None:
                return None
            self._runs[stamp] = result
        self.reused += 1
        return result

    def keep(self, case: Case, result: RunResult) -> None:
        """Keep ``result``, `plasma_fcs.runs.simulate.simulate` of ``case`` flown elsewhere (a
        worker process), as `simulate` keeps the runs it flies."""
        stamp = self._stamp(repr(case))
        self._write_run(stamp, result)
        self._runs[stamp] = result

    def _path(self, stamp: str, prefix: str, suffix: str) -> Path | None:
        if self.folder is None:
            return None
        return self.folder / (_name(stamp, prefix) + suffix)

    def _read_run(self, stamp: str, case: Case) -> RunResult | None:
        path = self._path(stamp, "run", ".npz")
        if not self.resume or path is None or not path.exists():
            return None
        try:
            with np.load(path, allow_pickle=False) as data:
                if str(data["stamp"]) != stamp:
                    return None
                history = pd.DataFrame(
                    {name[2:]: data[name] for name in data.files if name.startswith("h|")}
                )
                scalars = {name: float(data[f"s|{name}"]) for name in _SCALARS}
        except (OSError, ValueError, KeyError):
            return None  # unreadable or stale: fly it again
        return RunResult(case=case, history=history, metrics=step_metrics(history), **scalars)

    def _write_run(self, stamp: str, result: RunResult) -> None:
        path = self._path(stamp, "run", ".npz")
        if path is None:
            return
        buffer = io.BytesIO()
        np.savez(
            buffer,
            stamp=np.array(stamp),
            **{f"h|{column}": result.history[column].to_numpy() for column in result.history},
            **{f"s|{name}": np.array(float(getattr(result, name))) for name in _SCALARS},
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        replace_atomically(path, buffer.getvalue())

    # --- a flown section's results --------------------------------------------------------
    def part(self, name: str, parameters, fly) -> dict:
        """``fly()`` (a dict of DataFrames and JSON-able values), flown once per report and,
        with ``resume``, read back from the folder when ``parameters`` are the same."""
        stamp = self._stamp(repr((name, parameters)))
        if stamp in self._parts:
            self.reused += 1
            return self._parts[stamp]
        path = self._path(stamp, name, ".json")
        values = None
        if self.resume and path is not None and path.exists():
            try:
                kept = json.loads(path.read_text())
                if kept.get("stamp") == stamp:
                    values = frames_from_json(kept["values"])
                    self.reused += 1
            except (OSError, ValueError, KeyError, TypeError):
                values = None  # unreadable or stale: fly it again
        if values is None:
            values = fly()
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
                text = json.dumps({"stamp": stamp, "values": frames_to_json(values)})
                replace_atomically(path, text + "\n")
        self._parts[stamp] = values
        return values


def frames_to_json(values: dict) -> dict:
    """A dict of DataFrames and JSON-able values as JSON-able values: each frame as its columns,
    their dtypes and their values (floats as ``repr`` writes them: they read back exactly).

    >>> frame = pd.DataFrame({"a": [0.1, float("nan")], "b": ["x", 1.5], "c": [True, False]})
    >>> back = frames_from_json(json.loads(json.dumps(frames_to_json({"f": frame, "n": 3}))))
    >>> back["n"], back["f"].equals(frame), list(back["f"].dtypes.astype(str))
    (3, True, ['float64', 'object', 'bool'])
    """
    out = {}
    for key, value in values.items():
        if isinstance(value, pd.DataFrame):
            out[key] = {
                "__frame__": True,
                "columns": [str(c) for c in value.columns],
                "dtypes": [str(t) for t in value.dtypes],
                "data": {str(c): [_plain(v) for v in value[c].tolist()] for c in value.columns},
            }
        else:
            out[key] = value
    return out


def _plain(value):
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    return value


def frames_from_json(values: dict) -> dict:
    """The inverse of `frames_to_json`."""
    out = {}
    for key, value in values.items():
        if isinstance(value, dict) and value.get("__frame__"):
            frame = pd.DataFrame(
                {
                    c: pd.Series(value["data"][c], dtype=t)
                    for c, t in zip(value["columns"], value["dtypes"])
                }
            )
            out[key] = frame[value["columns"]]
        else:
            out[key] = value
    return out
