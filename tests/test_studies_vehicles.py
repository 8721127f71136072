"""Every study flies the vehicle it is given, as a value: a rig description with another span,
the plasma UAV and a UAV description in 6-DOF free flight; a JSBSim aircraft without plasma is
refused in the vehicle's words. Same numbers serial and with two worker processes (which get the
Vehicle pickled). Real JSBSim throughout; run counts kept small."""

from __future__ import annotations

import math
import pickle
from pathlib import Path

import numpy as np
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import Execution
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.grading import milspec
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.runs.simulate import physical_roll_time_constant_s, simulate
from plasma_fcs.runs.simulate_free_flight import simulate_uav
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
    parameters,
)
from plasma_fcs.studies.envelope import EnvelopeStudy
from plasma_fcs.studies.envelope_free_flight import (
    FreeFlightEnvelopeStudy,
    free_flight_envelope,
    size_free_flight,
)
from plasma_fcs.studies.results import run_study
from plasma_fcs.studies.sizing import SizingProblem
from plasma_fcs.vehicles import builtin
from plasma_fcs.vehicles.resources import any_vehicle, vehicle_of

REPO = Path(__file__).resolve().parents[1]
SERIAL = Execution(workers=1, progress=False)
TWO = Execution(workers=2, progress=False)


def _wide_wing(tmp_path: Path, span_m: float = 4.0, ixx_kg_m2: float = 7.2) -> Path:
    """A copy of airframes/plasma_wing.toml with another span and roll inertia."""
    text = (REPO / "airframes" / "plasma_wing.toml").read_text()
    text = text.replace('name = "plasma_wing"', 'name = "wide_wing"')
    text = text.replace("span_m = 3.0", f"span_m = {span_m}")
    text = text.replace("ixx_kg_m2 = 4.05", f"ixx_kg_m2 = {ixx_kg_m2}")
    text = text.replace("izz_kg_m2 = 4.0905", f"izz_kg_m2 = {ixx_kg_m2 + 0.0405}")
    text = text.replace('file = "sections/', f'file = "{REPO}/airframes/sections/')
    path = tmp_path / "wide_wing.toml"
    path.write_text(text)
    return path


def test_a_rig_description_is_flown_as_its_own_vehicle(tmp_path):
    wide = vehicle_of(str(_wide_wing(tmp_path)))
    assert wide.kind == "rig" and wide.span_m == 4.0
    pickle.loads(pickle.dumps(wide))  # what a worker process receives
    study = MonteCarloStudy(runs=2, seed=3, aircraft=wide, history_stride=0)
    assert study.aircraft == wide and study.wing is None
    assert parameters(study)["aircraft"]["span_m"] == 4.0  # the manifest names the vehicle
    serial = run_study(study, tmp_path / "a", SERIAL).metrics
    parallel = run_study(study, tmp_path / "b", TWO).metrics
    assert serial.equals(parallel)
    # the paper dynamics are calibrated to R1 (0 -> 10 deg in 1.5 s) whatever the wing: the
    # authority M / I, and so the nominal run, is the paper wing's
    paper = simulate(Case()).metrics.t63_s
    assert serial.loc[serial["label"] == "nominal", "t63_s"].item() == pytest.approx(
        paper, rel=1e-6
    )
    # strip theory: roll damping D ~ b^3 at one section and airspeed, so tau = I / D goes as
    # I / b^3 (the same strips, scaled): (7.2 / 4.05) (3 / 4)^3
    ratio = physical_roll_time_constant_s(12.0, 15.0, wide) / physical_roll_time_constant_s(12.0)
    assert ratio == pytest.approx((7.2 / 4.05) * (3.0 / 4.0) ** 3, rel=1e-6)


def test_the_built_in_rigs_keep_their_manifest_and_old_spelling():
    assert "aircraft" not in parameters(MonteCarloStudy(runs=1))
    assert "aircraft" not in parameters(SweepStudy(runs=1, wing="ar10"))
    study = SweepStudy(runs=1, wing="ar10")
    assert (study.aircraft, study.wing) == ("plasma_wing_ar10", "ar10")
    with pytest.raises(InputError, match="aircraft and wing disagree"):
        MonteCarloStudy(aircraft="plasma_wing", wing="ar10")


def test_free_flight_montecarlo_same_numbers_serial_and_two_workers(tmp_path):
    study = MonteCarloStudy(runs=2, seed=1, aircraft="plasma_uav", dynamics="physical")
    serial = run_study(study, tmp_path / "a", SERIAL)
    parallel = run_study(study, tmp_path / "b", TWO)
    assert serial.metrics.equals(parallel.metrics)
    assert serial.histories.equals(parallel.histories)
    # the nominal run is simulate --aircraft plasma_uav's free flight (to round-off: simulate
    # linearises once more before it flies, which leaves the trim's state 1e-15 apart)
    alone = simulate_uav(Case(aircraft="plasma_uav"))
    nominal = serial.metrics[serial.metrics["label"] == "nominal"].iloc[0]
    assert nominal["t63_s"] == pytest.approx(alone.metrics.t63_s, rel=1e-9)
    assert nominal["switches"] == alone.metrics.switches
    # the draws scale the plasma moment: a stronger draw arrives sooner
    mc = serial.metrics[serial.metrics["label"] == "mc"].sort_values("authority_scale")
    assert mc["arrival_time_s"].is_monotonic_decreasing


def test_a_uav_description_flies_as_the_built_in_uav(tmp_path):
    described = vehicle_of(str(REPO / "airframes" / "plasma_uav.toml"))
    assert described.kind == "free_flight" and described.root is not None
    series = CommandSeries.parse("0:10,2:-5")
    runs = [
        run_study(SeriesStudy(series, amplitude=0.0, aircraft=v), tmp_path / f"s{i}", SERIAL)
        for i, v in enumerate((described, builtin.plasma_uav))
    ]
    # the same description, the same generated XML: the same flight
    a, b = (r.tracking.drop(columns="index") for r in runs)
    assert np.allclose(
        a.select_dtypes("number"), b.select_dtypes("number"), rtol=1e-9, equal_nan=True
    )


def test_free_flight_sweep_and_disturbance(tmp_path):
    sweep = SweepStudy(targets_deg=(10.0,), alphas_deg=(), runs=1, aircraft="plasma_uav")
    t63 = run_study(sweep, tmp_path / "s", SERIAL).sweep_table()
    assert len(t63) == 1 and math.isfinite(t63["t63_mean_s"].item())
    dist = run_study(
        DisturbanceStudy(freqs_hz=(1.0,), aircraft="plasma_uav"), tmp_path / "d", SERIAL
    )
    labels = list(dist.metrics["label"])
    assert labels == ["nominal", "1 Hz"] and (dist.metrics["dynamics"] == "physical").all()


@pytest.mark.parametrize(
    ("make", "needle"),
    [
        (lambda: MonteCarloStudy(aircraft="plasma_uav"), "dynamics: the vehicle 'plasma_uav'"),
        (lambda: SweepStudy(aircraft="plasma_uav"), "alphas_deg: the vehicle 'plasma_uav' flies"),
        (lambda: MonteCarloStudy(aircraft=any_vehicle("c172x")), "has no plasma banks"),
        (lambda: EnvelopeStudy(aircraft="plasma_uav"), "aircraft: the vehicle 'plasma_uav' flies"),
        (lambda: SizingProblem(aircraft="plasma_uav"), "flies free"),
        (lambda: FreeFlightEnvelopeStudy("plasma_wing", (15.0,)), "flies on the roll rig"),
        (lambda: size_free_flight(any_vehicle("SGS")), "has no plasma banks"),
    ],
)
def test_studies_refuse_what_the_vehicle_cannot_fly(make, needle):
    with pytest.raises(InputError, match=needle):
        make()


def test_free_flight_envelope_grades_the_trim_and_is_the_same_on_two_workers(tmp_path):
    study = FreeFlightEnvelopeStudy("plasma_uav", (6.0, 15.0))
    assert study.flight_class == "I" and "by weight" in study.class_rule
    serial = free_flight_envelope(study, tmp_path / "a", SERIAL)
    parallel = free_flight_envelope(study, tmp_path / "b", TWO)
    assert serial.equals(parallel)
    assert serial[serial["airspeed_m_s"] == 6.0]["criterion"].tolist() == ["trim"]  # too slow
    at15 = serial[serial["airspeed_m_s"] == 15.0].set_index("criterion")
    # tau_R is the linearisation's at the trim, graded against Table VII by hand (Class I A)
    tau = FreeFlight(airspeed_m_s=15.0, dt_s=0.001).roll_time_constant_s()
    assert at15.loc["tau_R", "value"] == pytest.approx(tau, rel=1e-9)
    limits = milspec.roll_mode_time_constant("I", "A").limits
    assert at15.loc["tau_R", "level"] == 1 + sum(tau > lim for lim in limits)
    assert at15.loc["roll_performance", "level_label"] == "beyond 3"  # 60 deg not in 2.6 s


def test_free_flight_sizing_is_the_threshold_of_flown_rolls():
    result = size_free_flight("plasma_uav", level=3)
    assert result.status == "sized" and result.limit_s == 2.6 and result.bank_change_deg == 60.0
    k = result.multiplier

    def bank(multiplier):
        flight = FreeFlight(airspeed_m_s=15.0, dt_s=0.001, plasma_lag_s=0.04)
        flight.set_authority(multiplier)
        trace = flight.hold(1.0, 2600)
        return abs(math.degrees(trace.phi_rad[-1]))

    # independent flights either side of the answer: reached just above it, not just below
    assert bank(k * 1.002) >= 60.0 > bank(k * 0.995)
    # the closed form by hand: phi(T) = (k M / D) (T - tau (1 - exp(-T / tau))), I = M / a
    ixx = result.moment_Nm / result.authority_rad_s2
    damping = ixx / result.roll_tau_s
    reach = 2.6 - result.roll_tau_s * (1 - math.exp(-2.6 / result.roll_tau_s))
    by_hand = math.radians(60.0) * damping / (result.moment_Nm * reach)
    assert result.multiplier_closed_form == pytest.approx(by_hand, rel=1e-12)


def test_dask_workers_get_the_vehicle_as_a_value(tmp_path):
    """A description's Vehicle (its own JSBSim root) and a free-flight vehicle travel to Dask
    worker processes pickled, and fly the local pool's numbers."""
    distributed = pytest.importorskip("distributed")
    wide = vehicle_of(str(_wide_wing(tmp_path)))
    studies = [
        MonteCarloStudy(runs=2, seed=5, aircraft=wide, dynamics="physical", history_stride=0),
        DisturbanceStudy(freqs_hz=(1.0,), aircraft="plasma_uav"),
    ]
    local = [run_study(s, tmp_path / f"local{i}", SERIAL) for i, s in enumerate(studies)]
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        on_dask = [
            run_study(
                s,
                tmp_path / f"dask{i}",
                Execution(scheduler=cluster.scheduler_address, progress=False),
            )
            for i, s in enumerate(studies)
        ]
    for a, b in zip(local, on_dask):
        assert a.metrics.equals(b.metrics)


def test_envelope_and_size_fly_a_rig_description(tmp_path):
    from plasma_fcs.studies.envelope import run_envelope
    from plasma_fcs.studies.sizing import size_point

    wide = vehicle_of(str(_wide_wing(tmp_path)))
    sized = size_point(SizingProblem(level=3, aircraft=wide)).to_dict()
    paper_wing = size_point(SizingProblem(level=3)).to_dict()
    assert sized["status"] == "sized" and sized["span_m"] == 4.0
    assert sized["multiplier"] != pytest.approx(paper_wing["multiplier"], rel=1e-3)
    assert "aircraft" not in paper_wing  # a built-in rig's answer keeps its keys
    study = EnvelopeStudy(airspeeds_m_s=(15.0,), alphas_deg=(12.0,), aircraft=wide)
    assert study.scaling().span_m == 4.0 and study.case(15.0, 12.0).vehicle == wide
    table = run_envelope(study, tmp_path / "env", SERIAL).table
    assert table.loc[0, "paper_t63_label"] == "3"  # t63 0.86 s, as the paper wing's (R1)


def test_a_free_flight_summary_says_which_trim_it_flew(tmp_path):
    from plasma_fcs.studies.results import write_outputs

    study = SweepStudy(targets_deg=(10.0,), alphas_deg=(), runs=1, aircraft="plasma_uav")
    summary = write_outputs(run_study(study, tmp_path / "s", SERIAL), tmp_path / "s")
    trim = FreeFlight(airspeed_m_s=15.0).trim.alpha_deg
    assert summary["free_flight"]["trim_alpha_deg"] == pytest.approx(trim, rel=1e-9)
    rig = write_outputs(
        run_study(SweepStudy(targets_deg=(10.0,), alphas_deg=(), runs=1), tmp_path / "r", SERIAL),
        tmp_path / "r",
    )
    assert "free_flight" not in rig  # a rig's summary keeps its keys
