"""The sizes the report flies its studies at: the full ones and the smaller default ones.

``plasma-fcs report --full`` flies the full sizes; the default report flies the smaller ones,
each chosen from the tolerance evidence of docs/report-sizes.md (``benchmarks/report_sizes.py``
measures it from the full size's own runs: a Monte Carlo run i draws from (seed, i), a sweep's
run j of point k from (seed, k, j), gust field k is seed + k and the law scenarios'
sensor-noise runs draw from (seed, the law), so a smaller study flies exactly the first runs and
fields of the full one).

A light module (no numpy, no JSBSim): the CLI states these numbers in its help.
"""

from __future__ import annotations

__all__ = [
    "DEFAULT_GUST_SEEDS",
    "DEFAULT_RUNS",
    "DEFAULT_SCENARIO_RUNS",
    "DEFAULT_SWEEP_RUNS",
    "FULL_GUST_SEEDS",
    "FULL_RUNS",
    "MAX_GUST_SEEDS",
]

#: The full sizes (``--full``): the paper's 100 Monte Carlo runs, also per sweep point and per
#: law scenario, and the 5 gust fields per point the report flew before issue 22.
FULL_RUNS = 100
FULL_GUST_SEEDS = 5
#: The default report's sizes (docs/report-sizes.md: what they change, against what tolerance),
#: each study its own: the Monte Carlo keeps the paper's 100 (claim R2 quotes them).
DEFAULT_RUNS = 100
#: Runs per sweep point: 100. A sweep's run j of point k draws from (seed, k, j), so a 75-run
#: sweep is the full one's first 75 runs per point; its t63 mean and percentiles stay within
#: 0.85 % of the full size's, but claim R3's largest t63, an extreme value the report prints to
#: two decimals, moves from 2.84 to 2.82 s (docs/report-sizes.md, round 6), so 100 stays.
DEFAULT_SWEEP_RUNS = 100
#: Monte Carlo runs per law of the law scenarios: 50, since every run of a smaller study is the
#: full one's (Monte Carlo run i draws (seed, i), each sensor-noise run (seed, the law)) and at
#: 50 the table is within the tolerance: the Monte Carlo row's worst-run figures within 0.59 %,
#: its mean energies within 0.80 standard errors, every other row identical, no law order moved.
DEFAULT_SCENARIO_RUNS = 50
DEFAULT_GUST_SEEDS = 2
#: Gust fields per point at most (each field is 23 runs of 70 s of free flight).
MAX_GUST_SEEDS = 100
