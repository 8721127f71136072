"""A flag that does not apply is refused with its reason, never silently ignored (issue 23, item
6): one line on stderr, exit status 2, no traceback, nothing written. And a flag that applies is
not refused."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from plasma_fcs.cli import studies as cli_studies
from plasma_fcs.cli.common import given
from plasma_fcs.cli.main import build_parser

#: command -> (arguments, the flag the one error line must name), each flag given but ignored
#: before issue 23.
REFUSED = {
    "simulate": [
        (["--aircraft", "plasma_uav", "--alpha", "5"], "--alpha"),
        (["--vehicle", "uav", "--alpha=12"], "--alpha"),  # even at the default value
        (["--aircraft", "plasma_uav", "--dynamics", "paper"], "--dynamics"),
        (["--aircraft", "plasma_uav", "--hold-band", "0.5"], "--hold-band"),
        (["--hold-band", "0.5"], "--hold-band"),  # the paper law has no band, on the rig too
        (["--coordination", "off"], "--coordination"),  # the rig
        (["--aircraft", "plasma_uav", "--coordination", "off"], "--coordination"),  # still air
        (["--turbulence-seed", "3"], "--turbulence-seed"),
        (["--aircraft", "plasma_uav", "--turbulence-seed", "3"], "--turbulence-seed"),
        (["--sensor-seed", "3"], "--sensor-seed"),
        (["--sensor-noise", "0:0", "--sensor-seed", "3"], "--sensor-seed"),
        (["--sensor-delay", "0.0015"], "--sensor-delay"),  # 1.5 steps of 1 ms
        (["--sensor-delay", "0.003", "--dt", "0.002"], "--sensor-delay"),
    ],
    "montecarlo": [(["--runs", "2", "--sensor-seed", "3"], "--sensor-seed")],
    "size": [
        (["--airspeed", "20", "--airspeeds", "10:20:10"], "--airspeed"),
        (["--alpha", "8", "--alphas", "4:8:4"], "--alpha"),
    ],
    "size-point": [
        (["--out", "s2"], "--out"),
        (["--resume"], "--resume"),
        (["--force"], "--force"),
        (["--workers", "2"], "--workers"),
    ],
    "compare": [
        (["--scenarios", "--targets", "10"], "--targets"),
        (["--scenarios", "--alphas", "12"], "--alphas"),
        (["--scenarios", "--hold-band", "0.1"], "--hold-band"),
        (["--runs", "3"], "--runs"),
        (["--seed", "3"], "--seed"),
    ],
}


def _cases():
    for command, cases in REFUSED.items():
        for arguments, flag in cases:
            yield pytest.param(command, arguments, flag, id=f"{command} {' '.join(arguments)}")


def _command_line(command, arguments, out):
    if command == "size-point":
        return ["size", *arguments]
    needs_out = command in ("montecarlo", "compare") or (
        command == "size" and "--out" not in arguments
    )
    return [command, *arguments, *(["--out", str(out)] if needs_out else [])]


@pytest.mark.parametrize(("command", "arguments", "flag"), list(_cases()))
def test_a_flag_that_does_not_apply_is_refused(tmp_path, command, arguments, flag):
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *_command_line(command, arguments, tmp_path / "o")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    assert flag in lines[0], lines[0]
    assert (
        "the vehicle" in lines[0]
        or "appl" in lines[0]
        or "needs" in lines[0]
        or "whole" in lines[0]
    )
    assert list(tmp_path.iterdir()) == [], "nothing is written"
    (sub,) = build_parser()._subparsers._group_actions
    name = _command_line(command, arguments, "o")[0]
    flags = {s for action in sub.choices[name]._actions for s in action.option_strings}
    named = set(re.findall(r"(?<![\w-])--[a-z][\w-]*", lines[0]))
    assert named <= flags, (sorted(named - flags), lines[0])  # advice the command can take


def test_every_refusing_command_is_a_real_command():
    commands = set(build_parser()._subparsers._group_actions[0].choices)
    assert {c.replace("-point", "") for c in REFUSED} <= commands


def test_given_tells_a_flag_given_from_its_default():
    parser = build_parser()
    assert given(parser.parse_args(["simulate", "--alp", "12"]), "alpha")  # an abbreviation
    assert not given(parser.parse_args(["simulate"]), "alpha")
    assert given(parser.parse_args(["simulate", "--json"]), "json")


def test_flags_that_apply_on_the_uav_are_not_refused(tmp_path):
    """The plasma lag, the authority's scale and sine, and the hold law's band all reach the UAV's
    law and plasma (plasma_fcs.runs.simulate.fly_trace): they fly, and change the roll."""
    finals = []
    for extra in ([], ["--authority-scale", "0.5"], ["--plasma-lag", "0.2"]):
        run = subprocess.run(
            [sys.executable, "-m", "plasma_fcs", "simulate", "--aircraft", "plasma_uav"]
            + ["--duration", "1", "--json", *extra],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert run.returncode == 0, run.stderr
        finals.append(run.stdout)
    assert len(set(finals)) == 3, "each setting changes the flight"
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "simulate", "--aircraft", "plasma_uav"]
        + ["--duration", "0.5", "--law", "hold", "--hold-band", "0.5", "--authority-sine", "0.2:1"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr


def test_compare_scenarios_flies_the_airspeed_and_the_wing(monkeypatch):
    """``compare --scenarios`` reads --airspeed, --plasma-scaling and --aircraft (it ignored them)."""
    from plasma_fcs.cli.aircraft import resolve_aircraft

    flown = []
    monkeypatch.setattr(cli_studies, "_run_study", lambda args, study: flown.append(study) or 0)
    args = build_parser().parse_args(
        ["compare", "--scenarios", "--out", "x", "--airspeed", "20", "--plasma-scaling", "constant"]
        + ["--aircraft", "plasma_wing_ar10"]
    )
    resolve_aircraft(args)
    args.handler(args)
    (study,) = flown
    assert (study.airspeed_m_s, study.plasma_scaling, study.wing) == (20.0, "constant", "ar10")
    assert not Path("x").exists()
