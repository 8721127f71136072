"""``--speed-range`` on a free-flight vehicle (the c172x with the shipped plasma banks) is graded
or refused, never ignored nor lost.

Before: ``check`` and ``envelope`` of a Class III or IV free-flight vehicle dropped the speed range
given on the way to the roll performance's grading, so ``--class III --speed-range L`` ended with
"needs --speed-range ...; none given" (``envelope`` after creating its folder), and a speed range
given where no table has one (Class I, or Category C) was silently ignored by ``size``,
``envelope`` and ``check``. The refusals are rows of HOSTILE in test_hostile_commands.py; here the
speed range is shown to reach MIL-F-8785C's Table IXf (Class III, Category A, speed range L:
30 deg in 1.8 / 2.4 / 3.0 s; Class I Category A is 60 deg in 1.3 / 1.7 / 2.6 s, Table IXa)."""

from __future__ import annotations

import json
import subprocess
import sys

from plasma_fcs.vehicles.root import jsbsim_root

BANKS = str(jsbsim_root() / "airframes" / "plasma_banks_c172.toml")
RETROFIT = ["--aircraft", "c172x", "--plasma", BANKS]


def _run(tmp_path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_check_of_a_retrofit_grades_the_class_iii_speed_range_given(tmp_path):
    run = _run(tmp_path, "check", *RETROFIT, "--airspeed", "50", "--class", "III")
    assert run.returncode == 2 and "needs --speed-range" in run.stderr  # the table needs one
    run = _run(
        tmp_path,
        "check",
        *RETROFIT,
        "--airspeed",
        "50",
        "--class",
        "III",
        "--speed-range",
        "L",
        "--json",
    )
    assert run.returncode == 0, run.stderr
    (roll,) = [r for r in json.loads(run.stdout) if r["criterion"] == "roll_performance"]
    assert "Table IXf" in roll["reference"]
    limits = roll["limits"]
    assert (limits["level_1"], limits["level_2"], limits["level_3"]) == (1.8, 2.4, 3.0)
    assert limits["bank_change_deg"] == 30.0


def test_envelope_of_a_retrofit_grades_the_class_iii_speed_range_given(tmp_path):
    out = tmp_path / "e"
    run = _run(
        tmp_path,
        "envelope",
        *RETROFIT,
        "--airspeeds",
        "50",
        "--class",
        "III",
        "--speed-range",
        "L",
        "--out",
        str(out),
        "--json",
    )
    assert run.returncode == 0, run.stderr
    table = (out / "envelope.csv").read_text()
    (roll,) = [line for line in table.splitlines() if ",roll_performance," in line]
    # Table IXf's Class III Category A, L: 30 deg, Level 3 in 3 s (Class I's would be 60, 2.6)
    assert "30 deg not reached" in roll and "Level 3 allows 3 s" in roll


def test_check_of_a_retrofit_grades_its_own_class_when_none_is_given(tmp_path):
    # Before: check graded any free-flight vehicle in the parser's default Class I, while modes,
    # envelope and size grade its own: a T-38 (5205 kg, thrust/weight 0.51) is Class IV, whose
    # roll performance (Table IXb) needs a speed range.
    banks = tmp_path / "t38_banks.toml"
    text = (jsbsim_root() / "airframes" / "plasma_banks_c172.toml").read_text()
    banks.write_text(text.replace("outer_m = 5.4", "outer_m = 3.5"))  # its semi-span is 3.85 m
    t38 = ["check", "--aircraft", "T38", "--plasma", str(banks)]
    run = _run(tmp_path, *t38)
    assert run.returncode == 2
    assert "Class IV Category A needs --speed-range, one of VL, L, M, H" in run.stderr
    run = _run(tmp_path, *t38, "--speed-range", "M", "--json")
    assert run.returncode == 0, run.stderr
    rows = json.loads(run.stdout)
    assert {row["class"] for row in rows} == {"IV"}
    (roll,) = [r for r in rows if r["criterion"] == "roll_performance"]
    assert "Table IXb" in roll["reference"]
    # --class given is graded as given
    run = _run(tmp_path, *t38, "--class", "I", "--json")
    assert run.returncode == 0, run.stderr
    assert {row["class"] for row in json.loads(run.stdout)} == {"I"}


def test_the_reports_free_flight_section_grades_the_reports_speed_range():
    """``report --class III --speed-range L``: the free-flight section graded its UAV and rig
    rows without the speed range and stopped there ("Class III Category A needs speed_range ...
    none given")."""
    from plasma_fcs.report.free_flight import _fly

    levels = _fly("III", ("A",), "L")["levels"]
    rows = levels[levels["criterion"] == "roll_performance"]
    assert set(rows["vehicle"]) == {"UAV, free flight", "rig"}
    assert rows["reference"].str.contains("MIL-F-8785C 3.3.4").all()
