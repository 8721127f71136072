"""The paper's studies: seeded, parallel, resumable, and their claims against physics."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import Execution, chunk_size_for
from plasma_fcs.runs.authority import AuthorityModel
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.runs.series import PAPER_DELAY_BOUND_S, CommandSeries
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
    parameters,
    parse_range,
)
from plasma_fcs.studies.results import run_study, write_outputs

SERIAL = Execution(workers=1, progress=False)
PARALLEL = Execution(workers=2, progress=False)


def test_sampled_scales_are_uniform_in_the_band():
    spread, n = 0.2, 4000
    scales = np.array([AuthorityModel(spread=spread).draw(7, i).scale for i in range(n)])
    assert scales.min() >= 1 - spread and scales.max() <= 1 + spread
    # mean of U[1-s, 1+s] is 1 with standard error s / sqrt(3 n); 4 standard errors
    assert abs(scales.mean() - 1.0) < 4 * spread / math.sqrt(3 * n)
    assert scales.std() == pytest.approx(spread / math.sqrt(3), rel=0.05)
    # a run's draw depends on (seed, index) only
    assert AuthorityModel(spread=spread).draw(7, 123) == AuthorityModel(spread=spread).draw(7, 123)
    assert AuthorityModel(spread=spread).draw(8, 123) != AuthorityModel(spread=spread).draw(7, 123)


def test_same_seed_same_numbers_for_one_and_two_workers(tmp_path):
    study = MonteCarloStudy(runs=24, seed=3, history_stride=25)
    serial = run_study(study, tmp_path / "serial", SERIAL)
    parallel = run_study(study, tmp_path / "parallel", PARALLEL)
    pd.testing.assert_frame_equal(serial.metrics, parallel.metrics)
    pd.testing.assert_frame_equal(serial.histories, parallel.histories)
    other_seed = run_study(
        MonteCarloStudy(runs=24, seed=4, history_stride=25), tmp_path / "other", PARALLEL
    )
    assert not np.array_equal(
        other_seed.metrics["authority_scale"], serial.metrics["authority_scale"]
    )


def test_r2_spread_makes_overshoot_and_arrival_vary(tmp_path):
    """R2: with +-20 % some runs overshoot clearly more than nominal, and arrival times spread."""
    result = run_study(MonteCarloStudy(runs=100, spread=0.2, history_stride=0), tmp_path, PARALLEL)
    nominal = result.metrics[result.metrics["label"] == "nominal"].iloc[0]
    mc = result.metrics[result.metrics["label"] == "mc"]
    assert len(mc) == 100
    assert mc["overshoot_pct"].max() > nominal["overshoot_pct"] + 2.0
    assert mc["arrival_time_s"].max() - mc["arrival_time_s"].min() > 0.05
    # a weaker moment than nominal is what overshoots: the law starts braking where the nominal
    # moment would stop in time, and the weaker one cannot
    strong = mc[mc["authority_scale"] > 1.1]["overshoot_pct"]
    weak = mc[mc["authority_scale"] < 0.9]["overshoot_pct"]
    assert weak.min() > strong.max()


def ideal_max_dphi_pct(
    a: float, target: float, amplitude: float, freq_hz: float, dt: float, duration: float
) -> float:
    """Max |phi_perturbed - phi_nominal| in % of the target for an ideal double integrator
    phi'' = a u (1 + A sin(2 pi f t)), integrated exactly over each step, flown by the paper's
    law sampled every dt with a one-sample delay (as the Python loop on JSBSim acts)."""

    def fly(amp):
        w = 2 * math.pi * freq_hz
        phi = p = 0.0
        applied = None
        out = [0.0]
        for k in range(int(round(duration / dt))):
            t = k * dt
            s = phi + p * abs(p) / (2 * a) - target
            u = 1.0 if s < 0 else -1.0 if s > 0 else 1.0 if p < 0 else -1.0 if p > 0 else 0.0
            acting = u if applied is None else applied
            applied = u
            if amp:
                dv = a * acting * (dt - amp / w * (math.cos(w * (t + dt)) - math.cos(w * t)))
                dx = p * dt + a * acting * (
                    dt * dt / 2
                    + amp / w * dt * math.cos(w * t)
                    - amp / w**2 * (math.sin(w * (t + dt)) - math.sin(w * t))
                )
            else:
                dv, dx = a * acting * dt, p * dt + 0.5 * a * acting * dt * dt
            phi, p = phi + dx, p + dv
            out.append(phi)
        return np.array(out)

    return float(np.abs(fly(amplitude) - fly(0.0)).max() / target * 100)


def test_r4_disturbance_matches_the_ideal_double_integrator(tmp_path):
    result = run_study(DisturbanceStudy(freqs_hz=(1.0, 30.0), amplitude=0.2), tmp_path, SERIAL)
    table = result.disturbance_table().set_index("freq_hz")
    a = result.authority_rad_s2[12.0]
    duration = float(result.history_of(0)["time_s"].iloc[-1])
    ideal = {f: ideal_max_dphi_pct(a, math.radians(10), 0.2, f, 0.001, duration) for f in (1, 30)}
    # JSBSim's integrators against exact per-step integration: within 0.05 percentage points
    assert table.loc[1.0, "max_dphi_pct"] == pytest.approx(ideal[1], abs=0.05)
    assert table.loc[30.0, "max_dphi_pct"] == pytest.approx(ideal[30], abs=0.05)
    assert 4.5 < ideal[1] < 5.5  # "close to 5 %": the paper's "< 5 %" is on the edge
    assert table.loc[30.0, "max_dphi_pct"] < 0.1 * table.loc[1.0, "max_dphi_pct"]
    assert abs(table.loc[30.0, "arrival_change_s"]) < abs(table.loc[1.0, "arrival_change_s"])


def test_r5_every_reached_command_within_half_a_second(tmp_path):
    series = CommandSeries.parse("0:10,3:-20,6:30,9:0")
    result = run_study(SeriesStudy(series, amplitude=0.2, freq_hz=1.0), tmp_path, SERIAL)
    table = result.tracking
    assert set(table["index"]) == {0, 1}  # nominal and perturbed
    reached = table[table["reached"]]
    assert len(reached) >= 6  # 3 of 4 commands in each run; 30 deg at 6 s is superseded
    assert (reached["delay_s"].abs() < PAPER_DELAY_BOUND_S).all()
    superseded = table[~table["reached"]]
    assert set(superseded["target_deg"]) == {30.0}  # 50 deg needs 3.4 s, it gets 3 s


def test_sweep_t63_below_level3_and_best_near_20_deg(tmp_path):
    """R3: every t63 below the 10 s the paper quotes, most effective near alpha = 20 deg."""
    study = SweepStudy(targets_deg=(10.0, 90.0), alphas_deg=(4.0, 12.0, 20.0, 24.0), runs=8)
    result = run_study(study, tmp_path, PARALLEL)
    table = result.sweep_table()
    assert table["below_level3"].all()
    by_alpha = table[table["target_deg"] == 10.0].set_index("alpha_deg")["t63_mean_s"]
    assert by_alpha.idxmin() == 20.0
    assert len(table) == 5  # (12, 10) is shared by both lines and flown once


def test_a_smaller_sweep_flies_the_first_runs_of_each_point_of_a_larger_one():
    """A sweep's run j of point k draws from (seed, k, j): at R runs per point it flies the
    first R runs of every point of a larger sweep (the report's smaller default is then the
    full sweep's first runs, as the Monte Carlo's are), on the real engine."""
    lines = dict(targets_deg=(10.0, 30.0), alphas_deg=(8.0,), seed=3)
    small = run_study(SweepStudy(runs=2, **lines), None, SERIAL).metrics
    large = run_study(SweepStudy(runs=4, **lines), None, SERIAL).metrics
    columns = ["alpha_deg", "target_deg", "label", "run", "authority_scale", "t63_s"]
    first = large[large["run"] < 2].reset_index(drop=True)[columns]
    pd.testing.assert_frame_equal(small[columns].reset_index(drop=True), first)
    # and the points do not share their draws, nor with the Monte Carlo's runs (numpy pads
    # (seed, k, 0) to (seed, k): run 0 of point k must not be the Monte Carlo's run k)
    scales = large[large["label"] == "mc"].groupby(["alpha_deg", "target_deg"])["authority_scale"]
    assert len({tuple(values) for _, values in scales}) == 3
    mc_specs = MonteCarloStudy(runs=10, seed=3).specs()[1:]  # the random runs, not the nominal
    assert not {spec.case.authority.scale for spec in mc_specs} & set(
        large.loc[large["label"] == "mc", "authority_scale"]
    )
    # the sensor noise alike: no sweep run's noise seed is a Monte Carlo run's
    noise = Sensors(noise_phi_deg=0.05)
    sweep_seeds = {s.case.sensors.seed for s in SweepStudy(runs=4, sensors=noise, **lines).specs()}
    mc_seeds = {
        s.case.sensors.seed for s in MonteCarloStudy(runs=10, seed=3, sensors=noise).specs()
    }
    assert len(sweep_seeds) == 3 * 5 and not sweep_seeds & mc_seeds


def test_a_sweep_folder_of_the_older_draws_is_not_resumed(tmp_path):
    # before round 6 of issue 22 a sweep's run drew from its place in the sweep: its study.json
    # has no "draws", and resuming it would mix two draws in one table
    import json

    study = SweepStudy(targets_deg=(10.0,), alphas_deg=(), runs=1)
    run_study(study, tmp_path, SERIAL)
    manifest = json.loads((tmp_path / "study.json").read_text())
    assert manifest["parameters"]["draws"] == "seed, point, run"
    del manifest["parameters"]["draws"]
    (tmp_path / "study.json").write_text(json.dumps(manifest))
    with pytest.raises(InputError, match="different study"):
        run_study(study, tmp_path, Execution(workers=1, progress=False, resume=True))
    # the law scenarios' sensor noise, drawn per law since then, likewise
    from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy

    assert parameters(ScenarioComparisonStudy(runs=1))["noise_draws"] == "seed, law"


def test_resume_flies_only_missing_chunks_and_matches(tmp_path):
    study = MonteCarloStudy(runs=40, history_stride=50)
    full = run_study(study, tmp_path / "full", SERIAL)
    partial_dir = tmp_path / "partial"
    run_study(study, partial_dir, SERIAL)
    chunks = sorted((partial_dir / "chunks").glob("chunk-*.npz"))
    assert len(chunks) == math.ceil(41 / chunk_size_for(41))
    for path in chunks[1::2]:  # as if killed with half the chunks done
        path.unlink()
    (partial_dir / "chunks" / ".chunk-000099.npz.x.part").write_bytes(b"half")
    resumed = run_study(study, partial_dir, Execution(workers=2, resume=True, progress=False))
    pd.testing.assert_frame_equal(full.metrics, resumed.metrics)
    pd.testing.assert_frame_equal(full.histories, resumed.histories)
    assert not list((partial_dir / "chunks").glob("*.part"))


def test_resume_refuses_a_different_study_and_plain_rerun_refuses_to_overwrite(tmp_path):
    run_study(MonteCarloStudy(runs=3), tmp_path, SERIAL)
    with pytest.raises(InputError, match="already holds a study"):
        run_study(MonteCarloStudy(runs=3), tmp_path, SERIAL)
    with pytest.raises(InputError, match="different study"):
        run_study(MonteCarloStudy(runs=4), tmp_path, Execution(workers=1, resume=True))


def test_outputs_are_written_whole(tmp_path):
    result = run_study(MonteCarloStudy(runs=5, history_stride=20), tmp_path, SERIAL)
    summary = write_outputs(result, tmp_path, "csv")
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [
        "chunks",
        "histories.csv",
        "mc1.png",
        "runs.csv",
        "study.json",
        "summary.csv",
        "summary.json",
    ]
    histories = pd.read_csv(tmp_path / "histories.csv")
    assert set(histories["index"]) == set(range(6))
    assert set(summary["summary"]) == {
        "t63_s",
        "arrival_time_s",
        "overshoot_pct",
        "switches",
        "plasma_energy_J",
    }
    assert set(summary["summary"]["t63_s"]) == {
        "count",
        "mean",
        "std",
        "min",
        "max",
        "p5",
        "p50",
        "p95",
    }
    write_outputs(result, tmp_path, "parquet")
    parquet = pd.read_parquet(tmp_path / "histories.parquet")
    pd.testing.assert_frame_equal(parquet, histories, check_dtype=False)


@pytest.mark.parametrize(
    ("make", "needle"),
    [
        (lambda: MonteCarloStudy(runs=0), "^runs must"),
        (lambda: MonteCarloStudy(runs=-5), "^runs must"),
        (lambda: MonteCarloStudy(spread=1.0), "spread"),
        (lambda: MonteCarloStudy(spread=-0.1), "spread"),
        (lambda: MonteCarloStudy(seed=-1), "^seed must"),
        (lambda: DisturbanceStudy(freqs_hz=(0.0,)), "^freqs_hz must"),
        (lambda: DisturbanceStudy(amplitude=1.5), "^amplitude must"),
        (lambda: parse_range("10:5:1", "--targets"), "--targets"),
        (lambda: parse_range("1:x:1", "--alphas"), "--alphas"),
        (lambda: parse_range("1:10:0", "--alphas"), "STEP > 0"),
        (lambda: SweepStudy(targets_deg=(100.0,)), "target_deg"),
        (lambda: CommandSeries.parse("1:10,3:20"), "start at time 0"),
        (lambda: CommandSeries.parse("0:10,3"), "TIME:TARGET"),
        (lambda: CommandSeries.parse("0:10,3:10"), "change the target"),
        (lambda: CommandSeries.parse("0:10,5:20,4:30"), "increasing"),
    ],
)
def test_bad_study_inputs(make, needle):
    with pytest.raises(InputError, match=needle):
        make()


def test_run_study_in_memory_equals_on_disk_and_nominal_has_its_own_run_id(tmp_path):
    study = MonteCarloStudy(runs=3, seed=4, history_stride=0)
    memory = run_study(study, execution=SERIAL)
    disk = run_study(study, tmp_path / "mc", SERIAL)
    pd.testing.assert_frame_equal(memory.metrics, disk.metrics)
    assert memory.metrics["run"].tolist() == [-1, 0, 1, 2]
    assert list(tmp_path.iterdir()) == [tmp_path / "mc"]  # the in-memory run wrote nothing


def test_python_errors_speak_keywords_and_force_replaces(tmp_path):
    study = MonteCarloStudy(runs=1, seed=4, history_stride=0)
    run_study(study, tmp_path / "mc", SERIAL)
    with pytest.raises(InputError, match=r"resume=True .* force=True") as caught:
        run_study(study, tmp_path / "mc", SERIAL)
    assert "--" not in str(caught.value)  # no CLI flags in a Python error
    other = MonteCarloStudy(runs=2, seed=4, history_stride=0)
    with pytest.raises(InputError, match="force=True"):
        run_study(other, tmp_path / "mc", SERIAL, resume=True)
    replaced = run_study(other, tmp_path / "mc", SERIAL, force=True)
    assert len(replaced.metrics) == 3
    with pytest.raises(InputError, match="resume=True needs out_dir"):
        run_study(study, execution=SERIAL, resume=True)
