"""Build ``aircraft/plasma_uav/``: the plasma wing on a small UAV, for 6-DOF free flight.

Two steps, so that the tests never need the vortex-lattice codes:

1. ``python tools/build_uav.py --vlm`` (needs the ``build`` extra: ``pip install ".[build]"``)
   lays out the geometry below, runs two vortex-lattice codes on it - AVL (Drela & Youngren,
   through ``pyavl-wrapper``) as the source of every derivative, and AeroSandbox's VLM as the
   cross-check of the lateral-directional ones - and writes the derivatives, with their
   provenance and the two codes' differences, to ``tools/data/plasma_uav_derivatives.json``.
2. ``python tools/build_uav.py`` (numpy only) writes the JSBSim files from that JSON and from the
   committed rig aircraft ``aircraft/plasma_wing/`` (its C_z, C_D and plasma tables, and its
   strip-theory roll system), so that the wing flies exactly as it does on the rig.
   ``--tail none`` writes ``aircraft/plasma_uav_tailless/`` instead: the same aircraft with
   the tail's lateral-directional contribution removed (the wing-alone derivatives), used to
   show that the free-flight roll mode tends to the rig's.

Axes. Geometry (AVL, AeroSandbox) and JSBSim's structural frame: x aft from the wing's leading
edge, y right, z up, metres. The body x-axis lies along the wing chord, so the body angle of
attack is the wing's. The derivatives are stability-axis ones (AVL's own; AeroSandbox's body-axis
ones are rotated by alpha), non-dimensional rates p b / 2V, q c / 2V, r b / 2V, per radian;
JSBSim applies the moments in its STABILITY frame.

Layout. This script owns the command line and where the files go. The UAV's geometry, masses
and design point are in ``uav_design.py``, the vortex-lattice runs in ``uav_vlm.py``, its
JSBSim templates in ``uav_xml.py``, and what its files share with the rig's in
``aircraft_xml.py``: siblings in ``tools/``, which Python puts on ``sys.path`` when it runs this
script.
"""

from __future__ import annotations

import argparse
import json

from uav_design import ROOT
from uav_vlm import run_vlm
from uav_xml import build_xml

DERIVATIVES_JSON = ROOT / "tools" / "data" / "plasma_uav_derivatives.json"


def main(argv: list[str] | None = None) -> None:
    """Write the UAV's files (after rerunning the vortex-lattice codes with ``--vlm``).

    Parameters
    ----------
    argv : list of str, optional
        The command line after the program name (default: ``sys.argv[1:]``).
    """
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument(
        "--vlm",
        action="store_true",
        help="rerun AVL and AeroSandbox and rewrite the derivatives JSON first",
    )
    parser.add_argument(
        "--tail",
        choices=("full", "none", "both"),
        default="both",
        help="which aircraft to write (default both)",
    )
    args = parser.parse_args(argv)
    if args.vlm:
        DERIVATIVES_JSON.write_text(json.dumps(run_vlm(), indent=2) + "\n")
        print(f"wrote {DERIVATIVES_JSON.relative_to(ROOT)}")
    data = json.loads(DERIVATIVES_JSON.read_text())
    for tail in ("full", "none") if args.tail == "both" else (args.tail,):
        for rel, text in build_xml(data, tail).items():
            path = ROOT / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            print(f"wrote {rel}")


if __name__ == "__main__":
    main()
