"""`plasma_fcs.studies.flown_multiplier`: the one flown search for the plasma authority a
free-flight vehicle needs (``size`` in free flight and ``retrofit_roll``), and its physical bound.

Checked against physics and against independent flights, not against earlier output:

* the bound by hand, k_max = qbar c dC_l,max (b/2)^2 / (2 M), with qbar from the ISA density at
  the trim's 100 m (rho = 1.225 (1 - 2.25577e-5 h)^4.2559 kg/m^3) and the UAV's 15 m/s;
* the search's answer does not depend on where it starts (its bracket), and a bound below the
  answer gives "unreachable", not a number;
* the command's answer in body force and power per metre is the multiplier times the vehicle's
  actuator (1.14 N/m and 900 W/m for the Cessna's banks file), every Category.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from plasma_fcs.cli.main import main
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.studies.envelope_free_flight import size_free_flight
from plasma_fcs.studies.flown_multiplier import SECTION_LIFT_RANGE, flown_multiplier
from plasma_fcs.vehicles.paper_tunnel import CMU_SATURATION_RATIO
from plasma_fcs.vehicles.resources import vehicle_of

BANKS = Path(__file__).resolve().parent.parent / "airframes" / "plasma_banks_c172.toml"


@pytest.fixture(scope="module")
def uav_level3():
    return size_free_flight(vehicle_of("plasma_uav"), level=3)


def test_the_bound_is_the_half_wings_whole_lift_range_by_hand(uav_level3):
    uav = vehicle_of("plasma_uav")
    rho = 1.225 * (1.0 - 2.25577e-5 * 100.0) ** 4.2559  # ISA at the trim's 100 m, kg/m^3
    qbar = 0.5 * rho * 15.0**2
    most_Nm = qbar * uav.chord_m * SECTION_LIFT_RANGE * (uav.span_m / 2.0) ** 2 / 2.0
    assert uav_level3.multiplier_bound == pytest.approx(most_Nm / uav_level3.moment_Nm, rel=1e-4)
    # the answer in the actuator's terms: k times today's body force and power per metre
    k = uav_level3.multiplier
    assert uav_level3.status == "sized" and 1.0 < k < uav_level3.multiplier_bound
    assert uav_level3.body_force_N_per_m == pytest.approx(k * uav.plasma_body_force_N_per_m)
    assert uav_level3.power_W_per_m == pytest.approx(k * uav.plasma_power_W_per_m)
    reachable = k * uav_level3.cmu_ratio <= CMU_SATURATION_RATIO
    assert uav_level3.body_force_reachable is reachable


def test_the_search_is_independent_of_its_start_and_honest_beyond_its_bound(uav_level3):
    flight = FreeFlight(airspeed_m_s=15.0, dt_s=0.001, plasma_lag_s=0.04)
    k = uav_level3.multiplier
    for guess in (1.0, 1000.0):  # far below and far above the answer
        found = flown_multiplier(flight, 60.0, 2.6, bound=1e4, guess=guess)
        assert found.reachable and found.multiplier == pytest.approx(k, rel=3e-3)
    beyond = flown_multiplier(flight, 60.0, 2.6, bound=k / 2.0, guess=k)
    assert not beyond.reachable and math.isnan(beyond.multiplier) and beyond.bound == k / 2.0
    assert beyond.flights >= 1


def test_size_on_a_retrofit_answers_every_category_in_body_force_and_power(
    tmp_path, monkeypatch, capsys
):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)
    argv = ["size", "--aircraft", "c172x", "--plasma", str(BANKS), "--airspeed", "50", "--json"]
    assert main(argv) == 0
    answers = json.loads(capsys.readouterr().out)
    assert [a["category"] for a in answers] == ["A", "B", "C"]
    for answer in answers:
        k = answer["multiplier"]
        assert answer["status"] == "sized" and 100.0 < k < answer["multiplier_bound"]
        assert answer["body_force_N_per_m"] == pytest.approx(k * 1.14, rel=1e-3)
        assert answer["power_W_per_m"] == pytest.approx(k * 900.0, rel=1e-9)
        # beyond the C_mu model's saturation (x4 of C_mu_ref): no body force gives it
        assert k * answer["cmu_ratio"] > CMU_SATURATION_RATIO
        assert answer["body_force_reachable"] is False
    # Category B's Level 1 (60 deg in 1.7 s) asks less than A's (60 deg in 1.3 s)
    assert answers[1]["multiplier"] < answers[0]["multiplier"]
