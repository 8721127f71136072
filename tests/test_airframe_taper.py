"""Tapered and swept wings (issue 19): the trapezoid's closed forms, Helmbold with sweep, and
strip theory's roll damping of a tapered wing measured by JSBSim on the built rig.

References by hand:
* a trapezoid of span b, root chord c_r and taper lambda: S = b c_r (1 + lambda) / 2 and
  MAC = (2/3) c_r (1 + lambda + lambda^2) / (1 + lambda) (checked here against the integrals of
  their definitions, S = integral of c dy, MAC = integral of c^2 dy / S);
* strip theory's C_l_p = -(4 a / (S b^2)) integral of c y^2 dy = -a (1 + 3 lambda) /
  (12 (1 + lambda)), -a/6 at lambda = 1;
* Helmbold's slope with Kuchemann's cosine rule, a0' = a0 cos(sweep), evaluated by hand for
  A = 8, a0 = 2 pi, 30 deg: a0' = 5.4414, k = a0' / (pi A) = 0.21651, sqrt(1 + k^2) = 1.02317,
  a = a0' / (sqrt(1 + k^2) + k) = 5.4414 / 1.23968 = 4.3894 /rad.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import test_airframe_hostile as hostile
from test_airframe import STRIP_SUM_REL

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.vehicles.airframe import load_airframe, scaled_table
from plasma_fcs.vehicles.airframe_build import build_root, vehicle_of_airframe
from plasma_fcs.vehicles.airframe_section import helmbold, lifting_line

#: The section's attached slope, Sheldahl & Klimas below 7 deg: 0.11 per deg.
A0_PER_RAD = 0.11 * 180 / math.pi
#: Closed forms against the integrals of their definitions on 20 001 points (trapezoid rule on
#: a piecewise-linear and a piecewise-quadratic integrand).
INTEGRAL_REL = 1e-7


def _tapered(tmp_path, taper: float, sweep_deg: float = 0.0, name: str = "tapered") -> object:
    text = hostile.BASE.replace("chord_m = 0.25", f"chord_m = 0.3\ntaper_ratio = {taper!r}")
    text = text.replace('name = "hostile_wing"', f'name = "{name}"')
    if sweep_deg:
        text = text.replace("taper_ratio", f"sweep_deg = {sweep_deg!r}\ntaper_ratio")
    folder = tmp_path / name
    folder.mkdir()
    return hostile.write(folder, text)


@pytest.mark.parametrize("taper", [0.3, 0.5, 0.8])
def test_the_trapezoid_closed_forms_against_their_integrals(tmp_path, taper):
    wing = load_airframe(_tapered(tmp_path, taper)).wing
    y = np.linspace(-wing.span_m / 2, wing.span_m / 2, 20_001)
    chord = np.array([wing.chord_at(v) for v in y])
    area = np.trapezoid(chord, y)
    assert wing.area_m2 == pytest.approx(area, rel=INTEGRAL_REL)
    assert wing.mac_m == pytest.approx(np.trapezoid(chord**2, y) / area, rel=INTEGRAL_REL)
    assert wing.tip_chord_m == pytest.approx(0.3 * taper) and wing.chord_at(0.0) == 0.3
    assert wing.aspect == pytest.approx(wing.span_m**2 / area, rel=INTEGRAL_REL)


def test_helmbold_with_sweep_by_hand():
    assert helmbold(8.0, 2 * math.pi, 30.0) == pytest.approx(4.3894, abs=1e-4)
    assert helmbold(8.0, 2 * math.pi, 0.0) == helmbold(8.0, 2 * math.pi)


def test_lifting_line_of_a_tapered_wing():
    """A taper of about 0.35-0.4 loads a straight wing nearly elliptically (Anderson, Fig. 5.20:
    delta below 0.01 there, 0.05 rectangular at A = 6): the span efficiency rises with taper."""
    rect = lifting_line(6.0, 2 * math.pi, terms=80)
    tapered = lifting_line(6.0, 2 * math.pi, terms=80, taper=0.35)
    assert 1 / tapered.span_efficiency - 1 < 0.01 < 1 / rect.span_efficiency - 1
    # less chord outboard: less roll damping
    assert rect.roll_damping < tapered.roll_damping < 0


@pytest.mark.parametrize(("taper", "sweep_deg"), [(0.5, 0.0), (0.4, 20.0)])
def test_a_tapered_wing_damps_as_strip_theory(tmp_path, taper, sweep_deg):
    """JSBSim's measured roll damping of the built tapered rig wing against strip theory's
    -a (1 + 3 lambda) / (12 (1 + lambda)), a = Helmbold(A, a0, sweep), A = b^2 / S."""
    airframe = load_airframe(_tapered(tmp_path, taper, sweep_deg))
    vehicle = vehicle_of_airframe(airframe, build_root(airframe, tmp_path / "root"))
    rig = Rig(alpha_deg=0.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", aircraft=vehicle)
    qbar = 0.5 * 1.225 * 15.0**2
    wing = airframe.wing
    b, s = wing.span_m, wing.area_m2
    assert rig.area_m2 == pytest.approx(s, rel=1e-9)
    clp = rig.roll_damping_Nm_s() / (qbar * s * b * b / (2 * 15.0))
    a = helmbold(b * b / s, A0_PER_RAD, sweep_deg)
    expected = -a * (1 + 3 * taper) / (12 * (1 + taper))
    assert clp == pytest.approx(expected, rel=STRIP_SUM_REL)
    xml = (vehicle.root / "aircraft" / airframe.name / f"{airframe.name}.xml").read_text()
    assert f"{wing.mac_m / 0.3048:.10f}" in xml  # the reference chord is the MAC


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("taper_ratio", 0.1, "[wing] taper_ratio: must be in [0.2, 1], got 0.1"),
        ("taper_ratio", 1.5, "[wing] taper_ratio: must be in [0.2, 1], got 1.5"),
        ("sweep_deg", 45.0, "[wing] sweep_deg: must be in [-30, 30], got 45"),
    ],
)
def test_out_of_range_taper_and_sweep_are_refused(tmp_path, capsys, key, value, message):
    text = hostile.BASE.replace("chord_m = 0.25", f"chord_m = 0.25\n{key} = {value!r}")
    path = hostile.write(tmp_path, text)
    hostile.refused(capsys, tmp_path, path, message, "wing.toml:")


def test_a_scaled_tapered_copy_scales_area_and_roll_subsidence(tmp_path):
    """The scaled-copy invariant with taper and sweep (dimensionless: not scaled): S x N^2 and
    tau_R x N at constant airspeed."""
    import tomllib

    from test_airframe import dump_toml

    base = _tapered(tmp_path, 0.5, 10.0, "taper_base")
    data = tomllib.loads(base.read_text())
    data = scaled_table(data, 2.0)
    data["name"] = "taper_double"
    data["wing"]["section"]["file"] = str(base.parent / "section.csv")
    scaled = tmp_path / "taper_double.toml"
    scaled.write_text(dump_toml(data))
    taus, areas = [], []
    for path in (base, scaled):
        airframe = load_airframe(path)
        root = build_root(airframe, tmp_path / f"root_{airframe.name}")
        vehicle = vehicle_of_airframe(airframe, root)
        rig = Rig(
            alpha_deg=5.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", aircraft=vehicle
        )
        taus.append(rig.roll_time_constant_s())
        areas.append(airframe.wing.area_m2)
        assert airframe.wing.taper_ratio == 0.5 and airframe.wing.sweep_deg == 10.0
    assert areas[1] / areas[0] == pytest.approx(4.0, rel=1e-12)
    assert taus[1] / taus[0] == pytest.approx(2.0, rel=1e-6)


def test_a_tapered_uav_trims_and_rolls(tmp_path, monkeypatch):
    """The plasma UAV's wing as a trapezoid of the same area (c_r 0.4 m, lambda 0.5: S = 0.9
    m^2) and 5 deg of sweep: the same weight on the same area trims near the rectangular
    wing's angle (the slope differs by the aspect ratio's Helmbold, within 0.5 deg), and the
    roll subsidence stays near the rectangular wing's (less chord outboard, less damping; the
    inertia is the description's, unchanged: within 25 %)."""
    from test_airframe import description_copy

    from plasma_fcs.runs import free_flight
    from plasma_fcs.vehicles.airframe_build import vehicle_of_toml

    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = description_copy(tmp_path, "plasma_uav", rename="uav_taper")
    lines = [x for x in path.read_text().splitlines() if not x.startswith("derivatives_file")]
    text = "\n".join(lines) + "\n"
    assert "chord_m = 0.3\n" in text
    text = text.replace("chord_m = 0.3\n", "chord_m = 0.4\ntaper_ratio = 0.5\nsweep_deg = 5.0\n", 1)
    text = text.replace("[free_flight]\n", '[free_flight]\nderivatives = "estimates"\n', 1)
    path.write_text(text)
    assert load_airframe(path).wing.area_m2 == pytest.approx(0.9, rel=1e-12)
    vehicle = vehicle_of_toml(path)
    trim, rect = free_flight.trim(vehicle, 15.0), free_flight.trim("plasma_uav", 15.0)
    assert trim.alpha_deg == pytest.approx(rect.alpha_deg, abs=0.5)
    assert free_flight.modes(vehicle).roll_tau_s == pytest.approx(
        free_flight.modes("plasma_uav").roll_tau_s, rel=0.25
    )


def test_a_swept_paper_tunnel_wing_quotes_the_swept_helmbold_it_used(tmp_path):
    """The plasma UAV's description (the paper's tunnel section read by "helmbold") with a
    20 deg sweep: the slope its tables carry and the "Helmbold" printed and written beside it
    are both Kuchemann's, by hand: A = 10, a0' = 6.3 cos 20 deg = 5.92006, k = a0' / (10 pi) =
    0.188441, a = a0' / (sqrt(1 + k^2) + k) = 5.92006 / 1.206041 = 4.9087 /rad (the straight
    wing's 5.1621 was printed before the round-4 review)."""
    from plasma_fcs.vehicles.airframe_rig import wing_aero
    from plasma_fcs.vehicles.root import jsbsim_root

    shipped = jsbsim_root() / "airframes"
    text = (shipped / "plasma_uav.toml").read_text()
    text = text.replace("dihedral_deg = 4.0", "dihedral_deg = 4.0\nsweep_deg = 20.0")
    text = text.replace('file = "sections/', f'file = "{shipped}/sections/')
    text = text.replace('derivatives_file = "', f'derivatives_file = "{shipped}/')
    path = tmp_path / "swept_uav.toml"
    path.write_text(text)
    facts = wing_aero(load_airframe(path)).facts
    a0 = 6.3 * math.cos(math.radians(20.0))
    k = a0 / (10.0 * math.pi)
    by_hand = a0 / (math.sqrt(1 + k * k) + k)
    assert by_hand == pytest.approx(4.9087, abs=1e-4)
    assert facts["slope_wing"] == pytest.approx(by_hand, rel=1e-12)
    assert facts["a_ar10"] == pytest.approx(by_hand, rel=1e-12)  # what build-aircraft prints
