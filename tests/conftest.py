"""Shared test helpers: each test runs in its own temporary folder; the model's tables are read
straight from the aircraft XML so that references are hand-derived, not taken from the code."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plasma_fcs.vehicles import model_data

# The paper's case, SI (DESIGN.md section 2). These are the physics references.
RHO_KG_M3 = 1.225
SPEED_M_S = 15.0
AREA_M2 = 0.9
SPAN_M = 3.0
IXX_KG_M2 = 4.05
QBAR_PA = 0.5 * RHO_KG_M3 * SPEED_M_S**2


@pytest.fixture(autouse=True)
def _in_tmp_dir(tmp_path, monkeypatch):
    """JSBSim may write files relative to the working folder: keep each test in its own."""
    monkeypatch.chdir(tmp_path)


def xml_table(function_name: str) -> tuple[np.ndarray, np.ndarray]:
    """Rows (alpha_deg, value) of the 1-D table inside the named aerodynamics function."""
    return model_data.table(function_name)


def xml_value(function_name: str) -> float:
    """The constant <value> of the named aerodynamics function."""
    return model_data.constant(function_name)


def clp_at(alpha_deg: float) -> float:
    """C_lp at a table breakpoint, read from the XML."""
    alpha, clp = xml_table("aero/coefficient/Clp-plasma")
    return float(np.interp(alpha_deg, alpha, clp))


def hand_authority_rad_s2(alpha_deg: float) -> float:
    """a = C_lp(alpha) qbar S b / I_x from the paper's numbers and the XML table."""
    return clp_at(alpha_deg) * QBAR_PA * AREA_M2 * SPAN_M / IXX_KG_M2


def hand_minimum_time_s(change_deg: float, alpha_deg: float) -> float:
    """T* = 2 sqrt(|dphi| I_x / M), the double integrator's rest-to-rest minimum time."""
    return 2.0 * math.sqrt(abs(math.radians(change_deg)) / hand_authority_rad_s2(alpha_deg))
