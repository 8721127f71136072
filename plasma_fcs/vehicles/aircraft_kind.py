"""What kind of aircraft a JSBSim model is, as far as its XML says: the facts MIL-F-8785C's Class
follows from (`plasma_fcs.grading.milspec_class` states the rule).

Read from the aircraft's own file and its engines' files, nothing guessed:

* the weight as loaded: ``<mass_balance>`` empty weight plus its point masses plus the fuel in
  every ``<tank><contents>`` (the model's take-off state, which JSBSim flies when nothing else is
  set);
* the wing area ``<metrics><wingarea>``, for the wing loading;
* the engines: each ``<propulsion><engine file="F">`` is looked for as ``F.xml`` in the
  aircraft's ``Engines/`` folder, then in the root's ``engine/``; its root element names the
  type (``piston_engine``, ``turbine_engine``, ``turboprop_engine``, ``rocket_engine``,
  ``electric_engine``). A turbine's static sea-level thrust is its ``<maxthrust>`` (with
  afterburner) or else ``<milthrust>``, lbf;
* the words: the ``name`` attribute of ``<fdm_config>`` and ``<fileheader><description>``.

Examples
--------
>>> from plasma_fcs.vehicles.jsbsim_vehicle import resolve
>>> kind = aircraft_kind(resolve("T38"))
>>> kind.engine, round(kind.thrust_to_weight, 2)
('turbine', 0.51)
>>> aircraft_kind(resolve("SGS")).engine
'none'
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.root import jsbsim_root

__all__ = ["AircraftKind", "ENGINE_TYPES", "aircraft_kind"]

_G_M_S2 = 9.80665
_N_PER_LBF = 4.4482216152605
_WEIGHT_N = {"LBS": _N_PER_LBF, "KG": _G_M_S2, "N": 1.0}
_AREA_M2 = {"FT2": 0.3048**2, "M2": 1.0}
#: The engine types, by the root element of a JSBSim engine file; "none": no engine (a glider),
#: "mixed": engines of more than one type.
ENGINE_TYPES = {
    "piston_engine": "piston",
    "turbine_engine": "turbine",
    "turboprop_engine": "turboprop",
    "rocket_engine": "rocket",
    "electric_engine": "electric",
}


@dataclass(frozen=True)
class AircraftKind:
    """The facts of an aircraft that its MIL-F-8785C Class follows from.

    Attributes
    ----------
    weight_kg : float
        Weight as loaded (empty, point masses, fuel), kg.
    engine : str
        "none", one of `ENGINE_TYPES`' values, "mixed", or "unknown" (an engine file not found).
    engines : int
        Number of engines.
    thrust_to_weight : float or None
        Static sea-level thrust of all turbines over the weight (None: no turbine, or a turbine
        without a thrust figure).
    wing_loading_kg_m2 : float or None
        Weight over wing area, kg/m^2.
    words : str
        The model's name and description, for keywords ("fighter", "trainer", ...).
    """

    weight_kg: float
    engine: str
    engines: int = 0
    thrust_to_weight: float | None = None
    wing_loading_kg_m2: float | None = None
    words: str = ""

    def to_dict(self) -> dict:
        return {
            "weight_kg": self.weight_kg,
            "engine": self.engine,
            "engines": self.engines,
            "thrust_to_weight": self.thrust_to_weight,
            "wing_loading_kg_m2": self.wing_loading_kg_m2,
            "words": self.words,
        }


def _value(element, table: dict, default_unit: str) -> float:
    if element is None or element.text is None:
        return 0.0
    unit = (element.get("unit") or default_unit).upper()
    try:
        value = float(element.text.strip()) * table.get(unit, math.nan)
    except ValueError:
        return 0.0
    return value if math.isfinite(value) else 0.0


def _engine_file(name: str, aircraft_dir: Path, root: Path | None) -> Path | None:
    for folder in (aircraft_dir / "Engines", aircraft_dir / "engine") + (
        (root / "engine",) if root is not None else ()
    ):
        path = folder / f"{name}.xml"
        if path.is_file():
            return path
    return None


def _engine(name: str, aircraft_dir: Path, root: Path | None) -> tuple[str, float]:
    """(type, static thrust in N; 0 when none is given) of the engine file ``name``."""
    path = _engine_file(name, aircraft_dir, root)
    if path is None:
        return "unknown", 0.0
    try:
        element = ET.parse(path).getroot()
    except ET.ParseError:
        return "unknown", 0.0
    kind = ENGINE_TYPES.get(element.tag.lower(), "unknown")
    thrust = 0.0
    if kind == "turbine":
        for tag in ("maxthrust", "milthrust"):
            thrust = _value(element.find(tag), {"LBS": _N_PER_LBF, "N": 1.0}, "LBS")
            if thrust > 0:
                break
    return kind, thrust


def aircraft_kind(vehicle) -> AircraftKind:
    """The kind of ``vehicle`` (a JSBSim aircraft,
    `plasma_fcs.vehicles.jsbsim_vehicle.JSBSimVehicle`, a built-in or a description's), read from
    its XML (module docstring).

    Raises
    ------
    InputError
        If the model has no weight.
    """
    folder = getattr(vehicle, "aircraft_dir", None)
    if folder is None:  # a built-in or a description: its model under its own root
        folder = (vehicle.root or jsbsim_root()) / "aircraft" / vehicle.model
    root = vehicle.root or jsbsim_root()
    tree = ET.parse(Path(folder) / f"{vehicle.model}.xml").getroot()
    mass = tree.find("mass_balance")
    weight_n = 0.0
    if mass is not None:
        weight_n += _value(mass.find("emptywt"), _WEIGHT_N, "LBS")
        weight_n += sum(
            _value(p.find("weight"), _WEIGHT_N, "LBS") for p in mass.findall("pointmass")
        )
    propulsion = tree.find("propulsion")
    types, thrust_n, engines = set(), 0.0, 0
    if propulsion is not None:
        weight_n += sum(
            _value(t.find("contents"), _WEIGHT_N, "LBS") for t in propulsion.findall("tank")
        )
        for engine in propulsion.findall("engine"):
            engines += 1
            kind, thrust = _engine(engine.get("file", ""), Path(folder), root)
            types.add(kind)
            thrust_n += thrust
    if weight_n <= 0:
        raise InputError(f"aircraft: {vehicle.name!r} has no positive <mass_balance><emptywt>")
    engine = "none" if not types else types.pop() if len(types) == 1 else "mixed"
    metrics = tree.find("metrics")
    area = _value(None if metrics is None else metrics.find("wingarea"), _AREA_M2, "FT2")
    header = tree.find("fileheader")
    description = "" if header is None else (header.findtext("description") or "")
    words = " ".join(f"{tree.get('name') or ''} {description}".split())
    return AircraftKind(
        weight_kg=weight_n / _G_M_S2,
        engine=engine,
        engines=engines,
        thrust_to_weight=thrust_n / weight_n if thrust_n > 0 else None,
        wing_loading_kg_m2=weight_n / _G_M_S2 / area if area > 0 else None,
        words=words,
    )
