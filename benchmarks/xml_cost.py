"""A JSBSim step of the built-in vehicles, old tree against new: the same numbers, and its cost.

Evidence for a change to the generated aircraft XML that must not change any result (issue 22,
a cheaper step): every case is flown by the old tree and by this one, each in its own process
(``PYTHONPATH`` set to the tree, so each flies its own package and its own ``aircraft/``), and
every recorded array is compared with `numpy.array_equal`::

    python benchmarks/xml_cost.py --old /tmp/old_src [--new .] [--steps N] [--repeats R]
                                  [--no-identity] [--no-timing]

``--old`` is an unmodified checkout of the tree compared against (e.g. ``git archive HEAD`` of
main, unpacked). The cases: the rig in the paper and the physical dynamics at alpha 4, 12 and
20 deg with the paper, damped, hold, compensated and adaptive laws (`simulate`'s histories),
two UAV gust runs (`fly_gust` in W20 = 6 kt turbulence, seed 0, to 0 deg and to 20 deg), one
UAV `simulate_uav`, a tapered rig built from a description (the built-in's with
``taper_ratio = 0.5``: the strips' own chords; physical dynamics, the paper and compensated
laws) and the CSV outputs of the stock scripts (``scripts/*.xml`` through the
``jsbsim`` runner at 1000 Hz, docs/stock-jsbsim.md).

Then the cost: one long-lived process per tree and vehicle (rig paper dynamics, rig physical
dynamics, the UAV in light turbulence with its inner loops), told in turn to step ``--steps``
bare steps; each repeat times old then new, then new then old (alternating the order), and the
answer is the median CPU time per step (`time.process_time`: the machine is shared) and the
median of the repeats' new/old ratios, with their spread.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve()
VEHICLES = ("rig-paper", "rig-physical", "uav-light")


def _rig_cases():
    from plasma_fcs.runs.case import Case

    for dynamics in ("paper", "physical"):
        for alpha in (4.0, 12.0, 20.0):
            for law in ("paper", "damped", "hold", "compensated", "adaptive"):
                yield (
                    f"rig-{dynamics}-a{alpha:g}-{law}",
                    Case(alpha_deg=alpha, target_deg=10.0, law=law, dynamics=dynamics),
                )


def _fly_all(out: Path) -> None:
    """Worker: fly every case with the package on ``sys.path`` and save the arrays to ``out``."""
    from plasma_fcs.runs.case import Case
    from plasma_fcs.runs.gusts import GustCase, fly_gust
    from plasma_fcs.runs.simulate import simulate
    from plasma_fcs.runs.simulate_free_flight import simulate_uav
    from plasma_fcs.runs.turbulence import turbulence_from_w20
    from plasma_fcs.vehicles.resources import vehicle_of

    arrays = {}
    for name, case in _rig_cases():
        history = simulate(case).history
        for column in history.columns:
            arrays[f"{name}/{column}"] = history[column].to_numpy()
    # an airframe from a description, tapered: the same generators, its strips' own chords
    tree = Path(os.environ["XML_COST_TREE"])
    toml = (tree / "airframes" / "plasma_wing.toml").read_text()
    toml = toml.replace('name = "plasma_wing"', 'name = "tapered_wing"')
    toml = toml.replace("chord_m = 0.3\n", "chord_m = 0.3\ntaper_ratio = 0.5\n", 1)
    if "taper_ratio = 0.5" not in toml:
        raise RuntimeError("plasma_wing.toml no longer has the chord line this taper replaces")
    folder = Path(tempfile.mkdtemp(dir=Path.cwd()))
    (folder / "sections").symlink_to(tree / "airframes" / "sections")
    (folder / "tapered_wing.toml").write_text(toml)
    for law in ("paper", "compensated"):
        case = Case(
            alpha_deg=12.0,
            target_deg=10.0,
            law=law,
            dynamics="physical",
            aircraft=vehicle_of(str(folder / "tapered_wing.toml")),
        )
        history = simulate(case).history
        for column in history.columns:
            arrays[f"tapered-{law}/{column}"] = history[column].to_numpy()
    for target in (0.0, 20.0):
        run = fly_gust(GustCase(turbulence_from_w20(6.0), seed=0, target_deg=target))
        for column, values in run.columns.items():
            arrays[f"gust-{target:g}/{column}"] = np.asarray(values)
    history = simulate_uav(Case(target_deg=10.0)).history
    for column in history.columns:
        arrays[f"uav-simulate/{column}"] = history[column].to_numpy()
    np.savez(out, **arrays)


def _stock_scripts(tree: Path, out: Path) -> dict[str, np.ndarray]:
    """The stock scripts' CSV columns, flown by the ``jsbsim`` runner on ``tree``'s aircraft."""
    runner = Path(sys.executable).with_name("jsbsim")
    arrays = {}
    for script in sorted((tree / "scripts").glob("*.xml")):
        subprocess.run(
            [
                str(runner),
                f"--root={tree}",
                f"--script=scripts/{script.name}",
                "--simulation-rate=1000",
                f"--outputpath={out}",
            ],
            cwd=tree,
            check=True,
            capture_output=True,
        )
        for csv in sorted(out.glob("*.csv")):
            data = np.genfromtxt(csv, delimiter=",", names=True)
            for column in data.dtype.names:
                arrays[f"{script.stem}:{csv.stem}/{column}"] = data[column]
            csv.unlink()
    return arrays


def _worker_env(tree: Path, cache: Path) -> dict[str, str]:
    return {
        **os.environ,
        "PYTHONPATH": str(tree),
        "XML_COST_TREE": str(tree),
        # a description's build is cached by its content and its generator's: each its own
        "PLASMA_FCS_CACHE": str(cache),
    }


def _check_tree() -> None:
    """Worker: refuse to run on another tree's package than the one the parent asked for."""
    import plasma_fcs

    tree = Path(os.environ["XML_COST_TREE"])
    if Path(plasma_fcs.__file__).resolve().parents[1] != tree:
        raise RuntimeError(f"the worker imported {plasma_fcs.__file__}, not {tree}'s package")


def identity(old: Path, new: Path) -> bool:
    """Fly every case on both trees; print each mismatch and a summary; True if all equal."""
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for label, tree in (("old", old), ("new", new)):
            out = Path(tmp) / f"{label}.npz"
            subprocess.run(
                [sys.executable, str(HERE), "--worker-fly", str(out)],
                env=_worker_env(tree, Path(tmp) / f"{label}-cache"),
                cwd=tmp,
                check=True,
            )
            with np.load(out) as data:
                arrays = {key: data[key] for key in data.files}
            scripts = Path(tmp) / f"{label}-csv"
            scripts.mkdir()
            arrays.update(_stock_scripts(tree, scripts))
            results[label] = arrays
    old_a, new_a = results["old"], results["new"]
    same = sorted(old_a) == sorted(new_a)
    if not same:
        print(f"different arrays: {sorted(set(old_a) ^ set(new_a))}")
    unequal = [k for k in sorted(set(old_a) & set(new_a)) if not np.array_equal(old_a[k], new_a[k])]
    for key in unequal:
        print(f"NOT bit-identical: {key}")
    runs = sorted({k.split("/")[0] for k in old_a})
    values = sum(a.size for a in old_a.values())
    print(
        f"bit-identity: {len(old_a)} arrays of {len(runs)} runs ({values:,} values), "
        f"{len(old_a) - len(unequal)} np.array_equal, {len(unequal)} not"
    )
    return same and not unequal


def _worker_step(vehicle: str) -> None:
    """Worker: build ``vehicle``, then for each line N on stdin step N bare steps and print
    the CPU seconds they took."""
    import time

    if vehicle == "uav-light":
        from plasma_fcs.fdm.free_flight import FreeFlight
        from plasma_fcs.runs.turbulence import parse_turbulence

        model = FreeFlight(airspeed_m_s=15.0, dt_s=0.001)
        turbulence = parse_turbulence("light")
        model.set_turbulence(turbulence.w20_fps, turbulence.severity, 1)
        model.set_autopilot(True)
    else:
        from plasma_fcs.fdm.rig import Rig

        model = Rig(
            alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001, dynamics=vehicle.removeprefix("rig-")
        )
    print("ready", flush=True)
    for line in sys.stdin:
        model.start(1.0)
        t0 = time.process_time()
        model.step_bare(int(line))
        print(time.process_time() - t0, flush=True)


def timing(old: Path, new: Path, steps: int, repeats: int) -> None:
    """Interleaved bare-stepping CPU time of both trees on each vehicle; print the table."""
    with tempfile.TemporaryDirectory() as tmp:
        _timing(old, new, steps, repeats, tmp)


def _timing(old: Path, new: Path, steps: int, repeats: int, tmp: str) -> None:
    workers = {}
    for vehicle in VEHICLES:
        for label, tree in (("old", old), ("new", new)):
            proc = subprocess.Popen(
                [sys.executable, str(HERE), "--worker-step", vehicle],
                env=_worker_env(tree, Path(tmp) / f"{label}-cache"),
                cwd=tmp,
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
            )
            if proc.stdout.readline().strip() != "ready":
                raise RuntimeError(f"the {label} {vehicle} worker did not start")
            workers[vehicle, label] = proc

    def timed(vehicle: str, label: str) -> float:
        proc = workers[vehicle, label]
        proc.stdin.write(f"{steps}\n")
        proc.stdin.flush()
        return float(proc.stdout.readline()) / steps * 1e6

    load_start = os.getloadavg()[0]
    times = {key: [] for key in workers}
    ratios = {vehicle: [] for vehicle in VEHICLES}
    for r in range(repeats):
        for vehicle in VEHICLES:
            order = ("old", "new") if r % 2 == 0 else ("new", "old")
            got = {label: timed(vehicle, label) for label in order}
            for label, us in got.items():
                times[vehicle, label].append(us)
            ratios[vehicle].append(got["new"] / got["old"])
    load_end = os.getloadavg()[0]
    for proc in workers.values():
        proc.stdin.close()
        proc.wait()
    print(
        f"{repeats} interleaved repeats of {steps:,} bare steps; load average {load_start:.2f} "
        f"at the start, {load_end:.2f} at the end"
    )
    print("| vehicle | old us/step | new us/step | new/old (spread) |")
    print("|---|---|---|---|")
    for vehicle in VEHICLES:
        old_us = statistics.median(times[vehicle, "old"])
        new_us = statistics.median(times[vehicle, "new"])
        rs = ratios[vehicle]
        print(
            f"| {vehicle} | {old_us:.2f} | {new_us:.2f} | {statistics.median(rs):.3f} "
            f"({min(rs):.3f}-{max(rs):.3f}) |"
        )
    print(json.dumps({f"{v}/{lab}": times[v, lab] for v, lab in times}), file=sys.stderr)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", type=Path, help="the tree compared against")
    parser.add_argument("--new", type=Path, default=HERE.parents[1])
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--no-identity", action="store_true")
    parser.add_argument("--no-timing", action="store_true")
    parser.add_argument("--worker-fly", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--worker-step", choices=VEHICLES, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker_fly is not None:
        _check_tree()
        return _fly_all(args.worker_fly)
    if args.worker_step is not None:
        _check_tree()
        return _worker_step(args.worker_step)
    if args.old is None:
        parser.error("--old is required")
    old, new = args.old.resolve(), args.new.resolve()
    ok = True
    if not args.no_identity:
        ok = identity(old, new)
    if not args.no_timing:
        timing(old, new, args.steps, args.repeats)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
