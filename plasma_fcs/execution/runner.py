"""One study run, as a worker executes it: a spec in, a record of plain arrays out.

Workers keep one rig per (alpha, airspeed, dt) for their whole life: loading the model costs far
more than a run, and a reused rig flies exactly as a fresh one (each run resets it to t = 0 and
sets its own authority; tests/test_rig.py checks the equality bit for bit).
"""

from __future__ import annotations

import math
import os
import threading
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from plasma_fcs import tally
from plasma_fcs.execution.spec import T63_STOP_FRACTION, RunSpec
from plasma_fcs.fdm.history import history_columns
from plasma_fcs.grading.metrics import StepMetrics, after_arrival, step_metrics_arrays
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import tracking
from plasma_fcs.runs.simulate import fly_trace, hold_trace, rig_for
from plasma_fcs.vehicles.builtin import choose

__all__ = [
    "execute",
    "execute_chunk",
    "HISTORY_COLUMNS",
    "METRIC_COLUMNS",
    "PlantMinimumTimeSpec",
    "take_tally",
    "TALLY_TABLE",
]

#: History columns kept in study outputs (alpha_deg is in the run's metrics row).
HISTORY_COLUMNS = ("time_s", "phi_deg", "p_deg_s", "target_deg", "u", "roll_moment_Nm")
METRIC_COLUMNS = tuple(StepMetrics.__dataclass_fields__)
#: The table of a chunk's result that says what it cost (never saved with the chunk).
TALLY_TABLE = "_tally"


def _rig(
    alpha_deg: float,
    airspeed_m_s: float,
    dt_s: float,
    dynamics: str,
    roll_axis: str,
    lag_s: float,
    plasma_scaling: str = "cmu",
    aircraft=None,
):
    # One cache per thread: a Dask worker may run several tasks at once in threads, and a JSBSim
    # FDM (and its logger) must not be shared between them.
    # A free-flight vehicle is trimmed afresh for every run, never reused: a reused one flies the
    # next run from the state the last left (its nominal moment and roll time constant are read
    # from the model, its initial condition keeps 1e-15 of the last run), not as a fresh one.
    cached = _thread_rig if choose(aircraft).kind == "rig" else _thread_rig.__wrapped__
    return cached(
        threading.get_ident(),
        alpha_deg,
        airspeed_m_s,
        dt_s,
        dynamics,
        roll_axis,
        lag_s,
        plasma_scaling,
        aircraft,
    )


@lru_cache(maxsize=16)
def _thread_rig(
    thread: int,
    alpha_deg: float,
    airspeed_m_s: float,
    dt_s: float,
    dynamics: str,
    roll_axis: str,
    lag_s: float,
    plasma_scaling: str,
    aircraft,
):
    return rig_for(
        Case(
            alpha_deg=alpha_deg,
            airspeed_m_s=airspeed_m_s,
            dt_s=dt_s,
            dynamics=dynamics,
            roll_axis=roll_axis,
            plasma_lag_s=lag_s,
            plasma_scaling=plasma_scaling,
            aircraft=aircraft,
        )
    )


def execute(spec: RunSpec) -> dict[str, dict[str, np.ndarray]]:
    """Fly one spec; return tables of plain arrays: ``metrics`` (one row), ``history``, ``tracking``.

    Plain arrays, not DataFrames: a worker's per-run cost beside the flight itself is kept to a
    few per cent (benchmarks/scaling.py).
    """
    case = spec.case
    rig = _rig(
        case.alpha_deg,
        case.airspeed_m_s,
        case.dt_s,
        case.dynamics,
        case.roll_axis,
        case.lag_s,
        case.plasma_scaling,
        case.aircraft,  # the vehicle's name (or the Vehicle itself): the cache's key
    )
    if spec.hold_command is not None:
        trace = hold_trace(rig, case, spec.hold_command, case.duration_s)
    else:
        until = T63_STOP_FRACTION if spec.until_t63 and spec.series is None else None
        trace = fly_trace(rig, case, spec.series, until)
    columns = history_columns(trace)
    row = {
        "index": spec.index,
        "label": spec.label,
        "run": spec.run,
        "alpha_deg": case.alpha_deg,
        "target_deg": float(columns["target_deg"][0]),
        "law": case.law,
        "dynamics": case.dynamics,
        "plasma_lag_s": case.lag_s,
        "airspeed_m_s": case.airspeed_m_s,
        "plasma_scaling": case.plasma_scaling,
        # a description or a JSBSim aircraft has no reading: "" (a string column, no pickle)
        "wing": case.wing or "",
        "authority_scale": case.authority.scale,
        "sine_amplitude": case.authority.sine_amplitude,
        "sine_freq_hz": case.authority.sine_freq_hz,
    }
    if spec.series is None and spec.hold_command is None:
        # the vehicle's own plasma power (a description's or a retrofit's), not the paper's
        vehicle = case.vehicle
        metrics = step_metrics_arrays(
            columns["time_s"],
            columns["phi_deg"],
            row["target_deg"],
            columns["u"],
            vehicle.plasma_power_W,
            vehicle.plasma_power_right_W,
        )
        if spec.until_t63:  # the run ended at the crossing: t63 only
            row.update({name: np.nan for name in METRIC_COLUMNS}, t63_s=metrics.t63_s)
            rate, error = np.nan, np.nan
        else:
            row.update(asdict(metrics))
            rate, error = after_arrival(
                columns["time_s"],
                columns["phi_deg"],
                row["target_deg"],
                columns["u"],
                metrics.arrival_time_s,
            )
    else:
        row.update({name: np.nan for name in METRIC_COLUMNS})
        rate, error = np.nan, np.nan
    row.update(switch_rate_after_arrival_hz=rate, error_after_arrival_deg=error)
    if spec.evaluate is not None:
        row.update(spec.evaluate(rig, spec, columns))
    tables = {"metrics": {k: np.array([v]) for k, v in row.items()}}
    if spec.history_stride > 0:
        kept = {c: columns[c][:: spec.history_stride] for c in HISTORY_COLUMNS}
        tables["history"] = {"index": np.full(len(kept["time_s"]), spec.index), **kept}
    if spec.series is not None:
        table = tracking(pd.DataFrame(columns), spec.series, rig.nominal_authority_rad_s2)
        tables["tracking"] = {
            "index": np.full(len(table), spec.index),
            **{c: table[c].to_numpy() for c in table.columns},
        }
    return tables


@dataclass(frozen=True)
class PlantMinimumTimeSpec:
    """The plant's minimum times of one angle of attack (`plasma_fcs.runs.plant_minimum_time`),
    as a campaign worker computes them: one rig of the configuration flies the spec's targets in
    order. The law comparison gives each spec one target (one spec per (alpha, target), the
    longest first, so that they share out over the workers; issue 22), so each target flies on
    a fresh rig (tests/test_plant_minimum_time.py).

    ``execute()`` returns one ``metrics`` row per spec (its index and alpha) and one row per
    target in the ``plant`` table: alpha_deg, target_deg, time_s, switch_time_s, linear_time_s.
    """

    index: int
    alpha_deg: float
    targets_deg: tuple[float, ...]
    airspeed_m_s: float
    dt_s: float
    plasma_scaling: str = "cmu"
    wing: str | None = None
    label: str = "plant minimum time"

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        from plasma_fcs.fdm.rig import Rig
        from plasma_fcs.runs.plant_minimum_time import plant_minimum_time

        rig = Rig(
            alpha_deg=self.alpha_deg,
            airspeed_m_s=self.airspeed_m_s,
            dt_s=self.dt_s,
            dynamics="physical",
            plasma_scaling=self.plasma_scaling,
            wing=self.wing,
        )
        found = [
            plant_minimum_time(
                math.radians(target), alpha_deg=self.alpha_deg, dynamics="physical", rig=rig
            )
            for target in self.targets_deg
        ]
        n = len(self.targets_deg)
        return {
            "metrics": {"index": np.array([self.index]), "alpha_deg": np.array([self.alpha_deg])},
            "plant": {
                "alpha_deg": np.full(n, self.alpha_deg),
                "target_deg": np.array(self.targets_deg, dtype=float),
                "time_s": np.array([p.time_s for p in found], dtype=float),
                "switch_time_s": np.array([p.switch_time_s for p in found], dtype=float),
                "linear_time_s": np.array([p.linear_time_s for p in found], dtype=float),
            },
        }


def execute_chunk(specs: list[RunSpec]) -> dict[str, dict[str, np.ndarray]]:
    """Fly a chunk of specs in order; concatenate their tables.

    The result also carries `TALLY_TABLE`: the steps and flights the chunk cost and the process
    that flew it, which the campaign takes out before the chunk is saved (`plasma_fcs.tally`).
    """
    before = tally.snapshot()
    merged: dict[str, dict[str, list[np.ndarray]]] = {}
    for spec in specs:
        # a spec that knows how to fly itself (plasma_fcs.runs.gusts.GustSpec) does; a RunSpec is a rig run
        own = getattr(spec, "execute", None)
        for table, columns in (own() if own is not None else execute(spec)).items():
            target = merged.setdefault(table, {})
            for name, values in columns.items():
                target.setdefault(name, []).append(values)
    tables = {
        table: {name: np.concatenate(parts) for name, parts in columns.items()}
        for table, columns in merged.items()
    }
    steps, runs = tally.since(before)
    tables[TALLY_TABLE] = {
        "steps": np.array([steps]),
        "runs": np.array([runs]),
        "pid": np.array([os.getpid()]),
    }
    return tables


def take_tally(tables: dict) -> None:
    """Remove a chunk's `TALLY_TABLE` and count it in this process when another process flew it
    (a chunk flown here is counted already)."""
    record = tables.pop(TALLY_TABLE, None)
    if record is not None and int(record["pid"][0]) != os.getpid():
        tally.add(int(record["steps"][0]), int(record["runs"][0]))
