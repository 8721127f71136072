"""Monte Carlo scaling and the cost of the study machinery, measured in one run.

Prints, each on a line of its own:

* ``speedup(2 workers / 1 worker) = X.XX`` - wall time of the same Monte Carlo with one worker
  (in-process) over two worker processes (target >= 1.8 on 2 cores);
* ``study_overhead = X.X %`` - per-run wall time of the one-worker Monte Carlo (specs, history
  DataFrame, metrics, chunk files, assembly) over bare closed-loop runs of the same case on a
  reused rig (target <= 10 %).

Each measurement is repeated and the best time kept (shared, noisy machines)::

    python benchmarks/scaling.py [--runs N] [--repeats R]

``--gusts N`` (issue 13) instead times a gust study through the same campaign machinery: N seeds
(default 100) of a 60 s wings-level hold (after the 10 s lead-in) in MIL-F-8785C light turbulence
at 1 kHz with the compensated law, on 2 workers, and prints
``gust_study(N seeds x 60 s at 1 kHz, 2 workers) = T s`` and the time scaled to 100 seeds
(target < 300 s on 2 cores)::

    python benchmarks/scaling.py --gusts 100
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import numpy as np

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.laws.bang_bang import paper_law
from plasma_fcs.studies.definitions import MonteCarloStudy
from plasma_fcs.studies.results import run_study


def timed_study(study: MonteCarloStudy, workers: int) -> float:
    with tempfile.TemporaryDirectory() as folder:
        t0 = time.perf_counter()
        run_study(study, Path(folder) / "study", Execution(workers=workers, progress=False))
        return time.perf_counter() - t0


def timed_bare_runs(study: MonteCarloStudy) -> float:
    rig = Rig(alpha_deg=study.alpha_deg, airspeed_m_s=15.0, dt_s=study.dt_s)
    a = rig.nominal_authority_rad_s2
    n_rows = int(round((4 * math.sqrt(math.radians(study.target_deg) / a) + 1.0) / study.dt_s)) + 1
    targets = np.full(n_rows, math.radians(study.target_deg))
    law = paper_law(a)
    t0 = time.perf_counter()
    for _ in range(study.runs + 1):  # the study flies a nominal run besides
        rig.fly(law, targets)
    return time.perf_counter() - t0


def timed_gust_study(seeds: int, workers: int = 2) -> float:
    from plasma_fcs.execution.campaign import run_campaign
    from plasma_fcs.runs.gusts import GustCase, GustSpec
    from plasma_fcs.runs.turbulence import parse_turbulence

    light = parse_turbulence("light")
    specs = [
        GustSpec(
            index=k,
            case=GustCase(light, seed=k, control="compensated", window_s=60.0, dt_s=0.001),
            label="hold 0",
        )
        for k in range(seeds)
    ]
    with tempfile.TemporaryDirectory() as folder:
        t0 = time.perf_counter()
        run_campaign(
            Path(folder) / "gusts",
            "gusts-benchmark",
            {"seeds": seeds},
            specs,
            Execution(workers=workers, progress=False),
        )
        return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=400)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument(
        "--gusts",
        type=int,
        default=None,
        metavar="SEEDS",
        help="time a gust study of this many seeds instead (issue 13)",
    )
    args = parser.parse_args()
    if args.gusts is not None:
        wall = timed_gust_study(args.gusts)
        print(f"gust_study({args.gusts} seeds x 60 s at 1 kHz, 2 workers) = {wall:.1f} s")
        print(f"gust_study scaled to 100 seeds = {wall * 100 / args.gusts:.1f} s (target < 300 s)")
        return
    study = MonteCarloStudy(runs=args.runs, spread=0.2, seed=1)
    one, two, bare = [], [], []
    for _ in range(args.repeats):
        bare.append(timed_bare_runs(study))
        one.append(timed_study(study, 1))
        two.append(timed_study(study, 2))
    print(
        f"Monte Carlo, {args.runs} runs: 1 worker {min(one):.2f} s, 2 workers {min(two):.2f} s, "
        f"bare closed-loop runs {min(bare):.2f} s"
    )
    print(f"speedup(2 workers / 1 worker) = {min(one) / min(two):.2f}")
    print(f"study_overhead = {100 * (min(one) / min(bare) - 1):.1f} %")


if __name__ == "__main__":
    main()
