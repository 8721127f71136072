"""MIL-F-8785C tables as data: entries against the specification, Levels at the limits."""

from __future__ import annotations

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.grading import milspec


@pytest.mark.parametrize(
    ("cls", "cat", "limits"),
    [
        ("I", "A", (1.0, 1.4, 10.0)),
        ("IV", "A", (1.0, 1.4, 10.0)),
        ("II-L", "A", (1.4, 3.0, 10.0)),
        ("III", "A", (1.4, 3.0, 10.0)),
        ("I", "B", (1.4, 3.0, 10.0)),
        ("IV", "B", (1.4, 3.0, 10.0)),
        ("II-C", "C", (1.0, 1.4, 10.0)),
        ("II-L", "C", (1.4, 3.0, 10.0)),
        ("III", "C", (1.4, 3.0, 10.0)),
    ],
)
def test_table_vii_roll_mode_time_constant(cls, cat, limits):
    requirement = milspec.roll_mode_time_constant(cls, cat)
    assert requirement.limits == limits
    assert "Table VII" in requirement.reference and "3.3.1.2" in requirement.reference


def test_values_exactly_at_a_limit_comply():
    requirement = milspec.roll_mode_time_constant("I", "A")
    assert [requirement.level(v) for v in (0.5, 1.0, 1.0000001, 1.4, 10.0, 10.0000001)] == [
        1,
        1,
        2,
        2,
        3,
        None,
    ]
    spiral = milspec.spiral_stability("B")
    assert [spiral.level(v) for v in (25.0, 20.0, 19.9, 8.0, 4.0, 3.9)] == [1, 1, 2, 2, 3, None]


@pytest.mark.parametrize(
    ("cls", "cat", "speed", "bank", "limits", "table"),
    [
        ("I", "A", None, 60.0, (1.3, 1.7, 2.6), "IXa"),
        ("I", "B", None, 60.0, (1.7, 2.5, 3.4), "IXa"),
        ("I", "C", None, 30.0, (1.3, 1.8, 2.6), "IXa"),
        ("II-L", "A", None, 45.0, (1.4, 1.9, 2.8), "IXa"),
        ("II-L", "C", None, 30.0, (1.8, 2.5, 3.6), "IXa"),
        ("II-C", "C", None, 25.0, (1.0, 1.5, 2.0), "IXa"),
        ("III", "A", "M", 30.0, (1.5, 2.0, 3.0), "IXf"),
        ("III", "B", "L", 30.0, (2.3, 3.9, 5.0), "IXf"),
        ("III", "C", None, 30.0, (2.5, 4.0, 6.0), "IXf"),
        ("IV", "A", "M", 90.0, (1.3, 1.7, 2.6), "IXb"),
        ("IV", "A", "L", 30.0, (1.1, 1.5, 2.0), "IXb"),
        ("IV", "A", "H", 50.0, (1.1, 1.3, 2.6), "IXb"),
        ("IV", "B", "VL", 90.0, (2.0, 2.8, 3.7), "IXb"),
        ("IV", "C", None, 30.0, (1.1, 1.3, 2.0), "IXb"),
    ],
)
def test_roll_performance_tables(cls, cat, speed, bank, limits, table):
    requirement = milspec.roll_performance(cls, cat, speed)
    assert requirement.bank_change_deg == bank
    assert requirement.limits == limits
    assert f"Table {table}" in requirement.reference


def test_speed_range_is_required_where_the_table_has_one():
    with pytest.raises(InputError, match="needs speed_range"):
        milspec.roll_performance("III", "A")
    with pytest.raises(InputError, match="needs speed_range"):
        milspec.roll_performance("IV", "B", "X")


@pytest.mark.parametrize(("cls", "cat"), [("V", "A"), ("II", "A"), ("I", "D")])
def test_unknown_class_or_category(cls, cat):
    with pytest.raises(InputError):
        milspec.roll_mode_time_constant(cls, cat)


def test_roll_rate_oscillation_and_spiral_and_delay():
    a = milspec.roll_rate_oscillation("A")
    assert [a.level(r) for r in (0.6, 0.59, 0.25, 0.1)] == [1, 2, 2, 3]
    b = milspec.roll_rate_oscillation("B")
    assert [b.level(r) for r in (0.25, 0.2, 0.0, -0.1)] == [1, 2, 2, 3]
    assert milspec.spiral_stability("A").limits == (12.0, 8.0, 4.0)
    assert milspec.equivalent_time_delay().limits == (0.10, 0.20, 0.25)
