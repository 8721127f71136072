"""The aircraft's tables and constants read from its XML as data (no JSBSim): for the report's
figure of the model and for tests that derive references by hand."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache

import numpy as np

from plasma_fcs.vehicles.builtin import DEFAULT
from plasma_fcs.vehicles.resources import aircraft_file, vehicle_of
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["CALIBRATION", "CLP", "constant", "CZ_OFF", "CZ_ON", "STRIP_K", "table"]

CZ_OFF = "aero/coefficient/Cz-off"
CZ_ON = "aero/coefficient/Cz-on"
CLP = "aero/coefficient/Clp-plasma"
STRIP_K = "aero/plasma/strip-theory-k"
CALIBRATION = "aero/plasma/calibration-factor"


@lru_cache(maxsize=16)
def _functions(vehicle: Vehicle) -> dict:
    root = ET.parse(aircraft_file(vehicle)).getroot()
    return {f.get("name"): f for f in root.iter("function")}


def table(name: str, aircraft: str | Vehicle = DEFAULT.name) -> tuple[np.ndarray, np.ndarray]:
    """Breakpoints (alpha, deg) and values of the 1-D table of the named aerodynamics function
    of a vehicle's aircraft (default the paper's rig; ``aircraft`` a built-in name, an old wing
    reading ``"ar3"``/``"ar10"``, or a `Vehicle`)."""
    data = _functions(vehicle_of(aircraft))[name].find("table/tableData").text
    rows = np.array([[float(x) for x in line.split()] for line in data.strip().splitlines()])
    return rows[:, 0], rows[:, 1]


def constant(name: str, aircraft: str | Vehicle = DEFAULT.name) -> float:
    """The <value> of the named constant function (e.g. the calibration factor) of a vehicle's
    aircraft (``aircraft`` as in `table`)."""
    return float(_functions(vehicle_of(aircraft))[name].find("value").text)
