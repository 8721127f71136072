"""Asymmetric banks in a ``--plasma`` file (``side = "left" | "right" | "both"``), on c172x.

Hand computations: each side's moment is a (dalpha_ref / C_mu_ref) F' sum (y_o^2 - y_i^2) / 2
over ITS banks (the same numbers as tests/test_retrofit.py derives, from their sources), and its
power is 900 W/m x its own bank length.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate_free_flight import simulate_uav
from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.retrofit import retrofit
from plasma_fcs.vehicles.retrofit_plasma import load_plasma

HEAD = """[plasma]
body_force_N_per_m = 1.14
power_W_per_m = 900.0
x_over_c = 0.05
"""
#: Left: one bank 2.5-5.4 m; right: two banks 3.0-4.0 and 4.5-5.0 m, where the left one is.
ASYMMETRIC = (
    HEAD
    + """
[[plasma.banks]]
inner_m = 2.5
outer_m = 5.4
side = "left"

[[plasma.banks]]
inner_m = 3.0
outer_m = 4.0
side = "right"

[[plasma.banks]]
inner_m = 4.5
outer_m = 5.0
side = "right"
"""
)


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))


def _file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "sides.toml"
    path.write_text(text)
    return path


def _gain_N_m_per_m2() -> float:
    """a (dalpha_ref / C_mu_ref) F', N m per m^2 of arm: c172x's CLwbh slope (its points at 0,
    0.09, 0.10, 0.12 rad), the paper's 0.025 over Helmbold's A = 3 slope, the paper's C_mu."""
    a = np.polyfit([0.0, 0.09, 0.10, 0.12], [0.25, 0.73, 0.83, 0.92], 1)[0]
    k = 6.3 / (3.0 * math.pi)
    dalpha = 0.025 / (6.3 / (math.sqrt(1 + k * k) + k))
    cmu_ref = 19 * 1.225 * 7.0**2 * 1e-3 / (0.5 * 1.225 * 15.0**2 * 0.3)
    return a * dalpha / cmu_ref * 1.14


def test_each_side_rolls_by_its_own_strips_in_jsbsim(tmp_path):
    left_arm = (5.4**2 - 2.5**2) / 2  # 11.455 m^2
    right_arm = (4.0**2 - 3.0**2) / 2 + (5.0**2 - 4.5**2) / 2  # 3.5 + 2.375 = 5.875 m^2
    done = retrofit(resolve("c172x"), _file(tmp_path, ASYMMETRIC))
    assert done.model.side_arm_m2("left") == pytest.approx(left_arm, rel=1e-12)
    assert done.model.side_arm_m2("right") == pytest.approx(right_arm, rel=1e-12)
    flight = FreeFlight(aircraft=done.vehicle, airspeed_m_s=50.0, altitude_m=1000.0)
    off = flight.hold(0.0, 2).roll_moment_Nm[0]
    left = flight.hold(1.0, 2).roll_moment_Nm[0] - off
    right = off - flight.hold(-1.0, 2).roll_moment_Nm[0]
    assert left == pytest.approx(_gain_N_m_per_m2() * left_arm, rel=1e-9)  # 19.7 N m
    assert right == pytest.approx(_gain_N_m_per_m2() * right_arm, rel=1e-9)  # 10.1 N m
    # the laws' nominal is the left bank's (Clp-nominal), as the copy's header says
    assert flight.nominal_moment_Nm == pytest.approx(left, rel=1e-9)
    assert done.vehicle.plasma_power_W == pytest.approx(900.0 * 2.9, rel=1e-12)
    assert done.vehicle.plasma_power_right_W == pytest.approx(900.0 * 1.5, rel=1e-12)


def test_a_roll_to_the_left_pays_the_right_banks_power(tmp_path):
    """Target -10 deg: the right banks fire for the whole second (the Cessna is far from it)."""
    cessna = retrofit(resolve("c172x"), _file(tmp_path, ASYMMETRIC)).vehicle
    result = simulate_uav(
        Case(aircraft=cessna, airspeed_m_s=50.0, target_deg=-10.0, duration_s=1.0)
    )
    u = result.history["u"].to_numpy()
    assert (u[:-1] == -1.0).all()
    assert result.metrics.plasma_energy_J == pytest.approx(900.0 * 1.5 * 1.0, rel=1e-9)


def test_mirrored_banks_are_as_before(tmp_path):
    """side = "both" (the default) written out is the file without it: the same copy."""
    plain = HEAD + "\n[[plasma.banks]]\ninner_m = 2.5\nouter_m = 5.4\n"
    both = plain + 'side = "both"\n'
    one, two = (load_plasma(_file(tmp_path, text)).actuator for text in (plain, both))
    assert one == two and one.mirrored
    split = HEAD + "".join(
        f'\n[[plasma.banks]]\ninner_m = 2.5\nouter_m = 5.4\nside = "{side}"\n'
        for side in ("left", "right")
    )
    assert load_plasma(_file(tmp_path, split)).actuator.mirrored  # a matched pair mirrors


@pytest.mark.parametrize(
    ("banks", "words"),
    [
        # two banks overlapping on the left (the right one beside them is fine)
        (
            [(2.5, 4.0, "left"), (3.5, 5.0, "left"), (2.5, 5.0, "right")],
            "banks overlap: [2.5, 4] m and [3.5, 5] m on the left",
        ),
        # a "both" bank overlaps a right-only one on the right
        ([(2.5, 4.0, "both"), (3.0, 5.0, "right")], "on the right"),
        # no bank on the right: the law fires both sides
        ([(2.5, 5.0, "left")], "no bank on the right"),
        ([(2.5, 5.0, "up")], "side: must be one of left, right, both"),
    ],
)
def test_bad_sides_are_refused_in_one_line_with_the_line(tmp_path, banks, words):
    text = HEAD + "".join(
        f'\n[[plasma.banks]]\ninner_m = {i}\nouter_m = {o}\nside = "{s}"\n' for i, o, s in banks
    )
    with pytest.raises(InputError) as error:
        load_plasma(_file(tmp_path, text))
    message = str(error.value)
    assert words in message and "\n" not in message
    assert message.startswith(f"{tmp_path / 'sides.toml'}:")


def test_a_one_sided_bank_beyond_the_semi_span_is_refused(tmp_path):
    text = ASYMMETRIC.replace("outer_m = 5.0", "outer_m = 5.6")  # c172x: b / 2 = 5.49 m
    with pytest.raises(
        InputError, match=r"sides.toml:\d+: \[plasma.banks\]\[2\] outer_m: .*5.6\] m reaches beyond"
    ):
        retrofit(resolve("c172x"), _file(tmp_path, text))
    assert not (tmp_path / "cache" / "retrofits").exists() or not any(
        (tmp_path / "cache" / "retrofits").iterdir()
    )
