"""Bad airframe descriptions are refused before anything is written (issue 19, item 6).

Each case mutates one valid description and runs ``plasma-fcs build-aircraft`` on it: the answer
is exit status 2 and one line on stderr that names the file, the line where it can be known, and
the key, and the output folder is not created. ``--aircraft FILE.toml`` on another command
refuses the same way.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from plasma_fcs.cli.main import main
from plasma_fcs.vehicles.root import jsbsim_root

SECTION_2D = jsbsim_root() / "airframes" / "sections" / "naca0015_sheldahl_klimas_re1e6.csv"

BASE = """name = "hostile_wing"
kind = "rig"
reference_airspeed_m_s = 15.0

[wing]
span_m = 2.0
chord_m = 0.25

[wing.section]
source = "file"
file = "section.csv"
reading = "helmbold"

[plasma]
banks = [{ inner_m = 0.2, outer_m = 0.7 }]
calibration_time_s = 1.5

[mass]
mass_kg = 2.0
ixx_kg_m2 = 0.6667
iyy_kg_m2 = 0.0104
izz_kg_m2 = 0.6771
"""


def section_text(rows: int | None = None, shuffle: bool = False, upto_deg: float = 30.0) -> str:
    """A section file: the NACA 0015 section (Sheldahl & Klimas) plasma off, and a plasma-on
    column with 5 % more lift (test data only: the refusals are about the file's form)."""
    data = np.loadtxt(SECTION_2D, delimiter=",", comments="#", skiprows=3)
    data = data[data[:, 0] <= upto_deg]
    if rows is not None:
        data = data[:rows]
    lines = [
        "# reynolds: 1e6",
        "# source: Sheldahl & Klimas 1981 (off); on = 1.05 x off, test data",
        "alpha_deg,cl_off,cd_off,cl_on,cd_on",
    ]
    body = [f"{a:g},{cl:.4f},{cd:.4f},{1.05 * cl:.4f},{cd:.4f}" for a, cl, cd in data]
    if shuffle:
        body[3], body[4] = body[4], body[3]
    return "\n".join(lines + body) + "\n"


def write(tmp_path: Path, toml: str = BASE, section: str | None = None) -> Path:
    (tmp_path / "section.csv").write_text(section if section is not None else section_text())
    path = tmp_path / "wing.toml"
    path.write_text(toml)
    return path


def refused(capsys, tmp_path, path: Path, *parts: str) -> str:
    out = tmp_path / "built"
    status = main(["build-aircraft", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert status == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for part in parts:
        assert part in err, (part, err)
    assert not out.exists()
    return err


def line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


# the mutation of BASE, and what the refusal must say (beside the file name)
CASES = {
    "unknown key": (
        ("chord_m = 0.25", "chord_m = 0.25\nspam_m = 1.0"),
        ["[wing] spam_m", "unknown key 'spam_m'", "did you mean 'span_m'?"],
    ),
    "missing unit suffix": (
        ("span_m = 2.0", "span = 2.0"),
        ["[wing] span", "missing unit suffix: write 'span_m' (metres)"],
    ),
    "negative span": (("span_m = 2.0", "span_m = -2.0"), ["[wing] span_m", "(0, 100]", "-2"]),
    "zero chord": (("chord_m = 0.25", "chord_m = 0.0"), ["[wing] chord_m", "(0, 100]"]),
    "zero mass": (("mass_kg = 2.0", "mass_kg = 0"), ["[mass] mass_kg", "(0, 100000]"]),
    "bank outside the span": (
        ("outer_m = 0.7", "outer_m = 1.2"),
        ["[plasma]", "reaches beyond the semi-span of 1 m"],
    ),
    "overlapping banks": (
        (
            "banks = [{ inner_m = 0.2, outer_m = 0.7 }]",
            "banks = [{ inner_m = 0.2, outer_m = 0.7 }, { inner_m = 0.5, outer_m = 0.9 }]",
        ),
        ["[plasma]", "banks overlap"],
    ),
    "inertia not positive definite": (
        ("ixx_kg_m2 = 0.6667", "ixx_kg_m2 = 5.0"),
        ["[mass]", "inertia tensor is not that of a body"],
    ),
    "unknown reading": (
        ('reading = "helmbold"', 'reading = "datcom"'),
        ["[wing.section] reading", "as_measured, helmbold, lifting_line"],
    ),
    "stall outside the data": (
        ('reading = "helmbold"', 'reading = "helmbold"\nstall_deg = 45.0'),
        ["[wing.section] stall_deg", "stall_deg 45 lies outside the section data (0..30 deg)"],
    ),
    "missing section file": (
        ('file = "section.csv"', 'file = "nowhere.csv"'),
        ["[wing.section] file", "no such file 'nowhere.csv'"],
    ),
    "missing table": (("[mass]\n", "[masses]\n"), ["unknown key 'masses'", "did you mean 'mass'?"]),
}


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_a_bad_description_is_refused_in_one_line_naming_file_line_and_key(case, tmp_path, capsys):
    (old, new), parts = CASES[case]
    assert old in BASE
    text = BASE.replace(old, new, 1)
    path = write(tmp_path, text)
    err = refused(capsys, tmp_path, path, str(path), *parts)
    key = re.search(r"\] (\w+): ", err)
    if key and key.group(1) in text and case != "missing table":
        # the line named is the key's own line in the file
        assert f"{path}:{line_of(text, key.group(1) + ' =')}:" in err, err


@pytest.mark.parametrize(
    ("section", "parts"),
    [
        (section_text(shuffle=True), ["section.csv:8:", "must increase, 3 follows 4"]),
        (section_text(rows=4), ["section.csv", "too few rows: 4 (at least 5)"]),
        (section_text(upto_deg=9), ["section.csv", "the stall", "at the edge of the data"]),
        ("alpha_deg,cl_off,cd_off,cl_on,cd_on\n0,0,0.01,0,0.01\n", ["missing the header line"]),
        (section_text().replace("alpha_deg,cl_off", "alpha,cl_off"), ["header row must be"]),
        (section_text() + "31,abc,0.1,0.9,0.1\n", ["not a row of numbers"]),
        # a plasma-on c_d of 1e6 (a column or unit slip) was built and flown (round-4 review)
        (section_text() + "31,0.8,0.2,0.9,1e6\n", ["section.csv:", "c_d in [0, 3]"]),
        (section_text() + "31,80,0.2,0.9,0.2\n", ["section.csv:", "c_l must be in [-6, 6]"]),
    ],
    ids=[
        "not increasing",
        "too few rows",
        "stall at the edge",
        "no header",
        "bad columns",
        "text",
        "huge cd",
        "huge cl",
    ],
)
def test_a_bad_section_file_is_refused_naming_the_file(section, parts, tmp_path, capsys):
    path = write(tmp_path, section=section)
    refused(capsys, tmp_path, path, *parts)


def test_not_toml_and_not_a_description(tmp_path, capsys):
    path = write(tmp_path, "name = \n")
    refused(capsys, tmp_path, path, str(path), "not valid TOML")
    other = tmp_path / "wing.txt"
    other.write_text(BASE)
    refused(capsys, tmp_path, other, "ends in .toml")


def test_out_that_is_a_file_or_already_holds_the_aircraft(tmp_path, capsys):
    path = write(tmp_path)
    afile = tmp_path / "afile"
    afile.write_text("x")
    assert main(["build-aircraft", str(path), "--out", str(afile)]) == 2
    assert "--out" in capsys.readouterr().err and afile.read_text() == "x"
    out = tmp_path / "built"
    assert main(["build-aircraft", str(path), "--out", str(out)]) == 0
    capsys.readouterr()
    before = sorted(p.name for p in (out / "aircraft" / "hostile_wing").rglob("*"))
    assert main(["build-aircraft", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "exists already (not replaced)" in err and len(err.strip().splitlines()) == 1
    assert sorted(p.name for p in (out / "aircraft" / "hostile_wing").rglob("*")) == before
    assert [p.name for p in out.iterdir() if p.name.startswith(".")] == []  # no staging left


def test_aircraft_toml_on_another_command_refuses_the_same_way(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = write(tmp_path, BASE.replace("span_m = 2.0", "span_m = -2.0"))
    status = main(["simulate", "--aircraft", str(path), "--out", str(tmp_path / "h.csv")])
    err = capsys.readouterr().err.strip()
    assert status == 2 and len(err.splitlines()) == 1 and f"{path}:6: [wing] span_m" in err
    assert not (tmp_path / "h.csv").exists() and not (tmp_path / "cache").exists()


def test_a_study_flies_the_description_rather_than_ignore_it(tmp_path, capsys):
    # a study took only the built-in rigs once; now it flies the description's own wing
    path = write(tmp_path)
    out = tmp_path / "s"
    argv = ["sweep", "--aircraft", str(path), "--alphas", "6:6:2", "--runs", "1", "--out", str(out)]
    assert main(argv) == 0
    assert "hostile_wing" in (out / "study.json").read_text()  # the manifest names it


def test_the_paper_tunnel_model_refuses_a_file_that_is_not_section_data(tmp_path, capsys):
    text = BASE.replace('source = "file"', 'source = "paper_tunnel"').replace(
        'file = "section.csv"', 'file = "wing.toml"'
    )
    path = write(tmp_path, text)
    refused(capsys, tmp_path, path, "[wing.section] file", "three columns alpha_deg,cl,cd")
