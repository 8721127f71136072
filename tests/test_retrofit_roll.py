"""`plasma_fcs.studies.retrofit_roll` (issue 20 item 6): can plasma roll a Cessna 172? Checked
against physics, not against its own earlier output:

* the first-order closed form of a held command, I p' = k M - D p, D = I_x / tau_R, from rest:
  phi(T) = (k M / D) (T - tau_R (1 - exp(-T / tau_R))), so the multiplier that banks
  delta_phi in T is k = delta_phi D / (M (T - tau_R (1 - exp(-T / tau_R))));
* with the plasma's first-order lag tau_p (0.06 s, the banks file's), from rest,
  phi(T) = (k M / D) (T - tau_R - tau_p + (tau_R^2 e^(-T/tau_R) - tau_p^2 e^(-T/tau_p))
  / (tau_R - tau_p)): the flown bank at k = 1 lies below it (the Dutch roll takes some of the
  roll: 8 to 12 %), by 3 to 15 % (flown without the lag, as before the round-4 review, A and C
  were only 2.4 % below);
* the roll is linear in the plasma moment while the C_mu model is (C_mu / C_mu,ref < 4) and the
  bank small: the flown multiplier is delta_phi over the flown bank at k = 1, within 2 %.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.studies.retrofit_roll import retrofit_roll
from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.retrofit import retrofit

BANKS = Path(__file__).resolve().parent.parent / "airframes" / "plasma_banks_c172.toml"


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))


def test_the_cessnas_roll_against_the_first_order_closed_form():
    answer = retrofit_roll(retrofit(resolve("c172x"), BANKS).vehicle, 50.0, 1000.0)
    assert answer.cmu_ratio < 4.0
    moment, tau = answer.moment_Nm, answer.roll_tau_s
    damping = answer.ixx_kg_m2 / tau
    assert answer.roll_acceleration_rad_s2 == pytest.approx(moment / answer.ixx_kg_m2, rel=1e-12)
    for row in answer.categories:
        time = row.limits_s[0]
        reach = time - tau * (1.0 - math.exp(-time / tau))
        closed = math.radians(row.bank_change_deg) * damping / (moment * reach)
        assert row.multiplier_closed_form == pytest.approx(closed, rel=1e-9)
        lag = 0.06
        lagged = (
            time
            - tau
            - lag
            + (tau**2 * math.exp(-time / tau) - lag**2 * math.exp(-time / lag)) / (tau - lag)
        )
        bank_lagged_deg = math.degrees(moment / damping * lagged)
        assert 0.85 * bank_lagged_deg < row.bank_at_level1_time_deg < 0.97 * bank_lagged_deg
        linear = row.bank_change_deg / row.bank_at_level1_time_deg
        assert row.multiplier_flown == pytest.approx(linear, rel=0.02)
        assert row.level is None and math.isinf(row.time_s)


def test_an_aircraft_without_plasma_is_refused_by_name():
    with pytest.raises(InputError, match="c172x has no plasma banks"):
        retrofit_roll(resolve("c172x"), 50.0, 1000.0)
