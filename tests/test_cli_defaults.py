"""Every flag that sets a dataclass field defaults to that field's default: the default is said
once, in the dataclass, and the command line reads it from there."""

from __future__ import annotations

import dataclasses

import pytest

from plasma_fcs.cli.main import build_parser
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    LawComparisonStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
    parse_range,
)
from plasma_fcs.studies.envelope import EnvelopeStudy
from plasma_fcs.studies.gusts import GustStudy
from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy
from plasma_fcs.studies.sizing import SizingProblem


def _range(text):
    return parse_range(text, "range")


def _floats(text):
    return tuple(float(x) for x in text.split(","))


_FLOW = {"airspeed": "airspeed_m_s", "plasma_scaling": "plasma_scaling", "wing": "wing"}
_SENSORS = {
    "sensor_delay": (Sensors, "delay_s"),
    "sensor_bits": (Sensors, "bits"),
    "sensor_seed": (Sensors, "seed"),
}


def _study(cls, *names, **renamed):
    """Flag dest -> (dataclass, field): ``names`` are dests spelt as the field, ``renamed``
    maps a dest to its field."""
    table = {name: (cls, name) for name in names}
    table.update({dest: (cls, field) for dest, field in renamed.items()})
    return table


#: command -> (arguments it needs, {flag dest: (dataclass, field[, text -> field value])})
COMMANDS = {
    "simulate": (
        [],
        {
            **_study(
                Case,
                "dynamics",
                "roll_axis",
                "law",
                alpha="alpha_deg",
                target="target_deg",
                dt="dt_s",
                hold_band="hold_band_deg",
                **_FLOW,
            ),
            "authority_scale": (Authority, "scale"),
            **_SENSORS,
        },
    ),
    "montecarlo": (
        ["--out", "x"],
        {
            **_study(
                MonteCarloStudy,
                "runs",
                "spread",
                "seed",
                "history_stride",
                "law",
                alpha="alpha_deg",
                target="target_deg",
                dt="dt_s",
                **_FLOW,
            ),
            **_SENSORS,
        },
    ),
    "sweep": (
        ["--out", "x"],
        {
            **_study(SweepStudy, "runs", "spread", "seed", "law", dt="dt_s", **_FLOW),
            "targets": (SweepStudy, "targets_deg", _range),
            "alphas": (SweepStudy, "alphas_deg", _range),
            **_SENSORS,
        },
    ),
    "disturbance": (
        ["--out", "x"],
        {
            **_study(
                DisturbanceStudy,
                "amplitude",
                "law",
                alpha="alpha_deg",
                target="target_deg",
                dt="dt_s",
                **_FLOW,
            ),
            "freq": (DisturbanceStudy, "freqs_hz", tuple),
            **_SENSORS,
        },
    ),
    "series": (
        ["--out", "x"],
        {
            **_study(
                SeriesStudy,
                "amplitude",
                "law",
                freq="freq_hz",
                alpha="alpha_deg",
                dt="dt_s",
                **_FLOW,
            ),
            **_SENSORS,
        },
    ),
    "compare": (
        ["--out", "x"],
        {
            **_study(LawComparisonStudy, hold_band="hold_band_deg", dt="dt_s", **_FLOW),
            "targets": (LawComparisonStudy, "targets_deg", _range),
            "alphas": (LawComparisonStudy, "alphas_deg", _range),
            **_study(ScenarioComparisonStudy, "runs", "seed"),
        },
    ),
    "envelope": (
        ["--out", "x"],
        {
            **_study(
                EnvelopeStudy,
                "dynamics",
                "law",
                "flight_class",
                "category",
                "speed_range",
                "plasma_scaling",
                "wing",
                target="target_deg",
                hold="hold_s",
                dt="dt_s",
            ),
            "airspeeds": (EnvelopeStudy, "airspeeds_m_s", _range),
            "alphas": (EnvelopeStudy, "alphas_deg", _range),
        },
    ),
    "size": (
        [],
        _study(
            SizingProblem,
            "level",
            "criterion",
            "dynamics",
            "law",
            "flight_class",
            "category",
            "speed_range",
            "plasma_scaling",
            "wing",
            airspeed="airspeed_m_s",
            alpha="alpha_deg",
        ),
    ),
    "gusts": (
        ["--out", "x"],
        {
            **_study(
                GustStudy,
                "law",
                "seeds",
                "seed",
                "series",
                bank="bank_deg",
                series_turbulence="series_level",
                window="window_s",
                dt="dt_s",
                airspeed="airspeed_m_s",
            ),
            "turbulence": (GustStudy, "levels", lambda text: tuple(text.split(","))),
            "limit_grid": (GustStudy, "limit_grid_kt", _floats),
            "coordination": (GustStudy, "coordination", lambda text: text == "on"),
        },
    ),
}


#: Flags whose parser default is None: the chosen aircraft's reference airspeed and reading.
LEFT_TO_THE_AIRCRAFT = {"airspeed": "airspeed_m_s", "wing": "wing"}


def _default(cls, name):
    (field,) = [f for f in dataclasses.fields(cls) if f.name == name]
    return field.default


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_flag_defaults_to_its_dataclass_field(command):
    needed, flags = COMMANDS[command]
    args = build_parser().parse_args([command, *needed])
    wrong = {}
    for dest, (cls, name, *convert) in flags.items():
        value = getattr(args, dest)
        if value is None and dest in LEFT_TO_THE_AIRCRAFT and _default(cls, name) is not None:
            # the flag leaves it to the aircraft (cli/aircraft.py): the field's default must be
            # what the default aircraft flies
            value = getattr(Case(), LEFT_TO_THE_AIRCRAFT[dest])
        if convert:
            value = convert[0](value)
        if value != _default(cls, name):
            wrong[f"--{dest}"] = (value, f"{cls.__name__}.{name}", _default(cls, name))
    assert wrong == {}


def test_a_changed_dataclass_default_changes_the_flag_and_its_help(monkeypatch):
    field = MonteCarloStudy.__dataclass_fields__["runs"]
    monkeypatch.setattr(field, "default", 7)
    parser = build_parser()
    assert parser.parse_args(["montecarlo", "--out", "x"]).runs == 7
    (montecarlo,) = [
        choice
        for action in parser._subparsers._group_actions
        for name, choice in action.choices.items()
        if name == "montecarlo"
    ]
    assert "(default 7)" in " ".join(montecarlo.format_help().split())
