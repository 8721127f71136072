"""What the help and the docs say about the commands is what the commands do (issue 23, item 13):
each claim is read from the page and checked against the real parser and the code's constants, so
a flag added or removed, or a study resized, fails here until the page says so."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from plasma_fcs.cli.main import build_parser
from plasma_fcs.laws.bang_bang import LAW_NAMES
from plasma_fcs.report.gusts import REPORT_SEEDS
from plasma_fcs.studies.gusts import GustStudy
from plasma_fcs.studies.sizes import DEFAULT_RUNS, DEFAULT_SCENARIO_RUNS, DEFAULT_SWEEP_RUNS

DOCS = Path(__file__).resolve().parents[1] / "docs"


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def _flags(parser: argparse.ArgumentParser) -> set[str]:
    return {option for action in parser._actions for option in action.option_strings}


def _with(flag: str) -> set[str]:
    return {name for name, parser in _commands().items() if flag in _flags(parser)}


def _sentence(page: str, start: str) -> str:
    """The sentence of ``docs/page`` that begins with ``start`` (newlines joined)."""
    text = " ".join((DOCS / page).read_text().split())
    at = text.index(" ".join(start.split()))
    return text[at : text.index(". ", at) if ". " in text[at:] else None]


def _named(text: str) -> set[str]:
    """The commands a sentence names: its backticked lower-case words."""
    return set(re.findall(r"`([a-z][a-z-]*)`", text))


def test_the_page_names_every_command_that_takes_law():
    claim = _sentence("studies.md", "`--law` is taken by")
    head = claim.split("(")[0]
    assert _named(head) == _with("--law") - {"report"}, claim


def test_the_study_flags_page_says_which_studies_take_the_law_and_the_sensors():
    studies = {"montecarlo", "sweep", "disturbance", "series", "compare"}
    claim = _sentence("cli.md", "`montecarlo`, `sweep`, `disturbance` and `series` also take")
    taking = _named(claim.split(" also take")[0])
    assert taking == studies & _with("--law") == studies & _with("--sensor-noise")
    assert "`compare` takes neither" in claim and "compare" not in _with("--law")
    machinery = _sentence("cli.md", "`envelope`, `size` (with a grid) and `gusts` run on")
    for command in _named(machinery.split(" run on")[0]):
        flags = _flags(_commands()[command])
        for flag in re.findall(r"`(--[a-z-]+)`", machinery.split("(no ")[0]):
            assert flag in flags, (command, flag)
        for flag in re.findall(r"`(--[a-z-]+)`", machinery.split("(no ")[1]):
            assert flag not in flags, (command, flag)


def test_the_report_page_states_the_default_sizes():
    claim = _sentence("cli.md", "`--runs N`: Monte Carlo runs, runs per sweep point")
    sizes = f"{DEFAULT_RUNS}, {DEFAULT_SWEEP_RUNS} and {DEFAULT_SCENARIO_RUNS} today"
    assert f"`plasma_fcs/studies/sizes.py`: {sizes}" in claim, claim


def test_the_gust_answer_says_how_many_seeds_each_flies():
    claim = _sentence("free-flight.md", "The answer of `plasma-fcs gusts` at its defaults")
    assert f"({GustStudy().seeds} seeds," in claim
    assert f"the report's section flies the same study with {REPORT_SEEDS} seeds" in claim


def test_help_lists_the_real_laws_and_says_why_the_dynamics_defaults_differ():
    commands = _commands()
    for name in ("envelope", "size"):
        text = " ".join(commands[name].format_help().split())
        assert f"{', '.join(LAW_NAMES[:-1])} or {LAW_NAMES[-1]}" in text, name
    envelope = " ".join(commands["envelope"].format_help().split())
    size = " ".join(commands["size"].format_help().split())
    assert "default paper: the paper's own model" in envelope
    assert "default physical: the paper's dynamics have no roll damping" in size
    page = " ".join((DOCS / "envelope-sizing.md").read_text().split())
    assert (
        "`size` defaults to `physical`, because the paper's dynamics have no roll damping" in page
    )


def test_report_help_names_what_goes_beyond_the_paper():
    text = " ".join(_commands()["report"].format_help().split())
    for part in (
        "R1-R5",
        "physical dynamics",
        "laws compared",
        "compensated and adaptive",
        "airspeed scaling",
        "aspect ratio",
        "envelope",
        "plasma sizing",
        "free flight",
        "turbulence",
    ):
        assert part in text, part
