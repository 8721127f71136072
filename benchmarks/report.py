"""The speed of ``plasma-fcs report``, measured in one run.

Prints, each on a line of its own:

* ``full_report_s = X.X`` - the default report into an empty folder (target <= 30 s, 2 cores);
* ``resume_quiet_s = X.XX`` - ``report --resume`` on that filled folder: no run is flown again,
  the time is the tables, the MIL-F-8785C fit, the figures and the page (target <= 5 s);
* ``resume_busy_s = X.XX`` - the same while a busy loop keeps another core at 100 %;
* ``busy/quiet = X.XX`` - their ratio (target <= 1.5: nothing in the report waits on a threaded
  BLAS call that a busy core stalls).

Each resume is repeated and the best time kept (shared, noisy machines). The busy loop is a
child process of this script, ended when the measurement is done::

    python benchmarks/report.py [--repeats R]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BUSY_LOOP = "while True:\n    pass\n"


def timed_report(folder: Path, *extra: str) -> float:
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--out", str(folder), "--json", *extra],
        check=True,
        capture_output=True,
    )
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="resumes per condition (default 3)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "report"
        full = timed_report(folder)
        print(f"full_report_s = {full:.1f}")
        quiet = min(timed_report(folder, "--resume") for _ in range(args.repeats))
        print(f"resume_quiet_s = {quiet:.2f}")
        busy_loop = subprocess.Popen([sys.executable, "-c", BUSY_LOOP])
        try:
            time.sleep(0.5)  # let the loop reach full speed
            busy = min(timed_report(folder, "--resume") for _ in range(args.repeats))
        finally:
            busy_loop.kill()
            busy_loop.wait()
        print(f"resume_busy_s = {busy:.2f}")
        print(f"busy/quiet = {busy / quiet:.2f}")


if __name__ == "__main__":
    main()
