"""An airframe description: a TOML file that becomes a consistent JSBSim aircraft.

The description is a frozen tree of dataclasses (`Airframe` with its `Wing`, `Section`, `Mass`,
`PlasmaActuator` and, for free flight, `FreeFlight`), read and checked by `load_airframe` before
anything is written: every refusal is one line naming the file, the line, the table and the key
(`plasma_fcs.vehicles.airframe_toml`). Every quantity's key carries its unit (``_m``, ``_m2``,
``_kg``, ``_kg_m2``, ``_deg``, ``_s``, ``_N_per_m``, ``_W_per_m``...), so that a geometrically
scaled copy is written by scaling each number by its unit (`scaled_table`). The keys are listed,
each explained, in ``docs/airframes.md``; the built-in aircraft are descriptions in
``airframes/``.

Axes: x aft from the wing's leading edge, y right, z up, metres (JSBSim's structural frame).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.actuator import ACTUATOR_KEYS, PlasmaActuator
from plasma_fcs.vehicles.airframe_section import read_section
from plasma_fcs.vehicles.airframe_toml import (
    SCALING_EXPONENTS,
    TomlSource,
    check_table,
    number,
    read_toml,
)
from plasma_fcs.vehicles.airframe_wing import SWEEP_RANGE_DEG, TAPER_RANGE, Section, Wing

__all__ = [
    "Airframe",
    "Component",
    "FreeFlight",
    "load_airframe",
    "Mass",
    "READINGS",
    "scaled_table",
    "Section",
    "SOURCES",
    "Wing",
]

#: How a section's data are read onto the wing: converted to its own aspect ratio by Helmbold's
#: slope or by lifting line, or used "as measured" (the paper's reading on the rig).
READINGS = ("as_measured", "helmbold", "lifting_line")
#: Where a section's plasma-off and plasma-on data come from: a section-data file, or the paper's
#: tunnel model reconstructed from its stated facts (`plasma_fcs.vehicles.paper_tunnel`, resting
#: on the 2-D data of ``file``).
SOURCES = ("file", "paper_tunnel")
TOP_KEYS = (
    "name",
    "kind",
    "description",
    "created",
    "systems_of",
    "reference_airspeed_m_s",
    "wing",
    "plasma",
    "mass",
    "free_flight",
)
WING_KEYS = (
    "span_m",
    "chord_m",
    "taper_ratio",
    "sweep_deg",
    "dihedral_deg",
    "incidence_deg",
    "strips_per_semi_span",
    "section",
)
SECTION_KEYS = ("source", "file", "reading", "stall_deg", "oswald_e", "oswald_source")
MASS_KEYS = ("mass_kg", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "ixz_kg_m2", "x_m", "z_m", "note")
MASS_KEYS += ("components",)
COMPONENT_KEYS = ("name", "mass_kg", "x_m", "z_m", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "tail")
FREE_FLIGHT_KEYS = (
    "derivatives_file",
    "derivatives",
    "parasite_cd",
    "htail",
    "vtail",
    "propulsion",
    "elevator_max_deg",
    "rudder_max_deg",
    "tail",
    "initial_altitude_m",
)
#: Where the derivatives of a description without a ``derivatives_file`` come from: "auto"
#: the build extra's codes when installed (AVL with AeroSandbox's cross-check, or AeroSandbox
#: alone for the lateral-directional ones), else the textbook estimates; "estimates" always
#: the estimates; "avl" and "aerosandbox" refused without their code.
DERIVATIVE_METHODS = ("auto", "estimates", "aerosandbox", "avl")
HTAIL_KEYS = ("x_le_m", "span_m", "chord_m", "hinge_xc")
VTAIL_KEYS = ("x_le_root_m", "chord_root_m", "x_le_tip_m", "chord_tip_m", "height_m", "hinge_xc")
PROPULSION_KEYS = ("static_thrust_N", "pitch_speed_m_s", "x_m")
#: Largest length of any key, m, and largest mass, kg: a typo of a unit (mm for m) stays out.
MAX_LENGTH_M = 100.0
MAX_MASS_KG = 1.0e5


@dataclass(frozen=True)
class Component:
    """One mass item: mass, kg, centroid x and z, m, its own inertia about its centroid, kg m^2,
    and whether it belongs to the tail (removed with it)."""

    name: str
    mass_kg: float
    x_m: float
    z_m: float = 0.0
    ixx_kg_m2: float = 0.0
    iyy_kg_m2: float = 0.0
    izz_kg_m2: float = 0.0
    tail: bool = False


@dataclass(frozen=True)
class Mass:
    """The mass: components with positions (inertia computed), or totals with inertia given.

    Parameters
    ----------
    mass_kg : float
        Total mass, kg.
    x_m, z_m : float
        CG, m.
    ixx_kg_m2, iyy_kg_m2, izz_kg_m2, ixz_kg_m2 : float
        Inertia about the CG, kg m^2.
    components : tuple of Component
        The items it was computed from (empty when given as totals).
    note : str
        A comment written beside the mass balance.
    """

    mass_kg: float
    x_m: float
    z_m: float
    ixx_kg_m2: float
    iyy_kg_m2: float
    izz_kg_m2: float
    ixz_kg_m2: float = 0.0
    components: tuple[Component, ...] = ()
    note: str = ""

    @classmethod
    def of_components(cls, parts: tuple[Component, ...], note: str = "") -> Mass:
        """Total, CG and inertia about the CG by the parallel-axis theorem (every item on the
        plane of symmetry, so Ixy = Iyz = 0)."""
        mass = sum(p.mass_kg for p in parts)
        x_cg = sum(p.mass_kg * p.x_m for p in parts) / mass
        z_cg = sum(p.mass_kg * p.z_m for p in parts) / mass
        return cls(
            mass_kg=mass,
            x_m=x_cg,
            z_m=z_cg,
            ixx_kg_m2=sum(p.ixx_kg_m2 + p.mass_kg * (p.z_m - z_cg) ** 2 for p in parts),
            iyy_kg_m2=sum(
                p.iyy_kg_m2 + p.mass_kg * ((p.x_m - x_cg) ** 2 + (p.z_m - z_cg) ** 2) for p in parts
            ),
            izz_kg_m2=sum(p.izz_kg_m2 + p.mass_kg * (p.x_m - x_cg) ** 2 for p in parts),
            ixz_kg_m2=sum(p.mass_kg * (p.x_m - x_cg) * (p.z_m - z_cg) for p in parts),
            components=tuple(parts),
            note=note,
        )

    def tensor(self) -> np.ndarray:
        """The inertia tensor about the CG, kg m^2 (JSBSim's sign convention for Ixz)."""
        return np.array(
            [
                [self.ixx_kg_m2, 0.0, -self.ixz_kg_m2],
                [0.0, self.iyy_kg_m2, 0.0],
                [-self.ixz_kg_m2, 0.0, self.izz_kg_m2],
            ]
        )


@dataclass(frozen=True)
class FreeFlight:
    """What a free-flying airframe has besides its wing (lengths m, angles deg, thrust N)."""

    derivatives_file: Path | None
    htail: Mapping
    vtail: Mapping
    static_thrust_N: float
    pitch_speed_m_s: float
    motor_x_m: float
    parasite_cd: float
    elevator_max_deg: float = 20.0
    rudder_max_deg: float = 25.0
    tail: bool = True
    initial_altitude_m: float = 100.0
    derivatives: str = "auto"


@dataclass(frozen=True)
class Airframe:
    """An airframe description, checked (`load_airframe` reads one).

    Parameters
    ----------
    name : str
        The aircraft's name: its folder and file stem.
    kind : {"rig", "free_flight"}
        On the roll rig or in free flight.
    reference_airspeed_m_s : float
        The airspeed its data and runs refer to, m/s.
    wing : Wing
    mass : Mass
    plasma : PlasmaActuator
    free_flight : FreeFlight or None
        For ``kind = "free_flight"``.
    description : str
        One line for people, written into the XML.
    created : str
        The XML's creation date.
    systems_of : str
        The built-in aircraft whose hand-written systems it shares in the package's own root
        (``""``: its own; a root built elsewhere always holds its own copies).
    path : Path or None
        The file it was read from (relative files are found beside it).
    """

    name: str
    kind: str
    reference_airspeed_m_s: float
    wing: Wing
    mass: Mass
    plasma: PlasmaActuator
    free_flight: FreeFlight | None = None
    description: str = ""
    created: str = "2026-12-17"
    systems_of: str = ""
    path: Path | None = field(default=None, compare=False)


def _text(source: TomlSource, table_name: str, table: Mapping, key: str, default=None) -> str:
    value = table.get(key, default)
    if not isinstance(value, str):
        raise source.refuse(table_name, key, f"must be a string, got {value!r}")
    return value


def _choice(source, table_name, table, key, choices, default=None) -> str:
    value = table.get(key, default)
    if value not in choices:
        raise source.refuse(table_name, key, f"must be one of {', '.join(choices)}, got {value!r}")
    return value


def _file(source: TomlSource, table_name: str, table: Mapping, key: str) -> Path:
    rel = _text(source, table_name, table, key)
    path = (source.path.parent / rel).resolve()
    if not path.is_file():
        raise source.refuse(table_name, key, f"no such file {rel!r} (beside {source.path})")
    return path


def _length(source, name, table, key, default=None, low_open=True, index=0) -> float:
    return number(
        source, name, table, key, 0.0, MAX_LENGTH_M, default=default, low_open=low_open, index=index
    )


def _section(source: TomlSource, table: Mapping) -> Section:
    name = "wing.section"
    check_table(source, name, table, SECTION_KEYS, required=("file", "reading"))
    stall = table.get("stall_deg")
    kind = _choice(source, name, table, "source", SOURCES, default="file")
    path = _file(source, name, table, "file")
    stall_deg = None if stall is None else number(source, name, table, "stall_deg", -90, 90)
    if kind == "file":  # the data checked now, before anything is built
        read_section(path, source.where(name, "file"), stall_deg, source.where(name, "stall_deg"))
    return Section(
        source=kind,
        file=path,
        reading=_choice(source, name, table, "reading", READINGS),
        stall_deg=stall_deg,
        oswald_e=(
            None
            if "oswald_e" not in table
            else number(source, name, table, "oswald_e", 0.3, 1.0, low_open=True)
        ),
        oswald_source=_text(source, name, table, "oswald_source", ""),
    )


def _wing(source: TomlSource, table: Mapping) -> Wing:
    check_table(source, "wing", table, WING_KEYS, required=("span_m", "chord_m", "section"))
    strips = table.get("strips_per_semi_span", 12)
    if isinstance(strips, bool) or not isinstance(strips, int) or not 2 <= strips <= 100:
        raise source.refuse("wing", "strips_per_semi_span", f"must be 2..100, got {strips!r}")
    return Wing(
        span_m=_length(source, "wing", table, "span_m"),
        chord_m=_length(source, "wing", table, "chord_m"),
        dihedral_deg=number(source, "wing", table, "dihedral_deg", -15, 15, default=0.0),
        incidence_deg=number(source, "wing", table, "incidence_deg", -10, 10, default=0.0),
        strips_per_semi_span=strips,
        section=_section(source, table["section"]),
        taper_ratio=number(source, "wing", table, "taper_ratio", *TAPER_RANGE, default=1.0),
        sweep_deg=number(source, "wing", table, "sweep_deg", *SWEEP_RANGE_DEG, default=0.0),
    )


def _mass(source: TomlSource, table: Mapping) -> Mass:
    check_table(source, "mass", table, MASS_KEYS)
    note = _text(source, "mass", table, "note", "")
    if "components" in table:
        extra = [k for k in table if k not in ("components", "note")]
        if extra:
            raise source.refuse("mass", extra[0], "give components or totals, not both")
        raw = table["components"]
        if not isinstance(raw, list) or not raw:
            raise source.refuse("mass", "components", "must be a non-empty list of tables")
        parts = []
        for i, item in enumerate(raw):
            where = "mass.components"
            check_table(source, where, item, COMPONENT_KEYS, ("name", "mass_kg", "x_m"), i)
            parts.append(
                Component(
                    name=_text(source, where, item, "name"),
                    mass_kg=number(
                        source, where, item, "mass_kg", 0, MAX_MASS_KG, low_open=True, index=i
                    ),
                    x_m=number(source, where, item, "x_m", -MAX_LENGTH_M, MAX_LENGTH_M, index=i),
                    z_m=number(
                        source,
                        where,
                        item,
                        "z_m",
                        -MAX_LENGTH_M,
                        MAX_LENGTH_M,
                        default=0.0,
                        index=i,
                    ),
                    **{
                        k: number(source, where, item, k, 0, 1e9, default=0.0, index=i)
                        for k in ("ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2")
                    },
                    tail=bool(item.get("tail", False)),
                )
            )
        mass = Mass.of_components(tuple(parts), note)
    else:
        check_table(
            source, "mass", table, MASS_KEYS, ("mass_kg", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2")
        )
        mass = Mass(
            mass_kg=number(source, "mass", table, "mass_kg", 0, MAX_MASS_KG, low_open=True),
            x_m=number(source, "mass", table, "x_m", -MAX_LENGTH_M, MAX_LENGTH_M, default=0.0),
            z_m=number(source, "mass", table, "z_m", -MAX_LENGTH_M, MAX_LENGTH_M, default=0.0),
            **{
                k: number(source, "mass", table, k, 0, 1e9, low_open=True)
                for k in ("ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2")
            },
            ixz_kg_m2=number(source, "mass", table, "ixz_kg_m2", -1e9, 1e9, default=0.0),
            note=note,
        )
    eigen = np.linalg.eigvalsh(mass.tensor())
    ixx, iyy, izz = mass.ixx_kg_m2, mass.iyy_kg_m2, mass.izz_kg_m2
    triangle = ixx + iyy >= izz * (1 - 1e-9) and iyy + izz >= ixx * (1 - 1e-9)
    triangle = triangle and ixx + izz >= iyy * (1 - 1e-9)
    if eigen.min() <= 0 or not triangle:
        raise source.refuse(
            "mass",
            None,
            f"the inertia tensor is not that of a body (principal moments {eigen.round(6).tolist()} "
            "kg m^2: each must be positive and none larger than the sum of the others)",
        )
    return mass


def _free_flight(source: TomlSource, table: Mapping) -> FreeFlight:
    name = "free_flight"
    check_table(source, name, table, FREE_FLIGHT_KEYS, ("htail", "vtail", "propulsion"))
    tails = {}
    for key, keys in (("htail", HTAIL_KEYS), ("vtail", VTAIL_KEYS)):
        sub = f"{name}.{key}"
        check_table(source, sub, table[key], keys, keys)
        tails[key] = {
            k: (
                number(source, sub, table[key], k, 0.0, 1.0, low_open=True)
                if k == "hinge_xc"
                else number(source, sub, table[key], k, -MAX_LENGTH_M, MAX_LENGTH_M)
                if k.startswith("x_")
                else _length(source, sub, table[key], k)
            )
            for k in keys
        }
    if "derivatives_file" in table and table.get("derivatives", "auto") != "auto":
        raise source.refuse(
            name, "derivatives", "give a derivatives_file or a derivatives method, not both"
        )
    prop = table["propulsion"]
    sub = f"{name}.propulsion"
    check_table(source, sub, prop, PROPULSION_KEYS, PROPULSION_KEYS)
    return FreeFlight(
        derivatives_file=(
            _file(source, name, table, "derivatives_file")
            if "derivatives_file" in table
            else None  # the textbook estimates (plasma_fcs.vehicles.airframe_estimates)
        ),
        htail=tails["htail"],
        vtail=tails["vtail"],
        static_thrust_N=number(source, sub, prop, "static_thrust_N", 0, 1e7, low_open=True),
        pitch_speed_m_s=number(source, sub, prop, "pitch_speed_m_s", 0, 1000, low_open=True),
        motor_x_m=number(source, sub, prop, "x_m", -MAX_LENGTH_M, MAX_LENGTH_M),
        parasite_cd=number(source, name, table, "parasite_cd", 0, 1, default=0.0),
        elevator_max_deg=number(
            source, name, table, "elevator_max_deg", 0, 60, default=20, low_open=True
        ),
        rudder_max_deg=number(
            source, name, table, "rudder_max_deg", 0, 60, default=25, low_open=True
        ),
        tail=bool(table.get("tail", True)),
        initial_altitude_m=number(source, name, table, "initial_altitude_m", 0, 2e4, default=100),
        derivatives=_choice(source, name, table, "derivatives", DERIVATIVE_METHODS, default="auto"),
    )


def _name(source: TomlSource, data: Mapping) -> str:
    name = data.get("name")
    ok = isinstance(name, str) and name and len(name) <= 64
    if not ok or not all(c.isalnum() or c in "_-" for c in name) or name[0] in "-_":
        raise source.refuse("", "name", f"must be 1..64 letters, digits, '_' or '-', got {name!r}")
    return name


def airframe_of(source: TomlSource) -> Airframe:
    """The checked `Airframe` of a parsed description (`load_airframe` reads the file)."""
    data = source.data
    check_table(source, "", data, TOP_KEYS, ("name", "kind", "wing", "mass", "plasma"))
    kind = _choice(source, "", data, "kind", ("rig", "free_flight"))
    if (kind == "free_flight") != ("free_flight" in data):
        raise source.refuse(
            "", "kind", "a free_flight airframe needs a [free_flight] table, and only it"
        )
    wing = _wing(source, data["wing"])
    table = data["plasma"]
    check_table(source, "plasma", table, ACTUATOR_KEYS)  # the lines, and the unit suffixes
    plasma_where = source.where("plasma", "banks" if "banks" in table else None)
    try:
        plasma = PlasmaActuator.from_table(table, plasma_where)
        plasma.check_within(wing.span_m / 2, plasma_where)
    except InputError as error:
        raise InputError(str(error)) from None
    return Airframe(
        name=_name(source, data),
        kind=kind,
        reference_airspeed_m_s=number(
            source, "", data, "reference_airspeed_m_s", 0, 1000, default=15.0, low_open=True
        ),
        wing=wing,
        mass=_mass(source, data["mass"]),
        plasma=plasma,
        free_flight=_free_flight(source, data["free_flight"]) if kind == "free_flight" else None,
        description=_text(source, "", data, "description", ""),
        created=_text(source, "", data, "created", "2026-12-17"),
        systems_of=_text(source, "", data, "systems_of", ""),
        path=source.path,
    )


def load_airframe(path: str | Path) -> Airframe:
    """Read and check an airframe description (TOML).

    Raises
    ------
    InputError
        One line naming the file, the line, the table and the key, for every mistake the
        description can hold (unknown keys with the nearest valid one, a missing unit suffix,
        values out of range, banks outside the span or overlapping, an inertia tensor that is
        not positive definite, a section file that is not increasing or too short, a stall
        outside the data).

    Examples
    --------
    >>> from plasma_fcs.vehicles.root import jsbsim_root
    >>> wing = load_airframe(jsbsim_root() / "airframes" / "plasma_wing.toml")
    >>> wing.wing.area_m2, wing.mass.ixx_kg_m2
    (0.8999999999999999, 4.05)
    """
    return airframe_of(read_toml(path))


def _scale(value, key: str, factor: float):
    if isinstance(value, Mapping):
        return {k: _scale(v, k, factor) for k, v in value.items()}
    if isinstance(value, list):
        return [_scale(v, key, factor) for v in value]
    if isinstance(value, bool) or not isinstance(value, int | float):
        return value
    suffixes = [s for s in SCALING_EXPONENTS if key.endswith(s)]
    if not suffixes:
        return value
    return value * factor ** SCALING_EXPONENTS[max(suffixes, key=len)]


def scaled_table(data: Mapping, factor: float) -> dict:
    """A geometrically scaled copy of a parsed description: every quantity times the length
    ratio ``factor`` to the power its unit has (`SCALING_EXPONENTS`); dimensionless keys and
    text as they are.

    Examples
    --------
    >>> scaled_table({"wing": {"span_m": 3.0, "dihedral_deg": 4.0}, "mass": {"mass_kg": 1.0}}, 2.0)
    {'wing': {'span_m': 6.0, 'dihedral_deg': 4.0}, 'mass': {'mass_kg': 8.0}}
    """
    if not (isinstance(factor, int | float) and math.isfinite(factor) and factor > 0):
        raise InputError(f"factor must be a positive number, got {factor!r}")
    return _scale(copy.deepcopy(dict(data)), "", float(factor))
