"""Every command of the CLI has hostile cases (issue 23, Checks): the subcommands are read from the
real argparse parser, and each must have an entry in `HOSTILE` - bad inputs that must end with one
line naming the flag, exit status 2, no traceback and nothing written. A command added without
its entry fails `test_every_command_has_hostile_cases`, with what to add.

The deeper hostile tests (folders, locks, signals, disks, budgets) live in test_hostile.py,
test_hostile_data.py, test_flags_apply.py and test_refusal_advice.py; this table is the floor
every command stands on."""

from __future__ import annotations

import argparse
import subprocess
import sys

import pytest

from plasma_fcs.cli.main import build_parser
from plasma_fcs.vehicles.root import jsbsim_root

#: The shipped example of a --plasma file (the Cessna's banks).
BANKS = str(jsbsim_root() / "airframes" / "plasma_banks_c172.toml")

#: command -> its hostile cases: (arguments after the command, text the one line must hold).
HOSTILE: dict[str, list[tuple[list[str], str]]] = {
    "simulate": [
        (["--dt", "0"], "--dt"),
        (["--target", "nan"], "--target"),
        # --plasma: a file that is not there; a vehicle with banks of its own
        (["--aircraft", "c172x", "--plasma", "nope.toml"], "nope.toml: cannot read the plasma"),
        (["--plasma", "nope.toml"], "--plasma nope.toml: the default vehicle"),
        (["--aircraft", "plasma_uav", "--plasma", "nope.toml"], "plasma banks of its own"),
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--turbulence", "light"]
            + ["--coordination", "on", "--out", "h.csv"],
            "--coordination on: c172x+plasma flies none of the UAV's inner loops",
        ),
        # --altitude: out of its range; on the rig, whose freestream is the tunnel's
        (["--aircraft", "plasma_uav", "--altitude", "-5"], "--altitude must be in [0, 30000]"),
        (["--altitude", "1000"], "--altitude: the vehicle 'plasma_wing' flies on the roll rig"),
    ],
    "script": [(["no_such_script"], "NAME"), (["roll_10deg", "--out", "missing"], "--out")],
    "montecarlo": [
        (["--runs", "0", "--out", "m"], "--runs"),
        (["--spread", "inf", "--out", "m"], "--spread"),
        (["--dynamics", "damped", "--out", "m"], "--dynamics"),
        # a vehicle the study cannot fly, or a rig flag on a free-flight one
        (["--aircraft", "c172x", "--out", "m"], "has no plasma banks"),
        (["--aircraft", "plasma_uav", "--alpha", "8", "--out", "m"], "--alpha"),
        (["--aircraft", "plasma_uav", "--dynamics", "paper", "--out", "m"], "--dynamics"),
        (["--aircraft", "plasma_uav", "--sensor-noise", "0.1:0.1", "--out", "m"], "flies free"),
        (["--aircraft", "missing.toml", "--out", "m"], "cannot read the airframe description"),
    ],
    "sweep": [
        # a study flies a retrofit too: a plasma file that cannot be read is refused first
        (["--aircraft", "c172x", "--plasma", "nope.toml", "--out", "o"], "cannot read the plasma"),
        (["--targets", "10:inf:1", "--out", "s"], "--targets"),
        (["--runs", "100000000", "--out", "s"], "--runs"),
        (["--aircraft", "plasma_uav", "--alphas", "4:8:2", "--out", "s"], "--alphas"),
        (["--aircraft", "SGS", "--out", "s"], "has no plasma banks"),
    ],
    "disturbance": [
        (["--amplitude", "1.5", "--out", "d"], "--amplitude"),
        (["--freq", "nan", "--out", "d"], "--freq"),
        (["--aircraft", "T38", "--out", "d"], "has no plasma banks"),
    ],
    "series": [
        (["--commands", "0:10,0:5", "--out", "s"], "--commands"),
        (["--amplitude", "-1", "--out", "s"], "--amplitude"),
        (["--aircraft", "plasma_uav", "--alpha", "5", "--out", "s"], "--alpha"),
    ],
    "compare": [
        (["--alphas", "1:0:1", "--out", "c"], "--alphas"),
        (["--hold-band", "inf", "--out", "c"], "--hold-band"),
        (["--aircraft", "plasma_uav", "--out", "c"], "flies rig vehicles"),
        # the refusal names every command that flies a retrofit (it named four of twelve)
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--out", "c"],
            "check, qualities, size, envelope, gusts, montecarlo, sweep, disturbance and series",
        ),
    ],
    "envelope": [
        (["--airspeeds=-1e308:1e308:1", "--out", "e"], "--airspeeds"),
        (["--workers", "100000", "--out", "e"], "--workers"),
        (["--alphas", "1:29.971:0.029", "--airspeeds", "5:39.965:0.035", "--out", "e"], "study"),
        (["--aircraft", "c172x", "--out", "e"], "has no plasma banks"),
        (["--aircraft", "plasma_uav", "--alphas", "4:8:2", "--out", "e"], "--alphas"),
        (["--aircraft", "plasma_uav", "--law", "hold", "--out", "e"], "--law"),
        (["--aircraft", "plasma_uav", "--airspeeds", "10:nan:1", "--out", "e"], "--airspeeds"),
        # a speed range where no table has one (Class I) is refused, not ignored: rig and retrofit
        (["--speed-range", "L", "--out", "e"], "--speed-range applies only to Class III and IV"),
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--speed-range", "L", "--out", "e"],
            "--speed-range applies only to Class III and IV",
        ),
    ],
    "size": [
        (["--level", "4"], "--level"),
        (["--airspeeds=-1e308:1e308:1", "--out", "s"], "--airspeeds"),
        (["--aircraft", "T38"], "has no plasma banks"),
        (["--aircraft", "plasma_uav", "--alpha", "5"], "--alpha"),
        (["--aircraft", "plasma_uav", "--criterion", "tau_R"], "--criterion"),
        (["--aircraft", "plasma_uav", "--airspeeds", "12:20:4", "--out", "s"], "--airspeeds"),
        (["--aircraft", "plasma_uav", "--body-force", "3"], "--body-force"),
        (["--aircraft", "plasma_uav", "--workers", "2"], "--workers"),
        (["--aircraft", "plasma_uav", "--altitude", "40000"], "--altitude must be in [0, 30000]"),
        (["--altitude", "1000"], "--altitude: the vehicle 'plasma_wing' flies on the roll rig"),
        (["--speed-range", "20:60"], "--speed-range applies only to Class III and IV"),
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--speed-range", "L"],
            "--speed-range applies only to Class III and IV",
        ),
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--class", "IV", "--category", "C"]
            + ["--speed-range", "M"],
            "Class IV Category C takes none",
        ),
    ],
    "check": [
        (["--history", "missing.csv"], "--history"),
        (["--history", "h.csv", "--class", "V"], "--class"),
        # a history and a vehicle: the refusal names the flag given (--aircraft, not --vehicle)
        (["--history", "h.csv", "--aircraft", "c172x", "--plasma", BANKS], "and --aircraft"),
        (["--history", "h.csv", "--vehicle", "uav"], "--history and --vehicle uav exclude"),
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--airspeed", "50", "--speed-range", "L"],
            "--speed-range applies only to Class III and IV",
        ),
    ],
    "report": [(["--runs", "0", "--out", "r"], "--runs"), (["--category", "Z"], "--category")],
    "trim": [
        (["--sweep", "10:inf:1"], "--sweep"),
        (["--sweep", "10:30:1e-300"], "--sweep"),
        (["--aircraft", "c172x", "--plasma", "nope.toml"], "nope.toml: cannot read the plasma"),
        # a file without end: read bounded, refused by its size (read whole, it exhausted memory)
        (["--aircraft", "c172x", "--plasma", "/dev/zero"], "/dev/zero: a plasma description is"),
    ],
    "modes": [
        (["--airspeed", "nan"], "--airspeed"),
        (["--airspeed", "1e999"], "--airspeed"),
        (["--category", "Q"], "unrecognized arguments: --category Q"),  # a flag it does not have
        (["--plasma", "nope.toml"], "--plasma nope.toml: the default vehicle"),
    ],
    "gusts": [
        (["--turbulence", ",,,", "--out", "g"], "--turbulence"),
        (["--seeds", "100000", "--out", "g"], "--seeds"),
        (["--aircraft", "plasma_wing", "--out", "g"], "--aircraft plasma_wing"),
        (["--aircraft", "c172x", "--out", "g"], "--aircraft: the vehicle 'c172x' has no plasma"),
        # a retrofit flies none of the UAV's inner loops: the coordinator is refused, not ignored
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--coordination", "on", "--out", "g"],
            "--coordination on: c172x+plasma flies none of the UAV's inner loops",
        ),
        # an airspeed the vehicle cannot trim at: refused before the study's folder is made
        (
            ["--aircraft", "c172x", "--plasma", BANKS, "--airspeed", "5", "--out", "g"],
            "trim of c172x+plasma at 5 m/s, 100 m did not converge",
        ),
        (["--airspeed", "5", "--out", "g"], "trim at 5 m/s did not converge"),
    ],
    # the deeper cases are in test_airframe_hostile.py (each bad key of a description)
    "build-aircraft": [
        (["missing.toml", "--out", "b"], "cannot read the airframe description"),
        (["missing.toml"], "--out"),
    ],
    # the deeper cases are in test_qualities_hostile.py
    "qualities": [
        (["--aircraft", "c172x", "--airspeeds", "40:nan:1", "--out", "q"], "--airspeeds"),
        (["--aircraft", "c172x", "--airspeeds", "1:100:1", "--out", "q"], "--airspeeds"),
        (
            ["--aircraft", "c172x", "--airspeeds", "40", "--altitude", "-3", "--out", "q"],
            "--altitude",
        ),
    ],
}


def _commands() -> list[str]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return list(sub.choices)


def test_every_command_has_hostile_cases():
    commands = _commands()
    missing = [c for c in commands if not HOSTILE.get(c)]
    assert not missing, (
        f"the CLI command(s) {', '.join(missing)} have no hostile cases. Add to HOSTILE in "
        f"{__file__} an entry per command, e.g. "
        + "; ".join(f'"{c}": [(["--some-flag", "bad-value"], "--some-flag"), ...]' for c in missing)
        + ": each case is the arguments after the command name and the text its one-line error "
        "must hold (the flag it names); the case must exit 2 with that one line, no traceback, "
        "and write nothing (docs/reliability.md). Cover a value out of range, a non-finite "
        "number, and a range or size the budget must refuse, where the command has them."
    )
    gone = sorted(set(HOSTILE) - set(commands))
    assert not gone, f"HOSTILE in {__file__} lists commands the CLI no longer has: {gone}"


@pytest.mark.parametrize(
    ("command", "args", "needle"),
    [(c, a, n) for c, cases in HOSTILE.items() for a, n in cases],
    ids=[f"{c}-{i}" for c, cases in HOSTILE.items() for i in range(len(cases))],
)
def test_a_hostile_case_is_one_line_exit_2_and_writes_nothing(tmp_path, command, args, needle):
    if "h.csv" in args:  # a valid history, so that only the flag is wrong
        (tmp_path / "h.csv").write_text("time_s,phi_deg,p_deg_s,u\n0,0,0,1\n0.001,0,0,1\n")
    before = set(tmp_path.iterdir())
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", command, *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 2, (run.returncode, run.stderr)
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"plasma-fcs {command}: error:"), run.stderr
    assert needle in lines[0] and "Traceback" not in run.stderr
    assert run.stdout == ""
    assert set(tmp_path.iterdir()) == before  # nothing written, no folder created
