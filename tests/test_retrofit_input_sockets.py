"""A retrofitted copy opens no socket of the model's: its ``<input port=...>`` elements go as its
``<output>`` elements do. Before, the wheel's 737 (a telnet input on port 5137, a QTJSBSIM input
on 5139) kept them, and ``trim --aircraft 737 --plasma FILE`` ended "JSBSim reported an error
while initialising: Could not bind to TCP input socket, error = 98"."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from plasma_fcs.vehicles.jsbsim_vehicle import resolve
from plasma_fcs.vehicles.retrofit import retrofit
from plasma_fcs.vehicles.root import jsbsim_root

_COMMENT = re.compile(r"<!--.*?-->", re.S)


@pytest.fixture
def banks(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    text = (jsbsim_root() / "airframes" / "plasma_banks_c172.toml").read_text()
    path = tmp_path / "inner_banks.toml"  # inside every wheel aircraft's semi-span but the ball's
    path.write_text(text.replace("inner_m = 2.5", "inner_m = 0.5").replace("5.4", "1.0"))
    return path


def test_the_737s_input_sockets_are_left_out_of_its_copy(banks):
    original = (resolve("737").aircraft_dir / "737.xml").read_text()
    assert re.search(r"<input\s+port=", _COMMENT.sub("", original))  # the wheel's has them
    done = retrofit(resolve("737"), banks).vehicle
    copy = _COMMENT.sub("", (done.aircraft_dir / "737.xml").read_text())
    assert not re.search(r"<input\s[^>]*port\s*=", copy)
    assert "<input>fcs/aileron-cmd-norm</input>" in copy  # the components' inputs stay


def test_a_retrofitted_737_trims(banks, tmp_path):
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "trim", "--aircraft", "737", "--plasma", str(banks)]
        + ["--airspeed", "110", "--json"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
