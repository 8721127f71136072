"""An airframe description built: a self-contained JSBSim root, its `Vehicle`, and the cache.

* `generated_files`: the text of every file an `Airframe` generates, by path under a JSBSim
  root (the one code path of the built-ins and of users' descriptions);
* `build_root`: a whole JSBSim root in a folder - ``aircraft/<name>/`` with its generated files,
  copies of the hand-written systems and initial condition it flies, and ``engine/`` - loaded
  by the stock ``jsbsim --root=DIR`` runner and by ``jsbsim.FGFDMExec(DIR)``; written into a
  temporary folder beside the target and renamed into place, so that a refusal or a failure
  leaves nothing behind;
* `vehicle_of_toml`: ``--aircraft FILE.toml``: the description built on the fly into a cache
  folder named by the hash of its content (the description, the files it names and the
  package's version), and the `Vehicle` that flies it;
* `write_builtins`: the built-in aircraft from ``airframes/*.toml`` into the package's root.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.outputs import os_error
from plasma_fcs.vehicles.airframe import Airframe, load_airframe
from plasma_fcs.vehicles.airframe_vlm import code_version, derivatives_method
from plasma_fcs.vehicles.dbd import side_power_W
from plasma_fcs.vehicles.root import jsbsim_root
from plasma_fcs.vehicles.vehicle import Vehicle
from plasma_fcs.version import VERSION

__all__ = [
    "build_root",
    "BUILTIN_AIRFRAMES",
    "cache_dir",
    "generated_files",
    "vehicle_of_airframe",
    "vehicle_of_toml",
    "write_builtins",
]

#: The built-in descriptions, in the order they are built (the UAVs read nothing of the rig's
#: files, but the rig is the parent of everything).
BUILTIN_AIRFRAMES = ("plasma_wing", "plasma_wing_ar10", "plasma_uav", "plasma_uav_tailless")
#: Hand-written files each kind flies, under ``aircraft/`` of the package's root: (source folder,
#: file); copied into a built root's ``aircraft/<name>/``.
HAND_WRITTEN = {
    "rig": [
        ("plasma_wing", "Systems/roll_rig.xml"),
        ("plasma_wing", "Systems/bang_bang_law.xml"),
        ("plasma_wing", "Systems/compensated_law.xml"),
        ("plasma_wing", "Systems/plasma_actuator.xml"),
        ("plasma_wing", "Systems/sensors.xml"),
        ("plasma_wing", "rig_wings_level.xml"),
    ],
    "free_flight": [
        ("plasma_wing", "Systems/bang_bang_law.xml"),
        ("plasma_wing", "Systems/compensated_law.xml"),
        ("plasma_wing", "Systems/plasma_actuator.xml"),
        ("plasma_uav", "Systems/uav_autopilot.xml"),
    ],
}
#: The initial-condition file stem of each kind.
IC_STEM = {"rig": "rig_wings_level", "free_flight": "uav_level_15"}


def generated_files(airframe: Airframe, own_systems: bool = True) -> dict[str, str]:
    """The text of every file the description generates, by path under a JSBSim root.

    Parameters
    ----------
    airframe : Airframe
        The description.
    own_systems : bool
        True (a built root): the hand-written systems sit in the aircraft's own ``Systems/``.
        False (the package's root): they are the ``systems_of`` aircraft's, shared.
    """
    if airframe.kind == "rig":
        from plasma_fcs.vehicles.airframe_rig import rig_files

        shared = airframe.systems_of and not own_systems
        return rig_files(airframe, f"../../{airframe.systems_of}/Systems/" if shared else "")
    from plasma_fcs.vehicles.airframe_uav import uav_files

    return uav_files(airframe, own_systems)


def build_root(airframe: Airframe, out_dir: str | Path) -> Path:
    """Write a self-contained JSBSim root for ``airframe`` into ``out_dir``.

    The folder may exist (its other aircraft are kept), but ``aircraft/<name>/`` must not: an
    aircraft is never overwritten in place. Everything is written into a temporary folder and
    renamed into place at the end.

    Returns
    -------
    Path
        ``out_dir``.

    Raises
    ------
    InputError
        If ``out_dir`` is a file, or already holds ``aircraft/<name>``.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"out_dir: {out} exists and is not a folder")
    if (out / "aircraft" / airframe.name).exists():
        raise InputError(
            f"out_dir: {out / 'aircraft' / airframe.name} exists already (not replaced)"
        )
    files = generated_files(airframe, own_systems=True)  # refusals come before any write
    source = jsbsim_root()
    try:
        out.mkdir(parents=True, exist_ok=True)
        _write_root(airframe, files, source, out)
    except OSError as error:
        raise os_error(f"out_dir: {out}", error) from None
    return out


def _write_root(airframe: Airframe, files: dict[str, str], source: Path, out: Path) -> None:
    """Write the root into a temporary folder inside ``out``, then rename it into place."""
    staging = Path(tempfile.mkdtemp(prefix=f".{airframe.name}-", dir=out))
    try:
        folder = staging / "aircraft" / airframe.name
        for rel, text in files.items():
            path = staging / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
        for parent, rel in HAND_WRITTEN[airframe.kind]:
            target = folder / rel
            if target.exists():
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source / "aircraft" / parent / rel, target)
        engines = staging / "engine"
        engines.mkdir()
        for engine in sorted((source / "engine").glob("*.xml")):
            shutil.copyfile(engine, engines / engine.name)
        (out / "aircraft").mkdir(exist_ok=True)
        os.replace(folder, out / "aircraft" / airframe.name)
        if not (out / "engine").exists():
            os.replace(engines, out / "engine")
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def vehicle_of_airframe(airframe: Airframe, root: Path | None) -> Vehicle:
    """The `Vehicle` that flies a built description (``root``: the JSBSim root it is in)."""
    return Vehicle(
        name=airframe.name,
        model=airframe.name,
        initial_condition=f"{airframe.name}/{IC_STEM[airframe.kind]}",
        kind=airframe.kind,
        reference_airspeed_m_s=airframe.reference_airspeed_m_s,
        span_m=airframe.wing.span_m,
        chord_m=airframe.wing.mac_m,  # the reference chord (the chord of a rectangular wing)
        plasma=True,
        sensors=airframe.kind == "rig",
        tail=airframe.kind == "free_flight" and airframe.free_flight.tail,
        root=root,
        description=airframe.description,
        plasma_power_W=side_power_W(airframe.plasma),
    )


def _digest(path: Path, airframe: Airframe) -> str:
    """Hash of what a build depends on: the description, the files it names, the version and
    the generator's own source (so that a changed generator never flies a stale build)."""
    h = hashlib.sha256(VERSION.encode())
    here = Path(__file__).resolve().parent
    for module in sorted([*here.glob("airframe*.py"), here / "paper_tunnel.py"]):
        h.update(b"\0" + module.read_bytes())
    root = jsbsim_root()  # the hand-written systems and the engines a build copies
    for parent, rel in HAND_WRITTEN[airframe.kind]:
        h.update(b"\0" + (root / "aircraft" / parent / rel).read_bytes())
    for engine in sorted((root / "engine").glob("*.xml")):
        h.update(b"\0" + engine.read_bytes())
    if airframe.kind == "free_flight":  # "auto" derivatives depend on what is installed
        method = derivatives_method(airframe)
        h.update(f"\0{method} {code_version('aerosandbox')} {code_version('pyavl')}".encode())
    named = [path, airframe.wing.section.file]
    if airframe.free_flight is not None and airframe.free_flight.derivatives_file is not None:
        named.append(airframe.free_flight.derivatives_file)
    for item in named:
        h.update(b"\0" + Path(item).read_bytes())
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    """Where built descriptions are cached: ``$PLASMA_FCS_CACHE`` or ``~/.cache/plasma-fcs``."""
    base = os.environ.get("PLASMA_FCS_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "plasma-fcs"
    )
    return Path(base) / "airframes"


def vehicle_of_toml(path: str | Path) -> Vehicle:
    """``--aircraft FILE.toml``: build the description (once per content) and return its vehicle.

    Raises
    ------
    InputError
        For every mistake in the description (before anything is written).
    """
    path = Path(path)
    airframe = load_airframe(path)
    root = cache_dir() / f"{airframe.name}-{_digest(path, airframe)}"
    if not (root / "aircraft" / airframe.name / f"{airframe.name}.xml").is_file():
        root.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=".build-", dir=root.parent))
        try:
            build_root(airframe, staging / "root")
            try:
                os.replace(staging / "root", root)
            except OSError:  # another process built the same content first
                if not root.is_dir():
                    raise
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    return vehicle_of_airframe(airframe, root)


def write_builtins(root: Path, airframes_dir: Path) -> list[str]:
    """Write the built-in aircraft's generated files from ``airframes_dir/*.toml`` into the
    JSBSim root ``root`` (files replaced in place); returns the paths written."""
    written = []
    for name in BUILTIN_AIRFRAMES:
        airframe = load_airframe(airframes_dir / f"{name}.toml")
        for rel, text in generated_files(airframe, own_systems=False).items():
            path = root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            written.append(rel)
    return written
