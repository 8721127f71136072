"""Hostile inputs of issue 23, "Data loss and unbounded work": a locked folder refused under
``--force``, every range flag through one parser and the budget, empty turbulence lists, and a
bounded ``check --history``. Each test runs the CLI on the real engine, in its own folder, and
checks the rule of issue 15: one line, exit 2, no traceback, nothing left behind.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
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


# --- item 3: every range flag through one parser, every study-like command through the budget --

#: (arguments, what the line must say): each refused before anything flies or is written.
UNBOUNDED = [
    (["trim", "--sweep", "10:30:1e-300"], "at most 1000"),
    (["trim", "--sweep", "10:inf:1"], "finite"),
    (["trim", "--sweep=-inf:30:1"], "finite"),
    (["trim", "--sweep", "30:10:1"], "START <= STOP"),
    (["trim", "--sweep", "10:30:0"], "STEP > 0"),
    (["trim", "--sweep", "10:30:-1"], "STEP > 0"),
    (["trim", "--sweep", "10:10.00000000001:1e-12"], "too fine"),
    (["envelope", "--out", "o", "--airspeeds=-1e308:1e308:1"], "at most 1000"),
    (["envelope", "--out", "o", "--alphas", "nan"], "finite"),
    (["envelope", "--out", "o", "--airspeeds", "5:39.965:0.035", "--alphas", "1:29.971:0.029"],
     "2,000,000 runs"),
    (["envelope", "--out", "o", "--workers", "100000"], "--workers must be an integer in [1, "),
    (["montecarlo", "--out", "o", "--runs", "2", "--workers", "100000"], "--workers"),
    (["gusts", "--out", "o", "--seeds", "100000"], "2,300,000 runs"),
    (["gusts", "--out", "o", "--seeds", "100", "--window", "3600"], "8.3e+09 steps"),
    (["size", "--airspeeds=-1e308:1e308:1", "--out", "s"], "at most 1000"),
    (["size", "--airspeeds", "5:39.965:0.035", "--alphas", "1:29.971:0.029", "--out", "s"],
     "1,000,000 runs"),
]  # fmt: skip


@pytest.mark.parametrize(("args", "said"), UNBOUNDED, ids=[" ".join(a) for a, _ in UNBOUNDED])
def test_unbounded_ranges_and_studies_are_refused_before_anything_flies(tmp_path, args, said):
    run = cli(*args, cwd=tmp_path, timeout=120)  # before: OverflowError, or flying for hours
    line = one_line_error(run, 2)
    assert said in line, line
    assert "OverflowError" not in run.stderr
    assert list(tmp_path.iterdir()) == []


# --- item 4 (first half): an empty turbulence list is refused ------------------------------


@pytest.mark.parametrize("levels", ["", ",,,", " , "])
def test_gusts_with_an_empty_turbulence_list_is_refused(tmp_path, levels):
    run = cli("gusts", "--turbulence", levels, "--out", "o", cwd=tmp_path, timeout=120)
    line = one_line_error(run, 2)  # before the fix: it flew the limit search and the series
    assert "--turbulence must name at least one" in line
    assert list(tmp_path.iterdir()) == []


# --- item 2: check --history is bounded in memory: a NUL byte or an over-long line, by number ---

HEADER = "time_s,phi_deg,p_deg_s,u\n"
ROWS = "".join(f"{i * 0.001:.3f},{i * 0.01:.3f},1.0,1\n" for i in range(200))
TWO_ROWS = "".join(ROWS.splitlines(keepends=True)[:2])
#: A sparse file's size, bytes: 64 MiB of NUL bytes that take no disk and, read whole, would
#: take pandas hundreds of MB (the issue's 2 GB file took 19 GB).
SPARSE_BYTES = 64 * 2**20


def test_check_refuses_a_sparse_file_of_nul_bytes_at_its_first_line(tmp_path):
    path = tmp_path / "sparse.csv"
    path.write_text(HEADER + TWO_ROWS)  # a valid header and two rows, then NUL bytes
    os.truncate(path, SPARSE_BYTES)
    with open(path, "a") as handle:
        handle.write("\n" + ROWS)  # and a valid tail
    # the refusal at line 4 (not at the tail) is what shows the file was not read whole; the
    # timeout only guards against a hang (no wall time is asserted: these machines are shared)
    run = cli("check", "--history", "sparse.csv", cwd=tmp_path, timeout=120)
    line = one_line_error(run, 2)  # before the fix: pandas read the whole file into memory
    assert "'sparse.csv': line 4 holds a NUL byte" in line, line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sparse.csv"]


def test_check_refuses_a_line_longer_than_the_header_limit_by_number(tmp_path):
    from plasma_fcs.grading.history_file import MAX_LINE_BYTES

    (tmp_path / "long.csv").write_text(HEADER + TWO_ROWS + "1" * (MAX_LINE_BYTES + 1) + "\n")
    run = cli("check", "--history", "long.csv", cwd=tmp_path, timeout=120)
    line = one_line_error(run, 2)
    assert f"line 4 is longer than {MAX_LINE_BYTES:,} bytes" in line, line


def test_read_history_refuses_nul_and_long_lines_in_any_block(tmp_path, monkeypatch):
    from plasma_fcs.errors import InputError
    from plasma_fcs.grading import history_file

    monkeypatch.setattr(history_file, "MAX_LINE_BYTES", 100)
    monkeypatch.setattr(history_file, "_BLOCK_BYTES", 64)  # lines across blocks
    (tmp_path / "ok.csv").write_text(HEADER + ROWS)
    assert len(history_file.read_history(str(tmp_path / "ok.csv"))) == 200
    (tmp_path / "nul.csv").write_text(HEADER + ROWS + "0.2,\0,1,1\n")
    with pytest.raises(InputError, match="line 202 holds a NUL byte"):
        history_file.read_history(str(tmp_path / "nul.csv"))
    (tmp_path / "long.csv").write_text(HEADER + ROWS + "9" * 101 + "\n" + ROWS)
    with pytest.raises(InputError, match="line 202 is longer than 100 bytes"):
        history_file.read_history(str(tmp_path / "long.csv"))
