"""Issue 23, "Wrong or misleading output": what the Python API, `simulate`, `gusts`, `trim` and
`check` tell their reader, on the real engine; each test failed before its fix."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from plasma_fcs import evaluate, simulate
from plasma_fcs.errors import InputError
from plasma_fcs.grading.metrics import ARRIVAL_BAND, SETTLING_BAND
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate_free_flight import simulate_uav
from plasma_fcs.runs.turbulence import parse_turbulence

#: The gust columns a turbulent free-flight history carries (issue 23, item 14).
GUST_COLUMNS = ("u_gust_m_s", "v_gust_m_s", "w_gust_m_s", "p_gust_rad_s")


def test_evaluate_takes_a_run_result_for_its_history():
    result = simulate(Case())
    assert evaluate(result, "I", "A") == evaluate(result.history, "I", "A")


def test_evaluate_refuses_what_is_no_history_naming_the_argument():
    with pytest.raises(
        InputError, match=r"^history must be a pandas DataFrame or a run result, got int$"
    ):
        evaluate(3, "I", "A")


def test_evaluate_refuses_category_all_in_keyword_wording():
    history = simulate(Case()).history
    with pytest.raises(InputError) as caught:
        evaluate(history, "I", "all")
    assert str(caught.value).startswith("category must be one of A, B, C")
    assert "--" not in str(caught.value)


def test_a_turbulent_free_flight_history_carries_the_gusts_a_still_one_does_not():
    case = Case(target_deg=10.0, duration_s=2.0)
    still = simulate_uav(case).history
    gusty = simulate_uav(case, turbulence=parse_turbulence("moderate"), seed=3).history
    assert not set(GUST_COLUMNS) & set(still.columns)
    assert list(gusty.columns) == list(still.columns) + list(GUST_COLUMNS)
    for column in GUST_COLUMNS:
        assert gusty[column].abs().max() > 0.0, column  # the gusts blow
    # the rig's history is unchanged: no gust column there
    assert not set(GUST_COLUMNS) & set(simulate(Case()).history.columns)


def plasma_fcs(*args: str, cwd) -> subprocess.CompletedProcess:
    """The CLI as a user runs it, in its own process."""
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=600,
    )


def test_simulate_names_the_settling_and_arrival_bands(tmp_path):
    run = plasma_fcs("simulate", "--alpha", "12", "--target", "10", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    lines = {line.split()[0]: line for line in run.stdout.splitlines() if line.startswith("  ")}
    assert f"within {ARRIVAL_BAND * 100:g} % of the commanded change" in lines["arrival_time_s"]
    assert f"within {SETTLING_BAND * 100:g} % of it" in lines["settling_time_s"]
    assert "(" not in lines["overshoot_pct"]  # only the two banded times carry a note


def small_gusts(tmp_path, *levels: str, json_out: bool = True) -> subprocess.CompletedProcess:
    """A gust study small enough for a test (1 seed, 2 s windows at 500 Hz, one limit point)."""
    args = ["gusts", "--out", str(tmp_path / "g"), "--turbulence", ",".join(levels)]
    args += ["--seeds", "1", "--window", "2", "--limit-grid", "2", "--dt", "0.002"]
    args += ["--series", "0:5", "--workers", "1"] + (["--json"] if json_out else [])
    run = plasma_fcs(*args, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    return run


def test_the_gust_verdict_claims_only_the_level_flown(tmp_path):
    verdict = json.loads(small_gusts(tmp_path, "light").stdout)["verdict"]
    assert "MIL-F-8785C light turbulence" in verdict
    assert "moderate" not in verdict and "severe" not in verdict


def test_the_gust_verdict_in_still_air_says_still_air_and_lists_its_shares(tmp_path):
    verdict = json.loads(small_gusts(tmp_path, "0").stdout)["verdict"]
    assert verdict.startswith("Yes: ")  # plasma holds in still air: no claim of failing a level
    assert "in still air (share of 1 gust field held: wings level in still air: 100 %" in verdict
    assert "light, moderate" not in verdict and "held: )" not in verdict


def test_gusts_prints_its_answer_the_limit_and_the_series(tmp_path):
    out = small_gusts(tmp_path, "light", json_out=False).stdout
    summary = json.loads((tmp_path / "g" / "summary.json").read_text())
    assert out.startswith(summary["verdict"])
    limit = summary["intensity_limit"]
    assert (
        f"intensity limit: wings level held in every gust field up to W20 {limit['median_kt']:g} kt"
        in out
    )
    series = summary["series"]
    assert (
        f"series 0:5 in light turbulence: RMS error {series['rms_error_median_deg']:.2f} deg" in out
    )


def test_a_trim_that_fails_says_what_to_change(tmp_path):
    run = plasma_fcs("trim", "--airspeed", "9", cwd=tmp_path)
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr
    assert run.stderr.rstrip().endswith("try a higher --airspeed")
    sweep = plasma_fcs("trim", "--sweep", "8:9:1", cwd=tmp_path)
    assert sweep.returncode == 0, sweep.stderr
    assert sweep.stdout.count("try a higher airspeed\n") == 2 and "airspeed_m_s" not in sweep.stdout


def test_trim_sweep_plot_with_no_trimmed_point_is_refused_in_one_line(tmp_path):
    run = plasma_fcs("trim", "--sweep", "5:7:1", "--plot", "x.png", cwd=tmp_path)
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr
    assert "no airspeed of --sweep 5:7:1 trims" in run.stderr
    assert not (tmp_path / "x.png").exists()


def test_trim_sweep_plot_says_the_figure_was_written(tmp_path):
    run = plasma_fcs("trim", "--sweep", "14:15:1", "--plot", "env.png", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.splitlines()[-1] == "trim envelope figure written to env.png"
    assert (tmp_path / "env.png").stat().st_size > 0


@pytest.mark.parametrize(
    ("rows", "needle"),
    [
        (
            "0,0,0,1,0\n1,1,x,1,0\n2,2,2,1,0\n",
            "--history 'h.csv': p_deg_s has a non-numeric value 'x' in row 2",
        ),
        (
            "0,0,0,1,0\n1,1,1,1,0\n2,,2,1,0\n",
            "--history 'h.csv': phi_deg has an empty, NaN or infinite value in row 3",
        ),
        (
            "0,0,0,1,0\n1,1,1,1,\n2,2,2,1,0\n",
            "--history 'h.csv': target_deg has an empty, NaN or infinite value in row 2",
        ),
        (
            "0,0,0,1,0\n1,1,1,1,0\n1,2,2,1,0\n",
            "--history 'h.csv': time_s must increase strictly; row 3 (1) does not follow row 2 (1)",
        ),
    ],
)
def test_check_names_the_file_the_bad_column_and_its_row_and_no_flag_it_lacks(
    tmp_path, rows, needle
):
    (tmp_path / "h.csv").write_text("time_s,phi_deg,p_deg_s,u,target_deg\n" + rows)
    run = plasma_fcs("check", "--history", "h.csv", cwd=tmp_path)
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and needle in run.stderr, run.stderr
    assert "--target" not in run.stderr


def test_check_reads_past_bytes_that_are_not_utf8_in_a_column_it_does_not_use(tmp_path):
    body = b"0,0,0,1,a\n0.1,1,1,1,caf\xe9\n0.2,2,2,1,c\n0.3,3,3,1,d\n"
    (tmp_path / "h.csv").write_bytes(b"time_s,phi_deg,p_deg_s,u,n\xe9te\n" + body)
    run = plasma_fcs("check", "--history", "h.csv", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert len(json.loads(run.stdout)) == 4


def test_check_refuses_a_byte_that_is_not_utf8_in_a_column_it_uses_with_its_row(tmp_path):
    (tmp_path / "h.csv").write_bytes(
        b"time_s,phi_deg,p_deg_s,u\n0,0,0,1\n0.1,1,\xe9,1\n0.2,2,2,1\n"
    )
    run = plasma_fcs("check", "--history", "h.csv", cwd=tmp_path)
    assert run.returncode == 2 and run.stderr.count("\n") == 1, run.stderr
    assert "--history 'h.csv': p_deg_s has a non-numeric value" in run.stderr
    assert run.stderr.rstrip().endswith("in row 2")
