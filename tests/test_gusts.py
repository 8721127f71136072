"""Free flight in turbulence (issue 13), on the real engine: JSBSim's gusts against MIL-F-8785C's
low-altitude model, seeds, the inner loops' trim hold, turbulence off = issue 12's run, and the
gust study's determinism across worker counts."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.gust_searches import GustSearchSpec
from plasma_fcs.runs.gusts import GustCase, fly_gust, gust_metrics
from plasma_fcs.runs.simulate_free_flight import simulate_uav
from plasma_fcs.runs.turbulence import NONE, parse_turbulence
from plasma_fcs.studies.gusts import GustStudy, intensity_limit, run_gust_study, verdict

#: The issue's bound on JSBSim's gust statistics against the specification.
GUST_SIGMA_RTOL = 0.20
#: The issue's bounds on the trim drift of a 60 s wings-level hold in still air.
DRIFT_BANK_DEG = 0.5
DRIFT_AIRSPEED_M_S = 1.0
#: Gust statistics run: 4 gust fields x 1800 s at 100 Hz. The slowest gust (u, correlation time
#: L_u / V = 17.5 s) then has about 4 x 1800 / (2 x 17.5) = 200 independent samples: sigma is
#: estimated to about 5 %, so a 20 % band tests the model, not the sample. 100 Hz resolves the
#: fastest filter (p, L_p / V = 0.44 s) with 44 steps per time constant (bias < 1.2 %).
STATS_DT_S = 0.01
STATS_SECONDS = 1800.0
STATS_SEEDS = 4

#: A reused FDM starts a few ulps away from a fresh one: its gusts (m/s, rad/s) agree to this.
REUSED_ROUNDOFF_ATOL = 1e-12

FT = 0.3048
KT = 1852.0 / 3600.0


def milspec_low_altitude(w20_kt: float, h_m: float, span_m: float) -> dict[str, float]:
    """MIL-F-8785C's low-altitude model, written out here from the specification (Figs. 10, 11
    and the roll-gust spectrum Phi_p; plasma_fcs.runs.turbulence cites them), feet inside."""
    h, b = h_m / FT, span_m / FT
    sigma_w = 0.1 * w20_kt * KT / FT
    sigma_u = sigma_w / (0.177 + 0.000823 * h) ** 0.4
    length_w = h
    # sigma_p^2 = integral over Omega of sigma_w^2 / L_w 0.8 (pi L_w / 4b)^(1/3) / (1 + (4b Omega/pi)^2)
    sigma_p = sigma_w * math.sqrt(
        0.8 / length_w * (math.pi * length_w / (4 * b)) ** (1 / 3) * math.pi**2 / (8 * b)
    )
    return {"u_m_s": sigma_u * FT, "v_m_s": sigma_u * FT, "w_m_s": sigma_w * FT, "p_rad_s": sigma_p}


@pytest.fixture(scope="module")
def uav_100hz():
    return FreeFlight(airspeed_m_s=15.0, dt_s=STATS_DT_S)


@pytest.mark.freeflight
def test_gust_statistics_match_the_low_altitude_model(uav_100hz):
    light = parse_turbulence("light")
    samples = {name: [] for name in ("u_m_s", "v_m_s", "w_m_s", "p_rad_s")}
    for seed in range(STATS_SEEDS):
        uav_100hz.set_turbulence(light.w20_fps, light.severity, seed)
        gusts = uav_100hz.record_gusts(int(STATS_SECONDS / STATS_DT_S))
        for name in samples:
            samples[name].append(gusts[name])
    uav_100hz.set_turbulence()
    spec = milspec_low_altitude(15.0, uav_100hz.altitude_m, uav_100hz.span_m)
    for name, parts in samples.items():
        sigma = float(np.sqrt(np.mean(np.concatenate(parts) ** 2)))
        assert sigma == pytest.approx(spec[name], rel=GUST_SIGMA_RTOL), name


def test_same_seed_same_gusts_other_seed_other_gusts():
    uav_100hz = FreeFlight(airspeed_m_s=15.0, dt_s=STATS_DT_S)  # fresh: its first run is exact
    light = parse_turbulence("light")
    n = 500

    def gusts(vehicle, seed):
        vehicle.set_turbulence(light.w20_fps, light.severity, seed)
        return np.column_stack(list(vehicle.record_gusts(n).values()))

    first = gusts(uav_100hz, 0)
    other = gusts(uav_100hz, 1)
    again = gusts(uav_100hz, 0)  # the same FDM after another field: its filters re-initialised
    fresh = gusts(FreeFlight(airspeed_m_s=15.0, dt_s=STATS_DT_S), 0)
    uav_100hz.set_turbulence()
    assert np.array_equal(first, fresh)
    # a reused FDM: its initial condition carries the last run's round-off (psi 0 or 2 pi, the
    # airspeed to an ulp), and the gust filters' time constants L / V with it
    assert np.abs(first - again).max() < REUSED_ROUNDOFF_ATOL
    assert np.abs(first - other).max() > 0.1 * np.abs(first).max()


#: A FreeFlight that has flown before (even only FGLinearization's perturbations) differs from
#: simulate_uav's by round-off (issue 12's own door: up to 2e-13 rad), so "identical" on a
#: vehicle with a past is to this bound; simulate_uav itself is compared bit for bit.
REUSE_ATOL_RAD = 1e-11


def test_turbulence_off_is_issue_12s_free_flight():
    from plasma_fcs.runs.simulate import fly_trace

    case = Case(target_deg=10.0, dt_s=0.005, duration_s=3.0, law="compensated", dynamics="physical")
    reference = np.radians(simulate_uav(case).history["phi_deg"].to_numpy())
    # turbulence of 0 kt, and turbulence none, are issue 12's run bit for bit
    calm = simulate_uav(case, turbulence=parse_turbulence("0")).history
    assert np.array_equal(np.radians(calm["phi_deg"].to_numpy()), reference)
    vehicle = FreeFlight(airspeed_m_s=15.0, dt_s=0.005, plasma_lag_s=case.lag_s)
    vehicle.set_turbulence()
    assert np.abs(fly_trace(vehicle, case).phi_rad - reference).max() < REUSE_ATOL_RAD
    # a turbulent run with the inner loops leaves nothing behind once both are off again
    light = parse_turbulence("light")
    vehicle.set_turbulence(light.w20_fps, light.severity, 3)
    vehicle.set_autopilot(True)
    vehicle.hold(1.0, 200)
    vehicle.set_turbulence()
    vehicle.set_autopilot(False)
    assert np.abs(fly_trace(vehicle, case).phi_rad - reference).max() < REUSE_ATOL_RAD


@pytest.mark.freeflight
@pytest.mark.parametrize("control", ["none", "compensated"])
def test_sixty_seconds_wings_level_in_still_air_keep_the_trim(control):
    run = fly_gust(GustCase(NONE, control=control, window_s=60.0, lead_in_s=0.0))
    columns = run.columns
    assert np.abs(columns["phi_deg"]).max() < DRIFT_BANK_DEG
    assert np.abs(columns["airspeed_m_s"] - run.trim_airspeed_m_s).max() < DRIFT_AIRSPEED_M_S


def test_light_turbulence_moves_the_bank_and_plasma_fights_it():
    """Light turbulence rolls the UAV by degrees within seconds; the plasma law is on for it."""
    light = parse_turbulence("light")
    calm = fly_gust(GustCase(NONE, control="none", window_s=5.0, lead_in_s=0.0))
    gusty = fly_gust(GustCase(light, seed=0, control="none", window_s=5.0, lead_in_s=0.0))
    fought = fly_gust(GustCase(light, seed=0, control="compensated", window_s=5.0, lead_in_s=0.0))
    assert calm.metrics.peak_error_deg < 0.01
    assert gusty.metrics.peak_error_deg > 1.0
    assert fought.metrics.duty > 0.5


def test_gust_metrics_by_hand():
    t = np.arange(6) * 0.5
    phi = np.array([50.0, 1.0, -2.0, 2.0, 0.0, 6.0])
    u = np.array([1.0, 1.0, 0.0, -1.0, -1.0, 0.0])
    m = gust_metrics(t, phi, np.zeros(6), u, np.zeros(6), np.full(6, 15.0), 0.5, 15.0)
    # window rows 1..5: errors 1, -2, 2, 0, 6; span 2.5 s; on in rows 1, 3, 4 (the last row's
    # command acts after the window): 1.5 s; switches 1->0, 0->-1, -1->0: 3
    assert m.peak_error_deg == 6.0
    assert m.rms_error_deg == pytest.approx(math.sqrt((1 + 4 + 4 + 0 + 36) / 5))
    assert m.plasma_energy_J == pytest.approx(180.0 * 1.5)
    assert m.switches_per_s == pytest.approx(3 / 2.5)
    assert not m.holds


def test_intensity_limit_is_the_last_grid_value_held_in_a_row():
    runs = pd.DataFrame(
        {
            "label": ["limit"] * 6,
            "seed": [0, 0, 0, 1, 1, 1],
            "w20_kt": [1.0, 2.0, 4.0] * 2,
            "holds": [True, False, True, True, True, False],
        }
    )
    limit = intensity_limit(runs)
    assert limit["per_seed_kt"] == {0: 1.0, 1: 2.0}
    assert limit["median_kt"] == 1.5


@pytest.mark.freeflight
def test_gust_study_is_the_same_for_one_and_two_workers_and_on_dask(tmp_path):
    study = GustStudy(
        levels=("light",),
        seeds=2,
        window_s=2.0,
        limit_grid_kt=(2.0, 30.0),
        dt_s=0.002,
        series="0:5",
    )
    serial = run_gust_study(study, tmp_path / "one", Execution(workers=1, progress=False))
    parallel = run_gust_study(study, tmp_path / "two", Execution(workers=2, progress=False))
    pd.testing.assert_frame_equal(serial.runs, parallel.runs)
    pd.testing.assert_frame_equal(serial.histories, parallel.histories)
    # seed k is one gust field across the parts: its plasma and no-plasma runs differ
    holds = serial.runs[serial.runs["label"] == "hold 0"]
    assert holds["rms_error_deg"].nunique() == len(holds)
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        on_dask = run_gust_study(
            study, tmp_path / "dask", Execution(scheduler=cluster.scheduler_address, progress=False)
        )
    pd.testing.assert_frame_equal(serial.runs, on_dask.runs)
    pd.testing.assert_frame_equal(serial.histories, on_dask.histories)


@pytest.mark.freeflight
def test_limit_search_stopping_at_each_seeds_first_failure_changes_no_number_shown():
    """Issue 22: each seed's search ends at its first failure. Against the whole grid flown, on
    the real engine: the limit, the holds table, the section's text (verdict, per-seed limits,
    the series) and every run flown are the same, bit for bit; only runs above a failure are
    missing, and every seed's search ends at a failure or at the grid's top."""
    from plasma_fcs.report.gusts import gust_section
    from plasma_fcs.report.render import to_markdown

    sizes = dict(
        levels=("light",),
        seeds=2,
        window_s=2.0,
        limit_grid_kt=(2.0, 8.0, 30.0, 45.0),
        dt_s=0.002,
        series="0:5",
    )
    whole = run_gust_study(
        GustStudy(limit_search="whole_grid", **sizes), None, Execution(workers=1, progress=False)
    )
    first = run_gust_study(GustStudy(**sizes), None, Execution(workers=2, progress=False))
    assert first.limit == whole.limit
    pd.testing.assert_frame_equal(first.holds, whole.holds)
    assert to_markdown("t", [gust_section(first)]) == to_markdown("t", [gust_section(whole)])
    flown = whole.runs[whole.runs["index"].isin(first.runs["index"])].reset_index(drop=True)
    pd.testing.assert_frame_equal(first.runs, flown)
    kept = whole.histories[whole.histories["index"].isin(first.runs["index"])]
    pd.testing.assert_frame_equal(first.histories, kept.reset_index(drop=True))
    limit = first.runs[first.runs["label"] == "limit"]
    assert len(limit) < len(whole.runs[whole.runs["label"] == "limit"])  # it saved runs
    for _, rows in limit.groupby("seed"):
        rows = rows.sort_values("w20_kt")
        assert rows["holds"].iloc[:-1].all()  # held up to the last run flown
        grid_top = rows["w20_kt"].iloc[-1] == max(sizes["limit_grid_kt"])
        assert grid_top or not rows["holds"].iloc[-1]  # which failed, or is the grid's top


@pytest.mark.freeflight
def test_limit_bisection_finds_the_whole_grids_limit_with_fewer_runs():
    """The report's limit search bisects the W20 grid. Against the whole grid flown, on the real
    engine: each field holds up to its limit and fails above it (the property the bisection
    takes), the limits are the same, every run flown is the same bit for bit, and fewer fly."""
    sizes = dict(
        levels=("light",),
        seeds=2,
        window_s=2.0,
        limit_grid_kt=(1.0, 2.0, 4.0, 6.0, 8.0, 12.0, 16.0, 30.0, 45.0),
        dt_s=0.002,
        series="0:5",
    )
    whole = run_gust_study(
        GustStudy(limit_search="whole_grid", **sizes), None, Execution(workers=1, progress=False)
    )
    bisected = run_gust_study(
        GustStudy(limit_search="bisection", **sizes), None, Execution(workers=2, progress=False)
    )
    grid = whole.runs[whole.runs["label"] == "limit"]
    for _, rows in grid.groupby("seed"):
        held = rows.sort_values("w20_kt")["holds"].to_numpy()
        assert held[0] and not held[-1] and (np.diff(held.astype(int)) <= 0).all()  # monotone
    assert bisected.limit == whole.limit
    flown = whole.runs[whole.runs["index"].isin(bisected.runs["index"])].reset_index(drop=True)
    pd.testing.assert_frame_equal(bisected.runs, flown)
    limit = bisected.runs[bisected.runs["label"] == "limit"]
    assert len(limit) <= 2 * 4 < len(grid)  # log2(9 + 1) rounded up per field
    with pytest.raises(InputError, match="every case deciding"):
        GustSearchSpec(
            0,
            tuple(grid_case for _, grid_case in GustStudy(**sizes).layout()[:2]),
            (0, 1),
            deciding=(True, False),
            bisect=True,
        )


@pytest.mark.freeflight
def test_holds_climbing_to_each_fields_first_failure_change_no_verdict_and_no_run_flown():
    """Issue 22: each field's and target's holds stop after the first intensity at which the
    law fails. Against every level flown, on the real engine: every run flown is the same bit
    for bit, every hold the search left out fails when flown, so every level's share of fields
    held (and the verdict) is the same, and runs were saved."""
    sizes = dict(
        levels=("2", "8", "45"),
        seeds=2,
        window_s=2.0,
        limit_grid_kt=(2.0,),
        dt_s=0.002,
        series="0:5",
    )
    every = run_gust_study(GustStudy(**sizes), None, Execution(workers=1, progress=False))
    climbed = run_gust_study(
        GustStudy(hold_search="first_failure", **sizes), None, Execution(workers=2, progress=False)
    )
    flown = every.runs[every.runs["index"].isin(climbed.runs["index"])].reset_index(drop=True)
    pd.testing.assert_frame_equal(climbed.runs, flown)
    left_out = every.runs[~every.runs["index"].isin(climbed.runs["index"])]
    assert len(left_out) and left_out["label"].str.startswith("hold").all()
    law_left_out = left_out[left_out["control"] != "none"]
    assert len(law_left_out) and not law_left_out["holds"].any()  # decided right: they fail
    law = "compensated"
    for holds in (every.holds, climbed.holds):
        assert set(holds["control"]) == {law, "none"}
    shares = every.holds[every.holds["control"] == law].set_index(["w20_kt", "target_deg"])
    for (w20, target), row in shares.iterrows():
        mine = climbed.holds[
            (climbed.holds["control"] == law)
            & (climbed.holds["w20_kt"] == w20)
            & (climbed.holds["target_deg"] == target)
        ]
        # a level not flown at all counts as failing for every field
        share = float(mine["hold_fraction"].iloc[0]) if len(mine) else 0.0
        assert share == row["hold_fraction"]
        if len(mine):
            assert int(mine["seeds"].iloc[0] + mine["fields_decided"].iloc[0]) == sizes["seeds"]
    assert verdict(climbed).split(" (")[0] == verdict(every).split(" (")[0]
    with pytest.raises(InputError, match="own W20"):
        GustStudy(hold_search="first_failure", levels=("light", "15"))
    with pytest.raises(InputError, match="bank_deg must not be 0"):  # two wings-level targets
        GustStudy(hold_search="first_failure", bank_deg=0.0)


@pytest.mark.freeflight
def test_gusts_aircraft_flies_a_description_as_the_built_in_uav(tmp_path):
    """``gusts --aircraft FILE.toml`` flies the description's own JSBSim root (passed down as a
    `Vehicle`, never re-resolved): built from airframes/plasma_uav.toml it is the built-in UAV,
    so every number equals the built-in's, which ``GustStudy()`` flies by default, but the
    plasma energy: the description's own power per side (900 W/m over its banks), not the
    paper's 180 W the built-in keeps."""
    sizes = dict(levels=("light",), seeds=1, window_s=2.0, limit_grid_kt=(2.0, 30.0), dt_s=0.002)
    cache = tmp_path / "cache"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "plasma_fcs",
            "gusts",
            "--out",
            str(tmp_path / "built"),
            "--aircraft",
            str(Path(__file__).resolve().parents[1] / "airframes" / "plasma_uav.toml"),
            "--turbulence",
            "light",
            "--seeds",
            "1",
            "--window",
            "2",
            "--limit-grid",
            "2,30",
            "--dt",
            "0.002",
            "--series",
            "0:5",
            "--workers",
            "1",
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "PLASMA_FCS_CACHE": str(cache)},
    )
    assert done.returncode == 0, done.stderr
    flown = json.loads(done.stdout)["parameters"]["aircraft"]
    assert flown["kind"] == "free_flight" and flown["root"].startswith(str(cache))
    built = pd.read_csv(tmp_path / "built" / "runs.csv")
    builtin = run_gust_study(
        GustStudy(series="0:5", **sizes), None, Execution(workers=1, progress=False)
    ).runs
    numbers = built.select_dtypes("number").columns.drop("plasma_energy_J")
    assert len(built) == len(builtin) and len(numbers) > 10
    np.testing.assert_allclose(built[numbers], builtin[numbers], rtol=0, atol=1e-9)
    power_W = flown["plasma_power_W"]
    assert power_W != pytest.approx(180.0)  # else the energy below would not tell
    np.testing.assert_allclose(
        built["plasma_energy_J"], builtin["plasma_energy_J"] * power_W / 180.0, rtol=1e-12
    )


def test_gusts_cli_rejects_bad_input_in_one_line(tmp_path):
    out = tmp_path / "o"
    for flags, name in (
        (["--turbulence", "gale"], "--turbulence"),
        (["--seeds", "0"], "--seeds"),
        (["--coordination", "maybe"], "--coordination"),
        (["--bank", "80"], "--bank"),
        (["--limit-grid", "3,2"], "--limit-grid"),
    ):
        done = subprocess.run(
            [sys.executable, "-m", "plasma_fcs", "gusts", "--out", str(out), *flags],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert done.returncode == 2, flags
        assert name in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
        assert not out.exists()


#: The script's light turbulence must reach the model: its roll gust at least half the spec's
#: (the statistics test checks the level itself; 60 s is too short for a 20 % estimate).
SCRIPT_GUST_FRACTION = 0.5
#: The inner loops hold the airspeed within this in light turbulence (sigma_u is 1.1 m/s).
SCRIPT_AIRSPEED_BAND_M_S = 3.0


@pytest.mark.freeflight
def test_stock_script_flies_the_xml_law_in_light_turbulence(tmp_path):
    from plasma_fcs.fdm.scripts import run_script
    from plasma_fcs.vehicles.resources import script_file

    frame = pd.read_csv(run_script(script_file("uav_gusts_light"), tmp_path)[0])
    assert frame["time_s"].iloc[-1] == pytest.approx(61.0)
    before, after = frame[frame["time_s"] < 1.0], frame[frame["time_s"] > 2.0]
    assert np.abs(before["turb_p_rad_s"]).max() == 0.0  # still air while trimming
    spec = milspec_low_altitude(15.0, 100.0, 3.0)
    assert after["turb_p_rad_s"].std() > SCRIPT_GUST_FRACTION * spec["p_rad_s"]
    assert np.abs(after["airspeed_m_s"] - 15.0).max() < SCRIPT_AIRSPEED_BAND_M_S
    assert set(np.unique(after["u"])) <= {-1.0, 0.0, 1.0} and after["u"].abs().sum() > 0
    runner = Path(sys.executable).with_name("jsbsim")
    if runner.exists():  # and the stock runner flies it with no error
        repo = Path(__file__).resolve().parents[1]
        done = subprocess.run(
            [
                str(runner),
                f"--root={repo}",
                f"--script={repo / 'scripts' / 'uav_gusts_light.xml'}",
                "--simulation-rate=1000",
                f"--outputpath={tmp_path}",
            ],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0
        assert "ERROR" not in done.stdout.upper() and "ERROR" not in done.stderr.upper()


@pytest.mark.freeflight
def test_report_section_answers_first_and_draws_its_figures(tmp_path):
    from plasma_fcs.plot.runs import save_png
    from plasma_fcs.report.gusts import gust_report
    from plasma_fcs.report.render import to_markdown

    study = GustStudy(seeds=2, window_s=2.0, limit_grid_kt=(2.0, 30.0), dt_s=0.002, series="0:5")
    content = gust_report(tmp_path / "work", Execution(workers=1, progress=False), study=study)
    first = content.section.blocks[0][1]
    assert first.startswith(("Yes:", "No:"))
    assert all(level in first for level in ("light", "moderate", "severe"))
    assert "Free flight in turbulence" in to_markdown("t", [content.section])
    for name, build in content.figures.items():
        target = tmp_path / f"{name}.part"  # the report draws into a temporary file first
        save_png(build(), target)  # each figure is built when it is drawn
        assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert content.summary["intensity_limit"]["seeds"] == 2


#: The rudder coordinator must cut the sideslip of a released 20 deg bank by at least this share
#: (its yaw authority is small, N_dr = -4 rad/s^2 per rad: it reduces beta, it cannot null it).
COORDINATOR_BETA_CUT = 0.2


@pytest.mark.freeflight
def test_turn_coordinator_reduces_the_sideslip_of_a_bank():
    runs = {
        on: fly_gust(
            GustCase(
                NONE,
                control="none",
                target_deg=20.0,
                window_s=20.0,
                lead_in_s=0.0,
                dt_s=0.002,
                coordination=on,
            )
        )
        for on in (True, False)
    }
    assert (
        runs[True].metrics.rms_beta_deg
        < (1 - COORDINATOR_BETA_CUT) * runs[False].metrics.rms_beta_deg
    )
