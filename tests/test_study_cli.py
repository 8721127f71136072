"""The study commands end to end: the installed CLI, real processes, real signals, real Dask."""

from __future__ import annotations

import json
import math
import shutil
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from plasma_fcs.execution.campaign import Execution, chunk_size_for
from plasma_fcs.studies.definitions import MonteCarloStudy
from plasma_fcs.studies.results import run_study


def cli(*args, cwd, **kwargs):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
        **kwargs,
    )


@pytest.mark.parametrize(
    ("command", "files"),
    [
        (["montecarlo", "--runs", "8"], {"mc1.png", "summary.csv", "histories.parquet"}),
        (
            ["sweep", "--runs", "3", "--targets", "10:20:10", "--alphas", "8:12:4"],
            {"mc2.png", "sweep.csv"},
        ),
        (["disturbance", "--freq", "1", "30"], {"disturbance.png", "disturbance.csv"}),
        (["series", "--commands", "0:10,3:-20"], {"tvphi.png", "tracking.csv"}),
    ],
)
def test_each_study_command_writes_its_figure_and_json(tmp_path, command, files):
    run = cli(*command, "--out", "out", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""  # no progress line under --json
    summary = json.loads(run.stdout)
    assert summary["kind"] == command[0]
    written = {p.name for p in (tmp_path / "out").iterdir()}
    assert files | {"runs.csv", "summary.json", "study.json", "chunks"} <= written
    assert json.loads((tmp_path / "out" / "summary.json").read_text()) == summary


def test_progress_off_a_terminal_is_labelled_lines_every_10_percent(tmp_path):
    run = cli(
        "montecarlo",
        "--runs",
        "99",
        "--history-stride",
        "0",
        "--workers",
        "1",
        "--out",
        "mc",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    lines = run.stderr.strip().splitlines()
    assert lines[0] == "montecarlo 100 runs (99 + 1 nominal): 0/100"
    assert lines[-1].startswith("montecarlo 100 runs (99 + 1 nominal): 100/100, done in ")
    assert 3 <= len(lines) <= 12  # every 10 % (or 10 s), not every chunk, not silent
    assert "\r" not in run.stderr  # no terminal redraws in a log


def _wait_for_chunks(folder, count, process, limit_s=120):
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline and process.poll() is None:
        if len(list(folder.glob("chunk-*.npz"))) >= count:
            return
        time.sleep(0.01)
    raise AssertionError("the study finished or stalled before it could be interrupted")


def _interrupt_study(tmp_path, sig, runs):
    """Start a Monte Carlo study, send ``sig`` once 3 chunks are saved; return the args, the
    finished process, its output, and the chunks saved and in all."""
    args = ["montecarlo", "--runs", str(runs), "--seed", "5", "--history-stride", "0"]
    args += ["--workers", "2"]
    shutil.rmtree(tmp_path / "cut", ignore_errors=True)
    process = subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", *args, "--out", "cut"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_chunks(tmp_path / "cut" / "chunks", 3, process)
    process.send_signal(sig)
    out, err = process.communicate(timeout=120)
    saved = len(list((tmp_path / "cut" / "chunks").glob("chunk-*.npz")))
    total = math.ceil((runs + 1) / chunk_size_for(runs + 1))
    return args, process, out, err, saved, total


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    """The uninterrupted study's runs.csv for a set of arguments, flown once per module (the
    three signals compare against the same study)."""
    flown = {}

    def runs_of(args):
        key = tuple(args)
        if key not in flown:
            folder = tmp_path_factory.mktemp("whole")
            whole = cli(*args, "--out", "whole", cwd=folder)
            assert whole.returncode == 0, whole.stderr
            flown[key] = pd.read_csv(folder / "whole" / "runs.csv")
        return flown[key]

    return runs_of


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL])
def test_interrupt_keeps_finished_runs_and_resume_completes_them(tmp_path, sig, uninterrupted):
    # On a loaded machine this test's own process can be starved long enough for the whole
    # study to end before the signal is sent (exit 0, every chunk saved): that is no
    # interruption, so fly a study four times longer rather than grade it as one.
    for runs in (300, 1200):
        args, process, out, err, saved, total = _interrupt_study(tmp_path, sig, runs)
        if not (process.returncode == 0 and saved == total):
            break
    assert 3 <= saved < total, f"{saved} of {total} chunks saved: the signal came too late"
    if sig != signal.SIGKILL:
        assert process.returncode == 130, err
        *progress, last = err.strip().splitlines()
        assert "--resume" in last and "Traceback" not in err
        # off a terminal, progress is a few labelled lines, the nominal run said to be counted
        label = f"montecarlo {runs + 1} runs ({runs} + 1 nominal): "
        assert progress and all(line.startswith(label) for line in progress)
    assert not (tmp_path / "cut" / "runs.csv").exists()  # no half study presented as whole
    resumed = cli(*args, "--out", "cut", "--resume", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "cut" / "runs.csv"), uninterrupted(args))


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["montecarlo", "--runs", "0"], "--runs"),
        (["montecarlo", "--runs", "-3"], "--runs"),
        (["montecarlo", "--runs", "ten"], "--runs"),
        (["montecarlo", "--spread", "1"], "spread"),
        (["montecarlo", "--spread", "nan"], "spread"),
        (["montecarlo", "--workers", "0"], "--workers"),
        (["sweep", "--targets", "10:5:1"], "--targets"),
        (["sweep", "--alphas", "4:24"], "--alphas"),
        (["sweep", "--alphas", "0:10:2"], "each --alphas value"),  # the flag, not the field
        (["series", "--commands", "0:10,x"], "--commands"),
        (["series", "--commands", "2:10,5:20"], "--commands"),
        (["disturbance", "--freq", "-1"], "--freq"),
        (["montecarlo", "--scheduler", "tcp://127.0.0.1:9"], "--scheduler"),
    ],
)
def test_bad_study_input_is_one_line_exit_2_and_creates_nothing(tmp_path, args, needle):
    run = cli(*args, "--out", "out", cwd=tmp_path)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in run.stderr
    assert list(tmp_path.iterdir()) == []


def test_dask_cluster_gives_the_local_pool_numbers(tmp_path):
    distributed = pytest.importorskip("distributed")
    study = MonteCarloStudy(runs=16, seed=11, history_stride=40)
    local = run_study(study, tmp_path / "local", Execution(workers=2, progress=False))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        on_dask = run_study(
            study, tmp_path / "dask", Execution(scheduler=cluster.scheduler_address, progress=False)
        )
        via_cli = cli(
            "montecarlo",
            "--runs",
            "16",
            "--seed",
            "11",
            "--history-stride",
            "40",
            "--scheduler",
            cluster.scheduler_address,
            "--out",
            "cli",
            "--json",
            cwd=tmp_path,
        )
    pd.testing.assert_frame_equal(local.metrics, on_dask.metrics)
    pd.testing.assert_frame_equal(local.histories, on_dask.histories)
    assert via_cli.returncode == 0, via_cli.stderr
    pd.testing.assert_frame_equal(
        pd.read_csv(tmp_path / "cli" / "runs.csv"),
        local.metrics.reset_index(drop=True),
        check_dtype=False,
    )


def test_weak_moments_are_flown_long_enough_and_summaries_survive(tmp_path):
    """spread 0.99 draws moments down to 1 % of nominal: runs are sized for the weaker moment,
    and a run that still never reaches 63 % is counted, not allowed to break the tables."""
    run = cli(
        "sweep",
        "--runs",
        "12",
        "--spread",
        "0.99",
        "--targets",
        "10",
        "--alphas",
        "12",
        "--out",
        "out",
        "--json",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    (point,) = json.loads(run.stdout)["points"]
    assert point["runs"] == 12 and point["runs_not_reaching_63pct"] == 0
    assert point["t63_max_s"] > 3 * point["t63_nominal_s"]  # the weak draws are really weak
