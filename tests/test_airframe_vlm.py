"""The build extra's vortex-lattice derivatives (plasma_fcs.vehicles.airframe_vlm).

The default path needs neither AVL nor AeroSandbox (CI installs ``.[test]`` only): a description
asking for the estimates builds and names them, one asking for AeroSandbox without it is refused
in one line. With AeroSandbox installed (``pip install ".[build]"``), its lateral-directional
derivatives of the plasma UAV, computed from ``airframes/plasma_uav.toml``, are checked against
AVL's committed document (an independent vortex lattice) and against lifting line; with AVL too,
`run_vlm` on the description reproduces that document (the tools' port reads the description).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import test_airframe_hostile as hostile
from test_airframe import AIRFRAMES, description_copy

from plasma_fcs.errors import InputError
from plasma_fcs.runs import free_flight
from plasma_fcs.vehicles.airframe import load_airframe
from plasma_fcs.vehicles.airframe_build import vehicle_of_toml
from plasma_fcs.vehicles.airframe_section import lifting_line
from plasma_fcs.vehicles.airframe_vlm import (
    asb_derivatives,
    avl_derivatives,
    code_version,
    derivatives_method,
    run_vlm,
)

HAS_ASB = code_version("aerosandbox") is not None
HAS_AVL = code_version("pyavl") is not None
needs_asb = pytest.mark.skipif(
    not HAS_ASB, reason="AeroSandbox is not installed (the build extra: pip install '.[build]')"
)
needs_avl = pytest.mark.skipif(
    not (HAS_ASB and HAS_AVL),
    reason="AVL (pyavl-wrapper) and AeroSandbox are not installed (the build extra)",
)
DOCUMENT = json.loads((AIRFRAMES / "plasma_uav_derivatives.json").read_text())

#: AeroSandbox against AVL at the design lift (|a - b| over the larger, the committed document's
#: own cross-check measure): the
#: roll damping and C_l_r within 10 % (two lattices on one wing), C_n_p within 20 %; C_Y_beta,
#: C_n_beta and C_n_r within 40 % (the tail junction: AeroSandbox's tailplane end-plates the fin
#: by about 35 %, AVL's by about 5 %), C_l_beta within 45 % (AeroSandbox's horseshoes along x
#: lose the lift-dependent part: EXPLANATIONS in the module).
ASB_AVL_REL = {"Clp": 0.10, "Clr": 0.10, "Cnp": 0.20, "CYb": 0.40, "Cnb": 0.40, "Cnr": 0.40}
ASB_AVL_REL["Clb"] = 0.45
#: The wing alone's roll damping against lifting line (Glauert's series, a0 = 2 pi): a lattice
#: and a lifting line on an aspect-ratio-10 wing agree within 10 % (the dihedral, 4 deg, and
#: the section's thickness are in neither line).
CLP_LIFTING_LINE_REL = 0.10
#: The port of tools/uav_vlm.py reads the geometry and masses from the description, the same
#: numbers the tools held: AVL's answers agree to its printing precision.
PORT_REL = 1e-9


def _relative(a: float, b: float) -> float:
    """The document's own measure of two codes' difference: |a - b| over the larger."""
    return abs(a - b) / max(abs(a), abs(b))


def _without_derivatives_file(tmp_path: Path, name: str, method: str) -> Path:
    path = description_copy(tmp_path, "plasma_uav", rename=name)
    lines = [x for x in path.read_text().splitlines() if not x.startswith("derivatives_file")]
    text = "\n".join(lines) + "\n"
    text = text.replace("[free_flight]\n", f'[free_flight]\nderivatives = "{method}"\n', 1)
    path.write_text(text)
    return path


def test_the_estimates_need_neither_code(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = _without_derivatives_file(tmp_path, "uav_estimates", "estimates")
    assert derivatives_method(load_airframe(path)) == "estimates"
    vehicle = vehicle_of_toml(path)
    xml = (vehicle.root / "aircraft" / "uav_estimates" / "uav_estimates.xml").read_text()
    assert "(none: textbook estimates)" in xml and "AeroSandbox 4" not in xml
    assert derivatives_method(load_airframe(AIRFRAMES / "plasma_uav.toml")) == "file"


def test_a_method_beside_a_derivatives_file_is_refused(tmp_path):
    path = description_copy(tmp_path, "plasma_uav", rename="uav_both")
    text = path.read_text().replace("[free_flight]\n", '[free_flight]\nderivatives = "estimates"\n')
    path.write_text(text)
    with pytest.raises(InputError, match=r"\[free_flight\] derivatives: give a derivatives_file"):
        load_airframe(path)


@pytest.mark.skipif(HAS_ASB, reason="AeroSandbox is installed: the refusal cannot happen")
@pytest.mark.parametrize("method", ["aerosandbox", "avl"])
def test_a_code_without_the_build_extra_is_refused(tmp_path, monkeypatch, capsys, method):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = _without_derivatives_file(tmp_path, f"uav_{method}", method)
    with pytest.raises(InputError, match=r"needs .*AeroSandbox, the package's build extra"):
        vehicle_of_toml(path)
    hostile.refused(capsys, tmp_path, path, f"derivatives = '{method}' needs", "build extra")


@needs_asb
def test_aerosandbox_lateral_derivatives_against_avl_and_lifting_line():
    airframe = load_airframe(AIRFRAMES / "plasma_uav.toml")
    alpha = DOCUMENT["provenance"]["vlm_alpha_deg"]
    mine = asb_derivatives(airframe, alpha, "full")
    avl = DOCUMENT["avl"]["full"]
    for name, rel in ASB_AVL_REL.items():
        assert _relative(mine[name], avl[name]) <= rel, (name, mine[name], avl[name])
        assert math.copysign(1, mine[name]) == math.copysign(1, avl[name]), name
    wing = asb_derivatives(airframe, 0.0, "wing")
    line = lifting_line(airframe.wing.aspect, 2 * math.pi)
    assert wing["Clp"] == pytest.approx(line.roll_damping, rel=CLP_LIFTING_LINE_REL)


@needs_asb
def test_a_description_flies_aerosandbox_derivatives(tmp_path, monkeypatch):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = _without_derivatives_file(tmp_path, "uav_vlm", "aerosandbox")
    vehicle = vehicle_of_toml(path)
    xml = (vehicle.root / "aircraft" / "uav_vlm" / "uav_vlm.xml").read_text()
    assert "AeroSandbox's vortex lattice and textbook estimates" in xml
    assert "VortexLatticeMethod for the lateral-directional derivatives" in xml
    mine, avl = free_flight.modes(vehicle), free_flight.modes("plasma_uav")
    # the roll mode is the wing's (the lattices agree within 10 % on C_l_p); the Dutch roll
    # carries the fin's 35 % end-plate gain in AeroSandbox: its frequency as sqrt(C_n_beta)
    assert mine.roll_tau_s == pytest.approx(avl.roll_tau_s, rel=0.15)
    assert mine.dutch_roll.omega_rad_s == pytest.approx(avl.dutch_roll.omega_rad_s, rel=0.25)


@needs_avl
def test_run_vlm_on_the_description_reproduces_the_committed_document():
    airframe = load_airframe(AIRFRAMES / "plasma_uav.toml")
    alpha = DOCUMENT["provenance"]["vlm_alpha_deg"]
    for config in ("full", "wing"):
        mine = avl_derivatives(airframe, alpha, config)
        for name, value in DOCUMENT["avl"][config].items():
            assert mine[name] == pytest.approx(value, rel=PORT_REL, abs=1e-12), (config, name)
    document = run_vlm(airframe, DOCUMENT["provenance"]["design_alpha_deg"])
    assert document["provenance"]["vlm_alpha_deg"] == alpha
    assert document["mass"] == pytest.approx(DOCUMENT["mass"], rel=PORT_REL)
    assert (
        document["cross_check"]["explained"].keys() == DOCUMENT["cross_check"]["explained"].keys()
    )


@needs_avl
def test_avl_on_the_description_flies_as_the_committed_document(tmp_path, monkeypatch):
    """derivatives = "avl" (and "auto" with the whole build extra) runs AVL on the description at
    build time: the same numbers as the committed document, so the same modes."""
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    path = _without_derivatives_file(tmp_path, "uav_avl", "avl")
    assert derivatives_method(load_airframe(path)) == "avl"
    vehicle = vehicle_of_toml(path)
    xml = (vehicle.root / "aircraft" / "uav_avl" / "uav_avl.xml").read_text()
    assert "AVL and AeroSandbox run on the description at build time" in xml
    mine, committed = free_flight.modes(vehicle), free_flight.modes("plasma_uav")
    assert mine.roll_tau_s == pytest.approx(committed.roll_tau_s, rel=1e-6)
    assert mine.dutch_roll.omega_rad_s == pytest.approx(committed.dutch_roll.omega_rad_s, rel=1e-6)
    assert mine.spiral_time_to_double_s == pytest.approx(
        committed.spiral_time_to_double_s, rel=1e-6
    )
