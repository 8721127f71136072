"""``plasma-fcs check`` on long histories: reading and evaluating 10 million rows.

Prints, each on a line of its own, for N rows and for N / 10 rows of the same synthetic history
(a first-order roll-rate response to a held full command, tau = 0.2 s, sampled at 1 kHz):

* ``read(N) = X.X s, evaluate(N) = Y.Y s, total(N) = Z.Z s`` - `history_file.read_history` and
  `flying_qualities.evaluate`, as the command runs them (target: total(10M) <= 30 s);
* ``linearity = total(N) / (10 total(N/10)) = R.RR`` - 1.0 for a cost linear in the record length
  (the criteria's fit is issue 10's; the reading here is linear).

The CSV files are written to a temporary folder first (not timed)::

    python benchmarks/check_long.py [--rows N]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.grading.flying_qualities import evaluate
from plasma_fcs.grading.history_file import read_history

TAU_S = 0.2
GAIN_DEG_S = 3.5
DT_S = 0.001


def write_history(path: Path, rows: int) -> None:
    time_s = np.arange(rows) * DT_S
    rate = GAIN_DEG_S * (1.0 - np.exp(-time_s / TAU_S))
    phi = GAIN_DEG_S * (time_s - TAU_S * (1.0 - np.exp(-time_s / TAU_S)))
    pd.DataFrame({"time_s": time_s, "phi_deg": phi, "p_deg_s": rate, "u": np.ones(rows)}).to_csv(
        path, index=False
    )


def timed(path: Path) -> tuple[float, float]:
    t0 = time.perf_counter()
    frame = read_history(str(path))
    t1 = time.perf_counter()
    with np.errstate(all="ignore"):
        evaluate(frame, "I", "A", None)
    return t1 - t0, time.perf_counter() - t1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10_000_000)
    args = parser.parse_args()
    totals = {}
    with tempfile.TemporaryDirectory() as folder:
        for rows in (args.rows // 10, args.rows):
            path = Path(folder) / f"h{rows}.csv"
            write_history(path, rows)
            read_s, evaluate_s = timed(path)
            totals[rows] = read_s + evaluate_s
            print(
                f"read({rows:,}) = {read_s:.1f} s, evaluate({rows:,}) = {evaluate_s:.1f} s, "
                f"total({rows:,}) = {totals[rows]:.1f} s",
                flush=True,
            )
            path.unlink()
    small, large = args.rows // 10, args.rows
    print(f"linearity = total(N) / (10 total(N/10)) = {totals[large] / (10 * totals[small]):.2f}")


if __name__ == "__main__":
    main()
