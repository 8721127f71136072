"""What the report's envelope section adds to ``plasma-fcs report``, measured in one run.

Prints, each on a line of its own:

* ``envelope_section_s = X.X`` - wall time of the section (coarse envelope through the campaign,
  then the sizing table), best of the repeats, with ``--workers`` processes (default 2: the
  budget is <= 30 s on 2 cores);
* ``envelope_section / budget = X.XX`` - that time over the 30 s budget (target <= 1);
* ``envelope_section_cpu_s = X.X`` and ``cpu / (2 cores x budget) = X.XX`` - the CPU time of
  this process and its workers over the same runs: what the wall time would be on 2 idle
  cores, independent of what else loads a shared machine;
* with ``--full``, ``report_s = X.X`` and ``envelope_section / report = X.XX``: the whole default
  report once, and the section's share of it.

The section's work is all its own (its runs are not shared with the rest of the report), so
timing it alone is what it adds::

    python benchmarks/envelope_report.py [--workers 2] [--repeats 2] [--full]
"""

from __future__ import annotations

import argparse
import resource
import tempfile
import time
from pathlib import Path

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.report import envelope as report_envelope

BUDGET_S = 30.0


def _cpu_s() -> float:
    own, children = (
        resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
    )
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def timed_section(workers: int) -> tuple[float, float]:
    """(wall s, CPU s) of the report's envelope section."""
    with tempfile.TemporaryDirectory() as folder:
        t0, c0 = time.perf_counter(), _cpu_s()
        report_envelope.build(
            Path(folder) / "envelope", "I", "A", None, Execution(workers=workers, progress=False)
        )
        return time.perf_counter() - t0, _cpu_s() - c0


def timed_report(workers: int) -> float:
    from plasma_fcs.report.build import build_report
    from plasma_fcs.report.data import ReportOptions

    with tempfile.TemporaryDirectory() as folder:
        t0 = time.perf_counter()
        build_report(
            Path(folder) / "report",
            ReportOptions(execution=Execution(workers=workers, progress=False)),
        )
        return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--full", action="store_true", help="also time the whole report once")
    args = parser.parse_args()
    runs = [timed_section(args.workers) for _ in range(args.repeats)]
    section, cpu = min(r[0] for r in runs), min(r[1] for r in runs)
    print(f"envelope_section_s = {section:.1f}")
    print(f"envelope_section / budget = {section / BUDGET_S:.2f}")
    print(f"envelope_section_cpu_s = {cpu:.1f}")
    print(f"cpu / (2 cores x budget) = {cpu / (2 * BUDGET_S):.2f}")
    if args.full:
        report = timed_report(args.workers)
        print(f"report_s = {report:.1f}")
        print(f"envelope_section / report = {section / report:.2f}")


if __name__ == "__main__":
    main()
