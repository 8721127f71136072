"""The speed of ``plasma-fcs report``, measured in one run.

Prints, each on a line of its own:

* ``full_report_s = X.X`` - the default report into an empty folder (issue 22's target: <= 45 s
  on two quiet cores), then its cost table (``cost.csv``, the report's last section): per stage
  CPU seconds, wall seconds, flights, JSBSim steps and CPU seconds per million steps, and beside
  it ``bare_rig_cpu_s_per_Msteps`` and ``bare_uav_cpu_s_per_Msteps`` (bare JSBSim stepping of the
  rig and of the UAV in light turbulence with its inner loops, measured here): a stage's excess
  over bare stepping is what it costs outside JSBSim;
* ``resume_quiet_s = X.XX`` - ``report --resume`` on that filled folder: no run is flown again,
  the time is the tables, the MIL-F-8785C fit, the figures and the page (target <= 5 s);
* ``resume_busy_s = X.XX`` - the same while a busy loop keeps another core at 100 %;
* ``busy/quiet = X.XX`` - their ratio (target <= 1.5: nothing in the report waits on a threaded
  BLAS call that a busy core stalls);
* with ``--reports N``: N more default reports, each into an empty folder with bare rig stepping
  measured just before it (``report k: ...``), and their median: on a machine whose pace drifts
  (a virtual machine's host shared with others: the load average inside it says nothing of
  that), the bare stepping beside each report says how fast the machine was for it;
* with ``--full``: ``full_sizes_report_s`` - the report at ``--full`` sizes;
* with ``--workers-ratio``: ``flying_workers1_s``, ``flying_workers2_s`` and
  ``workers2/workers1`` - the wall time of the report's flying stages with one worker and with
  two (target >= 1.8), and the whole command's (``report_workers1_s``, ``report_workers2_s``);
* with ``--against SRC``: the same report and resume flown by another checkout of the package
  (``SRC``, e.g. ``git archive`` of the commit before a change, unpacked), alternated with this
  one in the same run (old, new, old, new...), and ``new/old`` for each: the ratio, not the
  absolute time, is what a shared machine can measure.

Each resume is repeated and the best time kept (shared, noisy machines); the load average at the
start and the end is printed, since every number here is wall time on a shared machine. The busy
loop is a child process of this script, ended when the measurement is done::

    python benchmarks/report.py [--repeats R] [--reports N] [--full] [--workers-ratio]
                                [--against SRC]
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

BUSY_LOOP = "while True:\n    pass\n"
#: The stages that fly (their wall time is the report's flying part).
NOT_FLYING = ("MIL-F-8785C criteria and tables", "other sections and figures", "total")


#: This checkout (the package flown unless ``--against`` names another).
HERE = Path(__file__).resolve().parents[1]


def timed_report(folder: Path, *extra: str, source: Path = HERE) -> float:
    """Wall seconds of ``plasma-fcs report --out folder`` flown by the package in ``source``."""
    env = {**os.environ, "PYTHONPATH": str(source), "PYTHONDONTWRITEBYTECODE": "1"}
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--out", str(folder), "--json", *extra],
        check=True,
        capture_output=True,
        env=env,
    )
    return time.perf_counter() - t0


def bare_cpu_s_per_million_steps(steps: int = 20_000) -> tuple[float, float]:
    """CPU seconds per million bare JSBSim steps: the rig, and the UAV in light turbulence with its
    inner loops on (what the gust runs step)."""
    from plasma_fcs.fdm.free_flight import FreeFlight
    from plasma_fcs.fdm.rig import Rig
    from plasma_fcs.runs.turbulence import parse_turbulence

    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    uav = FreeFlight(airspeed_m_s=15.0, dt_s=0.001)
    light = parse_turbulence("light")
    uav.set_turbulence(light.w20_fps, light.severity, 1)
    uav.set_autopilot(True)
    out = []
    for vehicle in (rig, uav):
        best = float("inf")
        for _ in range(3):
            vehicle.start(1.0)
            t0 = time.process_time()
            vehicle.step_bare(steps)
            best = min(best, time.process_time() - t0)
        out.append(best * 1e6 / steps)
    return out[0], out[1]


def flying_wall_s(folder: Path) -> float:
    table = pd.read_csv(folder / "cost.csv")
    return float(table[~table["stage"].isin(NOT_FLYING)]["wall_s"].sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="resumes per condition (default 3)")
    parser.add_argument("--full", action="store_true", help="also time the --full report")
    parser.add_argument(
        "--reports",
        type=int,
        default=0,
        metavar="N",
        help="N more reports, each beside bare stepping",
    )
    parser.add_argument(
        "--workers-ratio", action="store_true", help="also fly with --workers 1 and 2"
    )
    parser.add_argument(
        "--against",
        type=Path,
        default=None,
        metavar="SRC",
        help="another checkout of the package, flown alternately with this one",
    )
    args = parser.parse_args()
    if args.against is not None:
        against(args.against, args.repeats)
        return
    print(f"load average at start: {os.getloadavg()[0]:.2f} (cores: {os.cpu_count()})")
    rig_bare, uav_bare = bare_cpu_s_per_million_steps()
    print(f"bare_rig_cpu_s_per_Msteps = {rig_bare:.1f}")
    print(f"bare_uav_cpu_s_per_Msteps = {uav_bare:.1f}")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "report"
        full = timed_report(folder)
        print(f"full_report_s = {full:.1f}")
        table = pd.read_csv(folder / "cost.csv")
        table["cpu_s_per_Msteps"] = table["cpu_s"] * 1e6 / table["steps"].where(table["steps"] > 0)
        with pd.option_context("display.width", 160, "display.max_columns", 10):
            print(table.drop(columns=["cpu_us_per_step"]).round(2).to_string(index=False))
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
        if args.reports:
            walls = [full]
            for k in range(args.reports):
                rig_us, _ = bare_cpu_s_per_million_steps()
                where = Path(tmp) / f"again{k}"
                walls.append(timed_report(where))
                cpu = pd.read_csv(where / "cost.csv").set_index("stage").loc["total", "cpu_s"]
                print(
                    f"report {k + 2}: {walls[-1]:.1f} s wall, its stages {cpu:.1f} CPU-s; bare rig "
                    f"stepping just before: {rig_us:.1f} us/step; load {os.getloadavg()[0]:.2f}"
                )
                shutil.rmtree(where)
            print(f"reports_median_s = {float(np.median(walls)):.1f} (of {len(walls)})")
        if args.full:
            print(f"full_sizes_report_s = {timed_report(Path(tmp) / 'full', '--full'):.1f}")
        if args.workers_ratio:
            walls, whole = {}, {}
            for workers in (1, 2):
                where = Path(tmp) / f"workers{workers}"
                whole[workers] = timed_report(where, "--workers", str(workers))
                walls[workers] = flying_wall_s(where)
                print(f"flying_workers{workers}_s = {walls[workers]:.1f}")
                print(f"report_workers{workers}_s = {whole[workers]:.1f}")
            print(f"workers2/workers1 = {walls[1] / walls[2]:.2f}")
            print(f"report workers2/workers1 = {whole[1] / whole[2]:.2f}")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


def against(source: Path, repeats: int) -> None:
    """The report and its resume flown by ``source`` (old) and by this checkout (new),
    alternated, each into its own folder; prints each time, the cost tables' totals and new/old."""
    print(f"load average at start: {os.getloadavg()[0]:.2f} (cores: {os.cpu_count()})")
    sources = {"old": Path(source).resolve(), "new": HERE}
    with tempfile.TemporaryDirectory() as tmp:
        folders = {name: Path(tmp) / name for name in sources}
        full = {}
        for name in ("old", "new"):
            full[name] = timed_report(folders[name], source=sources[name])
            total = pd.read_csv(folders[name] / "cost.csv").set_index("stage").loc["total"]
            print(
                f"{name}: report_s = {full[name]:.1f} (its stages: {total['cpu_s']:.1f} CPU-s, "
                f"{total['wall_s']:.1f} s wall, {int(total['runs_flown'])} flights, "
                f"{total['steps'] / 1e6:.2f} M steps); load {os.getloadavg()[0]:.2f}"
            )
        print(f"report new/old = {full['new'] / full['old']:.2f}")
        for name in ("old", "new"):
            table = pd.read_csv(folders[name] / "cost.csv")
            print(f"{name} cost table:")
            with pd.option_context("display.width", 160, "display.max_columns", 10):
                print(table.drop(columns=["cpu_us_per_step"]).round(2).to_string(index=False))
        for name in ("old", "new"):  # a first resume may draw the figures again: not timed
            timed_report(folders[name], "--resume", source=sources[name])
        resume = {"old": [], "new": []}
        for _ in range(repeats):
            for name in ("old", "new"):
                resume[name].append(timed_report(folders[name], "--resume", source=sources[name]))
        for name in ("old", "new"):
            print(f"{name}: resume_s = {min(resume[name]):.2f} (best of {repeats})")
        print(f"resume new/old = {min(resume['new']) / min(resume['old']):.2f}")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
