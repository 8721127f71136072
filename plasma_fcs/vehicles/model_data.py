"""The aircraft's tables and constants read from its XML as data (no JSBSim): for the report's
figure of the model and for tests that derive references by hand."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache

import numpy as np

from plasma_fcs.vehicles.resources import AIRCRAFT_OF_WING, aircraft_file

__all__ = ["CALIBRATION", "CLP", "constant", "CZ_OFF", "CZ_ON", "STRIP_K", "table"]

CZ_OFF = "aero/coefficient/Cz-off"
CZ_ON = "aero/coefficient/Cz-on"
CLP = "aero/coefficient/Clp-plasma"
STRIP_K = "aero/plasma/strip-theory-k"
CALIBRATION = "aero/plasma/calibration-factor"


@lru_cache(maxsize=len(AIRCRAFT_OF_WING))
def _functions(wing: str = "ar3") -> dict:
    root = ET.parse(aircraft_file(wing)).getroot()
    return {f.get("name"): f for f in root.iter("function")}


def table(name: str, wing: str = "ar3") -> tuple[np.ndarray, np.ndarray]:
    """Breakpoints (alpha, deg) and values of the 1-D table of the named aerodynamics function
    (of the AR-3 reading's aircraft, or of ``wing``'s)."""
    data = _functions(wing)[name].find("table/tableData").text
    rows = np.array([[float(x) for x in line.split()] for line in data.strip().splitlines()])
    return rows[:, 0], rows[:, 1]


def constant(name: str, wing: str = "ar3") -> float:
    """The <value> of the named constant function (e.g. the calibration factor)."""
    return float(_functions(wing)[name].find("value").text)
