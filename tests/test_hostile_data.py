"""Hostile inputs of issue 23, "Data loss and unbounded work": a locked folder refused under
``--force``, every range flag through one parser and the budget, empty turbulence lists, and a
bounded ``check --history``. Each test runs the CLI on the real engine, in its own folder, and
checks the rule of issue 15: one line, exit 2, no traceback, nothing left behind.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

from test_hostile import cli, one_line_error

#: How long a first run may take to hold its folder's lock on a loaded machine, s.
LOCK_WAIT_S = 120


def _start(args, cwd):
    return subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


def _wait_for(path: Path, process):
    deadline = time.monotonic() + LOCK_WAIT_S
    while time.monotonic() < deadline and process.poll() is None:
        if path.exists():
            return
        time.sleep(0.02)
    raise AssertionError(f"{path} did not appear while the first run was flying")


def _stop(process):
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
    process.wait(timeout=120)


# --- item 1: --force never gets past the lock of a folder in use ---------------------------


def test_force_on_a_study_being_flown_is_refused_and_touches_nothing(tmp_path):
    first = _start(
        ["montecarlo", "--out", "m2", "--runs", "600", "--workers", "1", "--seed", "1"], tmp_path
    )
    try:
        _wait_for(tmp_path / "m2" / "chunks", first)  # made under the lock
        manifest = (tmp_path / "m2" / "study.json").read_text()
        forced = cli(
            "montecarlo", "--out", "m2", "--runs", "10", "--workers", "1", "--seed", "2",
            "--force", cwd=tmp_path, timeout=120,
        )  # fmt: skip
        line = one_line_error(forced, 2)  # before the fix: exit 0, a manifest of seed 2
        assert "--out" in line and "in use by another plasma-fcs run" in line
        assert (tmp_path / "m2" / "study.json").read_text() == manifest
        assert first.poll() is None  # the first study flies on
    finally:
        _stop(first)


def test_report_force_on_a_report_being_written_is_refused(tmp_path):
    first = _start(["report", "--runs", "2", "--out", "A"], tmp_path)
    try:
        _wait_for(tmp_path / "A" / ".plasma-fcs-report.json", first)  # written under the lock
        record = (tmp_path / "A" / ".plasma-fcs-report.json").read_text()
        studies = sorted(p.name for p in (tmp_path / "A").iterdir())
        forced = cli("report", "--runs", "2", "--out", "A", "--force", cwd=tmp_path, timeout=120)
        line = one_line_error(forced, 2)  # before the fix: it removed A/studies/* and flew
        assert "--out" in line and "in use by another plasma-fcs run of this report" in line
        assert (tmp_path / "A" / ".plasma-fcs-report.json").read_text() == record
        assert set(studies) <= {p.name for p in (tmp_path / "A").iterdir()}
        assert first.poll() is None
    finally:
        _stop(first)
    assert json.loads((tmp_path / "A" / ".plasma-fcs-report.json").read_text())["studies"]
