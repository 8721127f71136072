"""Plasma retrofitted onto any JSBSim aircraft: a copy of it, with the plasma UAV's properties.

`retrofit` takes a `plasma_fcs.vehicles.jsbsim_vehicle.JSBSimVehicle` (a name the jsbsim wheel
ships, or a user's folder) and a ``--plasma`` file (`plasma_fcs.vehicles.retrofit_plasma`) and
writes, into a cache folder named by the hash of everything it depends on (the aircraft's
files, the plasma file, the package's version and this generator's source, as the airframe
build cache does, `plasma_fcs.vehicles.airframe_build`), a JSBSim root holding:

* ``aircraft/<model>/``: a COPY of the aircraft's XML files (its folder's ``*.xml``, subfolders
  included; other files, a FlightGear model's meshes and textures, are not copied: JSBSim reads
  none). The copy of ``<model>.xml`` gains, as text inserted and nothing else changed:
  a header comment with the method and every assumption; the rig's laws and plasma actuator and
  the UAV's autopilot as ``<system>`` includes; the C_mu scaling and the nominal roll
  coefficient at the top of its ``<aerodynamics>``; the plasma rolling moment in its ``ROLL``
  axis (`plasma_fcs.vehicles.retrofit_model` says how it is computed). Its ``<output>``
  elements are removed (c172x's would write a CSV and open sockets at every initialisation), and
  so are its ``<input port=...>`` sockets (the 737's: binding them failed, error 98, and the run).
* ``aircraft/<model>/plasma_fcs/``: the hand-written systems (copied from the package's own
  root: the rig's ``bang_bang_law``, ``compensated_law``, ``plasma_actuator``; the UAV's
  ``uav_autopilot``) and the generated ``retrofit_controls`` (the trim angle of attack the law
  reads, the airspeed in m/s), and ``plasma_fcs_level.xml``, the initial condition with the
  engines running.
* ``engine/`` and ``systems/``: copies of the root's the aircraft is flown from.

The user's files are only read. The result is a free-flight `JSBSimVehicle` with ``plasma=True``
whose root is the cache folder: `plasma_fcs.fdm.free_flight.FreeFlight` flies it as it flies the
UAV, and `plasma_fcs.fdm.aircraft.Aircraft` trims and linearises it as it does the original.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.outputs import os_error
from plasma_fcs.vehicles.airframe_build import cache_dir
from plasma_fcs.vehicles.airframe_xml import law_and_actuator_systems_xml
from plasma_fcs.vehicles.dbd import PAPER_POWER_W_PER_M, side_power_W
from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle
from plasma_fcs.vehicles.retrofit_lines import SOURCES_FILE, write_sources
from plasma_fcs.vehicles.retrofit_model import PlasmaModel, plasma_model
from plasma_fcs.vehicles.retrofit_plasma import PlasmaFile, load_plasma
from plasma_fcs.vehicles.retrofit_xml import (
    aerodynamics_xml,
    controls_xml,
    header_comment,
    initial_condition_xml,
    roll_function_xml,
)
from plasma_fcs.vehicles.root import jsbsim_root
from plasma_fcs.version import VERSION

__all__ = ["HAND_WRITTEN", "MAX_COPY_BYTES", "Retrofit", "retrofit", "retrofit_files"]

#: The package's hand-written systems a retrofit copies into ``aircraft/<model>/plasma_fcs/``.
HAND_WRITTEN = (
    "plasma_wing/Systems/bang_bang_law.xml",
    "plasma_wing/Systems/compensated_law.xml",
    "plasma_wing/Systems/plasma_actuator.xml",
    "plasma_uav/Systems/uav_autopilot.xml",
)
#: Folder of the retrofit's own files inside the copied aircraft's.
OWN = "plasma_fcs"
#: The initial condition's file stem.
IC_STEM = "plasma_fcs_level"
#: Most bytes of XML a retrofit copies (a JSBSim aircraft is well under 1 MB).
MAX_COPY_BYTES = 50_000_000
_COMMENT = re.compile(r"<!--.*?-->", re.S)
#: A top-level <output> element: it has attributes (name, type); a flight-control
#: component's <output> never has.
_OUTPUT = re.compile(r"[ \t]*<output\s[^>]*?(/>|>.*?</output\s*>)[ \t]*\n?", re.S)
#: A top-level <input> element: a socket JSBSim listens on (the 737's telnet port 5137 and its
#: QTJSBSIM port 5139), named by its port attribute; a component's <input> has no attribute.
_INPUT = re.compile(r"[ \t]*<input\s[^>]*?\bport\s*=[^>]*?(/>|>.*?</input\s*>)[ \t]*\n?", re.S)


@dataclasses.dataclass(frozen=True)
class Retrofit:
    """A retrofit: the flying vehicle and what it was made of.

    Attributes
    ----------
    vehicle : JSBSimVehicle
        The copy with plasma, a free-flight vehicle (``plasma=True``, root the cache folder).
    original : JSBSimVehicle
        The aircraft it was copied from.
    plasma : PlasmaFile
        The plasma description.
    model : PlasmaModel
        The moment's numbers (lift slope, nominal coefficient, C_mu reference).
    """

    vehicle: JSBSimVehicle
    original: JSBSimVehicle
    plasma: PlasmaFile
    model: PlasmaModel


def _outside_comments(text: str, pattern: str) -> list[re.Match]:
    spans = [m.span() for m in _COMMENT.finditer(text)]
    return [m for m in re.finditer(pattern, text) if not any(a <= m.start() < b for a, b in spans)]


def _aircraft_files(vehicle: JSBSimVehicle) -> list[Path]:
    folder = vehicle.aircraft_dir
    files = sorted(p for p in folder.rglob("*") if p.is_file() and p.suffix.lower() == ".xml")
    total = sum(p.stat().st_size for p in files)
    if total > MAX_COPY_BYTES:
        raise InputError(
            f"aircraft: {folder} holds {total} bytes of XML, more than the {MAX_COPY_BYTES} a "
            "retrofit copies"
        )
    return files


def _edited_model(text: str, vehicle: JSBSimVehicle, model: PlasmaModel, where: str) -> str:
    """The aircraft's XML with the plasma system inserted (see the module docstring)."""
    label = vehicle.name if vehicle.shipped else f"the folder {str(vehicle.aircraft_dir)!r}"
    opening = _outside_comments(text, r"<aerodynamics\b[^>]*>")
    closing = _outside_comments(text, r"</aerodynamics\s*>")
    if len(opening) != 1 or len(closing) != 1 or "file=" in opening[0].group(0):
        raise InputError(
            f"plasma: {label}'s {vehicle.model}.xml has no single inline <aerodynamics> element "
            "(aerodynamics in a file of their own are not retrofitted)"
        )
    parts = []
    roll = [
        m
        for m in _outside_comments(text, r"<axis\b[^>]*>")
        if re.search(r"""name\s*=\s*["']ROLL["']""", m.group(0), re.I)
        and opening[0].end() <= m.start() < closing[0].start()
    ]
    head, body_start = opening[0].start(), opening[0].end()
    parts.append(text[:head])
    parts.append(
        f"<!-- plasma-fcs retrofit: the plasma systems ({where}) -->\n"
        + law_and_actuator_systems_xml(f"{OWN}/").replace("  <system", "    <system")
        + f'\n    <system file="{OWN}/uav_autopilot"/>\n    <system file="{OWN}/retrofit_controls"/>\n\n    '
    )
    parts.append(text[head:body_start])
    parts.append("\n" + aerodynamics_xml(model) + "\n")
    if roll:
        axis_close = _outside_comments(text[roll[0].end() :], r"</axis\s*>")[0]
        insert_at = roll[0].end() + axis_close.start()
        # at the start of the closing tag's line, when only blanks precede it there
        line_start = text.rfind("\n", 0, insert_at) + 1
        if not text[line_start:insert_at].strip():
            insert_at = line_start
        parts.append(text[body_start:insert_at])
        parts.append(roll_function_xml(model, "            ") + "\n")
        parts.append(text[insert_at:])
    else:
        parts.append(text[body_start : closing[0].start()])
        parts.append(
            '    <axis name="ROLL">\n' + roll_function_xml(model, "      ") + "\n    </axis>\n"
        )
        parts.append(text[closing[0].start() :])
    edited = "".join(parts)
    # the model's own outputs (files, sockets) and input sockets go: outputs are the door's,
    # and a socket listening is a side effect no run may have (the 737's failed to bind,
    # EADDRINUSE, and JSBSim's error failed the run)
    spans = [m.span() for m in _COMMENT.finditer(edited)]
    kept, last = [], 0
    found = sorted([*_OUTPUT.finditer(edited), *_INPUT.finditer(edited)], key=lambda m: m.start())
    for m in found:
        if m.start() < last or any(a <= m.start() < b for a, b in spans):
            continue  # inside one removed already, or commented out
        kept.append(edited[last : m.start()])
        last = m.end()
    kept.append(edited[last:])
    edited = "".join(kept)
    declaration = re.match(r"\s*<\?xml[^>]*\?>\s*\n?", edited)
    cut = declaration.end() if declaration else 0
    return edited[:cut] + header_comment(vehicle, model, where) + "\n" + edited[cut:]


def retrofit_files(
    vehicle: JSBSimVehicle, plasma: PlasmaFile
) -> tuple[dict[str, bytes], PlasmaModel]:
    """Every file of the retrofit's root, by path under it, and the moment's model.

    Raises
    ------
    InputError
        A bank beyond the aircraft's semi-span, or an aircraft XML the retrofit cannot edit.
    """
    if vehicle.plasma:
        vehicle.refuse("plasma", "already has plasma banks")
    plasma.check_within(vehicle.span_m / 2.0, vehicle.name)
    model_xml = vehicle.aircraft_dir / f"{vehicle.model}.xml"
    text = model_xml.read_bytes().decode("utf-8", errors="replace")
    tree = ET.fromstring(text.encode())
    metrics = tree.find("metrics")
    from plasma_fcs.vehicles.jsbsim_vehicle import _AREA_M2, _number

    area = _number(None if metrics is None else metrics.find("wingarea"), _AREA_M2, "FT2")
    model = plasma_model(plasma.actuator, vehicle.span_m, vehicle.chord_m, area, tree)
    where = f"from {plasma.path.name}"
    files: dict[str, bytes] = {}
    sources: dict[str, str] = {}  # each copy's original, to map JSBSim's FILE:LINE back
    base = f"aircraft/{vehicle.model}"
    for path in _aircraft_files(vehicle):
        rel = f"{base}/{path.relative_to(vehicle.aircraft_dir).as_posix()}"
        files[rel] = path.read_bytes()
        sources[rel] = str(path.resolve())
    files[f"{base}/{vehicle.model}.xml"] = _edited_model(text, vehicle, model, where).encode()
    sources[f"{base}/{vehicle.model}.xml"] = str(model_xml.resolve())
    own = jsbsim_root() / "aircraft"
    for rel in HAND_WRITTEN:
        files[f"{base}/{OWN}/{Path(rel).name}"] = (own / rel).read_bytes()
    files[f"{base}/{OWN}/retrofit_controls.xml"] = controls_xml().encode()
    files[f"{base}/{IC_STEM}.xml"] = initial_condition_xml(
        vehicle.reference_airspeed_m_s, vehicle.engines
    ).encode()
    root = vehicle.root
    for folder in ("engine", "systems"):
        source = root / folder
        if source.is_dir():
            for path in sorted(p for p in source.rglob("*") if p.is_file()):
                rel = f"{folder}/{path.relative_to(source).as_posix()}"
                files[rel] = path.read_bytes()
                sources[rel] = str(path.resolve())
    files[SOURCES_FILE] = write_sources(sources)
    return files, model


def _digest(files: dict[str, bytes]) -> str:
    """Hash of a retrofit's content: its files (they hold the aircraft's, the plasma file's
    numbers and the generator's output) and the package's version."""
    h = hashlib.sha256(VERSION.encode())
    for rel in sorted(files):
        h.update(b"\0" + rel.encode() + b"\0" + files[rel])
    return h.hexdigest()[:16]


def retrofit(vehicle: JSBSimVehicle, plasma_path: str | Path) -> Retrofit:
    """Retrofit the plasma banks of ``plasma_path`` onto ``vehicle`` (once per content).

    Parameters
    ----------
    vehicle : JSBSimVehicle
        A JSBSim aircraft (`plasma_fcs.vehicles.jsbsim_vehicle.resolve`), without plasma.
    plasma_path : str or Path
        The ``--plasma`` file.

    Returns
    -------
    Retrofit
        Its ``vehicle`` flies free with plasma.

    Raises
    ------
    InputError
        For a bad plasma file, a bank beyond the span, a vehicle that is not a JSBSim aircraft
        or already has plasma; nothing is written then.

    Examples
    --------
    >>> from plasma_fcs.vehicles.jsbsim_vehicle import resolve
    >>> from plasma_fcs.vehicles.root import jsbsim_root
    >>> done = retrofit(resolve("c172x"), jsbsim_root() / "airframes" / "plasma_banks_c172.toml")
    >>> done.vehicle.plasma, done.vehicle.kind, done.vehicle.model
    (True, 'free_flight', 'c172x')
    """
    if not isinstance(vehicle, JSBSimVehicle):
        raise InputError(
            f"plasma: the vehicle {getattr(vehicle, 'name', vehicle)!r} is not a JSBSim aircraft "
            "(plasma is retrofitted onto a name the jsbsim package ships or a folder holding one)"
        )
    plasma = load_plasma(plasma_path)
    files, model = retrofit_files(vehicle, plasma)
    root = cache_dir().parent / "retrofits" / f"{vehicle.model}-{_digest(files)}"
    marker = root / "aircraft" / vehicle.model / f"{vehicle.model}.xml"
    if not marker.is_file():
        try:
            root.parent.mkdir(parents=True, exist_ok=True)
            staging = Path(tempfile.mkdtemp(prefix=".retrofit-", dir=root.parent))
            try:
                for rel, content in files.items():
                    path = staging / "root" / rel
                    path.parent.mkdir(parents=True, exist_ok=True)
                    path.write_bytes(content)
                try:
                    os.replace(staging / "root", root)
                except OSError:  # another process wrote the same content first
                    if not marker.is_file():
                        raise
            finally:
                shutil.rmtree(staging, ignore_errors=True)
        except OSError as error:
            raise os_error(f"plasma: the retrofit cache {root.parent}", error) from None
    flying = dataclasses.replace(
        vehicle,
        name=f"{vehicle.model}+plasma",
        initial_condition=f"{vehicle.model}/{IC_STEM}",
        plasma=True,
        root=root,
        aircraft_dir=root / "aircraft" / vehicle.model,
        shipped=False,
        plasma_lag_s=plasma.actuator.lag_s,
        plasma_power_W=side_power_W(plasma.actuator, "left"),
        plasma_body_force_N_per_m=plasma.actuator.body_force_N_per_m,
        plasma_power_W_per_m=PAPER_POWER_W_PER_M
        if plasma.actuator.power_W_per_m is None
        else plasma.actuator.power_W_per_m,
        plasma_power_right_W=None
        if plasma.actuator.mirrored
        else side_power_W(plasma.actuator, "right"),
        description=f"{vehicle.description}, with the plasma banks of {plasma.path} retrofitted",
    )
    return Retrofit(vehicle=flying, original=vehicle, plasma=plasma, model=model)
