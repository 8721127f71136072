"""Any JSBSim aircraft as a `Vehicle`: a name the ``jsbsim`` wheel ships, or a user's folder.

``--aircraft`` resolves, in this order: a built-in name (`plasma_fcs.vehicles.builtin`), a
folder on disk holding a JSBSim aircraft (``FOLDER/<FOLDER name>.xml``), a name among the
aircraft the ``jsbsim`` Python wheel ships (``c172x``, ``SGS``, ``T38``...). The result is a
`JSBSimVehicle`: a free-flight `Vehicle` with no plasma banks and no sensor system, plus where
its files are and how many engines it has.

Where the files are. JSBSim reads ``<aircraft path>/<name>/<name>.xml`` and looks for engine
files in the root's ``engine/`` folder and the aircraft's own ``Engines/``, systems in the root's
``systems/`` and the aircraft's ``Systems/``. A folder that sits in a JSBSim root
(``ROOT/aircraft/NAME/NAME.xml``) is flown from that root; any other folder is flown with the
wheel's ``engine/`` and ``systems/`` (so that a user's aircraft may use the shipped engines).
Nothing is written into the user's folder.

The reference numbers come from the aircraft's own XML: span ``metrics/wingspan``, chord
``metrics/chord``, both with their units. The reference airspeed is the one that carries the
empty weight plus payload point masses at C_L = 0.5 at sea level, an ASSUMPTION (a middling cruise
lift coefficient: light aircraft cruise at C_L 0.3-0.5, gliders at 0.6-1.0), used only as the
default of ``--airspeed``.

The wheel's data folder is found without importing ``jsbsim`` (only `plasma_fcs.fdm` imports it):
``importlib.util.find_spec`` names the installed package's folder.
"""

from __future__ import annotations

import importlib.util
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "JSBSimVehicle",
    "resolve",
    "shipped_names",
    "shipped_root",
    "REFERENCE_LIFT_COEFFICIENT",
]

#: Lift coefficient of the default airspeed (ASSUMPTION, see the module docstring).
REFERENCE_LIFT_COEFFICIENT = 0.5
#: Sea-level density of the default airspeed, kg/m^3 (ISA).
_RHO0_KG_M3 = 1.225
_G_M_S2 = 9.80665
#: Length units JSBSim's <metrics> may carry, in metres.
_LENGTH_M = {"FT": 0.3048, "M": 1.0, "IN": 0.0254}
_AREA_M2 = {"FT2": 0.3048**2, "M2": 1.0}
_WEIGHT_N = {"LBS": 4.4482216152605, "KG": _G_M_S2, "N": 1.0}
#: How far a folder's XML is read, bytes: a JSBSim aircraft is a few hundred kB; a larger file is
#: refused before it is parsed (an XML bomb or a data file given by mistake).
MAX_XML_BYTES = 20_000_000


@dataclass(frozen=True)
class JSBSimVehicle(Vehicle):
    """A JSBSim aircraft flown free: the `Vehicle` with where its files are.

    Attributes
    ----------
    aircraft_dir : Path
        The folder holding ``<model>.xml``.
    engines : int
        Number of ``<engine>`` elements in its ``<propulsion>`` (0: a glider).
    shipped : bool
        Whether it is one of the wheel's aircraft (else a user's folder).
    plasma_lag_s : float or None
        A retrofit's plasma lag, s, from its ``--plasma`` file (`plasma_fcs.vehicles.retrofit`);
        None: the default of every vehicle,
        `plasma_fcs.vehicles.vehicle.LAG_CONVECTIVE_TIMES` c / U.
    """

    aircraft_dir: Path | None = None
    engines: int = 0
    shipped: bool = False
    plasma_lag_s: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.aircraft_dir is None:
            raise InputError("aircraft_dir must name the folder holding the aircraft's XML")
        object.__setattr__(self, "aircraft_dir", Path(self.aircraft_dir))
        if not isinstance(self.engines, int) or self.engines < 0:
            raise InputError(f"engines must be a whole number >= 0, got {self.engines!r}")

    def default_plasma_lag_s(self, airspeed_m_s: float | None = None) -> float:
        """The plasma lag, s: the ``--plasma`` file's where it gives one (at every airspeed),
        else `Vehicle.default_plasma_lag_s`."""
        if self.plasma_lag_s is not None:
            return float(self.plasma_lag_s)
        return super().default_plasma_lag_s(airspeed_m_s)

    @property
    def flies_uav_inner_loops(self) -> bool:
        """False: the UAV's inner-loop gains are not this aircraft's (a retrofit carries the
        file, `plasma_fcs.vehicles.retrofit`, but its elevator and engine are not the UAV's)."""
        return False

    @property
    def in_root(self) -> bool:
        """Whether the folder sits in its root as ``root/aircraft/<model>`` (load_model finds
        it); else the door loads it with explicit paths."""
        return self.root is not None and self.aircraft_dir == self.root / "aircraft" / self.model

    def to_dict(self) -> dict:
        out = super().to_dict()
        out.update(
            aircraft_dir=str(self.aircraft_dir),
            engines=self.engines,
            shipped=self.shipped,
            plasma_lag_s=self.plasma_lag_s,
        )
        return out


def shipped_root() -> Path:
    """The JSBSim root folder inside the installed ``jsbsim`` wheel (``aircraft/``, ``engine/``,
    ``systems/``), found without importing it.

    Raises
    ------
    JSBSimError
        If the ``jsbsim`` package is not installed.
    """
    spec = importlib.util.find_spec("jsbsim")
    if spec is None or not spec.submodule_search_locations:
        raise JSBSimError("the jsbsim package is not installed: no shipped aircraft")
    return Path(list(spec.submodule_search_locations)[0])


def shipped_names() -> tuple[str, ...]:
    """The names of the aircraft the wheel ships (folders ``aircraft/NAME/NAME.xml``)."""
    base = shipped_root() / "aircraft"
    return tuple(sorted(p.name for p in base.iterdir() if (p / f"{p.name}.xml").is_file()))


def _number(element, unit_table: dict, default_unit: str) -> float | None:
    if element is None or element.text is None:
        return None
    unit = (element.get("unit") or default_unit).upper()
    if unit not in unit_table:
        return None
    try:
        value = float(element.text.strip()) * unit_table[unit]
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _read(xml_file: Path, label: str) -> ET.Element:
    size = xml_file.stat().st_size
    if size > MAX_XML_BYTES:
        raise InputError(
            f"aircraft: {label}'s {xml_file.name} is {size} bytes, more than the "
            f"{MAX_XML_BYTES} a JSBSim aircraft file may have"
        )
    try:
        root = ET.parse(xml_file).getroot()
    except ET.ParseError as exc:
        raise InputError(f"aircraft: {label}'s {xml_file.name} is not valid XML ({exc})") from None
    if root.tag.lower() != "fdm_config":  # JSBSim's older models write <FDM_CONFIG>
        raise InputError(
            f"aircraft: {label}'s {xml_file.name} is not a JSBSim aircraft (its root element is "
            f"<{root.tag}>, not <fdm_config>)"
        )
    return root


def _vehicle(model: str, folder: Path, root: Path, shipped: bool) -> JSBSimVehicle:
    label = model if shipped else f"the folder {str(folder)!r}"
    tree = _read(folder / f"{model}.xml", label)
    metrics = tree.find("metrics")
    span = _number(None if metrics is None else metrics.find("wingspan"), _LENGTH_M, "FT")
    chord = _number(None if metrics is None else metrics.find("chord"), _LENGTH_M, "FT")
    area = _number(None if metrics is None else metrics.find("wingarea"), _AREA_M2, "FT2")
    for name, value in (("wingspan", span), ("chord", chord), ("wingarea", area)):
        if value is None or value <= 0:
            raise InputError(
                f"aircraft: {label} has no positive <metrics><{name}> in a unit JSBSim knows; "
                "its reference numbers come from there"
            )
    mass = tree.find("mass_balance")
    weight = _number(None if mass is None else mass.find("emptywt"), _WEIGHT_N, "LBS") or 0.0
    if mass is not None:
        for point in mass.findall("pointmass"):
            weight += _number(point.find("weight"), _WEIGHT_N, "LBS") or 0.0
    if weight <= 0:
        raise InputError(f"aircraft: {label} has no positive <mass_balance><emptywt>")
    airspeed = math.sqrt(2 * weight / (_RHO0_KG_M3 * area * REFERENCE_LIFT_COEFFICIENT))
    propulsion = tree.find("propulsion")
    engines = 0 if propulsion is None else len(propulsion.findall("engine"))
    description = (tree.get("name") or model).strip()
    try:
        return _record(model, folder, root, shipped, span, chord, airspeed, engines, description)
    except InputError as exc:  # a number beyond what a Vehicle takes: say whose and where from
        raise InputError(
            f"aircraft: {label}'s <metrics> give a vehicle out of range: {exc}"
        ) from None


def _record(model, folder, root, shipped, span, chord, airspeed, engines, description):
    return JSBSimVehicle(
        name=model,
        model=model,
        # no file: the door sets the initial condition from the trim's airspeed and altitude
        initial_condition=f"{model}/none",
        kind="free_flight",
        reference_airspeed_m_s=min(airspeed, 999.0),
        span_m=span,
        chord_m=chord,
        plasma=False,
        sensors=False,
        tail=True,
        root=root,
        description=f"JSBSim aircraft {description}"
        + (" (shipped with jsbsim)" if shipped else f" from {folder}"),
        aircraft_dir=folder,
        engines=engines,
        shipped=shipped,
    )


def resolve(spec: str) -> JSBSimVehicle:
    """The JSBSim aircraft ``spec`` names: a folder holding ``<folder name>.xml``, or the name of
    one of the wheel's aircraft.

    Raises
    ------
    InputError
        For a folder without its XML, a file that is not a JSBSim aircraft, or an unknown name;
        one line saying which (and, for a name, where the shipped names are listed).

    Examples
    --------
    >>> c172 = resolve("c172x")
    >>> c172.engines, round(c172.span_m, 2), c172.shipped
    (1, 10.97, True)
    """
    if not isinstance(spec, str) or not spec.strip():
        raise InputError(f"aircraft must be a name or a folder, got {spec!r}")
    path = Path(spec).expanduser()
    looks_like_path = "/" in spec or spec.startswith(".") or path.is_dir()
    if looks_like_path:
        if not path.is_dir():
            raise InputError(f"aircraft: no folder {spec!r}")
        folder = path.resolve()
        model = folder.name
        if not (folder / f"{model}.xml").is_file():
            raise InputError(
                f"aircraft: the folder {spec!r} holds no {model}.xml (a JSBSim aircraft folder "
                "holds an XML file of its own name)"
            )
        parent = folder.parent
        root = parent.parent if parent.name == "aircraft" else shipped_root()
        return _vehicle(model, folder, root, shipped=False)
    names = shipped_names()
    if spec not in names:
        close = [n for n in names if n.lower() == spec.lower()]
        hint = f" (did you mean {close[0]}?)" if close else ""
        raise InputError(
            f"aircraft must be a built-in name, a folder holding a JSBSim aircraft, or one of "
            f"the {len(names)} aircraft the jsbsim package ships ({', '.join(names[:8])}, ...; "
            f"docs/jsbsim-aircraft.md); got {spec!r}{hint}"
        )
    root = shipped_root()
    return _vehicle(spec, root / "aircraft" / spec, root, shipped=True)
