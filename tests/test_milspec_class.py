"""MIL-F-8785C Class by weight and kind: the rule of plasma_fcs.grading.milspec_class on the
aircraft the jsbsim wheel ships (read from their own XML) and on hand cases each side of every
boundary."""

from __future__ import annotations

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.grading.milspec_class import (
    CLASS_IV_MAX_WEIGHT_KG,
    CLASS_IV_THRUST_TO_WEIGHT,
    class_by_kind,
)
from plasma_fcs.runs.flight_class import vehicle_class
from plasma_fcs.vehicles import builtin
from plasma_fcs.vehicles.aircraft_kind import aircraft_kind
from plasma_fcs.vehicles.resources import any_vehicle

EPS = 1e-9


@pytest.mark.parametrize(
    ("name", "engine", "expected"),
    [
        ("c172x", "piston", "I"),  # light piston single, 1125 kg
        ("SGS", "none", "I"),  # a glider
        ("T38", "turbine", "IV"),  # a Class IV jet trainer: thrust/weight 0.51
        ("f16", "turbine", "IV"),
        ("C130", "turbine", "III"),  # the heavy transport: 49.8 t as loaded
        ("B747", "turbine", "III"),
        ("B17", "piston", "II-L"),  # 24 t
        ("p51d", "piston", "IV"),  # "fighter" in its description
    ],
)
def test_shipped_aircraft_classes(name, engine, expected):
    vehicle = any_vehicle(name)
    kind = aircraft_kind(vehicle)
    assert kind.engine == engine
    assert vehicle_class(vehicle).flight_class == expected


def test_the_kind_read_from_the_xml_by_hand():
    # T38.xml: two J85-GE-5, <maxthrust> 2900 lbf each; the weight as loaded is its empty weight,
    # point masses and tank contents, and the thrust over it is 2 * 2900 lbf / W
    kind = aircraft_kind(any_vehicle("T38"))
    assert kind.engines == 2
    weight_lbf = kind.weight_kg * 9.80665 / 4.4482216152605
    assert kind.thrust_to_weight == pytest.approx(2 * 2900.0 / weight_lbf, rel=1e-12)
    assert "T-38" in kind.words
    # the UAV: 6.6 kg, its own engine file in the package's engine/ folder
    uav = aircraft_kind(builtin.plasma_uav)
    assert uav.weight_kg == pytest.approx(6.6, rel=1e-9) and uav.engine != "unknown"
    assert vehicle_class(builtin.plasma_uav).flight_class == "I"


def test_class_given_overrides_the_rule():
    rule = vehicle_class(any_vehicle("T38"), "II-L")
    assert (rule.flight_class, rule.reason) == ("II-L", "as given")
    with pytest.raises(InputError, match="flight_class"):
        vehicle_class(any_vehicle("T38"), "V")


def test_thrust_to_weight_each_side_of_the_line():
    t = CLASS_IV_THRUST_TO_WEIGHT
    assert class_by_kind(5000.0, engine="turbine", thrust_to_weight=t).flight_class == "IV"
    assert class_by_kind(5000.0, engine="turbine", thrust_to_weight=t - EPS).flight_class == "I"
    assert class_by_kind(5000.0, engine="turbine", thrust_to_weight=None).flight_class == "I"
    # a turboprop or a piston with any figure is not placed by thrust
    assert class_by_kind(5000.0, engine="turboprop", thrust_to_weight=1.0).flight_class == "I"


def test_class_iv_weight_cap_each_side():
    w = CLASS_IV_MAX_WEIGHT_KG
    assert class_by_kind(w, engine="turbine", thrust_to_weight=0.6).flight_class == "IV"
    assert class_by_kind(w + 0.1, engine="turbine", thrust_to_weight=0.6).flight_class == "III"
    assert class_by_kind(w, engine="rocket").flight_class == "IV"
    assert class_by_kind(w + 0.1, engine="rocket").flight_class == "III"


@pytest.mark.parametrize(
    ("weight_kg", "expected"),
    [(1.0, "I"), (6000.0, "I"), (6000.1, "II-L"), (30000.0, "II-L"), (30000.1, "III")],
)
def test_weight_bounds(weight_kg, expected):
    assert class_by_kind(weight_kg, engine="piston").flight_class == expected


def test_words():
    # Class IV words win over the weight; whole words only, any case
    assert class_by_kind(100000.0, words="Heavy Interceptor").flight_class == "IV"
    assert class_by_kind(2000.0, words="an aerobatic biplane").flight_class == "IV"
    assert class_by_kind(2000.0, words="firefighters' spotter").flight_class == "I"
    # a bomber or transport is never placed in Class IV by its thrust
    bomber = class_by_kind(20000.0, engine="turbine", thrust_to_weight=0.9, words="a bomber")
    assert bomber.flight_class == "II-L"
    assert "by weight" in bomber.reason


def test_refusals():
    with pytest.raises(InputError, match="weight_kg"):
        class_by_kind(0.0)
