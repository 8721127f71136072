"""The flying-qualities envelope: the grid against the single-point check, regimes, determinism,
resume, the CLI and its figures."""

from __future__ import annotations

import doctest
import json
import math
import subprocess
import sys

import pandas as pd
import pytest

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.grading import flying_qualities as fq
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate, simulate_hold
from plasma_fcs.studies import envelope as flight_envelope
from plasma_fcs.studies.envelope import EnvelopeStudy, run_envelope

SERIAL = Execution(workers=1, progress=False)


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.mark.parametrize("dynamics", ["paper", "physical"])
def test_grid_reproduces_the_single_point_check_exactly(tmp_path, dynamics):
    study = EnvelopeStudy(airspeeds_m_s=(10.0, 15.0), alphas_deg=(12.0,), dynamics=dynamics)
    row = run_envelope(study, tmp_path / "env", SERIAL).at(15.0, 12.0)
    nominal = Case(alpha_deg=12.0, airspeed_m_s=15.0, dynamics=dynamics)
    # what `plasma-fcs check` computes on the held and the closed-loop histories
    held = fq.evaluate(simulate_hold(nominal, 1.0, study.hold_s), "I", "A")
    closed = fq.evaluate(simulate(nominal).history, "I", "A")
    expected = {c.criterion: c for c in held[1:]}
    expected["paper_t63"] = closed[0]
    for name, c in expected.items():
        value = row[f"{name}_value"]
        assert math.isnan(value) if c.value is None else value == c.value, name
        assert row[f"{name}_label"] == c.level_label, name
        assert row[f"{name}_reason"] == c.reason, name


def test_check_command_on_the_nominal_history_agrees_with_the_grid(tmp_path):
    study = EnvelopeStudy(airspeeds_m_s=(15.0,), alphas_deg=(12.0,), dynamics="physical")
    row = run_envelope(study, tmp_path / "env", SERIAL).at(15.0, 12.0)
    simulate_hold(Case(dynamics="physical"), 1.0, study.hold_s).to_csv(
        tmp_path / "h.csv", index=False
    )
    run = cli("check", "--history", "h.csv", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    for c in json.loads(run.stdout)[1:]:
        fields = {k: v for k, v in c.items() if k in fq.Criterion.__dataclass_fields__}
        assert row[f"{c['criterion']}_label"] == fq.Criterion(**fields).level_label
        if c["value"] is not None:  # the CSV round trip keeps 17 significant digits
            assert row[f"{c['criterion']}_value"] == pytest.approx(c["value"], rel=1e-12)


def test_autorotation_is_not_graded_and_stall_is_flagged(tmp_path):
    physical = run_envelope(
        EnvelopeStudy(
            airspeeds_m_s=(15.0,), alphas_deg=(12.0, 20.0), dynamics="physical", hold_s=2.0
        ),
        tmp_path / "a",
        SERIAL,
    )
    spun = physical.at(15.0, 20.0)
    assert spun["regime"] == "autorotation" and spun["roll_damping_Nm_s"] > 0
    assert all(math.isnan(spun[f"{n}_level"]) for n in flight_envelope.CRITERIA)
    assert spun["combined_label"] == "autorotation"
    assert physical.at(15.0, 12.0)["regime"] == "attached"
    # the paper dynamics have no roll damping: past stall the point is graded, but flagged
    paper = run_envelope(
        EnvelopeStudy(airspeeds_m_s=(15.0,), alphas_deg=(18.0,), hold_s=2.0), tmp_path / "b", SERIAL
    ).at(15.0, 18.0)
    assert paper["regime"] == "stall" and paper["roll_performance_label"] in ("1", "2", "3")
    assert physical.stall_alpha_deg == 17.0 and physical.stall_alpha_plasma_deg == 20.0


def test_combined_level_is_the_worst_spec_criterion(tmp_path):
    result = run_envelope(
        EnvelopeStudy(airspeeds_m_s=(15.0,), alphas_deg=(12.0,)), tmp_path / "e", SERIAL
    )
    row = result.at(15.0, 12.0)
    # paper dynamics: tau_R does not exist (beyond Level 3), whatever the roll performance
    assert row["tau_R_label"] == "beyond 3" and row["combined_label"] == "beyond 3"
    grid = result.level_grid("combined")
    assert grid.loc[15.0, 12.0] == flight_envelope.BEYOND_LEVEL_3


@pytest.mark.study
def test_same_numbers_serial_parallel_and_resumed(tmp_path):
    study = EnvelopeStudy(
        airspeeds_m_s=(10.0, 20.0), alphas_deg=(6.0, 12.0), dynamics="physical", hold_s=2.0
    )
    serial = run_envelope(study, tmp_path / "s", SERIAL).table
    parallel = run_envelope(study, tmp_path / "p", Execution(workers=2, progress=False)).table
    resumed = run_envelope(
        study, tmp_path / "p", Execution(workers=2, resume=True, progress=False)
    ).table
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)
    pd.testing.assert_frame_equal(parallel, resumed, check_exact=True)


def test_envelope_command_writes_csv_figure_and_json(tmp_path):
    run = cli(
        "envelope",
        "--airspeeds",
        "15",
        "--alphas",
        "12:20:8",
        "--dynamics",
        "physical",
        "--hold",
        "2",
        "--out",
        "env",
        "--json",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    summary = json.loads(run.stdout)
    assert summary["points"] == 2 and summary["regimes"]["autorotation"] == 1
    assert {"envelope.csv", "envelope.png", "summary.json", "study.json"} <= {
        p.name for p in (tmp_path / "env").iterdir()
    }


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--airspeeds", "1:3:1"], "--airspeeds must be in [5, 40]"),
        (["--alphas", "0:40:10"], "--alphas must be in [1, 30]"),
        (["--hold", "0.1"], "--hold must be in [0.5, 120]"),
        (["--category", "Z"], "--category must be one of"),
    ],
)
def test_bad_envelope_input_is_one_line_exit_2_and_creates_nothing(tmp_path, args, needle):
    run = cli("envelope", *args, "--out", "env", cwd=tmp_path)
    assert run.returncode == 2
    assert needle in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "env").exists()


def test_figures_are_built_without_pyplot(tmp_path):
    code = (
        "import sys, matplotlib; from plasma_fcs import envelope, Execution\n"
        "r = envelope([15.0], [12.0], hold_s=1.0, execution=Execution(workers=1))\n"
        "fig = r.figure(); fig.savefig('e.png')\n"
        "print(type(fig).__name__, 'matplotlib.pyplot' in sys.modules,"
        " matplotlib.get_backend() if 'matplotlib.pyplot' in sys.modules else '-')"
    )
    run = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.split()[:2] == ["Figure", "False"]
    assert (tmp_path / "e.png").stat().st_size > 10_000


def test_doctests():
    failures, tried = doctest.testmod(flight_envelope)
    assert tried > 0 and failures == 0


@pytest.mark.study
def test_dask_cluster_gives_the_local_envelope(tmp_path):
    distributed = pytest.importorskip("distributed")
    study = EnvelopeStudy(
        airspeeds_m_s=(10.0, 20.0), alphas_deg=(12.0,), dynamics="physical", hold_s=1.0
    )
    local = run_envelope(study, tmp_path / "local", SERIAL).table
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        on_dask = run_envelope(
            study, tmp_path / "dask", Execution(scheduler=cluster.scheduler_address, progress=False)
        )
    pd.testing.assert_frame_equal(local, on_dask.table, check_exact=True)


def test_resume_flies_only_the_missing_points(tmp_path):
    study = EnvelopeStudy(airspeeds_m_s=(15.0,), alphas_deg=(8.0, 12.0), hold_s=1.0)
    first = run_envelope(study, tmp_path / "env", SERIAL).table
    chunks = sorted((tmp_path / "env" / "chunks").iterdir())
    chunks[-1].unlink()  # as if killed before the last chunk was written
    resumed = run_envelope(
        study, tmp_path / "env", Execution(workers=1, resume=True, progress=False)
    ).table
    pd.testing.assert_frame_equal(first, resumed, check_exact=True)
    with pytest.raises(Exception, match="resume=True"):
        run_envelope(study, tmp_path / "env", SERIAL)  # not without --resume
