"""``plasma-fcs build-aircraft FILE.toml --out DIR``: an airframe description as a JSBSim root.

The description is read and checked first (every refusal one line naming the file, the line
and the key, exit status 2, nothing written); then ``DIR/aircraft/<name>/`` and ``DIR/engine/``
are written whole (`plasma_fcs.vehicles.airframe_build.build_root`), and the command prints
what the aerodynamics were derived from: the reading of the section, the lift slope against
Helmbold's and lifting line's, the Oswald factor and its source, and the roll damping of strip
theory against lifting line.
"""

from __future__ import annotations

__all__ = ["add_build_aircraft_command"]


def add_build_aircraft_command(sub) -> None:
    """Register ``build-aircraft`` on the subparsers ``sub``."""
    parser = sub.add_parser(
        "build-aircraft",
        help="build a JSBSim aircraft from an airframe description (TOML)",
        description="Read an airframe description (TOML; docs/airframes.md), check it, and write "
        "a self-contained JSBSim root into DIR: aircraft/<name>/ with its systems, and the "
        "engine. The stock runner (jsbsim --root=DIR) and jsbsim.FGFDMExec(DIR) load it; "
        "--aircraft FILE.toml on the other commands builds it on the fly instead.",
    )
    parser.add_argument("description", metavar="FILE.toml", help="the airframe description")
    parser.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="the JSBSim root to write (created if missing; an aircraft of the same name in it "
        "is not replaced)",
    )
    parser.set_defaults(handler=_run)


def _run(args) -> int:
    from pathlib import Path

    from plasma_fcs.errors import InputError
    from plasma_fcs.vehicles.airframe import load_airframe
    from plasma_fcs.vehicles.airframe_build import build_root
    from plasma_fcs.vehicles.airframe_rig import wing_aero

    if not str(args.description).endswith(".toml"):
        raise InputError(
            f"FILE.toml: an airframe description ends in .toml, got {args.description!r}"
        )
    airframe = load_airframe(args.description)
    out = Path(args.out)
    if not out.parent.is_dir():
        raise InputError(f"--out: the folder {out.parent} does not exist")
    build_root(airframe, out)
    aero = wing_aero(airframe)
    facts = aero.facts
    section = airframe.wing.section
    wing = airframe.wing
    print(
        f"built {airframe.name} ({airframe.kind.replace('_', ' ')}) into {out}/aircraft/{airframe.name}/"
    )
    print(
        f"  wing        {airframe.wing.span_m:g} m x {airframe.wing.chord_m:g} m, A = {facts['aspect_wing']:.4g}, S = {airframe.wing.area_m2:.4g} m^2"
    )
    print(
        f"  section     {section.source}, read {section.reading}: lift slope {facts['slope_wing']:.4f} /rad (Helmbold {facts['a_ar10']:.4f}, tunnel {facts['slope']:.4f})"
    )
    if wing.tapered or wing.sweep_deg:
        print(
            f"  planform    root chord {wing.chord_m:g} m, taper {wing.taper_ratio:g}, "
            f"sweep {wing.sweep_deg:g} deg: MAC {wing.mac_m:.4g} m (the reference chord)"
        )
    print(f"  induced     e = {facts['oswald_e']:.4f}")
    if aero.plasma_drag_note:
        print(f"  plasma drag {aero.plasma_drag_note.split(':')[1].strip().lower()}")
    print(
        f"  roll damp.  C_l_p strip theory {facts['clp_damping_strip']:.4f}, lifting line {facts['clp_damping_lifting_line']:.4f}"
    )
    print(
        f"  plasma      C_lp({airframe.plasma.calibration.alpha_deg:g} deg) = {facts['clp_r1']:.6f}, {facts['calibration']:.4f} times strip theory"
    )
    print(f"  mass        {airframe.mass.mass_kg:.4g} kg, Ixx {airframe.mass.ixx_kg_m2:.4g} kg m^2")
    if airframe.kind == "free_flight":
        from plasma_fcs.vehicles.airframe_vlm import derivatives_method

        method = derivatives_method(airframe)
        document = airframe.free_flight.derivatives_file
        source = {
            "file": f"the document {document.name if document else ''}",
            "avl": "AVL run on the description, cross-checked by AeroSandbox",
            "aerosandbox": "AeroSandbox's vortex lattice (lateral-directional) and textbook "
            "estimates (longitudinal, controls)",
            "estimates": "textbook estimates (no derivatives_file; AeroSandbox not asked for or "
            "not installed)",
        }[method]
        print(f"  derivatives {source}")
    print(
        f"  run it      jsbsim --root={out} --aircraft={airframe.name} ...  or  --aircraft {args.description}"
    )
    return 0
