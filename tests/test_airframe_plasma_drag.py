"""A section file's plasma-on drag column (issue 19): used where it is not negligible, refused
with its number where it is.

Reference by hand: with the left bank on at 15 m/s (the reference airspeed, where the C_mu
scaling g is 1), a constant section increment dc_d = 0.01 over the banks' 0.75 m x 0.3 m of one
side adds the drag qbar S_bank dc_d and, at the banks' centroid y = 0.75 m left of the CG, the
yaw moment -y qbar S_bank dc_d (nose left: adverse for the roll to the right the left bank
gives). Read on the real engine from the built aircraft's own functions.
"""

from __future__ import annotations

import jsbsim
import numpy as np
import pytest
import test_airframe_hostile as hostile
from test_airframe import SECTION_FILE, description_copy

from plasma_fcs.vehicles.airframe_build import vehicle_of_toml
from plasma_fcs.vehicles.airframe_rig import NEGLIGIBLE_DCD

RHO_KG_M3 = 1.225
N_PER_LBF = 4.4482216152605
M_PER_FT = 0.3048
#: The increment of the test section, everywhere below the stall.
DCD = 0.01
#: The tables are interpolated at the state's alpha and JSBSim's qbar is its own (ISA density
#: at 100 m, 1.1 % below sea level's): the hand value holds within 2 %.
HAND_REL = 0.02


def _uav_with_section(tmp_path, monkeypatch, section: str, name: str):
    monkeypatch.setenv("PLASMA_FCS_CACHE", str(tmp_path / "cache"))
    (tmp_path / "section.csv").write_text(section)
    path = description_copy(tmp_path, "plasma_uav", rename=name)
    lines = [x for x in path.read_text().splitlines() if not x.startswith("derivatives_file")]
    text = "\n".join(lines) + "\n"
    text = text.replace('source = "paper_tunnel"', 'source = "file"')
    text = text.replace(f'file = "{SECTION_FILE}"', 'file = "section.csv"')
    text = text.replace("[free_flight]\n", '[free_flight]\nderivatives = "estimates"\n', 1)
    path.write_text(text)
    vehicle = vehicle_of_toml(path)
    return vehicle, (vehicle.root / "aircraft" / name / f"{name}.xml").read_text()


def _section_with_drag(dcd: float) -> str:
    lines = hostile.section_text().splitlines()
    out = []
    for line in lines:
        cells = line.split(",")
        if line.startswith("#") or cells[0] == "alpha_deg":
            out.append(line)
            continue
        alpha, cl_off, cd_off, cl_on, cd_on = (float(c) for c in cells)
        extra = dcd if alpha <= 15 else 0.0  # below the stall (the section's is 12 deg)
        out.append(f"{alpha:g},{cl_off:.4f},{cd_off:.4f},{cl_on:.4f},{cd_on + extra:.4f}")
    return "\n".join(out) + "\n"


def test_a_negligible_plasma_drag_is_refused_with_its_number(tmp_path, monkeypatch):
    _, xml = _uav_with_section(tmp_path, monkeypatch, hostile.section_text(), "uav_nodrag")
    assert "Plasma drag: NOT USED" in xml and "at most 0.00e+00" in xml
    assert f"below {NEGLIGIBLE_DCD:g}" in xml and "Re = 1e+06" in xml
    assert "drag-plasma" not in xml and "yaw-plasma" not in xml


def test_the_plasma_drag_and_its_yaw_against_the_hand_values(tmp_path, monkeypatch):
    vehicle, xml = _uav_with_section(tmp_path, monkeypatch, _section_with_drag(DCD), "uav_drag")
    assert "Plasma drag: USED" in xml and "at most 1.00e-02" in xml
    fdm = jsbsim.FGFDMExec(str(vehicle.root))
    fdm.set_debug_level(0)
    assert fdm.load_model("uav_drag")
    fdm["ic/vt-fps"] = 15.0 / M_PER_FT
    fdm["ic/h-sl-ft"] = 100.0 / M_PER_FT
    fdm["ic/alpha-deg"] = 5.0
    fdm["law/enabled"] = 0.0
    fdm["plasma/lag-s"] = 0.0
    for command, sign in ((1.0, -1.0), (-1.0, 1.0), (0.0, 0.0)):
        fdm["fcs/plasma-cmd"] = command
        assert fdm.run_ic()
        qbar_pa = fdm["aero/qbar-psf"] * N_PER_LBF / M_PER_FT**2
        assert fdm["aero/plasma/increment-scale"] == pytest.approx(1.0, rel=HAND_REL)
        drag = qbar_pa * 0.75 * 0.3 * DCD * abs(command)
        drag_N = fdm["aero/force/drag-plasma"] * N_PER_LBF
        yaw_Nm = fdm["aero/moment/yaw-plasma"] * N_PER_LBF * M_PER_FT
        assert drag_N == pytest.approx(drag, rel=HAND_REL, abs=1e-12)
        assert yaw_Nm == pytest.approx(sign * 0.75 * drag, rel=HAND_REL, abs=1e-12)
        # the hand value at sea level, 15 m/s: 0.31 N and 0.23 N m
        assert np.isclose(drag, abs(command) * 0.5 * RHO_KG_M3 * 15**2 * 0.225 * DCD, rtol=0.02)
