"""The generated aircraft files are what tools/build_aircraft.py writes from the stated facts."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
GENERATED = [
    "aircraft/plasma_wing/plasma_wing.xml",
    "aircraft/plasma_wing/Systems/physical_roll.xml",
    "aircraft/plasma_wing_ar10/plasma_wing_ar10.xml",
    "aircraft/plasma_wing_ar10/Systems/physical_roll.xml",
]


def test_committed_xml_matches_the_generator(tmp_path):
    if not (REPO / "tools" / "build_aircraft.py").is_file():
        pytest.skip("not a checkout: the generator is not shipped")
    shutil.copytree(REPO / "tools", tmp_path / "tools")
    (tmp_path / "aircraft" / "plasma_wing" / "Systems").mkdir(parents=True)
    subprocess.run(
        [sys.executable, str(tmp_path / "tools" / "build_aircraft.py")],
        check=True,
        capture_output=True,
        timeout=300,
    )
    for name in GENERATED:
        assert (tmp_path / name).read_text() == (REPO / name).read_text(), name
